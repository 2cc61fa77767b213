#!/usr/bin/env bash
# `make check-asan`: the gtests of the motion core and of ff built with AddressSanitizer and UBSan
# (build-asan/, plain CMake: only those two binaries and what they link), then run. Any report fails.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="/usr/bin:$PATH"
bash scripts/install_deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DFLEXTAMP_SANITIZE=ON -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_DEVEL_PREFIX="$PWD/build-asan/devel" >/dev/null
make -C build-asan -j2 kautham_core_tests ff_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1
status=0
echo "== kautham_core_tests (ASan + UBSan)"
build-asan/devel/lib/flextamp/kautham_core_tests || status=1
# BenchmarkSubset's 60 s per instance is for an uninstrumented build (Zenotravel p20 takes 13 s).
echo "== ff_tests (ASan + UBSan)"
build-asan/devel/lib/flextamp/ff_tests --gtest_filter=-BenchmarkSubset.* || status=1
exit $status
