#!/usr/bin/python3
"""Counts the test cases in a folder of junit XML results and names the failed and skipped ones;
exit 1 on any failure or none run."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def skip_reason(case):
    """Why a test case was skipped, "" when it ran. gtest writes "file:line" then the reason; older
    gtests mark a skip only by attributes."""
    skipped = case.find("skipped")
    if skipped is not None:
        lines = [line.strip() for line in (skipped.get("message") or skipped.text or "").splitlines() if line.strip()]
        return lines[-1] if lines else "skipped"
    if case.get("result") == "skipped" or case.get("status") == "notrun":
        return "skipped"
    return ""


def count(folder):
    passed, failed, failures, skips = 0, 0, [], []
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
            elif skip_reason(case):
                skips.append(f"{name} ({skip_reason(case)})")
            else:
                passed += 1
    return passed, failed, failures, skips


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "build/flextamp/test_results/flextamp"
    passed, failed, failures, skips = count(folder)
    for name in skips:
        print(f"SKIPPED {name}")
    for name in failures:
        print(f"FAILED {name}")
    print(f"{passed} passed, {failed} failed, {len(skips)} skipped")
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
