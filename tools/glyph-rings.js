// Glyph outlines with their holes and parts as .poly files of rings
// (doc/formats.md), for the test data in tests/data/glyph-rings/.
//
//   npm install opentype.js@1
//   node tools/glyph-rings.js OUT_DIR FONT.ttf:name ... -- A B O 8 i
//
// Every contour of a glyph becomes a ring: quadratic and cubic pieces are
// flattened into 8 chords each, coordinates are font units rounded to 1/1000,
// consecutive repeats and collinear runs are dropped. A contour inside an odd
// number of the others is a hole of the smallest contour around it, as the
// nonzero fill of a well-formed font has it; parts come first, each followed
// by its holes. `polyblend check` decides afterwards that every file is a
// valid shape.
'use strict';
const fs = require('fs');
const path = require('path');
const opentype = require('opentype.js');

const round = (x) => Math.round(x * 1000) / 1000;

function contours(glyph) {
  const out = [];
  let ring = [];
  let at = null;
  const add = (x, y) => ring.push([round(x), round(y)]);
  for (const c of glyph.path.commands) {
    if (c.type === 'M') {
      if (ring.length) out.push(ring);
      ring = [];
      add(c.x, c.y);
    } else if (c.type === 'L') {
      add(c.x, c.y);
    } else if (c.type === 'Q') {
      for (let k = 1; k <= 8; ++k) {
        const t = k / 8, u = 1 - t;
        add(u * u * at[0] + 2 * u * t * c.x1 + t * t * c.x, u * u * at[1] + 2 * u * t * c.y1 + t * t * c.y);
      }
    } else if (c.type === 'C') {
      for (let k = 1; k <= 8; ++k) {
        const t = k / 8, u = 1 - t;
        add(u * u * u * at[0] + 3 * u * u * t * c.x1 + 3 * u * t * t * c.x2 + t * t * t * c.x,
            u * u * u * at[1] + 3 * u * u * t * c.y1 + 3 * u * t * t * c.y2 + t * t * t * c.y);
      }
    } else if (c.type === 'Z') {
      if (ring.length) out.push(ring);
      ring = [];
    }
    if (c.type !== 'Z') at = [c.x, c.y];
  }
  if (ring.length) out.push(ring);
  return out.map(cleaned).filter((r) => r.length >= 3);
}

// Without repeated points (the closing one included) and collinear runs.
function cleaned(ring) {
  let pts = ring.filter((p, i) => i === 0 || p[0] !== ring[i - 1][0] || p[1] !== ring[i - 1][1]);
  while (pts.length > 1 && pts[0][0] === pts[pts.length - 1][0] && pts[0][1] === pts[pts.length - 1][1]) pts.pop();
  let changed = true;
  while (changed && pts.length > 3) {
    changed = false;
    for (let i = 0; i < pts.length; ++i) {
      const a = pts[(i + pts.length - 1) % pts.length], b = pts[i], c = pts[(i + 1) % pts.length];
      if ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) === 0) {
        pts.splice(i, 1);
        changed = true;
        break;
      }
    }
  }
  return pts;
}

function area(ring) {
  let twice = 0;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++)
    twice += ring[j][0] * ring[i][1] - ring[i][0] * ring[j][1];
  return twice / 2;
}

function inside(p, ring) {
  let odd = false;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const [xi, yi] = ring[i], [xj, yj] = ring[j];
    if ((yi > p[1]) !== (yj > p[1]) && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) odd = !odd;
  }
  return odd;
}

// Parts, each followed by its holes, as the lines of a .poly file of rings.
function poly(rings) {
  const around = rings.map((r, k) => rings.map((o, m) => m !== k && inside(r[0], o)));
  const depth = around.map((row) => row.filter(Boolean).length);
  const parent = rings.map((r, k) => {
    let best = -1;
    rings.forEach((o, m) => {
      if (around[k][m] && depth[m] === depth[k] - 1) best = m;
    });
    return best;
  });
  const order = [];
  rings.forEach((r, k) => {
    if (depth[k] % 2 === 0) {
      order.push(k);
      rings.forEach((h, m) => {
        if (depth[m] % 2 === 1 && parent[m] === k) order.push(m);
      });
    }
  });
  const lines = ['rings ' + order.length];
  order.forEach((k) => {
    const hole = depth[k] % 2 === 1;
    // Parts counterclockwise, holes clockwise.
    const ring = (area(rings[k]) > 0) === !hole ? rings[k] : rings[k].slice().reverse();
    lines.push(ring.length + (hole ? ' hole ' + order.indexOf(parent[k]) : ' outer'));
    ring.forEach((p) => lines.push(p[0] + ' ' + p[1]));
  });
  return lines.join('\n') + '\n';
}

const args = process.argv.slice(2);
const dash = args.indexOf('--');
const [outDir, ...fonts] = args.slice(0, dash);
const letters = args.slice(dash + 1);
fs.mkdirSync(outDir, {recursive: true});
for (const spec of fonts) {
  const [file, name] = spec.split(':');
  const bytes = fs.readFileSync(file);
  const font = opentype.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
  for (const letter of letters) {
    const rings = contours(font.charToGlyph(letter));
    const label = letter.length === 1 && /[a-z]/.test(letter) ? 'small-' + letter : letter;
    fs.writeFileSync(path.join(outDir, 'glyph-' + name + '-' + label + '.poly'), poly(rings));
  }
}
