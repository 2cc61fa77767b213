#!/usr/bin/env bash
# Fuzzes the PDDL parser with libFuzzer for SECONDS (default 600). Seeds: the demo and test PDDL.
# Crashing inputs land in ff/fuzz/regressions/ (replayed by the gtest FuzzRegressions).
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-600}"
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
command -v clang++ >/dev/null || $SUDO apt-get install -y -qq --no-install-recommends clang
major=$(clang++ --version | sed -n 's/.*version \([0-9]*\).*/\1/p' | head -1)
ls /usr/lib/llvm-"$major"/lib/clang/*/lib/linux/libclang_rt.fuzzer-*.a >/dev/null 2>&1 ||
  $SUDO apt-get install -y -qq --no-install-recommends "libclang-rt-$major-dev"
work="${TMPDIR:-/tmp}/flextamp-fuzz"
mkdir -p "$work/corpus"
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -I../include ../src/*.cpp fuzz_parser.cpp -o "$work/fuzz_parser"
cp ../../demo/tiago_kitchen/pddl/*.pddl ../../test/data/pddl/*.pddl regressions/* "$work/corpus/" 2>/dev/null || true
"$work/fuzz_parser" "$work/corpus" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$PWD/regressions/" -print_final_stats=1
