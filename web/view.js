// The page of polyblend view: sliders send the settings to the server, which
// blends natively and answers with the polygon. At most one request is in
// flight; settings changed meanwhile go out, the latest only, when it returns.
"use strict";

const SVG = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);

const state = {
  info: null,
  weights: [],   // per group, one per shape
  pinned: [],    // per group: its weights are the sliders' (else its keyframes' at t)
  scaling: [],   // per group
  sigma: 4,
  t: 0,
  level: 0,
  compare: false,
  repair: false,
};

// For tests and the status line: how often the picture changed, how long
// requests took, and whether the picture shows the current settings.
window.polyblendView = {
  renders: 0, requests: 0, lastRoundTripMs: 0, ready: false, busy: false, error: null, shown: null,
  current: () => JSON.stringify(settings()),
};

// GET without a body, else POST of the settings (an object, or already as JSON text).
async function api(path, body) {
  const text = typeof body === "string" ? body : JSON.stringify(body);
  const options = body === undefined ? {} : { method: "POST", headers: { "Content-Type": "application/json" }, body: text };
  const response = await fetch(path, options);
  if (!response.ok) {
    const problem = await response.json().catch(() => ({ error: response.statusText }));
    throw new Error(problem.error);
  }
  return response;
}

function settings() {
  return {
    t: state.t,
    weights: state.weights.map((w, g) => (state.pinned[g] ? w : null)),
    scaling: state.scaling,
    sigma: state.sigma,
    compare: state.compare,
    repair: state.repair,
    level: state.level,
  };
}

// ---- coalesced updates --------------------------------------------------------

let inFlight = false;
let dirty = false;

function update() {
  dirty = true;
  window.polyblendView.busy = true;
  if (!inFlight) send();
}

async function send() {
  inFlight = true;
  dirty = false;
  const sent = JSON.stringify(settings());
  const start = performance.now();
  try {
    const result = await (await api("/api/blend", sent)).json();
    window.polyblendView.lastRoundTripMs = performance.now() - start;
    window.polyblendView.requests += 1;
    render(result);
    window.polyblendView.shown = sent;
    showStatus(`round trip ${window.polyblendView.lastRoundTripMs.toFixed(1)} ms`);
  } catch (e) {
    window.polyblendView.error = e.message;
    showStatus(e.message, true);
  }
  inFlight = false;
  if (dirty) send();
  else window.polyblendView.busy = false;
}

function showStatus(text, error = false) {
  $("status").textContent = text;
  $("status").classList.toggle("error", error);
}

// ---- drawing --------------------------------------------------------------------

// Path data in world coordinates, every number as JavaScript prints it: the
// shortest text that reads back to the same double, so the path holds the
// server's numbers exactly.
function pathData(points) {
  return points.map((p, i) => `${i ? "L" : "M"}${p[0]} ${p[1]}`).join(" ") + " Z";
}

// Presentation attributes, not CSS classes: a downloaded SVG looks the same.
const thin = { "vector-effect": "non-scaling-stroke" };
const looks = {
  input: { ...thin, fill: "none", stroke: "#9aa", "stroke-width": 1, "stroke-dasharray": "4 3" },
  blended: { ...thin, fill: "#3b7dd8", "fill-opacity": 0.35, stroke: "#123", "stroke-width": 1.5 },
  faint: { ...thin, fill: "none", stroke: "#3b7dd8", "stroke-opacity": 0.6, "stroke-width": 1 },
  level: { ...thin, fill: "none", stroke: "#111", "stroke-width": 1.5 },
  triangles: { stroke: "none" },  // thousands of thin triangles: outlines would grey them all
  run: { ...thin, fill: "none", "stroke-width": 3 },
};

function element(name, attributes, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) e.setAttribute(key, value);
  if (parent) parent.appendChild(e);
  return e;
}

function boundingBox(polygons) {
  const box = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
  for (const polygon of polygons)
    for (const [x, y] of polygon) {
      box.x0 = Math.min(box.x0, x); box.y0 = Math.min(box.y0, y);
      box.x1 = Math.max(box.x1, x); box.y1 = Math.max(box.y1, y);
    }
  return box;
}

// World y points up: the drawing is flipped inside a viewBox around `polygons`.
function frameSvg(svg, polygons, margin = 0.06) {
  const b = boundingBox(polygons);
  const pad = margin * Math.max(b.x1 - b.x0, b.y1 - b.y0);
  svg.setAttribute("viewBox", `${b.x0 - pad} ${-b.y1 - pad} ${b.x1 - b.x0 + 2 * pad} ${b.y1 - b.y0 + 2 * pad}`);
  svg.replaceChildren();
  return element("g", { transform: "scale(1,-1)" }, svg);
}

const drawing = {};

function setUpPictures() {
  const inputs = state.info.shapes.map((s) => s.points);
  for (const which of ["blend", "linear"]) {
    const g = frameSvg($(which), inputs);
    for (const input of inputs) element("path", { ...looks.input, d: pathData(input) }, g);
    drawing[which] = {
      triangles: element("g", { id: `${which}-triangles`, ...looks.triangles }, g),
      level: element("path", { id: `${which}-level`, ...looks.level }, g),
      shape: element("path", { id: `${which}-path`, ...looks.blended }, g),
    };
  }
}

// The triangles above the level, one path per colour (few colours, many triangles).
function drawLevel(target, level) {
  target.triangles.replaceChildren();
  if (!level) {
    target.level.removeAttribute("d");
    setLook(target.shape, looks.blended);
    return;
  }
  const byColour = new Map();
  const p = level.points;
  for (const [a, b, c, l] of level.triangles) {
    const colour = state.info.level_colours[l];
    if (!byColour.has(colour)) byColour.set(colour, []);
    byColour.get(colour).push(`M${p[a][0]} ${p[a][1]} L${p[b][0]} ${p[b][1]} L${p[c][0]} ${p[c][1]} Z`);
  }
  for (const [colour, parts] of byColour) element("path", { fill: colour, d: parts.join(" ") }, target.triangles);
  target.level.setAttribute("d", pathData(level.points));
  setLook(target.shape, looks.faint);
}

function setLook(e, look) {
  for (const key of ["fill", "fill-opacity", "stroke-opacity"]) e.removeAttribute(key);
  for (const [key, value] of Object.entries(look)) e.setAttribute(key, value);
}

function render(result) {
  drawing.blend.shape.setAttribute("d", pathData(result.points));
  const pulled = result.repair && result.repair.pulled_toward_heaviest_shape;
  const repaired = !result.repair ? ""
    : pulled ? ` (repaired; ${result.repair.vertices_pulled} vertices pulled ${pulled < 0.0005 ? "<0.1" : (100 * pulled).toFixed(1)}% toward the heaviest shape)`
    : result.repair.repaired ? " (repaired)" : " (simple, no repair needed)";
  $("blend-caption").textContent = result.level
    ? `hierarchical blend (outline) and its hierarchy at level ${result.level.level}: triangles coloured by level`
    : "hierarchical blend" + repaired;
  drawLevel(drawing.blend, result.level);
  $("linear-figure").hidden = !result.linear;
  if (result.linear) drawing.linear.shape.setAttribute("d", pathData(result.linear));
  result.weights.forEach((w, g) => {
    if (state.pinned[g]) return;
    state.weights[g] = w;
    w.forEach((value, s) => showWeight(g, s, value));
  });
  window.polyblendView.renders += 1;
}

// ---- controls -------------------------------------------------------------------

function showWeight(g, s, value) {
  $(`weight-${g}-${s}`).value = value;
  $(`weight-${g}-${s}-value`).textContent = value.toFixed(3);
}

function slider(id, min, max, step, value) {
  const input = document.createElement("input");
  Object.assign(input, { type: "range", id, min, max, step, value });
  return input;
}

function groupControls(group, g) {
  const box = document.createElement("fieldset");
  const legend = document.createElement("legend");
  const swatch = document.createElement("span");
  swatch.className = "swatch";
  swatch.style.background = group.colour;
  legend.append(swatch, state.info.groups.length > 1 ? group.name : "weights");
  box.appendChild(legend);
  state.info.shapes.forEach((shape, s) => {
    const row = document.createElement("div");
    row.className = "weight";
    const label = document.createElement("label");
    label.htmlFor = `weight-${g}-${s}`;
    label.textContent = shape.name;
    const input = slider(`weight-${g}-${s}`, 0, 1, 0.001, group.weights[s]);
    const output = document.createElement("output");
    output.id = `weight-${g}-${s}-value`;
    input.addEventListener("input", () => {
      state.weights[g][s] = Number(input.value);
      output.textContent = state.weights[g][s].toFixed(3);
      pin(g, true);
      update();
    });
    row.append(label, input, output);
    box.appendChild(row);
    output.textContent = group.weights[s].toFixed(3);
  });
  box.appendChild(groupFlags(group, g));
  return box;
}

function checkbox(id, text, checked, onChange) {
  const label = document.createElement("label");
  const input = document.createElement("input");
  Object.assign(input, { type: "checkbox", id, checked });
  input.addEventListener("change", () => onChange(input.checked));
  label.append(input, ` ${text}`);
  return label;
}

function groupFlags(group, g) {
  const flags = document.createElement("div");
  flags.className = "flags";
  flags.appendChild(checkbox(`scaling-${g}`, "scaling", group.scaling, (on) => { state.scaling[g] = on; update(); }));
  if (group.keyframed)
    flags.appendChild(checkbox(`follow-${g}`, "follow keyframes", true, (on) => { pin(g, !on); update(); }));
  return flags;
}

function pin(g, pinned) {
  state.pinned[g] = pinned;
  const follow = $(`follow-${g}`);
  if (follow) follow.checked = !pinned;
}

function thumbnails() {
  for (const shape of state.info.shapes) {
    const box = document.createElement("div");
    box.className = "thumbnail";
    const svg = document.createElementNS(SVG, "svg");
    const g = frameSvg(svg, [shape.points]);
    element("path", { ...looks.blended, d: pathData(shape.points) }, g);
    // Like the paper's Fig. 2: the vertices coloured by group, where there are groups.
    for (const group of state.info.groups.length > 1 ? state.info.groups : [])
      for (const [first, last] of group.ranges)
        element("polyline", { ...looks.run, stroke: group.colour,
                              points: shape.points.slice(first, last + 1).map((p) => p.join(",")).join(" ") }, g);
    box.append(svg, shape.name);
    $("thumbnails").appendChild(box);
  }
}

function generalControls() {
  const info = state.info;
  const sigma = $("sigma");
  $("sigma-control").hidden = info.groups.length < 2;
  sigma.value = Math.log2(info.sigma);
  $("sigma-value").textContent = info.sigma.toPrecision(3);
  sigma.addEventListener("input", () => {
    state.sigma = 2 ** Number(sigma.value);
    $("sigma-value").textContent = state.sigma.toPrecision(3);
    update();
  });
  $("time-control").hidden = !info.morph;
  $("time").addEventListener("input", () => setTime(Number($("time").value)));
  $("play").addEventListener("click", togglePlay);
  $("level").max = info.level_count;
  $("level").addEventListener("input", () => {
    state.level = Number($("level").value);
    $("level-value").textContent = state.level;
    update();
  });
  $("compare").addEventListener("change", () => { state.compare = $("compare").checked; update(); });
  $("repair").addEventListener("change", () => { state.repair = $("repair").checked; update(); });
  $("download-poly").addEventListener("click", () => downloadFrom("/api/poly", "polyblend-blend.poly"));
  $("download-spec").addEventListener("click", () => downloadFrom("/api/spec", "polyblend-frame.json"));
  $("download-svg").addEventListener("click", downloadSvg);
}

function setTime(t) {
  state.t = t;
  $("time").value = t;
  $("time-value").textContent = t.toFixed(3);
  update();
}

// Play: four seconds from 0 to 1, then again; every animation frame asks for
// the frame at its time (requests coalesce, so a slow server skips frames).
let playing = null;

function togglePlay() {
  if (playing) {
    cancelAnimationFrame(playing.frame);
    playing = null;
    $("play").textContent = "Play";
    return;
  }
  playing = { from: performance.now() - state.t * 4000 };
  $("play").textContent = "Pause";
  const step = (now) => {
    setTime(((now - playing.from) / 4000) % 1);
    playing.frame = requestAnimationFrame(step);
  };
  playing.frame = requestAnimationFrame(step);
}

// ---- downloads --------------------------------------------------------------------

function save(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

async function downloadFrom(path, name) {
  try {
    save(await (await api(path, settings())).blob(), name);
  } catch (e) {
    showStatus(e.message, true);
  }
}

function downloadSvg() {
  const text = new XMLSerializer().serializeToString($("blend"));
  save(new Blob([`<?xml version="1.0" encoding="UTF-8"?>\n${text}\n`], { type: "image/svg+xml" }), "polyblend-blend.svg");
}

// ---- start ------------------------------------------------------------------------

async function start() {
  try {
    state.info = await (await api("/api/info")).json();
  } catch (e) {
    showStatus(`cannot load the session: ${e.message}`, true);
    return;
  }
  const info = state.info;
  $("description").textContent = info.description ||
    `${info.shapes.map((s) => s.name).join(", ")}: ${info.vertex_count} vertices, ${info.level_count} levels`;
  state.sigma = info.sigma;
  info.groups.forEach((group, g) => {
    state.weights.push(group.weights.slice());
    state.pinned.push(!group.keyframed);
    state.scaling.push(group.scaling);
    $("groups").appendChild(groupControls(group, g));
  });
  setUpPictures();
  thumbnails();
  generalControls();
  window.polyblendView.ready = true;
  update();
}

start();
