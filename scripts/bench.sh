#!/usr/bin/env bash
# The benchmarks that print figures (see docs/benchmarks.md): motion planning against a Kautham-like
# baseline in the same run. `make bench` builds first.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
python3 bench/run_motion.py "$@"
