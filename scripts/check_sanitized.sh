#!/usr/bin/env bash
# `make check-asan` / `make check-tsan`: gtests built with a sanitizer (plain CMake, only the test
# binaries and what they link), then run; any report fails.
#   asan: AddressSanitizer and UBSan (build-asan/), the motion core's and ff's gtests. ff's
#         BenchmarkSubset is left out: its 60 s per instance is for an uninstrumented build.
#   tsan: ThreadSanitizer (build-tsan/), the motion core's gtests but the IK tests, whose time
#         limits are for an uninstrumented build (the core runs about ten times slower).
# libompl and libfcl are not instrumented: what they do inside is not seen.
set -euo pipefail
cd "$(dirname "$0")/.."
kind="${1:?usage: scripts/check_sanitized.sh asan|tsan}"
case "$kind" in
  asan) option=FLEXTAMP_SANITIZE; targets="kautham_core_tests ff_tests" ;;
  tsan) option=FLEXTAMP_TSAN; targets="kautham_core_tests" ;;
  *) echo "check_sanitized.sh: expected asan or tsan, got '$kind'" >&2; exit 64 ;;
esac
export PATH="/usr/bin:$PATH"
bash scripts/install_deps.sh
cmake -S . -B "build-$kind" -DCMAKE_BUILD_TYPE=Release -D"$option"=ON -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_DEVEL_PREFIX="$PWD/build-$kind/devel" >/dev/null
make -C "build-$kind" -j2 $targets
bin="build-$kind/devel/lib/flextamp"
status=0
if [ "$kind" = asan ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1
  echo "== kautham_core_tests (ASan + UBSan)"
  "$bin/kautham_core_tests" || status=1
  echo "== ff_tests (ASan + UBSan)"
  "$bin/ff_tests" --gtest_filter=-BenchmarkSubset.* || status=1
else
  echo "== kautham_core_tests (ThreadSanitizer)"
  TSAN_OPTIONS="halt_on_error=0 exitcode=66" "$bin/kautham_core_tests" --gtest_filter=-InverseKinematics.* || status=1
fi
exit $status
