#!/usr/bin/env python3
"""The peers' morphs beside polyblend's: flubber and GSAP's MorphSVGPlugin
(npm, tools/peers/) morph through every corpus set two shapes at a time, with
the frame schedule of `polyblend eval`, and each frame is measured as
`polyblend eval` measures (simple frames decided exactly by `polyblend
check`, area drift against the weighted mean of the input areas). Prints a
Markdown table.

    (cd tools/peers && npm ci) && python3 tools/peers.py [BUILD_DIR]
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build")
cli = os.path.join(build, "polyblend")
FRAMES = 101
MAX_VERTICES = 2000  # flubber takes minutes on the 20,000-vertex set
PEERS = {"flubber 0.4.2": "flubber_morph.mjs", "GSAP 3.15.1 MorphSVG": "gsap_morph.mjs"}


def read_poly(path):
    with open(path) as f:
        lines = f.read().split("\n")
    return [[float(v) for v in line.split()[:2]] for line in lines[1:] if line.strip()]


def signed_area(ring):
    n = len(ring)
    return 0.5 * sum(ring[i][0] * ring[(i + 1) % n][1] - ring[(i + 1) % n][0] * ring[i][1] for i in range(n))


def weights(shapes, k):
    if shapes == 1:
        return [1.0]
    along = k * (shapes - 1) / (FRAMES - 1)
    first = min(int(along), shapes - 2)
    w = [0.0] * shapes
    w[first] = 1 - (along - first)
    w[first + 1] = along - first
    return w


def is_simple(ring, folder, k):
    path = os.path.join(folder, f"{k}.poly")
    with open(path, "w") as f:
        f.write(f"{len(ring)}\n" + "".join(f"{x!r} {y!r}\n" for x, y in ring))
    return subprocess.run([cli, "check", path], capture_output=True).returncode == 0


def measure(set_dir, script):
    shapes = [read_poly(p) for p in sorted(glob.glob(os.path.join(set_dir, "*.poly")))]
    if len(shapes[0]) > MAX_VERTICES:
        return None
    morph = subprocess.run(["node", os.path.join(root, "tools", "peers", script)],
                           input=json.dumps({"shapes": shapes, "frames": FRAMES}), capture_output=True,
                           text=True, check=True)
    frames = json.loads(morph.stdout)
    areas = [signed_area(s) for s in shapes]
    simple, drifts = 0, []
    with tempfile.TemporaryDirectory() as folder:
        for k, ring in enumerate(frames):
            w = weights(len(shapes), k)
            mean = sum(a * b for a, b in zip(w, areas))
            drifts.append(abs(abs(signed_area(ring)) - abs(mean)) / abs(mean))
            simple += is_simple(ring, folder, k)
    return simple, sum(drifts) / len(drifts), max(drifts)


def main():
    print("| set | peer | simple frames | mean area drift | worst area drift |\n|---|---|---|---|---|")
    for set_dir in sorted(glob.glob(os.path.join(root, "tests", "data", "sets", "*"))):
        name = os.path.basename(set_dir)
        for peer, script in PEERS.items():
            m = measure(set_dir, script)
            if m is None:
                print(f"| {name} | {peer} | not measured (over {MAX_VERTICES} vertices) | | |")
            else:
                print(f"| {name} | {peer} | {m[0]} / {FRAMES} | {100 * m[1]:.2f}% | {100 * m[2]:.2f}% |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
