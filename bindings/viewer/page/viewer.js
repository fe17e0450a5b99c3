// The plan page's viewer: reads the plan embedded in #plan-data and draws it
// with three.js (r@THREE_VERSION@). World frame as in footfall: x forward,
// y left, z up, metres. Every colour comes from the data (the plan pictures').
// three.js and its OrbitControls addon, inlined in this page's import map,
// are under the MIT licence, Copyright 2010-2026 three.js authors.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const plan = JSON.parse(document.getElementById('plan-data').textContent);
const terrain = plan.terrain;
const C = plan.colours;
const BACKGROUND = 0x20242a;  // the page's background (its CSS too)

const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setClearColor(BACKGROUND);
const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(-1, -2, 4);
scene.add(sun);

// ---- The terrain: one vertex per sampled cell centre, a quad where all four are supported.
const lo = terrain.height_range[0] ?? 0;
const hi = terrain.height_range[1] ?? 0;
const span = hi - lo > 1e-6 ? hi - lo : 1;
const stops = C.height_map.map((h) => new THREE.Color(h));
function heightColour(z, out) {
  const t = Math.min(Math.max((z - lo) / span, 0), 1) * (stops.length - 1);
  const k = Math.min(Math.floor(t), stops.length - 2);
  return out.copy(stops[k]).lerp(stops[k + 1], t - k);
}
const reasonColours = terrain.reason_names.map((n) => (C.reasons[n] ? new THREE.Color(C.reasons[n]) : null));

const { nx, ny } = terrain;
const positions = new Float32Array(nx * ny * 3);
const heightColours = new Float32Array(nx * ny * 3);
const validityColours = new Float32Array(nx * ny * 3);
const colour = new THREE.Color();
for (let b = 0; b < ny; ++b) {
  for (let a = 0; a < nx; ++a) {
    const v = a + b * nx;
    const z = terrain.heights[v];
    positions.set([terrain.first_vertex[0] + a * terrain.spacing_m,
                   terrain.first_vertex[1] + b * terrain.spacing_m, z ?? lo], 3 * v);
    heightColour(z ?? lo, colour).toArray(heightColours, 3 * v);
    (reasonColours[terrain.reasons[v]] ?? colour).toArray(validityColours, 3 * v);
  }
}
const indices = [];
const supported = (a, b) => terrain.heights[a + b * nx] !== null;
for (let b = 0; b + 1 < ny; ++b) {
  for (let a = 0; a + 1 < nx; ++a) {
    if (!(supported(a, b) && supported(a + 1, b) && supported(a, b + 1) && supported(a + 1, b + 1))) continue;
    const v = a + b * nx;
    indices.push(v, v + 1, v + nx + 1, v, v + nx + 1, v + nx);
  }
}
const ground = new THREE.BufferGeometry();
ground.setAttribute('position', new THREE.BufferAttribute(positions, 3));
ground.setAttribute('color', new THREE.BufferAttribute(heightColours, 3));
ground.setIndex(indices);
ground.computeVertexNormals();
const groundMesh = new THREE.Mesh(ground, new THREE.MeshLambertMaterial({
  vertexColors: true, side: THREE.DoubleSide }));
scene.add(groundMesh);
function setColouring(kind) {
  ground.setAttribute('color', new THREE.BufferAttribute(kind === 'validity' ? validityColours : heightColours, 3));
  render();
}

// ---- The plan: each element a group the legend can hide.
const lift = Math.max(0.004, 0.25 * terrain.spacing_m);  // lines float just above the mesh
const groups = [];
function addGroup(name, swatch, object) {
  scene.add(object);
  groups.push({ name, swatch, object });
}
const liftedPoints = (points) => points.map(([x, y, z]) => new THREE.Vector3(x, y, z + lift));

const footRadius = Math.max(0.018, 0.6 * terrain.spacing_m);
const footGeometry = new THREE.SphereGeometry(footRadius, 12, 8);
for (const leg of plan.legs) {
  const steps = plan.footsteps.filter((f) => f.leg === leg);
  const feet = new THREE.InstancedMesh(footGeometry,
    new THREE.MeshLambertMaterial({ color: C.legs[leg] }), Math.max(steps.length, 1));
  feet.count = steps.length;
  const m = new THREE.Matrix4();
  steps.forEach((f, k) => feet.setMatrixAt(k, m.makeTranslation(f.position[0], f.position[1], f.position[2] + footRadius * 0.5)));
  addGroup(`${leg} footsteps (${steps.length})`, C.legs[leg], feet);
}

const triangleEdges = [];
for (const t of plan.support_triangles) {
  const [p, q, r] = liftedPoints(t);
  triangleEdges.push(p, q, q, r, r, p);
}
addGroup(`support triangles (${plan.support_triangles.length})`, C.support_triangle,
  new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(triangleEdges),
    new THREE.LineBasicMaterial({ color: C.support_triangle, transparent: true, opacity: 0.55 })));

addGroup('COM track', C.com_track, new THREE.Line(
  new THREE.BufferGeometry().setFromPoints(plan.com_track.map(([x, y, z]) => new THREE.Vector3(x, y, z))),
  new THREE.LineBasicMaterial({ color: C.com_track })));
addGroup('body path', C.body_path, new THREE.Line(
  new THREE.BufferGeometry().setFromPoints(liftedPoints(plan.body_path)),
  new THREE.LineBasicMaterial({ color: C.body_path })));

// The start: an arrow along its yaw; the goal: a ring of its tolerance and a post.
const [sx, sy, sz, yaw] = plan.start;
const arrowLength = Math.max(0.25, 0.06 * Math.hypot(terrain.max_corner[0] - terrain.min_corner[0],
                                                     terrain.max_corner[1] - terrain.min_corner[1]));
addGroup(plan.start_replaced ? 'start (moved)' : 'start', C.start, new THREE.ArrowHelper(
  new THREE.Vector3(Math.cos(yaw), Math.sin(yaw), 0), new THREE.Vector3(sx, sy, sz + 2 * lift),
  arrowLength, C.start, 0.35 * arrowLength, 0.2 * arrowLength));
const [gx, gy, gz] = plan.goal;
const goal = new THREE.Group();
const ring = new THREE.Mesh(new THREE.RingGeometry(0.8 * plan.goal_tolerance_m, plan.goal_tolerance_m, 48),
  new THREE.MeshBasicMaterial({ color: C.goal, side: THREE.DoubleSide }));
ring.position.set(gx, gy, gz + lift);
const post = new THREE.Mesh(new THREE.CylinderGeometry(0.01, 0.01, arrowLength, 8),
  new THREE.MeshBasicMaterial({ color: C.goal }));
post.rotation.x = Math.PI / 2;
post.position.set(gx, gy, gz + arrowLength / 2);
goal.add(ring, post);
addGroup('goal', C.goal, goal);

// ---- The camera: the whole map in view, from behind the start's side, looking down.
const min = new THREE.Vector3(terrain.min_corner[0], terrain.min_corner[1], lo);
const max = new THREE.Vector3(terrain.max_corner[0], terrain.max_corner[1], hi);
const centre = min.clone().add(max).multiplyScalar(0.5);
const radius = Math.max(min.distanceTo(max) / 2, 0.1);
const camera = new THREE.PerspectiveCamera(40, 1, radius / 100, radius * 20);
camera.up.set(0, 0, 1);
camera.position.copy(centre).add(new THREE.Vector3(-0.9, -1.4, 1.3).normalize().multiplyScalar(radius * 2.4));
const controls = new OrbitControls(camera, canvas);
controls.target.copy(centre);
controls.update();
controls.addEventListener('change', () => render());

// ---- The panel: title, message, legend (click an entry to hide it), colouring.
const title = `${plan.label ? plan.label + ' — ' : ''}${plan.status}` +
  (plan.status === 'success' ? '' : ` (${plan.cause})`) + `, ${plan.steps} steps`;
document.getElementById('title').textContent = title;
document.title = `footfall plan: ${title}`;
document.getElementById('message').textContent = plan.message;
const legend = document.getElementById('legend');
function legendEntry(swatch, text) {
  const li = document.createElement('li');
  const box = document.createElement('span');
  box.className = 'swatch';
  box.style.background = swatch;
  li.append(box, document.createTextNode(text));
  legend.append(li);
  return li;
}
for (const g of groups) {
  const li = legendEntry(g.swatch, g.name);
  li.style.cursor = 'pointer';
  li.addEventListener('click', () => {
    g.object.visible = !g.object.visible;
    li.style.opacity = g.object.visible ? 1 : 0.4;
    render();
  });
}
const bar = document.createElement('li');
const gradient = document.createElement('span');
gradient.className = 'bar';
gradient.style.background = `linear-gradient(to right, ${C.height_map.join(', ')})`;
bar.append(document.createTextNode(`${lo.toFixed(2)} m`), gradient, document.createTextNode(`${hi.toFixed(2)} m height`));
legend.append(bar);
const validityEntries = Object.entries(C.reasons).map(([n, c]) => legendEntry(c, `not a foothold: ${n.replace('_', ' ')}`));
const showValidity = (on) => validityEntries.forEach((li) => { li.style.display = on ? '' : 'none'; });
showValidity(false);
for (const input of document.querySelectorAll('input[name=colouring]')) {
  input.addEventListener('change', () => { showValidity(input.value === 'validity'); setColouring(input.value); });
}

// ---- Drawing: on demand (a change of view or size), not in a loop.
function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}
function render() {
  renderer.render(scene, camera);
}
window.addEventListener('resize', () => { resize(); render(); });
resize();
render();

// For tests and scripts: where terrain vertices appear on the canvas (CSS pixels).
window.footfallView = {
  ready: true,
  background: BACKGROUND,
  terrainTriangles: indices.length / 3,
  terrainScreenPoints(count = 200) {
    resize();
    render();
    const out = [];
    const v = new THREE.Vector3();
    const step = Math.max(1, Math.floor(indices.length / count));
    for (let k = 0; k < indices.length && out.length < count; k += step) {
      v.fromArray(positions, 3 * indices[k]).project(camera);
      if (Math.abs(v.x) < 0.98 && Math.abs(v.y) < 0.98 && v.z < 1)
        out.push([(v.x + 1) / 2 * canvas.clientWidth, (1 - v.y) / 2 * canvas.clientHeight]);
    }
    return out;
  },
};
