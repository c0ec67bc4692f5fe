#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds, and runs the main job on the bundled content: the glTF sample
# scene host renders the generated gallery (a room with a window and a display box showing the light field
# captured from the generated depth_study scene at build time), a camera walk past the window and around the
# box, to out/demo/demo.mp4 plus a few stills, and prints per-stage frame timings.
# Usage: bash scripts/demo.sh            (LF_DEVICE=gpu|cpu|auto picks the Vulkan device; lavapipe works)
# It also renders novel views of the generated layered light field and two frames of the render-graph
# node on it (through a window off the camera plane, beside a box).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"
mkdir -p out/demo
./build/Samples/SceneHost/lightfield-scene build/Content/scenes/gallery.gltf --out out/demo \
    --video out/demo/demo.mp4 --size 320x180 --frames 48 --fps 12 --stills 0,16,32,47 \
    --timings-json out/demo/timings.json
./build/Source/Tools/lightfield render build/Content/layered --view 1.5,1.5 --view 2.5,2.5 --view 3.25,1.75 --out out/demo
# The render-graph node on the same content (it needs the capture field of view and a d0 that puts the
# whole focus range at finite depth): through a window from off the camera plane, and beside a box. A box
# shows only the content inside it, so it reaches 6 cells beyond the outer views to hold the layers.
node="./build/Source/Tools/lightfield node-render build/Content/layered --fov 0.8 --d0 3 --size 256x256"
$node --eye 0.15,0.1,0.4 --target -0.1,-0.05,-3 --out out/demo/node_window.png
$node --proxy box --margin 6 --eye 0.5,0.3,0.5 --target 0,0,-1.5 --out out/demo/node_box.png
echo "demo: video, stills and images written to out/demo"
