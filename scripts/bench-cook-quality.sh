#!/bin/bash
# Issue 15 must-show 4: what the default `--quality auto` chooses per asset, and what that choice costs in
# the full stride-k protocol (docs/benchmarks.md "Cook quality"). For each light field: one default cook
# (its chosen CRF and bit depth, the sample's loss, the search's time), then `bench decode` at exactly those
# settings (rendered PSNR of the protocol's novel views from the decoded inputs against the uncooked ones),
# and at the fixed baselines CRF 20 and 26 / 4:4:4 8-bit.
# Heavy (minutes per dataset): run it once under nice. Usage: scripts/bench-cook-quality.sh [WORK_DIR]
# (default /tmp/lf-cook-quality); LIGHTFIELD names the tool (default build/Source/Tools/lightfield), CODEC the
# codec (vp9, the default, or hevc).
set -eu
ROOT=$(pwd)
W=${1:-/tmp/lf-cook-quality}
CODEC=${CODEC:-vp9}
mkdir -p "$W"
# A copy of the tool, so a rebuild during the run cannot change what is measured.
cp "$(realpath "${LIGHTFIELD:-build/Source/Tools/lightfield}")" "$W/lightfield-bench"
L=$W/lightfield-bench
log() { echo "$(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg) :: $*" | tee -a "$W/bench.log"; }
# name folder stride
for entry in "hci-cotton $ROOT/../shared/datasets/hci-cotton 4" \
             "lego $ROOT/../shared/datasets/stanford-lego-knights-256 4" \
             "depth_study $ROOT/build/Content/scenes/depth_study_capture/lightfield 2" \
             "still_life $ROOT/build/Content/scenes/still_life_capture/lightfield 2"; do
    set -- $entry
    name=$1 folder=$2 stride=$3
    log "cook $name (--quality auto, $CODEC)"
    /usr/bin/time -f "$name cook wall %e s user %U s" -a -o "$W/times.log" \
        "$L" cook "$folder" "$W/$name.lfa" --codec "$CODEC" > "$W/$name.cook.out" 2>&1
    settings=$(grep '^settings:' "$W/$name.cook.out")
    crf=$(echo "$settings" | sed -E 's/.* crf=([0-9]+) .*/\1/')
    depth=$(echo "$settings" | sed -E 's/.* bit-depth=([0-9]+) .*/\1/')
    log "$name chose crf $crf, $depth-bit: $(grep '^quality:' "$W/$name.cook.out")"
    log "bench decode $name at crf $crf / $depth-bit / 4:4:4, stride $stride"
    /usr/bin/time -f "$name bench wall %e s user %U s" -a -o "$W/times.log" \
        "$L" bench decode "$folder" --codec "$CODEC" --scheme single-i --random-views 1 --stride "$stride" \
        --crf-"$CODEC" "$crf" --chroma 444 --bit-depth "$depth" --json "$W/$name.json" > "$W/$name.bench.out" 2>&1
    log "bench decode $name at the baselines crf 20 and 26 / 8-bit / 4:4:4"
    "$L" bench decode "$folder" --codec "$CODEC" --scheme single-i --random-views 1 --stride "$stride" \
        --crf-"$CODEC" 20,26 --chroma 444 --bit-depth 8 --json "$W/$name.base.json" > "$W/$name.base.out" 2>&1
    log "done $name"
done
cat "$W/times.log"
