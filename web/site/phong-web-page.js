// The page around the canvas (docs/web.md): opens what the address asks, sends the keyboard to
// the desktop viewer's own bindings in the module, and shows what the module says of the scene,
// the lesson's step and your shade(). Every fact (the scene, the keys, the ranges, the errors)
// comes from the module; the page only lays it out.
"use strict";

const params = new URLSearchParams(location.search);
const frameOnly = params.get("frame") === "1";
const page = {module: null, width: 0, height: 0, state: null, shadeTimer: 0};
window.phongPage = page;  // what the page shows, for its tests (tests/web/web_page_test.py)
page.call = (...args) => call(...args);  // and for bench/web_frames.sh

// ?scene=scenes/report.json and ?lesson=lessons/report.json name the site's assets folder.
function openedPath() {
  const asked = params.get("lesson") || params.get("scene") || "lessons/report.json";
  return "/phong/assets/" + asked.replace(/^\/+/, "");
}

function call(name, ...args) {
  const types = args.map(a => (typeof a === "number" ? "number" : "string"));
  const returns = {phong_key: "number", phong_bench: "number", phong_course_shade: null}[name] ??
                  "string";
  return page.module.ccall(name, returns, types, args);
}

function say(text) {
  document.getElementById("status").textContent = text || "";
}

// The drawing buffer: the canvas's CSS size in device pixels (a frame-only page: width × height).
function sizeCanvas() {
  const canvas = document.getElementById("frame");
  if (frameOnly) {
    page.width = Number(params.get("width")) || 640;
    page.height = Number(params.get("height")) || 480;
    canvas.style.width = page.width + "px";
    canvas.style.height = page.height + "px";
  } else {
    const box = document.getElementById("view").getBoundingClientRect();
    const ratio = window.devicePixelRatio || 1;
    page.width = Math.max(1, Math.round(box.width * ratio));
    page.height = Math.max(1, Math.round(box.width * 9 / 16 * ratio));
    canvas.style.width = box.width + "px";
    canvas.style.height = box.width * 9 / 16 + "px";
  }
  canvas.width = page.width;
  canvas.height = page.height;
}

function draw() {
  const error = call("phong_draw", page.width, page.height);
  if (error) say(error);
  document.body.dataset.frames = String(Number(document.body.dataset.frames || 0) + 1);
  if (!frameOnly) showState();
}

// --- what the module says, laid out -----------------------------------------------------------

function showState() {
  const state = JSON.parse(call("phong_state", page.width, page.height));
  page.state = state;
  say(state.status || state.error || "");
  showLabels(state.tiles);
  const lesson = document.getElementById("lesson");
  lesson.hidden = !state.lesson;
  if (state.lesson) {
    document.getElementById("step-number").textContent =
        `${state.lesson.title}: step ${state.lesson.step + 1} of ${state.lesson.steps}`;
    document.getElementById("step-title").textContent = state.lesson.step_title;
    document.getElementById("caption").textContent = state.lesson.caption;
    showCode(state.lesson.code);
    document.getElementById("previous").disabled = state.lesson.step === 0;
    document.getElementById("next").disabled = state.lesson.step + 1 >= state.lesson.steps;
  }
  showFields(state.scene, state.selected_light);
}

// The step's code: each excerpt with its title and line numbers, its highlighted lines marked.
function showCode(excerpts) {
  const shown = JSON.stringify(excerpts);
  const box = document.getElementById("code");
  if (box.dataset.shown === shown) return;
  box.dataset.shown = shown;
  box.replaceChildren(...excerpts.map(excerpt => {
    const figure = document.createElement("figure");
    const title = document.createElement("figcaption");
    title.textContent = excerpt.title;
    const pre = document.createElement("pre");
    excerpt.lines.forEach((text, i) => {
      const line = document.createElement("span");
      line.className = excerpt.highlighted[i] ? "line highlighted" : "line";
      line.dataset.number = String(excerpt.first_line + i);
      line.textContent = text + "\n";
      pre.append(line);
    });
    figure.append(title, pre);
    return figure;
  }));
}

function showLabels(tiles) {
  const labels = document.getElementById("labels");
  const scale = document.getElementById("frame").getBoundingClientRect().width / page.width;
  labels.replaceChildren(...tiles.filter(t => t.label).map(tile => {
    const label = document.createElement("span");
    label.className = "label";
    label.textContent = tile.label;
    if (tile.difference) {
      // Its scale, as the desktop slide's legend gives it: viridis, dark violet 0 to yellow.
      const scale = document.createElement("span");
      scale.className = "scale";
      scale.textContent = `0 to ${tile.largest}/255`;
      label.append(document.createElement("br"), scale);
    }
    label.style.left = tile.x * scale + "px";
    label.style.top = tile.y * scale + "px";
    label.style.maxWidth = tile.width * scale + "px";
    return label;
  }));
}

// The scene's fields as the scene file names them (docs/scene-format.md): each input sends its
// path and value to the module, which checks it against the one table of ranges and says why a
// value is refused.
const FIELDS = [
  ["ambient", "Ia, the ambient light"],
  ["material.specular", "Ks"],
  ["material.shininess", "α, the shininess"],
];
const LIGHT_FIELDS = [
  ["enabled", "on"], ["position", "position"], ["direction", "direction"],
  ["diffuse", "Il, diffuse"], ["specular", "Is, specular"],
  ["attenuation", "C = (c0, c1, c2)"], ["cutoff_deg", "ε, the cut-off (°)"],
  ["exponent", "n, the falloff exponent"],
];

function valueAt(object, path) {
  return path.split(".").reduce((o, k) => (o === undefined ? undefined : o[k]), object);
}

function fieldRow(path, label, value) {
  const row = document.createElement("div");
  row.className = "field";
  row.dataset.path = path;
  const name = document.createElement("label");
  name.textContent = label;
  row.append(name);
  const inputs = document.createElement("span");
  const values = Array.isArray(value) ? value : [value];
  values.forEach((v, i) => {
    const input = document.createElement("input");
    if (typeof v === "boolean") {
      input.type = "checkbox";
      input.checked = v;
    } else {
      input.type = "number";
      input.step = "any";
      input.value = String(v);
    }
    input.dataset.index = String(i);
    input.setAttribute("aria-label", Array.isArray(value) ? `${label} [${i}]` : label);
    input.addEventListener("change", () => sendField(row, Array.isArray(value)));
    inputs.append(input);
  });
  row.append(inputs);
  const error = document.createElement("p");
  error.className = "field-error";
  row.append(error);
  return row;
}

function sendField(row, isArray) {
  const inputs = Array.from(row.querySelectorAll("input"));
  const read = input => (input.type === "checkbox" ? input.checked : Number(input.value));
  const value = isArray ? inputs.map(read) : read(inputs[0]);
  const error = call("phong_set", row.dataset.path, JSON.stringify(value));
  row.querySelector(".field-error").textContent = error;
  draw();
}

function showFields(scene, selected) {
  const fields = document.getElementById("fields");
  const rows = [];
  for (const [path, label] of FIELDS) {
    const value = valueAt(scene, path);
    if (value !== undefined) rows.push([path, label, value]);
  }
  (scene.lights || []).forEach((light, i) => {
    rows.push([null, `light ${i + 1}: ${light.name || light.type} (${light.type})` +
               (i === selected ? ", selected" : ""), null]);
    for (const [key, label] of LIGHT_FIELDS) {
      if (light[key] !== undefined) rows.push([`lights[${i}].${key}`, label, light[key]]);
    }
  });
  // Rebuilt when the fields change; otherwise the values follow, but for one being typed into.
  const shape = JSON.stringify(rows.map(r => [r[0], r[1]]));
  if (fields.dataset.shape !== shape) {
    fields.dataset.shape = shape;
    fields.replaceChildren(...rows.map(([path, label, value]) => {
      if (path !== null) return fieldRow(path, label, value);
      const heading = document.createElement("h3");
      heading.textContent = label;
      return heading;
    }));
    return;
  }
  for (const [path, , value] of rows) {
    if (path === null) continue;
    const row = fields.querySelector(`[data-path="${CSS.escape(path)}"]`);
    const values = Array.isArray(value) ? value : [value];
    row.querySelectorAll("input").forEach((input, i) => {
      if (input === document.activeElement) return;
      if (input.type === "checkbox") input.checked = values[i];
      else input.value = String(values[i]);
    });
  }
}

// --- your shade() -------------------------------------------------------------------------------

function compileShade(source) {
  const error = call("phong_compile", source);
  const status = document.getElementById("shade-status");
  status.textContent = error ? error + " (the last frame that compiled stays)"
                             : "compiled: your shade() draws the frames";
  status.className = error ? "error" : "ok";
  const line = /:(\d+):/.exec(error);
  if (line) markLine(Number(line[1]));
  draw();
}

// The line an error names, selected in the text area.
function markLine(number) {
  const area = document.getElementById("shade");
  const lines = area.value.split("\n");
  if (number < 1 || number > lines.length) return;
  const start = lines.slice(0, number - 1).join("\n").length + (number > 1 ? 1 : 0);
  area.dataset.errorLine = String(number);
  area.setSelectionRange(start, start + lines[number - 1].length);
}

function startShadeEditor() {
  const area = document.getElementById("shade");
  area.value = page.module.FS.readFile("/phong/assets/kit/phong.frag", {encoding: "utf8"});
  area.addEventListener("input", () => {
    clearTimeout(page.shadeTimer);
    page.shadeTimer = setTimeout(() => compileShade(area.value), 400);
  });
  document.getElementById("course-shade").addEventListener("click", () => {
    call("phong_course_shade");
    const status = document.getElementById("shade-status");
    status.textContent = "the course's shade() draws the frames; edit yours to draw with it again";
    status.className = "";
    draw();
  });
}

// --- the keyboard: the desktop viewer's bindings -----------------------------------------------

function onKey(event) {
  const target = event.target;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLInputElement) return;
  if (call("phong_key", event.code, event.shiftKey ? 1 : 0, event.ctrlKey ? 1 : 0,
           event.altKey ? 1 : 0, event.repeat ? 1 : 0)) {
    event.preventDefault();
    draw();
  }
}

function showKeys() {
  const list = document.getElementById("keys");
  for (const [keys, what] of JSON.parse(call("phong_keys"))) {
    const term = document.createElement("dt");
    term.textContent = keys;
    const text = document.createElement("dd");
    text.textContent = what;
    list.append(term, text);
  }
}

async function start() {
  if (frameOnly) document.body.classList.add("frame-only");
  sizeCanvas();
  const started = performance.now();
  page.module = await createPhongModule({canvas: document.getElementById("frame")});
  const error = call("phong_start", openedPath());
  if (error) {
    say(error);
    document.body.dataset.error = error;
    return;
  }
  draw();
  // From the address opened (performance.now()'s origin) to the first frame drawn, and from the
  // script's start: what bench/web_frames.sh reports.
  document.body.dataset.firstFrameMs = String(Math.round(performance.now()));
  document.body.dataset.moduleFrameMs = String(Math.round(performance.now() - started));
  document.body.dataset.ready = "1";
  if (frameOnly) return;
  document.addEventListener("keydown", onKey);
  document.getElementById("previous").addEventListener("click", () => {
    call("phong_go_to", page.state.lesson.step - 1);
    draw();
  });
  document.getElementById("next").addEventListener("click", () => {
    call("phong_go_to", page.state.lesson.step + 1);
    draw();
  });
  window.addEventListener("resize", () => {
    sizeCanvas();
    draw();
  });
  showKeys();
  startShadeEditor();
  document.getElementById("frame").focus();
}

start();
