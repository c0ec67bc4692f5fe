#!/usr/bin/env python3
"""How much of the far dolly's temporal error any pre-filter of the views could remove (issue 12 must-show 2).

Reads a folder written by `lightfield-scene-eval ... --compare-lod --save DIR` (DIR/<path>/frame_NNNN.png: node |
blend | truth | masks | error, and node_lod_NNNN.png) and, optionally, the same path saved by a run at F times the
size (`--size` F·W x F·H, `--supersample 1`, level of detail off). Box-filtered down by F, that run's node frame is
the full-resolution node averaged over F x F rays a pixel: every view texel a pixel spans is read, as an ideal
pre-filter would, with each ray's own focus. Prints, per variant (full resolution, level of detail, supersampled):
- the temporal error (as the evaluation computes it from the same 8-bit frames: the mean over frames of the mean
  over pixels covered in both frames of |(L_t - L_t-1) - (G_t - G_t-1)| per channel) over the covered pixels, the
  seen ones, and the interior (covered with all 8 neighbours covered, in both frames: no proxy border);
- the seen PSNR (mean over frames) and the mean absolute error over the covered pixels.
The truth and the masks are the W x H run's.

Usage: scripts/prefilter-bound.py DIR/<path> [BIGDIR/<path> F]   (standard library only)
"""
import glob
import importlib.util
import math
import os
import sys

_spec = importlib.util.spec_from_file_location(
    "prior_diagnosis", os.path.join(os.path.dirname(os.path.abspath(__file__)), "prior-diagnosis.py")
)
_pd = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_pd)


def panels(path, which):
    width, height, channels, pixels = _pd.read_png(path)
    w = (width - 4 * 2) // 5  # five panels, 2 px apart
    return w, [_pd.rgb(width, height, channels, pixels, p * (w + 2), w) for p in which]


def box_filtered(node, size, factor):
    big = size * factor
    out = []
    for y in range(size):
        for x in range(size):
            acc = [0, 0, 0]
            for j in range(factor):
                row = (y * factor + j) * big + x * factor
                for p in node[row : row + factor]:
                    acc[0] += p[0]
                    acc[1] += p[1]
                    acc[2] += p[2]
            out.append(tuple(a / (factor * factor) for a in acc))
    return out


def load(folder, big=None, factor=1):
    frames = []
    for k in range(len(glob.glob(folder + "/frame_*.png"))):
        w, (node, truth, masks) = panels(f"{folder}/frame_{k:04d}.png", (0, 2, 3))
        f = {"size": w, "truth": truth, "covered": [m[0] > 0 for m in masks], "seen": [m[0] == 255 for m in masks]}
        f["full"] = node
        if os.path.exists(f"{folder}/node_lod_{k:04d}.png"):
            f["lod"] = _pd.rgb(*_pd.read_png(f"{folder}/node_lod_{k:04d}.png"))
        if big:
            W, (big_node,) = panels(f"{big}/frame_{k:04d}.png", (0,))
            if W != w * factor:
                sys.exit(f"{big}: frames {W} px wide, not {factor} x {w}")
            f["supersampled"] = box_filtered(big_node, w, factor)
        w_, c = f["size"], f["covered"]
        f["interior"] = [
            c[i]
            and all(
                c[(i // w_ + dy) * w_ + i % w_ + dx]
                for dy in (-1, 0, 1)
                for dx in (-1, 0, 1)
                if 0 <= i // w_ + dy < w_ and 0 <= i % w_ + dx < w_
            )
            for i in range(w_ * w_)
        ]
        frames.append(f)
    return frames


def temporal(frames, key, region):
    per = []
    for a, b in zip(frames, frames[1:]):
        s = n = 0
        for i, (ra, rb) in enumerate(zip(a[region], b[region])):
            if ra and rb:
                s += sum(abs((b[key][i][c] - a[key][i][c]) - (b["truth"][i][c] - a["truth"][i][c])) for c in range(3))
                n += 3
        per.append(s / 255.0 / n if n else 0.0)
    return sum(per) / len(per)


def psnr(frames, key):
    values = []
    for f in frames:
        s = n = 0
        for i, r in enumerate(f["seen"]):
            if r:
                s += sum(((f[key][i][c] - f["truth"][i][c]) / 255.0) ** 2 for c in range(3))
                n += 3
        values.append(10 * math.log10(n / s) if n and s else float("inf"))
    return sum(values) / len(values)


def mean_abs(frames, key):
    s = n = 0
    for f in frames:
        for i, r in enumerate(f["covered"]):
            if r:
                s += sum(abs(f[key][i][c] - f["truth"][i][c]) for c in range(3))
                n += 3
    return s / 255.0 / n


def main(args):
    if len(args) not in (1, 3):
        sys.exit(__doc__)
    frames = load(args[0], *(args[1], int(args[2])) if len(args) == 3 else ())
    keys = [k for k in ("full", "lod", "supersampled") if k in frames[0]]
    print(f"{args[0]}: {len(frames)} frames, {frames[0]['size']} px")
    for region in ("covered", "seen", "interior"):
        base = temporal(frames, "full", region)
        cells = [f"{k} {temporal(frames, k, region):.5f} ({100 * (temporal(frames, k, region) / base - 1):+.1f} %)" for k in keys]
        print(f"  temporal error, {region}: " + "  ".join(cells))
    print("  seen PSNR mean (dB): " + "  ".join(f"{k} {psnr(frames, k):.2f}" for k in keys))
    print("  mean |error|, covered: " + "  ".join(f"{k} {mean_abs(frames, k):.5f}" for k in keys))


if __name__ == "__main__":
    main(sys.argv[1:])
