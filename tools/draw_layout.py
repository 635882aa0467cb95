#!/usr/bin/env python3
"""Draws doc/images/layout.svg: the stages of the pipeline as the tree holds
them, each with its public headers, coloured by the library it is in.
Rerun after moving a header: python3 tools/draw_layout.py"""
import html
import os

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
LIBRARIES = {
    "numeric": ("#dbe8fb", "#3b6fb6", "polyblend::numeric: doubles, no CGAL, GMP or Cairo"),
    "exact": ("#fde6d2", "#c2661a", "polyblend::polyblend: exact construction (CGAL)"),
    "pictures": ("#dcf2dc", "#3c8c3c", "polyblend::pictures: SVG and PNG (Cairo)"),
    "cli": ("#eeeeee", "#666666", "the polyblend command (src/cli/: one file per command)"),
}
# (folder or header, library, column, row, caption, what a single header holds):
# the pipeline runs left to right along the top row.
STAGES = [
    ("io", "numeric", 0, 0, "files in and out", None),
    ("correspondence", "numeric", 1, 0, "corresponding outlines", None),
    ("hierarchy", "exact", 2, 0, "exact construction, verification", None),
    ("handover.h", "exact", 3, 0, "exact world -> numeric copy",
     ["make_numeric_hierarchy", "to_double_points", "kernel_points", "to_document", "hierarchy_of"]),
    ("blend", "numeric", 4, 0, "weights, blend, repair", None),
    ("pictures", "pictures", 5, 0, "the blend, morphs, hierarchies drawn", None),
    ("base", "numeric", 0, 1, "points, errors, limits, simplicity", None),
    ("morph.h", "exact", 2, 1, "the front door", ["blend_shapes", "Morph", "Spec_morph", "Point_accessor"]),
    ("src/cli", "cli", 4, 1, "one file per command, on all of them", None),
]
W, H, GAP_X, GAP_Y, LEFT, TOP = 232, 180, 26, 36, 20, 60


def headers(name):
    if name == "src/cli":
        folder = os.path.join(ROOT, "src", "cli")
        support = ("main.cpp", "commands.cpp", "command_support.cpp", "session.cpp", "shape_files.cpp",
                   "view_server.cpp")
        return sorted(f for f in os.listdir(folder) if f.endswith(".cpp") and f not in support)
    folder = os.path.join(ROOT, "include", "polyblend", name)
    return sorted(f for f in os.listdir(folder) if f.endswith(".h"))


def box(x, y, name, library, caption, holds):
    fill, stroke, _ = LIBRARIES[library]
    title = name if name.endswith(".h") else name + "/"
    lines = holds if holds else headers(name)
    out = [f'<rect x="{x}" y="{y}" width="{W}" height="{H}" rx="8" fill="{fill}" stroke="{stroke}" '
           'stroke-width="1.5"/>',
           f'<text x="{x + 10}" y="{y + 22}" font-weight="bold" fill="{stroke}">{html.escape(title)}</text>',
           f'<text x="{x + 10}" y="{y + 39}" font-size="11" fill="#333">{html.escape(caption)}</text>']
    columns = 2 if len(lines) > 9 else 1
    per_column = (len(lines) + columns - 1) // columns
    for k, line in enumerate(lines):
        cx, cy = x + 12 + (k // per_column) * (W // 2), y + 58 + 15 * (k % per_column)
        out.append(f'<text x="{cx}" y="{cy}" font-size="11" font-family="monospace">{html.escape(line)}</text>')
    return out


def main():
    columns, rows = 6, 2
    width = LEFT * 2 + columns * W + (columns - 1) * GAP_X
    height = TOP + rows * H + (rows - 1) * GAP_Y + 30 + 22 * len(LIBRARIES)
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'font-family="sans-serif" font-size="13">',
             '<defs><marker id="arrow" markerWidth="10" markerHeight="8" refX="9" refY="4" orient="auto">'
             '<path d="M0,0 L10,4 L0,8 z" fill="#555"/></marker></defs>',
             f'<rect width="{width}" height="{height}" fill="white"/>',
             f'<text x="{LEFT}" y="32" font-size="17" font-weight="bold">'
             'include/polyblend/: the stages of the pipeline and their headers</text>']
    at = lambda column, row: (LEFT + column * (W + GAP_X), TOP + row * (H + GAP_Y))
    for column in range(5):  # the pipeline's arrows along the top row
        x, y = at(column, 0)
        parts.append(f'<line x1="{x + W}" y1="{y + H / 2}" x2="{x + W + GAP_X - 2}" y2="{y + H / 2}" '
                     'stroke="#555" stroke-width="2" marker-end="url(#arrow)"/>')
    for name, library, column, row, caption, holds in STAGES:
        parts += box(*at(column, row), name, library, caption, holds)
    y = TOP + rows * H + (rows - 1) * GAP_Y + 30
    for k, (fill, stroke, text) in enumerate(LIBRARIES.values()):
        parts.append(f'<rect x="{LEFT}" y="{y + 22 * k - 12}" width="16" height="16" fill="{fill}" stroke="{stroke}"/>')
        parts.append(f'<text x="{LEFT + 24}" y="{y + 22 * k + 1}">{html.escape(text)}</text>')
    parts.append(f'<text x="{LEFT + 2 * (W + GAP_X)}" y="{y + 1}" fill="#333">umbrella headers: polyblend.h '
                 '(all), numeric.h (the numeric library)</text>')
    parts.append(f'<text x="{LEFT + 2 * (W + GAP_X)}" y="{y + 23}" fill="#333">internal/: what the exact '
                 'templates need; every other private header is in src/</text>')
    parts.append("</svg>")
    path = os.path.join(ROOT, "doc", "images", "layout.svg")
    with open(path, "w") as out:
        out.write("\n".join(parts) + "\n")
    print("wrote", os.path.relpath(path, ROOT))


if __name__ == "__main__":
    main()
