#!/usr/bin/env bash
# Runs every test of the package (gtest, pytest, rostest) and prints one "N passed, N failed, N skipped" line.
# Exits non-zero when any test fails or none ran.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$PWD/log/ros}"
export ROS_HOSTNAME=localhost ROS_MASTER_URI=http://localhost:11311

set +u; source install/setup.bash; set -u
results=build/flextamp/test_results
rm -rf "$results"
colcon test --base-paths . --packages-select flextamp --event-handlers console_cohesion+ summary- || true
python3 scripts/test_summary.py "$results/flextamp"
