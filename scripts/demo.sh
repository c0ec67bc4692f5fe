#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds, and runs the main job on the bundled content: novel views
# and focus maps of the generated demo light field, written to out/demo. Usage: bash scripts/demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"
mkdir -p out/demo
./build/Source/Tools/lightfield render build/Content/layered --view 1.5,1.5 --view 2.5,2.5 --view 3.25,1.75 --out out/demo
echo "demo: images written to out/demo"
