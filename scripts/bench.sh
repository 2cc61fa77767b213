#!/usr/bin/env bash
# The benchmarks that print figures (see docs/benchmarks.md): motion planning against a Kautham-like
# baseline in the same run, then how promptly ff stops at its time and memory limits (figures the
# unit tests do not assert on: wall-clock time belongs here). `make bench` builds first.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
python3 bench/run_motion.py "$@"
python3 ff/bench/limits.py
