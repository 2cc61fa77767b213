"""Replacing one generated section of a markdown file, written whole."""
import os
import re
from pathlib import Path


def replace_section(path, name, text):
    """Puts text between <!-- name:begin --> and <!-- name:end --> (appended when absent)."""
    path = Path(path)
    old = path.read_text() if path.exists() else ""
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    block = f"{begin}\n{text}{end}"
    new = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: block, old, flags=re.S) if begin in old \
        else old + "\n" + block + "\n"
    tmp = path.with_suffix(".tmp")
    tmp.write_text(new)
    os.replace(tmp, path)
