#!/bin/bash
# Issue 15 item 4: why x265 CRF 1 / 10-bit / 4:4:4 loses 0.77 dB on cotton. The same bench with x265's
# psycho-visual tools off (psy-rd, psy-rdoq, adaptive quantisation: they trade PSNR for texture), and
# lossless (the conversion's ceiling). Experiment switch LF_X265_EXTRA (appended to x265-params).
cd /tmp/pipeline-q4
log() { echo "$(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg) :: $*" | tee -a bench.log; }
for v in "default:" "psyoff:psy-rd=0:psy-rdoq=0:aq-mode=0" "lossless:lossless=1"; do
    tag=${v%%:*} extra=${v#*:}
    log "hevc cotton crf 1 10-bit 444, $tag ($extra)"
    LF_X265_EXTRA=$extra /usr/bin/time -f "hevc $tag wall %e s user %U s" -a -o times.log nice -n 10 ./lightfield-x265 bench decode /work/shared/datasets/hci-cotton \
        --codec hevc --scheme single-i --random-views 1 --stride 4 --crf-hevc 1 --chroma 444 --bit-depth 10 \
        --json hevc-$tag.json > hevc-$tag.out 2>&1
    log "done $tag: $(grep -E '^hevc ' hevc-$tag.out | tr -s ' ')"
done
