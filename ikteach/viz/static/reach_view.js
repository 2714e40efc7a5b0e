// The skeleton view of ikteach's ReachPanel: three.js (WebGL) in the browser, numbers from the kernel.
//
// The kernel sends only numbers: the joint points of the pose (root start, then every bone's end),
// the bone segments, the chain, the target and its box, optionally the Jacobian columns and the
// J Jᵀ ellipsoid's axes. Orbit, zoom and pan happen here (OrbitControls), with no kernel message.
// The red ball is the target: drag it and it moves in the plane facing the camera. Each move sets
// the panel's sliders and asks the kernel for a solve — at most
// one request in flight: newer targets replace the pending one and go out when the pose for the
// last one arrives (`ack`). Without a kernel (a static page), the view shows the solve precomputed
// for the nearest point of a grid over the reachable region, and says so.
//
// Source of reach_view.bundle.js (esbuild with three.js; see tools/build_view_js.py in the repository).

import {
  AmbientLight, BufferAttribute, BufferGeometry, Color, CylinderGeometry, DirectionalLight, Group,
  InstancedMesh, Line, LineBasicMaterial, Matrix4, Mesh, MeshBasicMaterial, MeshLambertMaterial,
  PerspectiveCamera, Plane, Points, PointsMaterial, Quaternion, Raycaster, Scene, SphereGeometry,
  Vector2, Vector3, WebGLRenderer, ArrowHelper, GridHelper,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const BONE = new Color(0x8a8f98);
const CHAIN = new Color(0xe8710a);
const UP = new Vector3(0, 1, 0);

function decodeF32(b64) {
  if (!b64) return new Float32Array(0);
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

function fmt(v) {
  if (!isFinite(v)) return String(v);
  if (v === Math.round(v) && Math.abs(v) < 1e15) return String(v);
  return Number(v.toPrecision(4)).toString();
}

class SkeletonScene {
  constructor(model, host) {
    this.model = model;
    this.host = host;
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xffffff, 1);
    this.canvas = this.renderer.domElement;
    this.canvas.className = "ikteach-canvas";
    host.appendChild(this.canvas);
    this.scene = new Scene();
    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, 2, 1.5);
    this.scene.add(sun);
    this.camera = new PerspectiveCamera(35, 1, 0.01, 1000);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener("change", () => this.draw("orbit"));
    this.frames = 0;
    this.pending = false;
    this.build();
  }

  size() {
    const lo = this.model.get("box").slice(0, 3), hi = this.model.get("box").slice(3, 6);
    return Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) || 1;
  }

  build() {
    const segs = this.model.get("segs");
    const s = this.size();
    this.radius = 0.006 * s;
    const cyl = new CylinderGeometry(1, 1, 1, 8, 1, false);
    cyl.translate(0, 0.5, 0);
    this.bones = new InstancedMesh(cyl, new MeshLambertMaterial({ color: 0xffffff }), segs.length);
    this.scene.add(this.bones);
    const ball = new SphereGeometry(1, 16, 12);
    this.joints = new InstancedMesh(ball, new MeshLambertMaterial({ color: 0x555a63 }), segs.length + 1);
    this.scene.add(this.joints);
    this.target = new Mesh(ball, new MeshLambertMaterial({ color: 0xd62728 }));
    this.target.scale.setScalar(0.022 * s);
    this.hit = new Mesh(ball, new MeshBasicMaterial({ visible: false }));
    this.hit.scale.setScalar(0.05 * s);
    this.end = new Mesh(ball, new MeshLambertMaterial({ color: 0x1f77b4 }));
    this.end.scale.setScalar(0.014 * s);
    this.snapMark = new Mesh(ball, new MeshBasicMaterial({ color: 0x222222, wireframe: true }));
    this.snapMark.scale.setScalar(0.028 * s);
    this.snapMark.visible = false;
    this.gap = new Line(new BufferGeometry().setFromPoints([new Vector3(), new Vector3()]),
                        new LineBasicMaterial({ color: 0x999999 }));
    this.ellipsoid = new Mesh(new SphereGeometry(1, 24, 16),
                              new MeshBasicMaterial({ color: 0x2ca02c, wireframe: true, transparent: true, opacity: 0.45 }));
    this.arrows = new Group();
    this.gridPoints = new Points(new BufferGeometry(), new PointsMaterial({ color: 0xbbbbbb, size: 0.008 * s }));
    this.gridPoints.visible = false;
    const lo = this.model.get("box").slice(0, 3);
    const floor = new GridHelper(2 * s, 10, 0xdddddd, 0xeeeeee);
    floor.position.set(0.5 * (lo[0] + this.model.get("box")[3]), lo[1], 0.5 * (lo[2] + this.model.get("box")[5]));
    this.scene.add(floor, this.target, this.hit, this.end, this.snapMark, this.gap, this.ellipsoid, this.arrows,
                   this.gridPoints);
    this.fitCamera();
  }

  fitCamera() {
    const b = this.model.get("box");
    const c = new Vector3((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
    const s = this.size();
    this.controls.target.copy(c);
    this.camera.position.set(c.x + 0.55 * s, c.y + 0.3 * s, c.z + 1.25 * s);
    this.camera.near = 0.01 * s;
    this.camera.far = 50 * s;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  resize(width) {
    const w = Math.max(120, Math.floor(width));
    const h = Math.floor(w * this.model.get("aspect"));
    this.renderer.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.draw("resize");
  }

  setPose(pts) {
    const segs = this.model.get("segs");
    const chain = new Set(this.model.get("chain_bones"));
    const m = new Matrix4(), q = new Quaternion(), a = new Vector3(), b = new Vector3(), d = new Vector3();
    const r = this.radius;
    for (let i = 0; i < segs.length; i++) {
      a.fromArray(pts, 3 * segs[i]);
      b.fromArray(pts, 3 * (i + 1));
      d.subVectors(b, a);
      const len = d.length();
      q.setFromUnitVectors(UP, len > 0 ? d.clone().divideScalar(len) : UP);
      const k = chain.has(i) ? 1.7 : 1.0;
      m.compose(a, q, new Vector3(r * k, Math.max(len, 1e-9), r * k));
      this.bones.setMatrixAt(i, m);
      this.bones.setColorAt(i, chain.has(i) ? CHAIN : BONE);
    }
    for (let j = 0; j < segs.length + 1; j++) {
      a.fromArray(pts, 3 * j);
      m.compose(a, new Quaternion(), new Vector3(r * 1.3, r * 1.3, r * 1.3));
      this.joints.setMatrixAt(j, m);
    }
    this.bones.instanceMatrix.needsUpdate = true;
    if (this.bones.instanceColor) this.bones.instanceColor.needsUpdate = true;
    this.joints.instanceMatrix.needsUpdate = true;
    this.end.position.fromArray(pts, 3 * (this.model.get("end_bone") + 1));
    this.updateGap();
  }

  setTarget(t) {
    this.target.position.set(t[0], t[1], t[2]);
    this.hit.position.copy(this.target.position);
    this.updateGap();
  }

  updateGap() {
    const g = this.gap.geometry.attributes.position;
    g.setXYZ(0, this.end.position.x, this.end.position.y, this.end.position.z);
    g.setXYZ(1, this.target.position.x, this.target.position.y, this.target.position.z);
    g.needsUpdate = true;
  }

  setJacobian(jac, show, scale) {
    this.arrows.clear();
    if (!show) return;
    const n = jac.length / 3;
    for (let k = 0; k < n; k++) {
      const v = new Vector3(jac[3 * k], jac[3 * k + 1], jac[3 * k + 2]).multiplyScalar(scale);
      const len = v.length();
      if (len < 1e-12) continue;
      this.arrows.add(new ArrowHelper(v.clone().divideScalar(len), this.end.position.clone(), len, 0x9467bd,
                                      0.15 * len, 0.08 * len));
    }
  }

  setEllipsoid(axes, show, scale) {
    this.ellipsoid.visible = show && axes.length === 9;
    if (!this.ellipsoid.visible) return;
    const ax = [0, 1, 2].map((k) => new Vector3(axes[3 * k], axes[3 * k + 1], axes[3 * k + 2]).multiplyScalar(scale));
    const m = new Matrix4().makeBasis(ax[0], ax[1], ax[2]);
    m.setPosition(this.end.position);
    this.ellipsoid.matrixAutoUpdate = false;
    this.ellipsoid.matrix.copy(m);
  }

  setGridPoints(targets) {
    this.gridPoints.geometry.setAttribute("position", new BufferAttribute(targets, 3));
    this.gridPoints.visible = targets.length > 0;
  }

  // Render on the next animation frame (several changes in one frame draw once).
  draw(why) {
    this.why = why;
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.scene, this.camera);
      this.frames += 1;
      const root = this.host.closest(".ikteach-view") || this.host;
      root.dataset.frames = String(this.frames);
      root.dispatchEvent(new CustomEvent("ikteach-rendered", { detail: { why: this.why, t: performance.now() } }));
    });
  }

  // The point under the pointer in the plane facing the camera through `through`, or null.
  pointOnPlane(ev, through) {
    const rect = this.canvas.getBoundingClientRect();
    const ndc = new Vector2(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const n = new Vector3();
    this.camera.getWorldDirection(n);
    const plane = new Plane().setFromNormalAndCoplanarPoint(n, through);
    const out = new Vector3();
    return ray.ray.intersectPlane(plane, out) ? out : null;
  }

  hitsTarget(ev) {
    const rect = this.canvas.getBoundingClientRect();
    const ndc = new Vector2(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new Raycaster();
    ray.setFromCamera(ndc, this.camera);
    return ray.intersectObject(this.hit, false).length > 0;
  }

  dispose() {
    this.controls.dispose();
    this.renderer.dispose();
  }
}

// The kernel link: at most one target request in flight, the newest one pending.
class Solver {
  constructor(model, onStatus) {
    this.model = model;
    this.seq = model.get("ack");
    this.inflight = false;
    this.next = null;
    this.timer = null;
    this.onStatus = onStatus;
  }

  request(t) {
    // `gen` counts the kernel's own target changes (code in a cell): a request made before the
    // latest of them is stale, and the kernel drops it
    this.next = { t, gen: this.model.get("gen") };
    queueMicrotask(() => this.pump());
  }

  pump() {
    if (this.inflight || this.next === null) return;
    const { t, gen } = this.next;
    this.next = null;
    const solved = this.model.get("solved_target");
    // the target already solved, as far as the sliders can tell (within half a slider step)
    const tol = this.model.get("same_within");
    if (solved.length === 3 && [0, 1, 2].every((k) => Math.abs(t[k] - solved[k]) <= tol)) return;
    this.seq += 1;
    this.inflight = true;
    this.model.send({ type: "target", seq: this.seq, gen, t });
    clearTimeout(this.timer);
    // a reply lost (kernel gone, restarted): do not wait forever
    this.timer = setTimeout(() => { this.inflight = false; this.onStatus("no answer from the kernel"); this.pump(); }, 5000);
  }

  acked() {
    if (this.model.get("ack") >= this.seq) {
      this.inflight = false;
      clearTimeout(this.timer);
      this.pump();
    }
  }
}

function hasKernel(model) {
  const wm = model.widget_manager;
  try {
    return !!(wm && wm.kernel);
  } catch (e) {
    return false;
  }
}

function render({ model, el }) {
  const root = document.createElement("div");
  root.className = "ikteach-view";
  const host = document.createElement("div");
  host.className = "ikteach-view-canvas";
  const status = document.createElement("div");
  status.className = "ikteach-view-status";
  const help = document.createElement("div");
  help.className = "ikteach-view-help";
  help.textContent = "drag the red ball: move the target · drag elsewhere: turn · wheel/pinch: zoom · right-drag: pan";
  root.append(host, status, help);
  el.appendChild(root);

  const live = hasKernel(model);
  root.dataset.mode = live ? "live" : "static";
  const view = new SkeletonScene(model, host);
  const solver = new Solver(model, (s) => { status.dataset.warning = s; });
  const grid = { targets: null, points: null, info: null };
  const clip = { frames: null };
  // for tests and benchmarks: where the target ball is on screen (client pixels)
  const targetScreen = () => {
    const v = view.target.position.clone().project(view.camera);
    const r = view.canvas.getBoundingClientRect();
    return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height };
  };
  root.__ikteach = { view, solver, model, grid, targetScreen };

  function loadGrid() {
    const g = model.get("grid");
    grid.info = g && g.count ? g : null;
    grid.targets = grid.info ? decodeF32(g.targets) : null;
    grid.points = grid.info ? decodeF32(g.points) : null;
    if (!live) view.setGridPoints(grid.targets || new Float32Array(0));
  }

  // The target shown: the kernel's (`solved_target`, taken whenever code moved it: `gen`), or the
  // person's, from the sliders (only changes a slider's own view made, and not its snapping a
  // kernel value onto its grid: below half a step) and the dragged ball.
  const cur = (model.get("solved_target").length === 3 ? model.get("solved_target") : [0, 0, 0]).slice();
  const sliders = [];
  function target() { return cur.slice(); }
  function userMove(t) {
    for (let k = 0; k < 3; k++) cur[k] = t[k];
    onTarget();
  }
  async function connectSliders() {
    const wm = model.widget_manager;
    const refs = model.get("sliders") || [];
    for (let k = 0; k < refs.length; k++) {
      const m = await wm.get_model(String(refs[k]).replace(/^IPY_MODEL_/, ""));
      sliders[k] = m;
      m.on("change:value", (mm, v, options) => {
        if (!options || !options.updated_view) return;  // the kernel's value, or ours (drag)
        if (Math.abs(v - cur[k]) < 0.5 * mm.get("step")) return;  // a value snapped onto the grid
        const t = target();
        t[k] = v;
        userMove(t);
      });
    }
  }

  function showStatic(t) {
    if (!grid.info) {
      status.textContent = "no kernel: this page shows the pose saved when the notebook ran (no precomputed solves)";
      return;
    }
    const n = grid.targets.length / 3, m = grid.points.length / n;
    let best = 0, bd = Infinity;
    for (let i = 0; i < n; i++) {
      const d = (grid.targets[3 * i] - t[0]) ** 2 + (grid.targets[3 * i + 1] - t[1]) ** 2 + (grid.targets[3 * i + 2] - t[2]) ** 2;
      if (d < bd) { bd = d; best = i; }
    }
    view.setPose(grid.points.subarray(best * m, (best + 1) * m));
    view.snapMark.position.fromArray(grid.targets, 3 * best);
    view.snapMark.visible = true;
    const g = grid.info;
    root.dataset.gridIndex = String(best);
    status.textContent = `precomputed: no kernel, so this shows the nearest of ${n} solves on a ${g.n}×${g.n}×${g.n} grid ` +
      `over the reachable region (method ${g.method}): ${g.iterations[best]} iterations, error ${fmt(g.error[best])}, ` +
      `${g.reason[best]}. Run the notebook for live solves.`;
  }

  function onTarget() {
    const t = target();
    view.setTarget(t);
    if (live) solver.request(t);
    else showStatic(t);
    view.draw("target");
  }

  function onPose() {
    const f = model.get("frame");
    if (clip.frames && f >= 0 && f < clip.count) {
      view.setPose(clip.frames.subarray(f * clip.stride, (f + 1) * clip.stride));
      if (clip.targets) view.setTarget(Array.from(clip.targets.subarray(3 * f, 3 * f + 3)));
    } else if (live || !grid.info) {
      view.setPose(model.get("points"));
      view.setTarget(target());
    }
    view.setJacobian(model.get("jac"), model.get("show_jac"), model.get("arrow_scale"));
    view.setEllipsoid(model.get("ell"), model.get("show_ell"), model.get("arrow_scale"));
    view.draw("pose");
  }

  function onFrames() {
    const f = decodeF32(model.get("frames"));
    const stride = 3 * (model.get("segs").length + 1);
    clip.frames = f.length ? f : null;
    clip.stride = stride;
    clip.count = f.length / stride;
    const ft = decodeF32(model.get("frame_targets"));
    clip.targets = ft.length ? ft : null;
    onPose();
  }

  // -- dragging the target in the plane facing the camera
  let dragging = null;
  const box = () => model.get("box");
  host.addEventListener("pointerdown", (ev) => {
    if (ev.button !== 0 || !view.hitsTarget(ev)) return;
    dragging = { id: ev.pointerId };
    view.controls.enabled = false;
    host.setPointerCapture(ev.pointerId);
    root.dataset.dragging = "1";
    ev.preventDefault();
  }, { capture: true });
  host.addEventListener("pointermove", (ev) => {
    if (!dragging || ev.pointerId !== dragging.id) return;
    const p = view.pointOnPlane(ev, view.target.position);
    if (!p) return;
    const b = box();
    const t = [0, 1, 2].map((k) => Math.min(Math.max(p.getComponent(k), b[k]), b[k + 3]));
    sliders.forEach((m, k) => { m.set("value", t[k]); m.save_changes(); });
    userMove(t);
  });
  const endDrag = (ev) => {
    if (!dragging) return;
    dragging = null;
    view.controls.enabled = true;
    root.dataset.dragging = "";
    try { host.releasePointerCapture(ev.pointerId); } catch (e) { /* already released */ }
  };
  host.addEventListener("pointerup", endDrag);
  host.addEventListener("pointercancel", endDrag);

  model.on("change:gen", () => {  // code in the kernel moved the target
    const s = model.get("solved_target");
    if (s.length === 3 && !dragging) { for (let k = 0; k < 3; k++) cur[k] = s[k]; view.setTarget(cur); view.draw("target"); }
  });
  model.on("change:points", onPose);
  model.on("change:frame", onPose);
  model.on("change:frames", onFrames);
  model.on("change:jac", onPose);
  model.on("change:show_jac", onPose);
  model.on("change:ell", onPose);
  model.on("change:show_ell", onPose);
  model.on("change:grid", () => { loadGrid(); if (!live) showStatic(target()); view.draw("grid"); });
  model.on("change:ack", () => { root.dataset.ack = String(model.get("ack")); solver.acked(); });

  connectSliders().catch((e) => console.warn("ikteach: the target sliders are not connected", e));
  loadGrid();
  onFrames();
  view.setTarget(target());
  if (live) {
    status.textContent = "live: the kernel solves each move";
  } else {
    showStatic(target());
  }
  const ro = new ResizeObserver((entries) => {
    const w = entries[0].contentRect.width;
    view.resize(Math.min(w, model.get("width")));
  });
  ro.observe(root);
  view.resize(Math.min(root.clientWidth || model.get("width"), model.get("width")));
  return () => { ro.disconnect(); view.dispose(); };
}

export default { render };
