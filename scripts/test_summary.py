#!/usr/bin/python3
"""Counts the test cases in a folder of junit XML results; exit 1 on any failure or none run."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def count(folder):
    passed, failed, skipped, failures = 0, 0, 0, []
    for path in sorted(Path(folder).glob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as err:
            failed += 1
            failures.append(f"{path.name}: unreadable result ({err})")
            continue
        for case in root.iter("testcase"):
            name = f"{path.stem}: {case.get('classname', '')}.{case.get('name', '')}"
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                failures.append(name)
            elif case.find("skipped") is not None:
                skipped += 1
            else:
                passed += 1
    return passed, failed, skipped, failures


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "build/flextamp/test_results/flextamp"
    passed, failed, skipped, failures = count(folder)
    for name in failures:
        print(f"FAILED {name}")
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
