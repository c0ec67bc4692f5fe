#!/usr/bin/env bash
# Packs what scripts/gpu-bench.sh needs on a machine that has a GPU driver but none of this project's build
# dependencies (the device tool's GPU machines: no Debian packages, no network) into .bench/ (git-ignored):
#   .bench/tool.tar.xz   the release `lightfield` tool and every shared library it loads but the C
#                        library's own, taken from this machine;
#   .bench/datasets/     the datasets (../shared/datasets or LF_DATASETS), which do not travel otherwise.
# The device tool carries at most 64 MiB, and FFmpeg's dependency closure is most of it: libraries that
# libavcodec links for codecs the project never uses (codec2, SVG, ICU through libxml2, the AV1 encoders,
# JPEG XL) are replaced by generated stubs that export the same symbols and do nothing (the loader binds
# them at start-up; nothing the benchmarks run ever calls them).
# Usage: bash scripts/bench-bundle.sh [build-dir]      (default: build; built first when absent)
# Then: device run with carry [".bench", ".gl"], command: "for f in .gl/*.deb; do dpkg -x $f /; done;
#       ldconfig; bash scripts/gpu-bench.sh" (see docs/benchmarks.md "GPU benchmarks").
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
if [ ! -x "$build/Source/Tools/lightfield" ]; then
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
    cmake --build "$build" --target lightfield
fi
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/bin" "$stage/lib"
cp "$build/Source/Tools/lightfield" "$stage/bin/"
strip "$stage/bin/lightfield"

# Libraries the codecs this project uses (VP9, HEVC) never reach; stubbed, not shipped.
stubbed='^lib(codec2|rsvg-2|icudata|icuuc|icui18n|SvtAv1Enc|aom|rav1e|jxl|jxl_threads|cairo|pango|gdk_pixbuf)[.-]'
stub_library() { # real library path → a stub with its SONAME, its exported symbols and their versions
    local real="$1" name
    name=$(basename "$real")
    nm -D --defined-only "$real" | awk -v c="$stage/$name.c" -v m="$stage/$name.map" '
        $2 == "A" { next }                                  # version nodes themselves
        {
            split($3, part, "@"); symbol = part[1]; version = (part[3] != "") ? part[3] : ""
            if (seen[symbol]++) next
            if ($2 ~ /[TtWi]/) print "void " symbol "(void) {}" > c; else print "char " symbol "[64];" > c
            if (version != "") nodes[version] = nodes[version] " " symbol ";"
        }
        END {
            n = 0
            for (v in nodes) print v " { global:" nodes[v] ((++n == 1) ? " local: *;" : "") " };" > m
        }'
    local script=()
    if [ -s "$stage/$name.map" ]; then script=(-Wl,--version-script="$stage/$name.map"); fi
    cc -shared -fPIC -w -o "$stage/lib/$name" -Wl,-soname,"$(objdump -p "$real" | awk '/SONAME/ {print $2}')" \
        "${script[@]}" "$stage/$name.c"
    rm -f "$stage/$name.c" "$stage/$name.map"
}
ldd "$build/Source/Tools/lightfield" | awk '$3 ~ /^\// {print $3}' | while read -r lib; do
    name=$(basename "$lib")
    case "$name" in libc.so.* | libm.so.* | libdl.so.* | librt.so.* | libpthread.so.* | ld-linux*) continue ;; esac
    if [[ "$name" =~ $stubbed ]]; then stub_library "$lib"; else cp -L "$lib" "$stage/lib/" && strip "$stage/lib/$name" || true; fi
done
# The bundle must run: its own libraries only, the tool's help answered.
LD_LIBRARY_PATH="$stage/lib" "$stage/bin/lightfield" --help > /dev/null
mkdir -p .bench
tar -cJf .bench/tool.tar.xz -C "$stage" bin lib
rm -rf .bench/datasets
mkdir -p .bench/datasets
. scripts/datasets-dir.sh
if source=$(lf_datasets_dir); then
    for d in hci-cotton stanford-lego-knights-256; do
        if [ -d "$source/$d" ]; then cp -r "$source/$d" .bench/datasets/; fi
    done
else
    echo "bench-bundle: the bundle carries no datasets (see the line above)"
fi
du -sh .bench/tool.tar.xz .bench/datasets
total=$(du -sm .bench | cut -f1)
echo "bench-bundle: .bench is ${total} MiB (the device tool carries 64 MiB with the working tree)"
