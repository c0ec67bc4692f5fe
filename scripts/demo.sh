#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds, and runs the main job on the bundled content: the glTF sample
# scene host renders the generated gallery (a room with a window and a display box showing the light field
# captured from the generated depth_study scene at build time), a camera walk past the window and around the
# box, to out/demo/demo.mp4 plus a few stills, and prints per-stage frame timings.
# Usage: bash scripts/demo.sh            (LF_DEVICE=gpu|cpu|auto picks the Vulkan device; lavapipe works)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"
mkdir -p out/demo
./build/Samples/SceneHost/lightfield-scene build/Content/scenes/gallery.gltf --out out/demo \
    --video out/demo/demo.mp4 --size 320x180 --frames 48 --fps 12 --stills 0,16,32,47 \
    --timings-json out/demo/timings.json
echo "demo: video and stills written to out/demo"
