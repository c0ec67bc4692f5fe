#!/usr/bin/env bash
# The GPU benchmarks in one prepared run (about 3 minutes on a real GPU): the focus benchmark on both
# datasets and strides, the node's live/precomputed/hybrid modes on the synthetic grid and the datasets,
# and the decode benchmark (single-I against all-intra, FFmpeg hardware decoding tried). Each writes its
# JSON (and the focus benchmark its plot) under $OUT, with the device it ran on; the console log is
# there too.
#
# Usage: OUT=dir bash scripts/gpu-bench.sh [--quick]
#   --quick   reduced sizes (lego only, one stride, the default against the baseline, one codec), so the
#             script is known to work on lavapipe (a few minutes on 2 quiet cores) before a GPU is lent.
# The tool comes from a bundle made by scripts/bench-bundle.sh (.bench/, for a machine without this
# project's build dependencies, e.g. the device tool's GPU machines), else it is built here (with ccache when
# it is installed). Datasets: LF_DATASETS, else the bundle's, else ../shared/datasets, beside this checkout or
# beside the main checkout of a git worktree (scripts/datasets-dir.sh); without any, their rows are skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/datasets-dir.sh
quick=0
if [ "${1:-}" = --quick ]; then quick=1; fi
out="${OUT:-out/gpu-bench}"
mkdir -p "$out"
exec > >(tee "$out/gpu-bench.log") 2>&1

if [ -f .bench/tool.tar.xz ]; then
    unpacked=/tmp/lf-bench-tool
    rm -rf "$unpacked" && mkdir -p "$unpacked"
    tar -xJf .bench/tool.tar.xz -C "$unpacked"
    export LD_LIBRARY_PATH="$unpacked/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    tool="$unpacked/bin/lightfield"
    datasets=$(lf_datasets_dir .bench/datasets) || datasets=""
else
    launcher=()
    if command -v ccache > /dev/null; then
        launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
    fi
    cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > /dev/null
    cmake --build build-bench --target lightfield
    tool=build-bench/Source/Tools/lightfield
    datasets=$(lf_datasets_dir) || datasets=""
fi
if [ -z "$datasets" ]; then
    echo "gpu-bench: no datasets (see the line above): the dataset rows are skipped"
    datasets=/nonexistent-lf-datasets
else
    echo "gpu-bench: datasets from $datasets"
fi
cotton="$datasets/hci-cotton"
lego="$datasets/stanford-lego-knights-256"
present=()
for d in "$cotton" "$lego"; do
    if [ -d "$d" ]; then present+=("$d"); else echo "gpu-bench: $d is absent; its rows are skipped"; fi
done

# The machine, for the record; LF_DEVICE=auto prefers a discrete GPU and falls back to lavapipe.
export LF_DEVICE="${LF_DEVICE:-auto}"
{ uname -a; nproc; command -v nvidia-smi > /dev/null && nvidia-smi -L || echo "no nvidia-smi"; } \
    > "$out/machine.txt" 2>&1 || true
cat "$out/machine.txt"

step() { # name, then the command; a failed step is reported and the others still run
    local name="$1"
    shift
    echo "== $name: $*"
    local start=$SECONDS
    if "$@"; then echo "== $name: done in $((SECONDS - start)) s"; else echo "== $name: FAILED ($?)"; failed=1; fi
}
failed=0

if [ "$quick" = 1 ]; then # the smallest dataset only, one stride, the default against the baseline
    if [ -d "$lego" ]; then present=("$lego"); else present=("${present[@]:0:1}"); fi
    strides=(--stride 8)
    configs=(--config "default:" --repeats 1)
    sizes=(128x128)
    codecs=(--codec vp9 --scheme single-i,all-intra --crf-vp9 32 --stride 0 --random-views 10)
    node_datasets=()
else
    strides=(--stride 4 --stride 8)
    configs=()
    sizes=(256x256 1024x1024)
    codecs=(--codec vp9,hevc --scheme single-i,all-intra --crf-vp9 32 --crf-hevc 28 --stride 4 --hardware)
    node_datasets=() # the node needs the capture's field of view: cotton's parameters.cfg has it, lego has none
    if [ -d "$cotton" ]; then node_datasets=("$cotton"); fi
fi

focus_sets=("${present[@]}") # inputs are positional: bench focus and bench decode take every dataset
if [ ${#focus_sets[@]} -gt 0 ]; then
    step focus "$tool" bench focus "${focus_sets[@]}" "${strides[@]}" "${configs[@]}" \
        --json "$out/focus.json" --csv "$out/focus.csv" --png "$out/focus.png"
fi

for size in "${sizes[@]}"; do
    step "node synthetic $size" "$tool" bench node --size "$size" --json "$out/node-synthetic-$size.json"
    for d in "${node_datasets[@]}"; do
        step "node $(basename "$d") $size" "$tool" bench node "$d" --size "$size" \
            --json "$out/node-$(basename "$d")-$size.json"
    done
done

if [ ${#focus_sets[@]} -gt 0 ]; then
    step decode "$tool" bench decode "${focus_sets[@]}" "${codecs[@]}" --json "$out/decode.json"
fi

echo "gpu-bench: results in $out"
exit "$failed"
