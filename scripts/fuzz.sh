#!/usr/bin/env bash
# Builds the libFuzzer target for the .lfa reader and decoder front end with clang, ASan and UBSan, and
# runs it for a bounded time over the generated seed corpus. Any finding (crash, sanitizer report, leak,
# timeout) fails the script and leaves the reproducer in the build folder.
# Usage: bash scripts/fuzz.sh [seconds (default 60)] [build-dir (default build-fuzz)]
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
seconds="${1:-60}"
build="${2:-build-fuzz}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
      -DCMAKE_CXX_COMPILER=clang++ -DLF_BUILD_FUZZERS=ON -DLF_BUILD_TESTS=OFF -DLF_BUILD_TOOLS=OFF -DLF_WERROR=ON
cmake --build "$build" --target lf_fuzz_lfa lf_fuzz_corpus --parallel "$(nproc)"
corpus="$build/Tests/Fuzz/corpus"
mkdir -p "$corpus"
cd "$build/Tests/Fuzz"
# New inputs go to corpus/ (kept between runs); seeds/ is read only. -timeout: one input taking longer is
# a finding; -rss_limit_mb bounds memory like the reader's limits promise.
# lsan.supp: leaks inside x265 itself (see the file).
export LSAN_OPTIONS="suppressions=$root/Tests/Fuzz/lsan.supp"
./lf_fuzz_lfa -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 corpus seeds
