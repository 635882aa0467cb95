// Reads {"shapes": [[[x, y], ...], ...], "frames": F} on standard input and
// writes the F frames of GSAP's MorphSVGPlugin morph through the shapes, two
// at a time with the schedule of polyblend's morph_through_shapes, as a JSON
// array of rings: the end points of the cubic segments of the morphed path.
// The plugin runs on a path element of a jsdom document, with its defaults.
import { JSDOM } from "jsdom";

const dom = new JSDOM('<!DOCTYPE html><svg xmlns="http://www.w3.org/2000/svg"><path id="p" d=""/></svg>');
Object.assign(globalThis, { window: dom.window, document: dom.window.document, navigator: dom.window.navigator });
const { gsap } = await import("gsap");
const { MorphSVGPlugin } = await import("gsap/MorphSVGPlugin.js");
gsap.registerPlugin(MorphSVGPlugin);

const path_of = (ring) => "M" + ring.map(([x, y]) => `${x} ${y}`).join(" L") + " Z";

// The end points of the segments of path data made of M, C, L and Z.
function ring_of(d) {
  const numbers = d.match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi).map(Number);
  const commands = d.match(/[MCLZ]/gi);
  const ring = [[numbers[0], numbers[1]]];
  const step = commands.includes("C") || commands.includes("c") ? 6 : 2;
  for (let i = 2 + step - 2; i + 1 < numbers.length; i += step) ring.push([numbers[i], numbers[i + 1]]);
  const [first, last] = [ring[0], ring[ring.length - 1]];
  if (ring.length > 1 && first[0] === last[0] && first[1] === last[1]) ring.pop();
  return ring;
}

let input = "";
for await (const chunk of process.stdin) input += chunk;
const { shapes, frames } = JSON.parse(input);
const element = document.getElementById("p");
const out = [];
let tween = null, pair = -1;
for (let k = 0; k < frames; ++k) {
  const along = (k * (shapes.length - 1)) / (frames - 1);
  const from = Math.min(Math.floor(along), shapes.length - 2);
  if (from !== pair) {
    if (tween) tween.kill();
    element.setAttribute("d", path_of(shapes[from]));
    tween = gsap.to(element, { morphSVG: path_of(shapes[from + 1]), duration: 1, paused: true, ease: "none" });
    pair = from;
  }
  tween.progress(along - from);
  out.push(ring_of(element.getAttribute("d")));
}
process.stdout.write(JSON.stringify(out));
