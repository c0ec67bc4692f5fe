#!/usr/bin/env python3
"""Where the temporal prior changes the frame, and how much of the temporal error lies there (issue 12).

Reads a folder written by `lightfield-scene-eval ... --compare-prior --save DIR` (DIR/<path>/frame_NNNN.png:
node | blend | truth | masks | error, and node_prior_NNNN.png), and prints per path:
- the temporal error of both variants (mean over frames of the mean over pixels covered in both frames of
  |(L_t - L_t-1) - (G_t - G_t-1)| per channel, as the evaluation computes it from the same 8-bit frames);
- the seen PSNR (mean over frames);
- the share of covered pixels where the prior's frame differs from the full scan's (any channel by more than
  2/255, in either frame of the pair), and the share of the full scan's temporal error on those pixels: an
  upper bound of what a prior that leaves the other pixels as they are can remove;
- the full scan's temporal error over its mean absolute error: near 0 the error is fixed to the image, near
  1.4 (two independent errors) it moves with the camera — frame to frame change no focus choice removes.

Usage: scripts/prior-diagnosis.py DIR/<path> [...]   (standard library only)
"""
import glob
import math
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width, height, kind = 8, b"", 0, 0, 0
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos : pos + 4])
        tag, chunk = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + n]
        pos += 12 + n
        if tag == b"IHDR":
            width, height, depth, kind = struct.unpack(">IIBB", chunk[:10])
            assert depth == 8, path
        elif tag == b"IDAT":
            idat += chunk
        elif tag == b"IEND":
            break
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[kind]
    raw, stride = zlib.decompress(idat), width * channels
    pixels, previous, i = bytearray(height * stride), bytearray(stride), 0
    for y in range(height):
        kind_of_filter, line = raw[i], bytearray(raw[i + 1 : i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = previous[x]
            c = previous[x - channels] if x >= channels else 0
            if kind_of_filter == 1:
                line[x] = (line[x] + a) & 255
            elif kind_of_filter == 2:
                line[x] = (line[x] + b) & 255
            elif kind_of_filter == 3:
                line[x] = (line[x] + ((a + b) >> 1)) & 255
            elif kind_of_filter == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        pixels[y * stride : (y + 1) * stride] = line
        previous = line
    return width, height, channels, pixels


def rgb(width, height, channels, pixels, x0=0, panel_width=None):
    w = panel_width or width
    return [
        tuple(pixels[(y * width + x0 + x) * channels + c] for c in range(3)) for y in range(height) for x in range(w)
    ]


def frame(folder, k):
    width, height, channels, pixels = read_png(f"{folder}/frame_{k:04d}.png")
    w = (width - 4 * 2) // 5  # five panels, 2 px apart
    node, truth, masks = (rgb(width, height, channels, pixels, p * (w + 2), w) for p in (0, 2, 3))
    prior = rgb(*read_png(f"{folder}/node_prior_{k:04d}.png"))
    return {"live": node, "prior": prior}, truth, [m[0] > 0 for m in masks], [m[0] == 255 for m in masks]


def diagnose(folder):
    count = len(glob.glob(folder + "/frame_*.png"))
    te = {"live": [], "prior": []}
    psnr = {"live": [], "prior": []}
    changed, share, ratio = [], [], []
    previous = None
    for k in range(count):
        nodes, truth, covered, seen = frame(folder, k)
        for v, image in nodes.items():
            squared = [sum((image[i][c] - truth[i][c]) ** 2 for c in range(3)) for i in range(len(truth)) if seen[i]]
            if squared:
                psnr[v].append(10 * math.log10(255.0**2 * 3 * len(squared) / max(sum(squared), 1e-9)))
        if previous:
            p_nodes, p_truth, p_covered = previous
            sums, on_changed, n, n_changed, abs_error = {"live": 0.0, "prior": 0.0}, 0.0, 0, 0, 0.0
            for i in range(len(truth)):
                if not (covered[i] and p_covered[i]):
                    continue
                n += 1
                differs = any(
                    abs(nodes["prior"][i][c] - nodes["live"][i][c]) > 2
                    or abs(p_nodes["prior"][i][c] - p_nodes["live"][i][c]) > 2
                    for c in range(3)
                )
                n_changed += differs
                for v in sums:
                    e = sum(
                        abs((nodes[v][i][c] - p_nodes[v][i][c]) - (truth[i][c] - p_truth[i][c])) for c in range(3)
                    ) / (3 * 255.0)
                    sums[v] += e
                    if v == "live" and differs:
                        on_changed += e
                abs_error += sum(abs(nodes["live"][i][c] - truth[i][c]) for c in range(3)) / (3 * 255.0)
            if n:
                for v in sums:
                    te[v].append(sums[v] / n)
                changed.append(n_changed / n)
                share.append(on_changed / max(sums["live"], 1e-12))
                ratio.append(sums["live"] / max(abs_error, 1e-12))
        previous = (nodes, truth, covered)
    mean = lambda x: sum(x) / max(len(x), 1)
    live, prior = mean(te["live"]), mean(te["prior"])
    print(
        f"{folder.rstrip('/').split('/')[-1]}: {len(te['live'])} pairs; temporal error live {live:.5f}, prior "
        f"{prior:.5f} ({(prior / max(live, 1e-12) - 1) * 100:+.1f} %); seen PSNR live {mean(psnr['live']):.2f}, "
        f"prior {mean(psnr['prior']):.2f} dB; prior differs on {mean(changed) * 100:.2f} % of covered px, "
        f"{mean(share) * 100:.1f} % of live's temporal error; live temporal / abs error {mean(ratio):.2f}"
    )


if __name__ == "__main__":
    for folder in sys.argv[1:]:
        diagnose(folder)
