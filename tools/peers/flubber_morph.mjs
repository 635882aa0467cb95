// Reads {"shapes": [[[x, y], ...], ...], "frames": F} on standard input and
// writes the F frames of flubber's morph through the shapes, two at a time
// with the schedule of polyblend's morph_through_shapes, as a JSON array of
// rings.
import flubber from "flubber";

let input = "";
for await (const chunk of process.stdin) input += chunk;
const { shapes, frames } = JSON.parse(input);
const pairs = shapes.slice(1).map((to, i) => flubber.interpolate(shapes[i], to, { string: false }));
const out = [];
for (let k = 0; k < frames; ++k) {
  const along = (k * (shapes.length - 1)) / (frames - 1);
  const from = Math.min(Math.floor(along), shapes.length - 2);
  out.push(pairs[from](along - from));
}
process.stdout.write(JSON.stringify(out));
