#!/bin/bash
# Issue 15 must-show 3: wall time of a 27 x 27 x 960 x 640 cook on this machine, one process against two
# shards run in parallel, the merge alone, and one shard of 64 (the 64-machine projection, docs/benchmarks.md
# "Sharded cook wall time"). Heavy (about a gigabyte of PNGs, minutes of CPU per cook): run it on a quiet
# machine, `uptime` first. Usage: scripts/bench-cook-shards.sh [WORK_DIR] (default /tmp/lf-cook-shards);
# LIGHTFIELD names the tool (default build/Source/Tools/lightfield). Writes WORK_DIR/times.log, bench.log and
# load.log (the load average every 15 s).
# The cooks use the default settings (--quality auto). The one-process cook searches for its quality itself;
# the sharded cook chooses it once (--choose-quality, as lightfield_cook(... SHARDS) does) and its shards read
# the choice (--quality-from). The tool's "time:" line in NAME.out splits each cook's stages.
set -eu
W=${1:-/tmp/lf-cook-shards}
mkdir -p "$W"
# A copy of the tool, so a rebuild during the run cannot change what is measured.
cp "$(realpath "${LIGHTFIELD:-build/Source/Tools/lightfield}")" "$W/lightfield-bench"
L=$W/lightfield-bench
cd "$W"
while sleep 15; do echo "$(date -u +%H:%M:%S) $(cut -d' ' -f1-3 /proc/loadavg)" >> load.log; done &
sampler=$!
trap 'kill $sampler' EXIT
log() { echo "$(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg) :: $*" | tee -a bench.log; }
timed() {
    local name=$1; shift
    log "start $name"
    /usr/bin/time -f "$name wall %e s user %U s sys %S s maxrss %M KB" -a -o times.log "$@" > "$name.out" 2> "$name.err"
    log "end $name"
}
[ -f grid27/lightfield.json ] || timed synth "$L" synth grid27 --scene layered --grid 27x27 --size 960x640
rm -f whole.lfa quality.txt p1.lfp p2.lfp merged.lfa s64.lfp
timed whole "$L" cook grid27 whole.lfa
timed choose "$L" cook grid27 quality.txt --choose-quality
log "start shards 1/2 and 2/2 together"; start=$(date +%s.%N)
timed shard1of2 "$L" cook grid27 p1.lfp --shard 1/2 --quality-from quality.txt & first=$!
timed shard2of2 "$L" cook grid27 p2.lfp --shard 2/2 --quality-from quality.txt & second=$!
wait $first $second
log "end shards: $(echo "$(date +%s.%N) - $start" | bc) s wall for both"
timed merge "$L" cook --merge p1.lfp p2.lfp merged.lfa
if cmp -s merged.lfa whole.lfa; then log "merged.lfa == whole.lfa (bytes)"; else log "merged.lfa DIFFERS from whole.lfa"; fi
timed shard1of64 "$L" cook grid27 s64.lfp --shard 1/64 --quality-from quality.txt
ls -l whole.lfa quality.txt p1.lfp p2.lfp merged.lfa s64.lfp | tee -a bench.log
cat times.log
grep -h "^time:" whole.out choose.out shard1of2.out shard2of2.out merge.out shard1of64.out | tee -a bench.log
