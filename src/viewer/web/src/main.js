// The ikpath viewer page: the robot, its scene, the Cartesian path and the executed trajectories of
// one or more strategies, with playback controls, ghosts of the arm before and after each
// reconfiguration and the test hook (hook.js). Every name from the data reaches the page through
// textContent or a DOM property, never as markup.

import {
  AmbientLight,
  AxesHelper,
  BufferGeometry,
  CanvasTexture,
  Color,
  ColorManagement,
  LinearSRGBColorSpace,
  DirectionalLight,
  Float32BufferAttribute,
  GridHelper,
  Group,
  HemisphereLight,
  InstancedMesh,
  Line,
  LineBasicMaterial,
  Matrix4,
  MeshBasicMaterial,
  MeshLambertMaterial,
  MeshStandardMaterial,
  OrthographicCamera,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  SRGBColorSpace,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Arm } from './arm.js';
import { clearanceAt, jointsAt, KIND_COLOURS, KIND_WORDS, readData, segmentAt } from './data.js';
import { boundingSphere, decodeMeshes, shapeObject } from './geometry.js';
import { readQuery, stateOf, writeState } from './hook.js';

const $ = (id) => document.getElementById(id);

function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

const warnings = [];
function warn(text) {
  warnings.push(text);
  const box = $('warnings');
  if (box) {
    box.hidden = false;
    box.append(el('div', 'warning', text));
  }
}

// Colours are used as the files give them and lit without colour management, as RViz (Ogre)
// draws them: a URDF or COLLADA colour looks here as it looks there.
ColorManagement.enabled = false;

// ---- materials -------------------------------------------------------------------------------

/** A colour of the data ([r, g, b, a], sRGB as in URDF and RViz) as a three.js Color. */
function colourOf(rgba, fallback) {
  const c = rgba || fallback;
  return new Color().setRGB(c[0], c[1], c[2], SRGBColorSpace);
}

const DEFAULT_LINK_COLOUR = [0.74, 0.35, 0.16, 1];
const DEFAULT_OBJECT_COLOUR = [0.55, 0.62, 0.7, 0.55];
const DEFAULT_TOOL_COLOUR = [0.75, 0.77, 0.8, 1];

function solidStyle(fallback) {
  const cache = new Map();
  return {
    replace: false,
    material(rgba) {
      const c = rgba || fallback;
      const key = c.join(',');
      if (!cache.has(key)) {
        cache.set(
          key,
          new MeshStandardMaterial({
            color: colourOf(c, fallback),
            roughness: 0.55,
            metalness: 0.1,
            transparent: c[3] < 1,
            opacity: c[3],
            depthWrite: c[3] >= 1,
          }),
        );
      }
      return cache.get(key);
    },
    // A mesh file's own material becomes a standard one of its colour and texture, so that
    // meshes and primitives are lit alike; its colours are sRGB values like URDF's (ColladaLoader
    // reads them as linear). One replacement per source material, shared by every copy.
    tint(material) {
      const list = Array.isArray(material) ? material : [material];
      const out = list.map((m) => {
        if (!cache.has(m)) {
          const colour = m.color ? m.color.clone() : new Color(1, 1, 1);
          const opacity = m.opacity === undefined ? 1 : m.opacity;
          cache.set(
            m,
            new MeshStandardMaterial({
              color: colour,
              map: m.map || null,
              vertexColors: !!m.vertexColors,
              roughness: 0.55,
              metalness: 0.1,
              transparent: opacity < 1,
              opacity,
              side: m.side,
            }),
          );
        }
        return cache.get(m);
      });
      return Array.isArray(material) ? out : out[0];
    },
  };
}

function glassStyle(hex, opacity) {
  const material = new MeshLambertMaterial({
    color: new Color(hex),
    emissive: new Color(hex).multiplyScalar(0.35),
    transparent: true,
    opacity,
    depthWrite: false,
    // drawn a little behind coincident surfaces of the solid arm (a ghost's base, a joint that did
    // not move), which would otherwise show through in stripes
    polygonOffset: true,
    polygonOffsetFactor: 2,
    polygonOffsetUnits: 2,
  });
  return { replace: true, material: () => material };
}

const ARM_COLOURS = { overlay: 0x6e9bff, before: 0x36c5f0, after: 0xff5fa2 };

// ---- the page ---------------------------------------------------------------------------------

let data;
const query = readQuery(location.search);
try {
  data = readData(document);
} catch (e) {
  writeState(document, { ready: false, error: `the page's data could not be read: ${e.message}` });
  throw e;
}

const robot = data.robot;
const templates = decodeMeshes(data.meshes || [], warn);
const strategies = data.strategies || [];

document.title = `${robot.name} - ikpath viewer`;
$('robot-name').textContent = robot.name;
$('title').textContent = data.title || '';

const scene = new Scene();
scene.background = new Color(0x181c21);
scene.add(new HemisphereLight(0xf2f5ff, 0x4a505a, 1.2));
scene.children[0].position.set(0, 0, 1);
scene.add(new AmbientLight(0xffffff, 0.25));
const key = new DirectionalLight(0xffffff, 1.6);
key.position.set(2.5, -3.5, 5);
scene.add(key);
const fill = new DirectionalLight(0xdfe8ff, 0.7);
fill.position.set(-4, 2.5, 1.5);
scene.add(fill);

const mainStyle = solidStyle(DEFAULT_LINK_COLOUR);
const arm = new Arm(robot, templates, mainStyle);
scene.add(arm.root);

// a copy with frames only: the executed tool path and the camera framing are read off it
const probe = new Arm({ ...robot, links: robot.links.map((l) => ({ ...l, visuals: [] })) }, templates, mainStyle);

const objectStyle = solidStyle(DEFAULT_OBJECT_COLOUR);
const toolStyle = solidStyle(DEFAULT_TOOL_COLOUR);
const sceneGroup = new Group();
scene.add(sceneGroup);
const sceneData = data.scene || { objects: [], tool: null };
for (const o of sceneData.objects || []) {
  const obj = shapeObject(o.geometry, o.pose, o.colour, templates, objectStyle);
  if (obj) {
    obj.userData.objectName = o.name;
    sceneGroup.add(obj);
  } else {
    warn(`scene object ${o.name} could not be drawn`);
  }
}

function attachTool(a, style) {
  if (!sceneData.tool) return null;
  const t = sceneData.tool;
  const obj = shapeObject(t.geometry, t.pose, t.colour, templates, style);
  if (obj) a.links[robot.tool_link].add(obj);
  return obj;
}
const toolObject = attachTool(arm, toolStyle);

// ---- the reach: framing, grid, axes ----------------------------------------------------------

const pathPoints = ((data.path && data.path.points) || []).map((p) => new Vector3(p[0], p[1], p[2]));

/** Tool positions along a strategy, at most ~4000 of them, with the kind of segment at each. */
function traceOf(strategy) {
  const n = strategy.times.length;
  const step = Math.max(1, Math.ceil(n / 4000));
  const points = [];
  const kinds = [];
  for (let i = 0; i < n; i += step) {
    const t = strategy.times[i];
    probe.setJoints(strategy.joints[i]);
    points.push(new Vector3(...probe.toolPosition()));
    const seg = segmentAt(strategy, t);
    kinds.push(seg ? seg.kind : 'other');
  }
  if (n > 0 && (n - 1) % step !== 0) {
    probe.setJoints(strategy.joints[n - 1]);
    points.push(new Vector3(...probe.toolPosition()));
    const seg = segmentAt(strategy, strategy.times[n - 1]);
    kinds.push(seg ? seg.kind : 'other');
  }
  return { points, kinds };
}

const traces = strategies.map(traceOf);

function reachSphere() {
  const pts = [...pathPoints];
  for (const tr of traces) pts.push(...tr.points.filter((_, i) => i % 8 === 0));
  probe.setJoints(strategies.length ? strategies[0].joints[0] || [0, 0, 0, 0, 0, 0] : [0, 0, 0, 0, 0, 0]);
  for (const f of probe.links) pts.push(new Vector3().setFromMatrixPosition(f.matrixWorld));
  pts.push(new Vector3(0, 0, 0));
  const s = boundingSphere(pts);
  s.radius *= 1.25;
  return s;
}
const reach = reachSphere();

const gridSize = Math.max(1, 2 * Math.ceil(Math.hypot(reach.centre.x, reach.centre.y) + reach.radius));
const gridStep = gridSize <= 6 ? 0.1 : 0.5;
const minorGrid = new GridHelper(gridSize, Math.round(gridSize / gridStep), 0x2c323a, 0x2c323a);
minorGrid.rotation.x = Math.PI / 2;
const majorGrid = new GridHelper(gridSize, gridSize, 0x465060, 0x465060);
majorGrid.rotation.x = Math.PI / 2;
majorGrid.position.z = 1e-4;
const gridGroup = new Group();
gridGroup.add(minorGrid, majorGrid);
scene.add(gridGroup);
$('grid-note').textContent = `grid ${gridStep} m, bold lines 1 m`;
const axes = new AxesHelper(Math.max(0.15, reach.radius * 0.25));
axes.position.z = 2e-4;
scene.add(axes);

// ---- path and executed tool path --------------------------------------------------------------

const pathGroup = new Group();
scene.add(pathGroup);
if (pathPoints.length > 1) {
  const g = new BufferGeometry().setFromPoints(pathPoints);
  pathGroup.add(new Line(g, new LineBasicMaterial({ color: 0xf0f3f6, transparent: true, opacity: 0.9 })));
}
const uncovered = (data.path && data.path.uncovered) || [];
if (uncovered.length) {
  const r = Math.max(0.003, reach.radius * 0.008);
  const marks = new InstancedMesh(new SphereGeometry(r, 12, 8), new MeshBasicMaterial({ color: 0xff3b3b }), uncovered.length);
  const m = new Matrix4();
  uncovered.forEach((idx, k) => {
    const p = pathPoints[idx];
    if (p) m.makeTranslation(p.x, p.y, p.z);
    marks.setMatrixAt(k, m);
  });
  pathGroup.add(marks);
}

function traceLine(trace) {
  const g = new BufferGeometry().setFromPoints(trace.points);
  const colours = [];
  for (const kind of trace.kinds) {
    const c = new Color(KIND_COLOURS[kind] || KIND_COLOURS.other);
    colours.push(c.r, c.g, c.b);
  }
  g.setAttribute('color', new Float32BufferAttribute(colours, 3));
  return new Line(g, new LineBasicMaterial({ vertexColors: true }));
}
const traceGroup = new Group();
scene.add(traceGroup);

// ---- camera, renderer, controls ----------------------------------------------------------------

const canvas = $('canvas');
const viewBox = $('view');
const camera = new PerspectiveCamera(40, 1, reach.radius / 200, reach.radius * 200);
camera.up.set(0, 0, 1);
// a headlight from just above the camera, as CAD viewers have, so that what is looked at is lit
const headlight = new DirectionalLight(0xffffff, 1.3);
headlight.position.set(0.3, 0.8, 0);
headlight.target.position.set(0, 0, -1);
camera.add(headlight, headlight.target);
scene.add(camera);
const HOME_DIRECTION = new Vector3(1.25, -1.7, 0.95).normalize();

let renderer = null;
try {
  renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.outputColorSpace = LinearSRGBColorSpace;
} catch (e) {
  renderer = null;
  $('message').hidden = false;
  $('message').textContent = `WebGL is not available in this browser (${e.message}); the controls and the state still work.`;
}

const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
controls.screenSpacePanning = true;

function homeView() {
  const distance = reach.radius / Math.sin((camera.fov * Math.PI) / 360);
  controls.target.copy(reach.centre);
  camera.position.copy(reach.centre).addScaledVector(HOME_DIRECTION, distance);
  camera.lookAt(reach.centre);
  controls.update();
  requestRender();
}

// the axis triad in the corner, turning with the view
const gizmoScene = new Scene();
const gizmoCamera = new OrthographicCamera(-1.6, 1.6, 1.6, -1.6, 0.1, 10);
gizmoCamera.up.set(0, 0, 1);
gizmoScene.add(new AxesHelper(1));
for (const [text, pos, colour] of [
  ['X', [1.3, 0, 0], '#ff6b6b'],
  ['Y', [0, 1.3, 0], '#69db7c'],
  ['Z', [0, 0, 1.3], '#74c0fc'],
]) {
  const c = document.createElement('canvas');
  c.width = 64;
  c.height = 64;
  const g = c.getContext('2d');
  if (g) {
    g.fillStyle = colour;
    g.font = 'bold 44px sans-serif';
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(text, 32, 34);
  }
  const s = new Sprite(new SpriteMaterial({ map: new CanvasTexture(c), depthTest: false }));
  s.position.set(...pos);
  s.scale.set(0.7, 0.7, 0.7);
  gizmoScene.add(s);
}

let renderQueued = false;
function requestRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => {
    renderQueued = false;
    render();
  });
}

function render() {
  if (!renderer) return;
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  renderer.setScissorTest(false);
  renderer.setViewport(0, 0, w, h);
  renderer.autoClear = true;
  renderer.render(scene, camera);
  const size = Math.min(110, Math.floor(Math.min(w, h) / 4));
  gizmoCamera.position.copy(camera.position).sub(controls.target).normalize().multiplyScalar(4);
  gizmoCamera.lookAt(0, 0, 0);
  renderer.autoClear = false;
  renderer.setScissorTest(true);
  renderer.setScissor(8, 8, size, size);
  renderer.setViewport(8, 8, size, size);
  renderer.clearDepth();
  renderer.render(gizmoScene, gizmoCamera);
  renderer.setScissorTest(false);
}

function resize() {
  const w = Math.max(1, viewBox.clientWidth);
  const h = Math.max(1, viewBox.clientHeight);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  if (renderer) renderer.setSize(w, h, true);
  requestRender();
}
window.addEventListener('resize', () => {
  resize();
  buildTimeline();
  publish();
});
controls.addEventListener('change', () => {
  requestRender();
  publishSoon();
});

// ---- state of the view -------------------------------------------------------------------------

const view = {
  robot,
  arm,
  strategy: strategies[0] || null,
  overlay: null,
  time: 0,
  joints: [0, 0, 0, 0, 0, 0],
  segment: null,
  clearance: null,
  ghosts: 'near',
  webgl: renderer !== null,
  camera: null,
};

let overlayArm = null;
let ghostArms = [];
let ghostMode = query.ghosts || 'near';
let speed = 1;
let playing = false;

function cameraState() {
  camera.updateMatrixWorld(true);
  const vp = new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
  const r = canvas.getBoundingClientRect();
  return {
    view_projection: Array.from(vp.elements),
    viewport: [r.left, r.top, r.width, r.height],
    window: [window.innerWidth, window.innerHeight],
  };
}

// a bad query (unknown strategy, t not a number) is the state until the page is reloaded
let failure = null;

function publish() {
  if (failure) {
    writeState(document, { ready: false, error: failure });
    return;
  }
  view.camera = cameraState();
  writeState(document, stateOf(view));
}
let publishQueued = false;
function publishSoon() {
  if (publishQueued) return;
  publishQueued = true;
  setTimeout(() => {
    publishQueued = false;
    publish();
  }, 100);
}

function buildGhosts() {
  for (const g of ghostArms) scene.remove(g.arm.root);
  ghostArms = [];
  const s = view.strategy;
  if (!s) return;
  for (const ghost of s.ghosts || []) {
    const a = new Arm(robot, templates, glassStyle(ARM_COLOURS[ghost.when] || ARM_COLOURS.before, 0.28));
    attachTool(a, glassStyle(ARM_COLOURS[ghost.when] || ARM_COLOURS.before, 0.28));
    a.setJoints(ghost.joints);
    a.root.visible = false;
    scene.add(a.root);
    ghostArms.push({ ghost, arm: a });
  }
  applyLinkVisibility();
}

function updateGhosts() {
  view.ghosts = ghostMode;
  const s = view.strategy;
  let near = null;
  if (ghostMode === 'near' && s) {
    let best = Infinity;
    for (const span of s.segments) {
      if (span.kind !== 'reconf') continue;
      const d = view.time < span.start ? span.start - view.time : view.time > span.end ? view.time - span.end : 0;
      if (d < best) {
        best = d;
        near = span.name;
      }
    }
  }
  for (const g of ghostArms) {
    g.arm.root.visible = ghostMode === 'all' || (ghostMode === 'near' && g.ghost.segment === near);
  }
}

const overlayTraceGroup = new Group();
traceGroup.add(overlayTraceGroup);

function buildOverlay(index) {
  if (overlayArm) scene.remove(overlayArm.root);
  overlayArm = null;
  overlayTraceGroup.clear();
  view.overlay = index === null ? null : strategies[index];
  if (view.overlay) {
    const g = new BufferGeometry().setFromPoints(traces[index].points);
    overlayTraceGroup.add(
      new Line(g, new LineBasicMaterial({ color: ARM_COLOURS.overlay, transparent: true, opacity: 0.8 })),
    );
    overlayArm = new Arm(robot, templates, glassStyle(ARM_COLOURS.overlay, 0.35));
    attachTool(overlayArm, glassStyle(ARM_COLOURS.overlay, 0.35));
    scene.add(overlayArm.root);
    applyLinkVisibility();
  }
}

/** Poses the arm (and the overlay) at time t (clamped to the strategy's duration). */
function setTime(t) {
  const s = view.strategy;
  const d = s ? s.duration : 0;
  view.time = Math.min(Math.max(t, 0), d);
  view.joints = s ? jointsAt(s, view.time) : [0, 0, 0, 0, 0, 0];
  arm.setJoints(view.joints);
  view.segment = s ? segmentAt(s, view.time) : null;
  view.clearance = s ? clearanceAt(s, view.time) : null;
  if (overlayArm && view.overlay) {
    overlayArm.setJoints(jointsAt(view.overlay, Math.min(view.time, view.overlay.duration)));
  }
  updateGhosts();
  updateReadouts();
  requestRender();
}

// ---- panel -------------------------------------------------------------------------------------

const jointRows = [];
function buildJointTable() {
  const table = $('joints');
  table.textContent = '';
  for (let i = 0; i < 6; i++) {
    const info = (robot.joints && robot.joints[i]) || { name: `q${i + 1}`, limits: null };
    const tr = el('tr');
    const name = el('td', 'jname', info.name);
    name.title = info.name;
    const deg = el('td', 'num');
    const rad = el('td', 'num dim');
    const barCell = el('td', 'barcell');
    const bar = el('div', 'bar');
    const mark = el('div', 'mark');
    bar.append(mark);
    barCell.append(bar);
    if (info.limits) {
      barCell.title = `limits ${(info.limits[0] * 180 / Math.PI).toFixed(1)} to ${(info.limits[1] * 180 / Math.PI).toFixed(1)} deg`;
    } else {
      bar.classList.add('nolimits');
    }
    tr.append(name, deg, rad, barCell);
    table.append(tr);
    jointRows.push({ deg, rad, mark, limits: info.limits, bar });
  }
}

function updateReadouts() {
  const s = view.strategy;
  const d = s ? s.duration : 0;
  $('time').textContent = `${view.time.toFixed(2)} / ${d.toFixed(2)} s`;
  const scrub = $('scrub');
  if (document.activeElement !== scrub || !playing) scrub.value = String(view.time);
  const seg = view.segment;
  $('segment-name').textContent = seg ? seg.name : '-';
  $('segment-chip').style.background = seg ? KIND_COLOURS[seg.kind] || KIND_COLOURS.other : 'transparent';
  $('segment-kind').textContent = seg ? KIND_WORDS[seg.kind] || seg.kind : '';
  const c = view.clearance;
  $('clearance').textContent = c === null ? 'not in the data' : `${(c * 1000).toFixed(1)} mm`;
  $('clearance').classList.toggle('bad', c !== null && c <= 0);
  jointRows.forEach((row, i) => {
    const q = view.joints[i];
    row.deg.textContent = `${((q * 180) / Math.PI).toFixed(1)}\u00b0`;
    row.rad.textContent = q.toFixed(3);
    if (row.limits) {
      const [lo, hi] = row.limits;
      const f = hi > lo ? (q - lo) / (hi - lo) : 0.5;
      row.mark.style.left = `${Math.min(Math.max(f, 0), 1) * 100}%`;
      row.bar.classList.toggle('near', f < 0.03 || f > 0.97);
    } else {
      row.mark.style.left = '50%';
    }
  });
  const play = $('play');
  play.textContent = playing ? '\u275a\u275a' : '\u25b6';
  play.title = playing ? 'Pause (space)' : 'Play (space)';
}

function buildTimeline() {
  const segs = $('segments');
  segs.textContent = '';
  const s = view.strategy;
  const scrub = $('scrub');
  const d = s ? s.duration : 0;
  scrub.max = String(d);
  scrub.step = 'any';
  scrub.disabled = !s || d <= 0;
  if (!s || d <= 0) return;
  for (const span of s.segments) {
    const div = el('div', `seg kind-${span.kind}`);
    div.style.left = `${(span.start / d) * 100}%`;
    div.style.width = `${Math.max(((span.end - span.start) / d) * 100, 0.15)}%`;
    div.style.background = KIND_COLOURS[span.kind] || KIND_COLOURS.other;
    div.title = `${span.name}: ${span.start.toFixed(2)} to ${span.end.toFixed(2)} s`;
    // a name only where it fits; every span has it as its tooltip
    if (((span.end - span.start) / d) * segs.clientWidth > 8 * span.name.length + 8) {
      div.append(el('span', 'seglabel', span.name));
    }
    segs.append(div);
  }
  const legend = $('legend');
  legend.textContent = '';
  const kinds = [...new Set(s.segments.map((x) => x.kind))];
  for (const kind of kinds) {
    const item = el('span', 'legend-item');
    const chip = el('span', 'chip');
    chip.style.background = KIND_COLOURS[kind] || KIND_COLOURS.other;
    item.append(chip, document.createTextNode(KIND_WORDS[kind] || kind));
    legend.append(item);
  }
}

function selectStrategy(index) {
  view.strategy = strategies[index] || null;
  traceGroup.clear();
  traceGroup.add(overlayTraceGroup);
  if (view.strategy) traceGroup.add(traceLine(traces[index]));
  const s = view.strategy;
  $('summary').textContent = s
    ? `${s.duration.toFixed(2)} s, ${s.segments.filter((x) => x.kind === 'reconf').length} reconfigurations`
    : 'no trajectory in the data';
  buildTimeline();
  buildGhosts();
  const overlaySelect = $('overlay');
  if (overlaySelect) {
    for (const opt of overlaySelect.options) opt.disabled = opt.value === String(index);
    if (overlaySelect.value === String(index)) {
      overlaySelect.value = '';
      buildOverlay(null);
    }
  }
  setTime(view.time);
}

function buildStrategySwitch() {
  const box = $('strategies');
  box.textContent = '';
  if (strategies.length === 0) return;
  const row = el('label', 'row');
  row.append(el('span', 'key', 'strategy'));
  const sel = el('select');
  sel.id = 'strategy';
  strategies.forEach((s, i) => {
    const o = el('option', null, s.name);
    o.value = String(i);
    sel.append(o);
  });
  sel.addEventListener('change', () => {
    selectStrategy(Number(sel.value));
    publish();
  });
  row.append(sel);
  box.append(row);
  if (strategies.length > 1) {
    const row2 = el('label', 'row');
    row2.append(el('span', 'key', 'overlay'));
    const ov = el('select');
    ov.id = 'overlay';
    const none = el('option', null, 'none');
    none.value = '';
    ov.append(none);
    strategies.forEach((s, i) => {
      const o = el('option', null, `${s.name} (ghost)`);
      o.value = String(i);
      ov.append(o);
    });
    ov.addEventListener('change', () => {
      buildOverlay(ov.value === '' ? null : Number(ov.value));
      setTime(view.time);
      publish();
    });
    row2.append(ov);
    box.append(row2);
  }
}

const linkVisible = robot.links.map(() => true);
function applyLinkVisibility() {
  const arms = [arm, ...(overlayArm ? [overlayArm] : []), ...ghostArms.map((g) => g.arm)];
  for (const a of arms) linkVisible.forEach((v, i) => a.setLinkVisible(i, v));
  requestRender();
}

function checkbox(parent, text, checked, onChange) {
  const label = el('label', 'check');
  const input = el('input');
  input.type = 'checkbox';
  input.checked = checked;
  input.addEventListener('change', () => onChange(input.checked));
  label.append(input, document.createTextNode(text));
  parent.append(label);
  return input;
}

function buildLinkList() {
  const box = $('links');
  box.textContent = '';
  robot.links.forEach((link, i) => {
    if (link.visuals.length === 0) return;
    checkbox(box, link.name, true, (on) => {
      linkVisible[i] = on;
      applyLinkVisibility();
    });
  });
  if (!box.childElementCount) box.append(el('div', 'dim', 'no link has a shape'));
}

function buildDisplayToggles() {
  const box = $('display');
  box.textContent = '';
  checkbox(box, 'Cartesian path', true, (on) => {
    pathGroup.visible = on;
    requestRender();
  });
  checkbox(box, 'executed tool path', true, (on) => {
    traceGroup.visible = on;
    requestRender();
  });
  checkbox(box, 'scene objects', true, (on) => {
    sceneGroup.visible = on;
    requestRender();
  });
  if (toolObject) {
    checkbox(box, 'tool', true, (on) => {
      toolObject.visible = on;
      requestRender();
    });
  }
  checkbox(box, 'grid', true, (on) => {
    gridGroup.visible = on;
    requestRender();
  });
  checkbox(box, 'base axes', true, (on) => {
    axes.visible = on;
    requestRender();
  });
  const row = el('label', 'row');
  row.append(el('span', 'key', 'ghosts'));
  const sel = el('select');
  sel.id = 'ghosts';
  for (const [value, text] of [
    ['near', 'nearest reconfiguration'],
    ['all', 'every reconfiguration'],
    ['off', 'off'],
  ]) {
    const o = el('option', null, text);
    o.value = value;
    sel.append(o);
  }
  sel.value = ghostMode;
  sel.addEventListener('change', () => {
    ghostMode = sel.value;
    updateGhosts();
    requestRender();
  });
  row.append(sel);
  box.append(row);
}

function buildObjectList() {
  const box = $('objects');
  box.textContent = '';
  const names = (sceneData.objects || []).map((o) => o.name);
  if (sceneData.tool) names.push(`${sceneData.tool.name} (tool)`);
  if (!names.length) {
    box.append(el('div', 'dim', 'none'));
    return;
  }
  for (const n of names) box.append(el('div', 'objname', n));
}

// ---- playback ----------------------------------------------------------------------------------

let lastFrame = null;
function tick(now) {
  if (!playing) {
    lastFrame = null;
    return;
  }
  if (lastFrame !== null) {
    const d = view.strategy ? view.strategy.duration : 0;
    // at most 0.1 s of trajectory time per frame: a tab that was hidden resumes where it was
    let t = view.time + Math.min((now - lastFrame) / 1000, 0.1) * speed;
    if (t >= d) {
      t = d;
      playing = false;
    }
    setTime(t);
    publishSoon();
  }
  lastFrame = now;
  if (playing) requestAnimationFrame(tick);
  else updateReadouts();
}

function setPlaying(on) {
  const d = view.strategy ? view.strategy.duration : 0;
  if (on && d <= 0) return;
  if (on && view.time >= d) setTime(0);
  playing = on;
  updateReadouts();
  if (playing) {
    lastFrame = null;
    requestAnimationFrame(tick);
  }
}

$('play').addEventListener('click', () => setPlaying(!playing));
$('scrub').addEventListener('input', () => {
  setTime(Number($('scrub').value));
  publishSoon();
});
$('speed').addEventListener('change', () => {
  speed = Number($('speed').value);
});
$('home-view').addEventListener('click', homeView);
window.addEventListener('keydown', (e) => {
  if (e.target && (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT') && e.key !== ' ') return;
  const step = view.strategy && view.strategy.times.length > 1 ? Math.max(0.02, view.strategy.duration / 500) : 0.02;
  if (e.key === ' ') {
    setPlaying(!playing);
    e.preventDefault();
  } else if (e.key === 'ArrowRight') {
    setTime(view.time + step);
    publishSoon();
  } else if (e.key === 'ArrowLeft') {
    setTime(view.time - step);
    publishSoon();
  } else if (e.key === 'Home') {
    setTime(0);
  } else if (e.key === 'End') {
    setTime(view.strategy ? view.strategy.duration : 0);
  }
});

// ---- start -------------------------------------------------------------------------------------

buildJointTable();
buildStrategySwitch();
buildDisplayToggles();
buildLinkList();
buildObjectList();
resize();
homeView();

let startIndex = 0;
failure = query.error;
if (!failure && query.strategy !== null) {
  startIndex = strategies.findIndex((s) => s.name === query.strategy);
  if (startIndex < 0) {
    failure = `unknown strategy '${query.strategy}' (the page has: ${strategies.map((s) => s.name).join(', ') || 'none'})`;
    startIndex = 0;
  }
}
if (strategies.length) {
  $('strategy').value = String(startIndex);
}
selectStrategy(startIndex);
// the overlay: `&overlay=NAME` or `none`; by default the first other strategy
let overlayIndex = strategies.length > 1 ? (startIndex === 0 ? 1 : 0) : null;
if (!failure && query.overlay !== null) {
  if (query.overlay === 'none') {
    overlayIndex = null;
  } else {
    overlayIndex = strategies.findIndex((s) => s.name === query.overlay);
    if (overlayIndex < 0) {
      failure = `unknown overlay strategy '${query.overlay}' (the page has: ${strategies.map((s) => s.name).join(', ') || 'none'})`;
      overlayIndex = null;
    }
  }
}
if (overlayIndex !== null && overlayIndex !== startIndex) {
  $('overlay').value = String(overlayIndex);
  buildOverlay(overlayIndex);
}
setTime(query.t === null ? 0 : query.t);
render();
publish();
if (failure) warn(failure);
if (query.t === null && !failure && strategies.length) setPlaying(true);
