#!/bin/bash
# Issue 15 item 1 (session 5): which sample should the quality search render? Two samples, both 3 x 3 inputs
# and 4 novel views: s2 = today's 5 x 5 window at stride 2; s4 = a 9 x 9 window at stride 4 (the datasets'
# protocol stride; experiment switch LF_QUALITY_SAMPLE_STRIDE=4, grids >= 9 x 9). Each sample's search (its
# bisection, plus extra candidates LF_QUALITY_EXTRA measured for comparison, never chosen), then the full
# protocol (`bench decode`, GPU renderer on lavapipe) at the candidates, so each sample's prediction can be set
# against the protocol's loss. Two streams in parallel: A = lego, B = cotton then the captures.
# Usage: run.sh A|B (inside `flock /work/.heavy.lock`).
set -u
W=${W:-/tmp/pipeline-q4}
L=/tmp/pipeline-q4/lightfield-exp
cd $W
D=/work/shared/datasets
LEGO=${LEGO:-$D/stanford-lego-knights-256}
COTTON=${COTTON:-$D/hci-cotton}
CAP=${CAP:-/work/wt/cook-m2/build/Content/scenes}
log() { echo "$(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg) :: $*" | tee -a bench.log; }
choose() { # name folder samplestride extras
    log "choose $1 sample s$3"
    /usr/bin/time -f "$1 s$3 choose wall %e s user %U s" -a -o times.log \
        env LF_QUALITY_SAMPLE_STRIDE=$3 LF_QUALITY_EXTRA=$4 nice -n 10 "$L" cook "$2" q-$1-s$3.txt --choose-quality > choose-$1-s$3.out 2>&1
    log "$1 s$3: $(head -1 choose-$1-s$3.out)"
}
pick() { grep '^chosen ' q-$1-s$2.txt | sed -E 's/chosen crf=([0-9]+) bit-depth=([0-9]+) .*/\1 \2/'; }
bench() { # tag folder stride crfs bits
    log "bench $1: stride $3 at crf $4 / $5-bit"
    /usr/bin/time -f "$1 bench ($4 / $5-bit) wall %e s user %U s" -a -o times.log \
        nice -n 10 "$L" bench decode "$2" --codec vp9 --scheme single-i --random-views 1 --stride "$3" \
        --crf-vp9 "$4" --chroma 444 --bit-depth "$5" --json bench-$1.json > bench-$1.out 2>&1
    log "done $1: $(grep -E '^vp9 ' bench-$1.out | tr -s ' ' | cut -d' ' -f2,4,11 | tr '\n' ';')"
}
# "crf bits" lines -> comma list of the CRFs at `bits`, with extra CRFs, unique, sorted
crfs() { local bits=$1; shift; (for x in "$@"; do echo "$x"; done) | awk -v b=$bits '$2==b{print $1} NF==1{print $1}' | sort -n -u | paste -sd, ; }
MODE=$1
case $MODE in
A)
    choose lego $LEGO 4 26/8,30/8,20/8,18/10,22/10,26/10,30/10
    choose lego $LEGO 2 26/8,30/8,20/8,18/10,22/10,26/10,30/10
    c4=$(pick lego 4); c2=$(pick lego 2)
    bench lego-s4-10 $LEGO 4 "$(crfs 10 "$c4" "$c2" 18 22 26 30)" 10
    bench lego-s4-8 $LEGO 4 "$(crfs 8 "$c4" "$c2" 20 26 30)" 8
    set -- $c2
    bench lego-stride2 $LEGO 2 26 8
    bench lego-stride2-c2 $LEGO 2 $1 $2
    ;;
B)
    choose cotton $COTTON 4 2/10,4/10,6/10,20/8,26/8
    choose cotton $COTTON 2 2/10,4/10,6/10,20/8,26/8
    c4=$(pick cotton 4); c2=$(pick cotton 2)
    bench cotton-s4-10 $COTTON 4 "$(crfs 10 "$c4" "$c2" 2 4 6)" 10
    bench cotton-s4-8 $COTTON 4 20,26 8
    for cap in depth_study still_life; do
        choose $cap $CAP/${cap}_capture/lightfield 2 ""
        set -- $(pick $cap 2)
        bench $cap-c $CAP/${cap}_capture/lightfield 2 $1 $2
        bench $cap-base $CAP/${cap}_capture/lightfield 2 20,26 8
    done
    ;;
esac
log "stream $MODE done"
