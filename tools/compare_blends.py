#!/usr/bin/env python3
"""Compares the blends of two polyblend command-line builds: every corpus set
of at most 2,000 vertices, seven frames of a morph through its shapes, with
the default blend, the paper's and repair. Each pair of outputs must agree to
TOLERANCE times the bounding-box diagonal (largest vertex distance). Usage:
    tools/compare_blends.py CLI_A CLI_B TOLERANCE"""
import glob
import math
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FRAMES = [0, 17, 33, 50, 67, 83, 100]
VARIANTS = [[], ["--triangle-blend", "paper", "--placement", "paper"], ["--repair"]]


def read_poly(path):
    with open(path) as f:
        lines = f.read().split("\n")
    return [tuple(map(float, line.split())) for line in lines[1:int(lines[0]) + 1]]


def morph_weights(shapes, frame, frames=101):
    """The weights of polyblend's morph_through_shapes."""
    along = frame * (shapes - 1) / (frames - 1)
    i = min(int(along), shapes - 2)
    w = [0.0] * shapes
    w[i], w[i + 1] = 1 - (along - i), along - i
    return w


def largest_gap(a, b):
    xs, ys = [p[0] for p in a], [p[1] for p in a]
    diagonal = math.hypot(max(xs) - min(xs), max(ys) - min(ys))
    return max(math.dist(p, q) for p, q in zip(a, b)) / diagonal


def main():
    cli_a, cli_b, tolerance = sys.argv[1], sys.argv[2], float(sys.argv[3])
    worst, compared = 0.0, 0
    with tempfile.TemporaryDirectory() as tmp:
        for set_dir in sorted(glob.glob(os.path.join(root, "tests", "data", "sets", "*"))):
            shapes = sorted(glob.glob(os.path.join(set_dir, "*.poly")))
            if int(open(shapes[0]).readline()) > 2000:
                continue
            hierarchy = os.path.join(tmp, "h.json")
            subprocess.run([cli_a, "hierarchy", *shapes, "-o", hierarchy], check=True, capture_output=True)
            for frame in FRAMES:
                weights = ",".join(repr(w) for w in morph_weights(len(shapes), frame))
                for variant in VARIANTS:
                    outputs = []
                    for cli, name in ((cli_a, "a.poly"), (cli_b, "b.poly")):
                        out = os.path.join(tmp, name)
                        subprocess.run([cli, "blend", "--hierarchy", hierarchy, "-w", weights, *variant, "-o", out],
                                       check=True, capture_output=True)
                        outputs.append(read_poly(out))
                    gap = largest_gap(*outputs)
                    compared += 1
                    worst = max(worst, gap)
                    if gap > tolerance:
                        sys.exit(f"{os.path.basename(set_dir)} frame {frame} {' '.join(variant) or 'default'}: "
                                 f"the blends differ by {gap:.3g} of the diagonal (> {tolerance:g})")
    print(f"{compared} blends agree: largest difference {worst:.3g} of the diagonal (tolerance {tolerance:g})")


if __name__ == "__main__":
    main()
