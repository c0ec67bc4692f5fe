#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds with warnings as errors and runs the whole test suite
# (GPU tests on lavapipe with the Vulkan validation layer). Usage: bash scripts/test.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
bash scripts/install-deps.sh
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLF_WERROR=ON
cmake --build "$build" --parallel "$(nproc)"
# The CPU Vulkan device keeps the suite deterministic and runnable on machines without a GPU.
export LF_DEVICE="${LF_DEVICE:-cpu}"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)"
