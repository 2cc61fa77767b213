#!/usr/bin/env bash
# `make check-tsan`: the motion core's gtests built with ThreadSanitizer (build-tsan/, plain CMake),
# then run. Any report fails. Left out: the IK tests, whose time limits are for an uninstrumented
# build (ThreadSanitizer makes the core about ten times slower). libompl and libfcl are not
# instrumented: what they do inside is not seen.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
bash scripts/install_deps.sh
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DFLEXTAMP_TSAN=ON -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_DEVEL_PREFIX="$PWD/build-tsan/devel" >/dev/null
make -C build-tsan -j2 kautham_core_tests
echo "== kautham_core_tests (ThreadSanitizer)"
TSAN_OPTIONS="halt_on_error=0 exitcode=66" build-tsan/devel/lib/flextamp/kautham_core_tests --gtest_filter=-InverseKinematics.*
