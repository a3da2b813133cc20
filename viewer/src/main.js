// The page `clothsim view` serves: runs played in three.js, run.json's per-frame numbers plotted with uPlot.
// World frame as in clothsim: Z up, metres. The server's routes are listed in clothsim/view/server.py.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

const CLOTH_COLOURS = [0xd94d40, 0x3b7dd8, 0x3aa35b, 0xc28a1e]; // per run, the previews' red first
const METRICS = [
  ['largest_strain', 'largest strain'],
  ['residual', 'residual |grad Phi| / |M g|'],
  ['contacts', 'collider contacts'],
  ['self_contacts', 'self-collision contacts'],
  ['step_seconds', 'wall time per step [s]'],
];
const STRAIN_SCALE = 0.05; // the strain map runs from 0 to 5 % stretch
const $ = (id) => document.getElementById(id);

async function fetchJSON(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status} ${await response.text()}`);
  return response.json();
}

async function fetchArray(url, Type) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status}`);
  return new Type(await response.arrayBuffer());
}

// Diverging blue - grey - red (Moreland's cool-warm), value in [0, 1].
function coolWarm(value, out, offset) {
  const v = Math.min(Math.max(value, 0), 1);
  const [a, b, s] = v < 0.5 ? [[0.23, 0.3, 0.75], [0.87, 0.87, 0.87], v * 2] : [[0.87, 0.87, 0.87], [0.71, 0.02, 0.15], v * 2 - 1];
  for (let c = 0; c < 3; c++) out[offset + c] = a[c] + (b[c] - a[c]) * s;
}

// The unique edges of a triangle mesh, as a flat [a0, b0, a1, b1, ...] array.
function uniqueEdges(triangles, vertexCount) {
  const seen = new Set();
  const edges = [];
  for (let t = 0; t < triangles.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k], b = triangles[t + ((k + 1) % 3)];
      const key = Math.min(a, b) * vertexCount + Math.max(a, b);
      if (!seen.has(key)) { seen.add(key); edges.push(a, b); }
    }
  }
  return Uint32Array.from(edges);
}

// One run on the stage: its cloth (two-sided, optionally coloured and wireframed) and its colliders and bodies.
class RunView {
  constructor(meta, frames, rest, triangles, colour, shapeFrames = []) {
    this.meta = meta;
    this.frames = frames;
    this.n = meta.vertexCount;
    this.count = meta.frameCount;
    this.group = new THREE.Group();
    this.position = new THREE.BufferAttribute(new Float32Array(this.n * 3), 3);
    this.colour = new THREE.BufferAttribute(new Float32Array(this.n * 3), 3);
    this.geometry = new THREE.BufferGeometry();
    this.geometry.setAttribute('position', this.position);
    this.geometry.setAttribute('color', this.colour);
    this.geometry.setIndex(new THREE.BufferAttribute(triangles, 1));
    this.material = new THREE.MeshLambertMaterial({ color: colour, side: THREE.DoubleSide });
    this.baseColour = new THREE.Color(colour);
    this.colourMode = 'none';
    this.group.add(new THREE.Mesh(this.geometry, this.material));
    this.wire = new THREE.Mesh(this.geometry, new THREE.MeshBasicMaterial({
      color: 0x202020, wireframe: true, transparent: true, opacity: 0.35 }));
    this.wire.visible = false;
    this.group.add(this.wire);
    this.edges = uniqueEdges(triangles, this.n);
    this.restLength = new Float32Array(this.edges.length / 2);
    for (let e = 0; e < this.restLength.length; e++) this.restLength[e] = this.distance(rest, this.edges[2 * e], this.edges[2 * e + 1]);
    this.value = new Float32Array(this.n);
    this.shapes = meta.shapes.map((shape, k) => this.addShape(shape, shapeFrames[k]));
    this.frame = -1;
  }

  addShape(shape, frames) { // frames: a deforming collider's vertices at every frame, else undefined
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(shape.vertices), 3));
    geometry.setIndex(shape.triangles);
    geometry.computeVertexNormals();
    const floor = shape.name.startsWith('plane');
    const material = new THREE.MeshLambertMaterial({
      color: floor ? 0xd8d8d4 : shape.body ? 0x8a9bb0 : 0xb4b8bd, side: THREE.DoubleSide });
    const mesh = new THREE.Mesh(geometry, material);
    mesh.name = shape.name;
    this.group.add(mesh);
    return { shape, mesh, floor, frames };
  }

  distance(array, a, b) {
    const dx = array[3 * a] - array[3 * b], dy = array[3 * a + 1] - array[3 * b + 1], dz = array[3 * a + 2] - array[3 * b + 2];
    return Math.sqrt(dx * dx + dy * dy + dz * dz);
  }

  framePositions(k) {
    const j = Math.min(Math.max(k, 0), this.count - 1);
    return this.frames.subarray(j * 3 * this.n, (j + 1) * 3 * this.n);
  }

  show(k, colourMode, speedScale) {
    const frame = Math.min(Math.max(k, 0), this.count - 1);
    this.position.array.set(this.framePositions(frame));
    this.position.needsUpdate = true;
    this.geometry.computeVertexNormals();
    this.geometry.computeBoundingSphere();
    for (const { shape, mesh, frames } of this.shapes) {
      const j = shape.static ? 0 : frame;
      if (frames) {
        const size = shape.vertices.length;
        mesh.geometry.attributes.position.array.set(frames.subarray(j * size, (j + 1) * size));
        mesh.geometry.attributes.position.needsUpdate = true;
        mesh.geometry.computeVertexNormals();
        mesh.geometry.computeBoundingSphere();
      }
      const [w, x, y, z] = shape.q[j];
      mesh.position.fromArray(shape.x[j]);
      mesh.quaternion.set(x, y, z, w);
    }
    this.paint(frame, colourMode, speedScale);
    this.frame = frame;
  }

  paint(frame, colourMode, speedScale) {
    if (colourMode !== this.colourMode) { // a new shader program only when the mode changes
      this.material.vertexColors = colourMode !== 'none';
      this.material.color.set(colourMode === 'none' ? this.baseColour : 0xffffff);
      this.material.needsUpdate = true;
      this.colourMode = colourMode;
    }
    if (colourMode === 'none') return;
    const value = colourMode === 'strain' ? this.strain(frame) : this.speed(frame);
    const scale = colourMode === 'strain' ? STRAIN_SCALE : speedScale;
    for (let i = 0; i < this.n; i++) coolWarm(value[i] / scale, this.colour.array, 3 * i);
    this.colour.needsUpdate = true;
  }

  // Per vertex: the largest stretch (L / L0 - 1, not below 0) of the triangle edges meeting there.
  strain(frame) {
    const x = this.framePositions(frame);
    this.value.fill(0);
    for (let e = 0; e < this.restLength.length; e++) {
      const a = this.edges[2 * e], b = this.edges[2 * e + 1];
      const stretch = this.distance(x, a, b) / this.restLength[e] - 1;
      if (stretch > this.value[a]) this.value[a] = stretch;
      if (stretch > this.value[b]) this.value[b] = stretch;
    }
    return this.value;
  }

  // Per vertex: the speed [m/s] by central differences between the neighbouring frames.
  speed(frame) {
    const before = Math.max(frame - 1, 0), after = Math.min(frame + 1, this.count - 1);
    const span = this.meta.t[after] - this.meta.t[before];
    const a = this.framePositions(before), b = this.framePositions(after);
    for (let i = 0; i < this.n; i++) {
      this.value[i] = span > 0 ? Math.hypot(b[3 * i] - a[3 * i], b[3 * i + 1] - a[3 * i + 1], b[3 * i + 2] - a[3 * i + 2]) / span : 0;
    }
    return this.value;
  }

  fastest() {
    let top = 0;
    for (let k = 0; k < this.count; k++) for (const v of this.speed(k)) top = Math.max(top, v);
    return top;
  }

  // The cloth's box over its first and last frames, and of the shapes that are not floors.
  box() {
    const box = new THREE.Box3();
    for (const k of [0, this.count - 1]) {
      const x = this.framePositions(k);
      for (let i = 0; i < x.length; i += 3) box.expandByPoint(new THREE.Vector3(x[i], x[i + 1], x[i + 2]));
    }
    for (const { mesh, floor } of this.shapes) if (!floor) box.expandByObject(mesh);
    return box;
  }
}

class Viewer {
  constructor(runs) {
    this.runs = runs;
    this.count = Math.max(0, ...runs.map((run) => run.count));
    this.fps = runs.length ? runs[0].meta.fps : 60;
    this.frame = 0;
    this.clock = 0;
    this.playing = false;
    this.colourMode = 'none';
    this.speedScale = 1;
    this.renderer = new THREE.WebGLRenderer({ canvas: $('view'), antialias: false, preserveDrawingBuffer: false });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f4f2);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(-2, -3, 5);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.draw());
    for (const run of runs) this.scene.add(run.group);
    this.layout('side');
    this.frameAll();
    new ResizeObserver(() => this.resize()).observe($('stage'));
    this.resize();
    this.setFrame(0);
    requestAnimationFrame((now) => this.tick(now, now));
  }

  layout(mode) {
    let left = 0;
    for (const run of this.runs) {
      run.group.position.set(0, 0, 0);
      if (mode !== 'side') continue;
      const box = run.box();
      run.group.position.x = left - box.min.x;
      left += box.max.x - box.min.x + 0.25 * Math.max(box.max.x - box.min.x, 0.1);
    }
    this.draw();
  }

  // Look at every run from the previews' direction (azimuth -55 deg, elevation 22 deg).
  frameAll() {
    const box = new THREE.Box3();
    for (const run of this.runs) box.union(run.box().translate(run.group.position));
    if (box.isEmpty()) return;
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.05);
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 1.05;
    const azimuth = THREE.MathUtils.degToRad(-55), elevation = THREE.MathUtils.degToRad(22);
    this.camera.position.set(
      centre.x + distance * Math.cos(elevation) * Math.cos(azimuth),
      centre.y + distance * Math.cos(elevation) * Math.sin(azimuth),
      centre.z + distance * Math.sin(elevation));
    this.controls.target.copy(centre);
    this.controls.update();
  }

  resize() {
    const stage = $('stage');
    this.renderer.setSize(stage.clientWidth, stage.clientHeight, false);
    this.camera.aspect = stage.clientWidth / Math.max(stage.clientHeight, 1);
    this.camera.updateProjectionMatrix();
    this.draw();
  }

  setFrame(k) {
    this.frame = Math.min(Math.max(Math.round(k), 0), Math.max(this.count - 1, 0));
    this.clock = this.frame;
    this.show();
  }

  show() {
    for (const run of this.runs) run.show(this.frame, this.colourMode, this.speedScale);
    $('timeline').value = this.frame;
    const t = this.runs.length ? this.runs[0].meta.t[Math.min(this.frame, this.runs[0].count - 1)] : 0;
    $('clock').textContent = `frame ${this.frame} / ${this.count - 1}   t = ${t.toFixed(3)} s`;
    for (const plot of plots) plot.showFrame(this.frame);
    this.draw();
  }

  setColour(mode) {
    this.colourMode = mode;
    if (mode === 'speed') this.speedScale = Math.max(1e-6, ...this.runs.map((run) => run.fastest()));
    const legend = $('legend');
    legend.hidden = mode === 'none';
    const top = mode === 'strain' ? `${(100 * STRAIN_SCALE).toFixed(0)} % stretch` : `${this.speedScale.toPrecision(3)} m/s`;
    legend.innerHTML = `${mode === 'strain' ? 'strain (largest edge stretch)' : 'speed'}<div class="bar"
      style="background: linear-gradient(to right, rgb(59,76,192), rgb(221,221,221), rgb(180,4,38))"></div>0 &ndash; ${top}`;
    this.show();
  }

  setWireframe(on) {
    for (const run of this.runs) run.wire.visible = on;
    this.draw();
  }

  draw() {
    this.dirty = true;
  }

  tick(now, last) {
    if (this.playing && this.count > 1) {
      this.clock += ((now - last) / 1000) * this.fps * Number($('speed').value);
      if (this.clock > this.count - 1) {
        if ($('loop').checked) this.clock %= this.count - 1;
        else { this.clock = this.count - 1; this.togglePlay(false); }
      }
      if (Math.floor(this.clock) !== this.frame) {
        this.frame = Math.floor(this.clock);
        this.show();
      }
    }
    if (this.dirty) {
      this.renderer.render(this.scene, this.camera);
      this.dirty = false;
      if (this.onDrawn) { this.onDrawn(); this.onDrawn = null; }
    }
    requestAnimationFrame((next) => this.tick(next, now));
  }

  togglePlay(on = !this.playing) {
    this.playing = on;
    if (on && this.frame >= this.count - 1) this.setFrame(0);
    $('play').innerHTML = on ? '&#10074;&#10074;' : '&#9654;';
  }
}

const plots = [];

// An axis label that stays readable for small and large numbers (strains of 1e-4, step times of 1e-5 s).
function tick(value) {
  if (value === 0) return '0';
  return Math.abs(value) < 1e-2 || Math.abs(value) >= 1e5 ? value.toExponential(1) : String(+value.toPrecision(3));
}

// One plot per run.json number any run has, a series per run, a line at the current frame; a click jumps there.
function drawPlots(runs, viewer) {
  const frames = Array.from({ length: viewer.count }, (_, k) => k);
  for (const [key, label] of METRICS) {
    const series = runs.map((run) => {
      const perFrame = run.meta.perFrame;
      const values = perFrame && perFrame[key];
      if (!values || !values.some((v) => v !== null && v !== 0)) return null;
      const y = new Array(viewer.count).fill(null);
      values.forEach((v, i) => { y[perFrame.first_frame + i] = v; });
      return y;
    });
    if (!series.some((y) => y)) continue;
    const element = document.createElement('div');
    element.className = 'plot';
    element.dataset.metric = key;
    $('plots').append(element);
    const plot = new uPlot({
      title: label, width: 330, height: 120, legend: { show: false },
      cursor: { y: false, drag: { x: false, y: false } },
      scales: { x: { time: false } },
      axes: [{ size: 28 }, { size: 64, values: (u, splits) => splits.map(tick) }],
      series: [{}, ...runs.map((run, r) => ({ stroke: hex(CLOTH_COLOURS[r % CLOTH_COLOURS.length]),
        width: 1.5, label: run.meta.name, show: series[r] !== null, spanGaps: false }))],
    }, [frames, ...series.map((y) => y || new Array(viewer.count).fill(null))], element);
    const line = document.createElement('div'); // the current frame: a line moved, not a plot redrawn
    line.className = 'frame-line';
    plot.over.append(line);
    plot.showFrame = (frame) => { line.style.transform = `translateX(${plot.valToPos(frame, 'x')}px)`; };
    plot.showFrame(viewer.frame);
    plot.over.addEventListener('click', () => {
      if (plot.cursor.left >= 0) viewer.setFrame(plot.posToVal(plot.cursor.left, 'x'));
    });
    plots.push(plot);
  }
}

// A sweep's manifest as a table; a run opens in this page, sorted by a click on a column.
function drawSweep(sweep) {
  const section = document.createElement('section');
  section.innerHTML = `<h2>sweep ${sweep.folder}</h2>`;
  const table = document.createElement('table');
  table.className = 'sweep';
  const head = table.createTHead().insertRow();
  for (const column of sweep.columns) head.insertCell().outerHTML = `<th>${escape(column)}</th>`;
  const body = table.createTBody();
  const fill = (rows) => {
    body.replaceChildren();
    for (const row of rows) {
      const line = body.insertRow();
      for (const column of sweep.columns) {
        const cell = line.insertCell();
        if (column === 'run') cell.innerHTML = `<a href="?run=${encodeURIComponent(`${sweep.id}:${row.run}`)}">${escape(row.run)}</a>`;
        else cell.textContent = row[column];
      }
    }
  };
  let order = 1;
  head.addEventListener('click', (event) => {
    const column = event.target.textContent;
    order = -order;
    const number = (v) => (v === '' || isNaN(Number(v)) ? v : Number(v));
    fill([...sweep.rows].sort((a, b) => (number(a[column]) > number(b[column]) ? order : -order)));
  });
  fill(sweep.rows);
  section.append(table);
  $('sweeps').append(section);
}

function escape(text) {
  const element = document.createElement('span');
  element.textContent = text;
  return element.innerHTML;
}

function hex(colour) {
  return `#${colour.toString(16).padStart(6, '0')}`;
}

// One line per run, in its cloth's colour (the plots' too): its folder, scene, size, solver and speed.
function summarise(runs) {
  const label = (run) => {
    const folder = run.meta.folder.split(/[\\/]/).pop();
    return folder === run.meta.name ? folder : `${folder} (${run.meta.name})`;
  };
  $('title').textContent = runs.map(label).join(' | ') || 'clothsim';
  $('summary').replaceChildren(...runs.map((run, r) => {
    const s = run.meta.summary;
    const line = document.createElement('div');
    line.style.borderLeft = `6px solid ${hex(CLOTH_COLOURS[r % CLOTH_COLOURS.length])}`;
    line.style.paddingLeft = '6px';
    const rate = s.steps_per_second ? `, ${Math.round(s.steps_per_second).toLocaleString()} steps/s` : '';
    line.textContent = `${label(run)}: ${run.meta.vertexCount.toLocaleString()} particles, ${run.count} frames at ` +
      `${run.meta.fps} fps${s.solver ? `, ${s.solver}` : ''}${rate}${s.status && s.status !== 'completed' ? ` (${s.status})` : ''}`;
    return line;
  }));
}

async function loadRun(id, index) {
  const base = `api/runs/${encodeURIComponent(id)}`;
  const [meta, frames, rest, triangles] = await Promise.all([
    fetchJSON(`${base}/meta.json`), fetchArray(`${base}/positions.bin`, Float32Array),
    fetchArray(`${base}/rest.bin`, Float32Array), fetchArray(`${base}/triangles.bin`, Uint32Array)]);
  const shapeFrames = await Promise.all(meta.shapes.map((shape, k) =>
    shape.deforming ? fetchArray(`${base}/shape${k}.bin`, Float32Array) : undefined));
  return new RunView(meta, frames, rest, triangles, CLOTH_COLOURS[index % CLOTH_COLOURS.length], shapeFrames);
}

async function start() {
  const index = await fetchJSON('api/index.json');
  const asked = new URLSearchParams(location.search).getAll('run');
  const ids = asked.length ? asked : index.runs.map((run) => run.id);
  index.sweeps.forEach(drawSweep);
  if (!ids.length) {
    document.body.classList.add('sweep-only');
    current = { count: 0, frame: 0, runs: [], setFrame() {}, draw() {} };
    return;
  }
  const runs = await Promise.all(ids.map(loadRun));
  summarise(runs);
  const viewer = new Viewer(runs);
  $('timeline').max = Math.max(viewer.count - 1, 0);
  $('timeline').addEventListener('input', (event) => { viewer.togglePlay(false); viewer.setFrame(Number(event.target.value)); });
  $('play').addEventListener('click', () => viewer.togglePlay());
  $('colour').addEventListener('change', (event) => viewer.setColour(event.target.value));
  $('wireframe').addEventListener('change', (event) => viewer.setWireframe(event.target.checked));
  $('layout-label').hidden = runs.length < 2;
  $('layout').addEventListener('change', (event) => { viewer.layout(event.target.value); viewer.frameAll(); });
  window.addEventListener('keydown', (event) => {
    if (event.target.tagName === 'INPUT' && event.target.type !== 'checkbox') return;
    if (event.key === ' ') { event.preventDefault(); viewer.togglePlay(); }
    if (event.key === 'ArrowRight') viewer.setFrame(viewer.frame + 1);
    if (event.key === 'ArrowLeft') viewer.setFrame(viewer.frame - 1);
  });
  drawPlots(runs, viewer);
  $('status').textContent = '';
  current = viewer;
  await new Promise((resolve) => { viewer.onDrawn = resolve; viewer.draw(); });
}

// The page's API for scripts and tests.
let current = null;
const ready = start().catch((error) => {
  $('status').textContent = `error: ${error.message}`;
  throw error;
});
window.clothsim = {
  ready: ready.then(() => undefined),
  get frameCount() { return viewerOf().count; },
  get frame() { return viewerOf().frame; },
  setFrame(k) { viewerOf().setFrame(k); return new Promise((resolve) => { viewerOf().onDrawn = resolve; viewerOf().draw(); }); },
  positions(run = 0) { return Float32Array.from(viewerOf().runs[run].position.array); },
  shapePositions(run = 0, k = 0) { return Float32Array.from(viewerOf().runs[run].shapes[k].mesh.geometry.attributes.position.array); },
  colours(run = 0) { return Float32Array.from(viewerOf().runs[run].colour.array); },
  setColour(mode) { viewerOf().setColour(mode); $('colour').value = mode; },
};
function viewerOf() {
  if (!current) throw new Error('clothsim: not ready; await window.clothsim.ready first');
  return current;
}
