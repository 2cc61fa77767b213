"""scripts/test_summary.py: the "N passed, N failed, N skipped" line of `make test`, the skipped
tests named with their reason (a benchmark subset skipped where its suite is absent says so)."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
SUMMARY = ROOT / "scripts" / "test_summary.py"

# As gtest 1.12 writes them: a GTEST_SKIP has a <skipped> element whose message starts with file:line.
GTEST = """<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="3" failures="1" disabled="0" errors="0" name="AllTests">
  <testsuite name="Planner" tests="3" failures="1" disabled="0" skipped="1" errors="0">
    <testcase name="Solves" status="run" result="completed" classname="Planner" />
    <testcase name="Breaks" status="run" result="completed" classname="Planner">
      <failure message="boom" type=""><![CDATA[boom]]></failure>
    </testcase>
    <testcase name="QuickInstances" status="run" result="skipped" classname="BenchmarkSubset">
      <skipped message="ff/test/test_planner.cpp:419&#x0A;no benchmark suite at /x/shared"><![CDATA[ff/test/test_planner.cpp:419
no benchmark suite at /x/shared]]></skipped>
    </testcase>
  </testsuite>
</testsuites>
"""
PYTEST = """<?xml version="1.0" encoding="utf-8"?><testsuites><testsuite name="pytest" tests="2">
<testcase classname="test_rviz" name="test_picture"><skipped type="pytest.skip" message="Xvfb cannot start">x.py:3: Xvfb cannot start</skipped></testcase>
<testcase classname="test_rviz" name="test_other" />
</testsuite></testsuites>
"""


def summarise(folder):
    return subprocess.run([sys.executable, str(SUMMARY), str(folder)], capture_output=True, text=True)


def test_counts_and_names_the_skipped_tests(tmp_path):
    (tmp_path / "gtest-ff_tests.xml").write_text(GTEST)
    (tmp_path / "pytest-rviz.xml").write_text(PYTEST)
    out = summarise(tmp_path)
    lines = out.stdout.splitlines()
    assert lines[-1] == "2 passed, 1 failed, 2 skipped"
    assert "SKIPPED gtest-ff_tests: BenchmarkSubset.QuickInstances (no benchmark suite at /x/shared)" in lines
    assert "SKIPPED pytest-rviz: test_rviz.test_picture (Xvfb cannot start)" in lines
    assert "FAILED gtest-ff_tests: Planner.Breaks" in lines
    assert out.returncode == 1


def test_green_with_skips_and_red_when_nothing_ran(tmp_path):
    (tmp_path / "pytest-rviz.xml").write_text(PYTEST)
    out = summarise(tmp_path)
    assert out.stdout.splitlines()[-1] == "1 passed, 0 failed, 1 skipped"
    assert out.returncode == 0
    (tmp_path / "pytest-rviz.xml").unlink()
    assert summarise(tmp_path).returncode == 1
