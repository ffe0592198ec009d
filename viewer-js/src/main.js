// The kinopt viewer's page: draws the robot the server describes, a draggable target per
// task frame, and applies each solve's link poses as soon as they arrive (no frame wait).
//
// Protocol (JSON over the WebSocket /ws; matrices are 16 numbers, row-major 4x4; spheres
// [x, y, z, r] in the world [m]):
//   server -> page  {type: "scene", links: [{name, meshes: [{url, color, opacity}]}],
//                    world: [{url, color, opacity}] (obstacles), targets: [{name, pose,
//                    planar, active}], poses: [... one per link ...], spheres, status}
//                   {type: "state", id, t, success, poses, spheres, status, error, solve_ms,
//                    tip, q}                  (a solve's answer to the target with that id)
//                   {type: "playback", frames: [poses per time step], tips: [[x, y, z]],
//                    spheres: [per step], dt}  (a run behind the time slider)
//                   {type: "points", positions: [x, y, z, ...], colors: [r, g, b, ...]}
//   page -> server  {type: "target", name, pose, id, t}  (t: performance.now() at sending)
// A mesh URL answers uint32 vertex and triangle counts, float32 positions, uint32 indices.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { TransformControls } from "three/examples/jsm/controls/TransformControls.js";

const info = document.getElementById("status");
const canvas = document.getElementById("view");
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf2f2f2);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
camera.up.set(0, 0, 1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x777777, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(2, -3, 4);
scene.add(sun);
const grid = new THREE.GridHelper(4, 40, 0xbbbbbb, 0xdddddd);
grid.rotation.x = Math.PI / 2;
scene.add(grid);

const orbit = new OrbitControls(camera, canvas);
orbit.addEventListener("change", render);
const gizmo = new TransformControls(camera, canvas);
gizmo.setSize(0.8);
gizmo.addEventListener("dragging-changed", (e) => { orbit.enabled = !e.value; });
gizmo.addEventListener("change", render);
gizmo.addEventListener("objectChange", sendTarget);
scene.add(gizmo.getHelper());

const links = [];           // THREE.Group per link, in the server's order
const linkAxes = [];        // each link's frame (x red, y green, z blue), a child of its group
const targets = new Map();  // name -> THREE.Object3D
const planar = new Set();   // targets held in the z = 0 plane (a planar arm's)
const kinopt = {            // read by the tests and the latency benchmark
  connected: false, drawn: false, drawnAt: null, latencies: [], renderMs: [], states: 0,
  lastState: null, sent: 0, received: 0,
};
window.kinopt = kinopt;
let nextId = 0;

function matrixOf(rowMajor) {
  const m = new THREE.Matrix4();
  m.set(...rowMajor);
  return m;
}

function rowMajor(m) {
  const e = m.elements;  // column-major
  return [e[0], e[4], e[8], e[12], e[1], e[5], e[9], e[13], e[2], e[6], e[10], e[14],
          e[3], e[7], e[11], e[15]];
}

function render() {
  renderer.render(scene, camera);
}

function resize() {
  const w = window.innerWidth, h = window.innerHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  render();
}
window.addEventListener("resize", resize);

async function loadMesh(spec) {
  const data = await (await fetch(spec.url)).arrayBuffer();
  const head = new Uint32Array(data, 0, 2);
  const positions = new Float32Array(data, 8, head[0] * 3);
  const indices = new Uint32Array(data, 8 + head[0] * 12, head[1] * 3);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(new THREE.BufferAttribute(indices, 1));
  geometry.computeVertexNormals();
  const opacity = spec.opacity ?? 1.0;
  const material = new THREE.MeshLambertMaterial({
    color: new THREE.Color(...spec.color), transparent: opacity < 1, opacity,
  });
  return new THREE.Mesh(geometry, material);
}

const spheres = [];  // the collision spheres, [x, y, z, r] each (world)
const sphereMaterial = new THREE.MeshLambertMaterial({
  color: 0x3a9e5c, transparent: true, opacity: 0.25, depthWrite: false,
});
const unitSphere = new THREE.SphereGeometry(1, 16, 12);

const showFrames = document.getElementById("show-frames");
const showSpheres = document.getElementById("show-spheres");
function applyLayers() {
  for (const a of linkAxes) a.visible = showFrames.checked;
  for (const s of spheres) s.visible = showSpheres.checked;
  kinopt.framesShown = showFrames.checked ? linkAxes.length : 0;
  kinopt.spheresShown = showSpheres.checked ? spheres.length : 0;
  render();
}
showFrames.addEventListener("change", applyLayers);
showSpheres.addEventListener("change", applyLayers);

function applyPoses(poses, balls) {
  for (let i = 0; i < links.length; i++) {
    links[i].matrix.copy(matrixOf(poses[i]));
    links[i].matrixWorldNeedsUpdate = true;
  }
  for (let i = 0; i < (balls ?? []).length; i++) {
    if (i >= spheres.length) {
      spheres.push(new THREE.Mesh(unitSphere, sphereMaterial));
      spheres[i].visible = showSpheres.checked;
      scene.add(spheres[i]);
    }
    spheres[i].position.set(balls[i][0], balls[i][1], balls[i][2]);
    spheres[i].scale.setScalar(balls[i][3]);
  }
}

function sendTarget() {
  const obj = gizmo.object;
  if (!obj || !kinopt.connected) return;
  if (planar.has(obj.name)) obj.position.z = 0;  // (the centre handle drags in the view plane)
  obj.updateMatrix();
  nextId += 1;
  kinopt.sent += 1;
  ws.send(JSON.stringify({
    type: "target", name: obj.name, pose: rowMajor(obj.matrix), id: nextId,
    t: performance.now(),
  }));
}

function targetMarker(spec) {
  const marker = new THREE.Group();
  marker.name = spec.name;
  const ball = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 12),
                              new THREE.MeshLambertMaterial({ color: 0xe0462c }));
  ball.name = "ball";
  marker.add(ball);
  const axes = new THREE.AxesHelper(4);
  axes.name = "axes";
  marker.add(axes);
  matrixOf(spec.pose).decompose(marker.position, marker.quaternion, marker.scale);
  return marker;
}

function frame(box) {
  const size = box.getSize(new THREE.Vector3()).length() || 1;
  const center = box.getCenter(new THREE.Vector3());
  for (const t of targets.values()) {  // markers a size the robot's scale
    t.getObjectByName("ball").scale.setScalar(0.015 * size);
    t.getObjectByName("axes").scale.setScalar(0.015 * size);
  }
  for (const a of linkAxes) a.scale.setScalar(0.05 * size);
  grid.scale.setScalar(Math.max(size, 0.5) / 2);
  orbit.target.copy(center);
  const view = planar.size ? [0.0, -0.35, 1.1] : [0.45, -0.95, 0.7];  // a plane seen from above
  camera.position.copy(center).add(new THREE.Vector3(...view).multiplyScalar(size));
  camera.near = size / 100;
  camera.far = size * 100;
  camera.updateProjectionMatrix();
  orbit.update();
}

async function onScene(msg) {
  for (const spec of msg.links) {
    const group = new THREE.Group();
    group.name = spec.name;
    group.matrixAutoUpdate = false;
    const meshes = await Promise.all(spec.meshes.map(loadMesh));
    for (const mesh of meshes) group.add(mesh);
    const axes = new THREE.AxesHelper(1);
    axes.name = "frame";
    axes.material.depthTest = false;  // (drawn over the meshes that hide the frame's origin)
    axes.renderOrder = 1;
    group.add(axes);
    linkAxes.push(axes);
    scene.add(group);
    links.push(group);
  }
  for (const mesh of await Promise.all((msg.world ?? []).map(loadMesh))) scene.add(mesh);
  kinopt.worldMeshes = (msg.world ?? []).length;
  applyPoses(msg.poses, msg.spheres);
  kinopt.spheres = spheres.length;
  kinopt.linkFrames = linkAxes.length;
  for (const spec of msg.targets) {
    const marker = targetMarker(spec);
    scene.add(marker);
    targets.set(spec.name, marker);
    if (spec.planar) planar.add(spec.name);
  }
  const first = msg.targets.find((t) => t.active) ?? msg.targets[0];
  if (first) gizmo.attach(targets.get(first.name));
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3();
  for (const g of links) for (const c of g.children) if (c.isMesh) box.expandByObject(c);
  for (const t of targets.values()) box.expandByPoint(t.position);
  frame(box);
  applyLayers();
  info.textContent = msg.status;
  resize();
  kinopt.drawn = true;
  kinopt.drawnAt = performance.now();  // [ms] since the page's navigation started
}

function onState(msg) {
  applyPoses(msg.poses, msg.spheres);
  const began = performance.now();
  render();  // drawn now, not at the next animation frame
  kinopt.renderMs.push(performance.now() - began);
  kinopt.received += 1;
  if (msg.t !== undefined && msg.t !== null) kinopt.latencies.push(performance.now() - msg.t);
  kinopt.states += 1;
  kinopt.lastState = msg;
  const solve = msg.solve_ms === undefined ? "" : ` · solve ${msg.solve_ms.toFixed(2)} ms`;
  const err = msg.error === undefined ? "" : ` · error ${(1e3 * msg.error).toFixed(3)} mm`;
  info.textContent = `${msg.status}${solve}${err}`;
  info.className = msg.success ? "ok" : "failed";
}

// Playback: a run's configurations behind a time slider and a play button.
const bar = document.getElementById("playback");
const slider = document.getElementById("time");
const clock = document.getElementById("clock");
const playButton = document.getElementById("play");
let run = null;
let playing = null;
const trail = new THREE.Line(new THREE.BufferGeometry(),
                             new THREE.LineBasicMaterial({ color: 0xe0462c }));
scene.add(trail);

function showFrame(k) {
  applyPoses(run.frames[k], run.spheres[k]);
  slider.value = String(k);
  clock.textContent = `t = ${(k * run.dt).toFixed(2)} s (${k + 1} / ${run.frames.length})`;
  kinopt.frame = k;
  render();
}

function onPlayback(msg) {
  run = msg;
  bar.style.display = "flex";
  slider.max = String(msg.frames.length - 1);
  trail.geometry.setFromPoints(msg.tips.map((p) => new THREE.Vector3(...p)));
  showFrame(0);
}
slider.addEventListener("input", () => { if (run) showFrame(Number(slider.value)); });
playButton.addEventListener("click", () => {
  if (playing !== null) { clearInterval(playing); playing = null; playButton.textContent = "play"; return; }
  playButton.textContent = "pause";
  playing = setInterval(() => {
    const k = (Number(slider.value) + 1) % run.frames.length;
    showFrame(k);
  }, Math.max(5, 1000 * run.dt));
});

// A point cloud (a reachability map), coloured per point.
function onPoints(msg) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.Float32BufferAttribute(msg.positions, 3));
  geometry.setAttribute("color", new THREE.Float32BufferAttribute(msg.colors, 3));
  const cloud = new THREE.Points(geometry, new THREE.PointsMaterial({
    size: 4, sizeAttenuation: false, vertexColors: true,
  }));
  scene.add(cloud);
  kinopt.points = msg.positions.length / 3;
  render();
}

// Pick a target to drag by clicking its marker.
const picker = new THREE.Raycaster();
canvas.addEventListener("pointerdown", (e) => {
  if (gizmo.dragging || gizmo.axis !== null) return;  // (a gizmo handle was grabbed)
  const r = canvas.getBoundingClientRect();
  const p = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1,
                              -((e.clientY - r.top) / r.height) * 2 + 1);
  picker.setFromCamera(p, camera);
  const hit = picker.intersectObjects([...targets.values()], true)[0];
  if (hit) {
    let o = hit.object;
    while (o.parent && !targets.has(o.name)) o = o.parent;
    if (targets.has(o.name) && gizmo.object !== o) gizmo.attach(o);
  }
});

// The screen position [CSS px] of a world point, for scripted drags.
kinopt.screenOf = (x, y, z) => {
  camera.updateMatrixWorld();
  const v = new THREE.Vector3(x, y, z).project(camera);
  const r = canvas.getBoundingClientRect();
  return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height];
};
kinopt.targetPosition = (name) => {
  const t = targets.get(name ?? gizmo.object?.name);
  return t ? [t.position.x, t.position.y, t.position.z] : null;
};
kinopt.linkPose = (i) => rowMajor(links[i].matrix);
kinopt.moveTarget = (name, x, y, z) => {  // a drag step without a pointer (the benchmark)
  const t = targets.get(name);
  t.position.set(x, y, z);
  gizmo.attach(t);
  sendTarget();
  render();
};

const ws = new WebSocket(`ws://${location.host}/ws`);
ws.addEventListener("open", () => { kinopt.connected = true; });
ws.addEventListener("close", () => { kinopt.connected = false; info.textContent = "disconnected"; });
ws.addEventListener("message", (event) => {
  const msg = JSON.parse(event.data);
  if (msg.type === "scene") onScene(msg).catch((e) => { info.textContent = `error: ${e}`; throw e; });
  else if (msg.type === "state") onState(msg);
  else if (msg.type === "playback") onPlayback(msg);
  else if (msg.type === "points") onPoints(msg);
});
resize();
