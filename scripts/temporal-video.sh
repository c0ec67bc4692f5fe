#!/usr/bin/env bash
# Issue 12 must-show 5: the gallery walk (the scene's animated camera) drawn by the render-graph node twice per
# frame, interleaved — the full live focus scan (left) and the live scan with the temporal prior (right) — and
# written side by side to OUT/camera.mp4 by the scene host's own video writer (FFmpeg's libraries, H.264 where
# the build has libx264). The scene host scores both against the rasterised truth and prints, per path, the
# temporal error of each beside its PSNR (the "temporal" column: covered pixels; the JSON also has the seen
# pixels' figure); this script repeats the two temporal errors at the end.
#
# Usage: bash scripts/temporal-video.sh [OUT] [WxH]     (default out/temporal-video, 128x72)
# Needs a build (build/, or BUILD=dir; EVAL=file for another scene-eval binary) with the generated gallery;
# a few minutes on lavapipe at the default size (LF_DEVICE=cpu|gpu|auto picks the Vulkan device).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
evaluate=${EVAL:-$build/Samples/SceneHost/lightfield-scene-eval}
out=${1:-out/temporal-video}
size=${2:-128x72}
mkdir -p "$out"
"$evaluate" "$build/Content/scenes/gallery.gltf" --path camera \
    --compare-prior --size "$size" --video "$out" --json "$out/camera.json" | tee "$out/eval.txt"
python3 - "$out/camera.json" <<'EOF'
import json, sys
report = json.load(open(sys.argv[1]))
for path in report["paths"]:
    summary = path.get("summary", {})
    label = "temporal prior" if path["name"].endswith("[prior]") else "full scan"
    print(f"{label:15s} temporal error {summary.get('temporal_error_mean', float('nan')):.5f} (covered), "
          f"{summary.get('temporal_error_seen_mean', float('nan')):.5f} (seen), "
          f"seen PSNR mean {summary.get('psnr_seen_mean', float('nan')):.2f} dB")
print(f"video: {sys.argv[1].rsplit('/', 1)[0]}/camera.mp4 (left: full scan, right: temporal prior)")
EOF
