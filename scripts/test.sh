#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds with warnings as errors and runs the whole test suite
# (GPU tests on lavapipe with the Vulkan validation layer), then fuzzes the .lfa reader for a minute.
# Usage: bash scripts/test.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bash scripts/install-deps.sh
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLF_WERROR=ON
cmake --build "$build" --parallel "$(nproc)"
# The CPU Vulkan device keeps the suite deterministic and runnable on machines without a GPU.
export LF_DEVICE="${LF_DEVICE:-cpu}"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)"
# The .lfa reader and decoder front end under libFuzzer with ASan/UBSan, bounded (LF_FUZZ_SECONDS, default
# 60; 0 skips it), in its own clang build folder beside the main one.
fuzz_seconds="${LF_FUZZ_SECONDS:-60}"
if [ "$fuzz_seconds" != 0 ]; then
  bash scripts/fuzz.sh "$fuzz_seconds" "$build-fuzz"
fi
