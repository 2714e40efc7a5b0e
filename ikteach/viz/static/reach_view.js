// The skeleton view of ikteach's ReachPanel: three.js (WebGL) draws, ik.js solves, in the page.
//
// Where the solve happens:
// * the page (the default): every target move (the sliders, the red ball dragged, the arrow keys)
//   and every settings change is solved here by ik.js — the course's solver, pinned to
//   `ikteach.solve` to 1e-9 — once per animation frame, and the pose, the readout and the error
//   curve are drawn here. Without a kernel (the static site, `ikteach app`) that is all; the
//   buttons (solve, 1 iteration, reset, play) are handled here too.
// * with a kernel (JupyterLab, Voilà) the kernel still follows: each page solve goes out as a
//   request carrying its whole input (target, start pose, settings), at most one in flight, the
//   newest pending; the kernel solves it with `ikteach.solve` and answers with its pose. The view
//   says which solve it shows and whether the kernel's agreed (to 1e-9 rad); a disagreement is
//   shown as an error. The buttons and code in a cell solve in the kernel; the page draws that.
// * a rule the page has not got (a Python function as the method, your own Jacobian): the kernel
//   solves every move, as before, and the view says so (`page_solve` holds the reason).
//
// Source of reach_view.bundle.js (esbuild with three.js; see tools/build_view_js.py).

import * as IK from "./ik.js";
import { SkeletonScene } from "./view_scene.js";
import { fmtNumber, readoutHtml, readoutText, messagesHtml, errorCurveSvg } from "./page_readout.js";
import { checkParam, checkTarget } from "./page_settings.js";
import { watchPanel } from "./page_a11y.js";

const AGREE_RAD = 1e-9;  // the page's and the kernel's pose agree within this (radians, per DOF)
const COMPARE_MODE_NOTE = "solved from the start pose (compare mode; tick warm start to continue)";

function decodeF32(b64) {
  if (!b64) return new Float32Array(0);
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

function flat(points) {
  if (!points || !points.length) return [];
  return Array.isArray(points[0]) ? points.flat() : Array.from(points);
}

function hasKernel(model) {
  const wm = model.widget_manager;
  try {
    return !!(wm && wm.kernel);
  } catch (e) {
    return false;
  }
}

// The page's solver: ik.js on the chain model the kernel sent (`ikteach.page_model`).
export class PageSolver {
  constructor(chainModel) {
    IK.prepare(chainModel);  // a model that does not parse throws here (an IKError, one line)
    this.model = chainModel;
    this.dof = chainModel.chain.dof;
    this.methods = (chainModel.methods || []).map((m) => m.name).filter((m) => IK.supports(m));
  }

  // Solve for `t` from `theta0` with `s` (the settings, Python's keyword names): ikteach.solve's
  // result as a plain record (theta: every DOF; points: the joint points, flat).
  solve(t, theta0, s, maxIter, record = false) {
    const opts = { method: s.method, step: s.step, lam: s.lam, tol: s.tol, max_iter: maxIter ?? s.max_iter,
                   limits: !!s.limits, pose: theta0, record_poses: record, ...(s.extra || {}) };
    const t0 = performance.now();
    const r = IK.solve(this.model, t, opts);
    const ms = performance.now() - t0;
    const theta = Array.from(r.theta);
    if (!theta.every(Number.isFinite)) throw new Error("the solve produced a non-finite pose");
    return { theta, theta0: Array.from(theta0), points: flat(r.points), reason: r.reason, iterations: r.iterations,
             errors: Array.from(r.errors || []), error: r.error, method: r.method || s.method, ms, poses: r.poses || null,
             input: { t, s, maxIter } };
  }

  // The joint points of every iteration of `r` (a clip for *play*), flat per frame: the same solve
  // again, recording its poses (a drag does not record them).
  clip(r) {
    const again = r.poses ? r : this.solve(r.input.t, r.theta0, r.input.s, r.input.maxIter, true);
    return (again.poses || []).map((q) => {
      const th = r.theta0.slice();
      this.dof.forEach((k, c) => { th[k] = q[c]; });
      return flat(IK.jointPoints(this.model, th));
    });
  }

  points(theta) {
    return flat(IK.jointPoints(this.model, theta));
  }
}

// The kernel link: at most one request in flight, the newest one pending (`ack` answers it).
class KernelLink {
  constructor(model, onAnswer, onStatus) {
    this.model = model;
    this.seq = model.get("ack");
    this.inflight = null;
    this.next = null;
    this.timer = null;
    this.onAnswer = onAnswer;
    this.onStatus = onStatus;
  }

  // `msg`: {type: "solve", t, theta0, settings, max_iter} with the page's result (`mine`), or
  // {type: "target", t} (the kernel solves; no result of the page's)
  request(msg, mine) {
    // `gen` counts the kernel's own target changes (code in a cell): a request made before the
    // latest of them is stale, and the kernel drops it
    this.next = { msg: { ...msg, gen: this.model.get("gen") }, mine };
    queueMicrotask(() => this.pump());
  }

  pump() {
    if (this.inflight || this.next === null) return;
    const { msg, mine } = this.next;
    this.next = null;
    if (msg.type === "target") {
      const solved = this.model.get("solved_target");
      const tol = this.model.get("same_within");
      if (solved.length === 3 && [0, 1, 2].every((k) => Math.abs(msg.t[k] - solved[k]) <= tol)) return;
    }
    this.seq += 1;
    this.inflight = { seq: this.seq, mine, sent: performance.now() };
    this.model.send({ ...msg, seq: this.seq });
    clearTimeout(this.timer);
    // a reply lost (kernel gone, restarted): do not wait forever
    this.timer = setTimeout(() => { this.inflight = null; this.onStatus("no answer from the kernel"); this.pump(); }, 5000);
  }

  acked() {
    const f = this.inflight;
    if (f && this.model.get("ack") >= f.seq) {
      this.inflight = null;
      clearTimeout(this.timer);
      this.onAnswer(f, this.model.get("answer") || {});
      this.pump();
    }
  }
}

function makeDom(el) {
  const root = document.createElement("div");
  root.className = "ikteach-view";
  const host = document.createElement("div");
  host.className = "ikteach-view-canvas";
  host.tabIndex = 0;
  host.setAttribute("role", "application");
  host.setAttribute("aria-roledescription", "3D skeleton view");
  host.setAttribute("aria-label", "skeleton view: arrow keys move the target in the view's plane (with Shift: ten times further)");
  const status = document.createElement("div");
  status.className = "ikteach-view-status";
  status.setAttribute("role", "status");
  const help = document.createElement("div");
  help.className = "ikteach-view-help";
  help.textContent = "drag the red ball or press the arrow keys: move the target · drag elsewhere: turn · wheel/pinch: zoom · right-drag: pan";
  root.append(host, status, help);
  el.appendChild(root);
  return { root, host, status };
}

function render({ model, el }) {
  const { root, host, status } = makeDom(el);
  const live = hasKernel(model);
  const view = new SkeletonScene(model, host);
  const unwatch = watchPanel(el);
  const box = () => model.get("box");
  const size = () => { const b = box(); return Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]) || 1; };

  // -- who solves: the page (ik.js on the chain model), unless the kernel must (`page_solve`)
  let solver = null, noPage = "";
  function makeSolver() {
    noPage = model.get("page_solve") || "";
    solver = null;
    try {
      if (!noPage) solver = new PageSolver(model.get("chain_model"));
    } catch (e) {
      noPage = `the page cannot read the chain model (${e.message})`;
    }
    root.dataset.solver = solver ? "page" : "kernel";
  }
  makeSolver();
  root.dataset.mode = live ? "live" : "static";

  // -- what is shown: the pose `theta` and its points, the target `cur`, the last page solve
  const st = {
    theta: Array.from((model.get("theta") || []).length ? model.get("theta") : model.get("theta0") || []), cur: (model.get("solved_target").length === 3 ? model.get("solved_target") : [0, 0, 0]).slice(),
    points: Array.from(model.get("points") || []), result: null, msgs: {}, shown: "saved", kernelNote: "", confirmed: null, disagree: null, solves: 0,
  };
  const ctl = {};           // the panel's widget models by role (see SkeletonView.controls)
  const good = {};          // the last good value of each setting
  const sliders = [];
  const clip = { frames: null };

  const setWidget = (name, key, value) => { const m = ctl[name]; if (m && m.get(key) !== value) m.set(key, value); };
  function showMessages() {
    setWidget("message", "value", messagesHtml(st.msgs));
    root.dataset.message = Object.values(st.msgs).join(" | ");
  }
  function setMsg(key, text) { if (text) st.msgs[key] = text; else delete st.msgs[key]; }

  function writeStatus() {
    let s;
    if (!solver) {
      s = live ? `the kernel solves each move: ${noPage}`
        : `no kernel, and ${noPage}: this page shows the pose saved when the notebook ran`;
    } else if (st.shown === "page") {
      const r = st.result;
      s = `solved in this page (ik.js, ${r.ms.toFixed(2)} ms, ${r.iterations} iterations)`;
      if (live) s += st.disagree ? "" : st.confirmed ? `; the kernel's solve agrees (largest angle difference ${fmtNumber(st.confirmed.diff)} rad)` : "; the kernel follows";
    } else if (st.shown === "kernel") {
      s = `solved in the kernel (${st.kernelNote || "code or a button"}); the page solves your next move`;
    } else {
      s = live ? "this page solves each move (ik.js); the kernel follows and checks it"
        : "this page solves each move (ik.js, no kernel): drag the red ball or move a slider";
    }
    if (st.disagree) s += `; ERROR: ${st.disagree}`;
    status.textContent = s;
    root.dataset.shown = st.shown;
    root.dataset.disagree = st.disagree ? "1" : "";
  }

  // -- the settings, read from the panel's controls and checked as the kernel checks them
  function control(key) {
    const m = ctl[key];
    if (!m) return good[key];
    if (key === "method") { const labels = m.get("_options_labels") || []; return labels[m.get("index")]; }
    return m.get("value");
  }
  function settings() {
    for (const key of ["method", "step", "lam", "tol", "max_iter"]) {
      try {
        good[key] = checkParam(key, control(key), good[key], size(), solver ? solver.methods : []);
        setMsg(key, null);
      } catch (e) {
        setMsg(key, e.message);
      }
    }
    for (const key of ["warm_start", "limits"]) if (ctl[key]) good[key] = !!ctl[key].get("value");
    return { ...good, extra: model.get("solve_extra") || {} };
  }

  // -- the page's solve, once per animation frame (the newest target, the strongest request)
  let want = null, raf = 0;
  function schedule(kind) {
    const rank = { target: 0, solve: 1, iterate: 2, param: 3 };
    if (!want || rank[kind] >= rank[want]) want = kind;
    if (!raf) raf = requestAnimationFrame(runSolve);
  }
  function runSolve() {
    raf = 0;
    const kind = want;
    want = null;
    if (!kind || !solver) return;
    const s = settings();
    let t;
    try {
      t = checkTarget(st.cur, box());
      setMsg("target", null);
    } catch (e) {
      setMsg("target", e.message);
      showMessages();
      return;
    }
    const fromStart = kind === "param" && !s.warm_start;
    const theta0 = fromStart ? Array.from(model.get("theta0")) : st.theta;
    let r;
    try {
      r = solver.solve(t, theta0, s, kind === "iterate" ? 1 : undefined);
      setMsg("solve", null);
    } catch (e) {
      setMsg("solve", `the solve failed: ${e.message}; keeping the last good pose`);
      showMessages();
      return;
    }
    st.theta = r.theta;
    st.result = r;
    st.shown = "page";
    st.solves += 1;
    root.dataset.solves = String(st.solves);
    clip.frames = null;
    st.points = r.points;
    view.setPose(r.points);
    view.setTarget(t);
    view.draw("pose", true);  // in this animation frame: the new pose is on screen with it
    const note = fromStart ? COMPARE_MODE_NOTE : "";
    writeResult(r, note);
    showMessages();
    if (live) link.request({ type: "solve", t, theta0, max_iter: kind === "iterate" ? 1 : s.max_iter,
                             settings: { method: s.method, step: s.step, lam: s.lam, tol: s.tol, max_iter: s.max_iter,
                                         limits: s.limits, warm_start: s.warm_start } }, r);
    writeStatus();
  }

  // The readout and the curve of a solve: at once, or while a drag goes on every 100 ms at most
  // (the pose follows every frame; the text need not, and a screen reader would not keep up).
  let textTimer = 0, textLast = 0, textNext = null;
  function writeResult(r, note) {
    textNext = [r, note];
    const wait = dragging ? 100 - (performance.now() - textLast) : 0;
    if (wait <= 0) { clearTimeout(textTimer); textTimer = 0; flushResult(); }
    else if (!textTimer) textTimer = setTimeout(() => { textTimer = 0; flushResult(); }, wait);
  }
  function flushResult() {
    if (!textNext) return;
    const [r, note] = textNext;
    textNext = null;
    textLast = performance.now();
    const parts = [["iterations", String(r.iterations)], ["error", fmtNumber(r.error)], ["reason", String(r.reason)],
                   ["method", r.method], ["time", `${r.ms.toFixed(1)} ms`]];
    setWidget("readout", "value", readoutHtml(parts, note));
    root.dataset.readout = readoutText(parts, note);
    setWidget("curve", "value", errorCurveSvg(r.errors, good.tol, model.get("unit") || "m"));
    const n = Math.max(r.errors.length - 1, 0);
    for (const name of ["player", "frame"]) {
      const m = ctl[name];
      if (!m) continue;
      if (name === "player") m.set("playing", false);
      if (n >= m.get("max")) { m.set("max", n); m.set("value", n); } else { m.set("value", n); m.set("max", n); }
    }
  }

  // -- the kernel's answers: compare with the page's solve of the same request
  const link = new KernelLink(model, (f, a) => {
    root.dataset.ack = String(model.get("ack"));
    if (!f.mine || a.seq !== f.seq) return;
    if (!a.theta) { st.disagree = null; st.kernelNote = a.message || ""; writeStatus(); return; }
    const k = a.theta, p = f.mine.theta;
    let diff = k.length === p.length ? 0 : Infinity;
    for (let i = 0; i < k.length && i < p.length; i++) diff = Math.max(diff, Math.abs(k[i] - p[i]));
    const same = diff <= AGREE_RAD && a.reason === f.mine.reason && a.iterations === f.mine.iterations;
    root.dataset.kernelDiff = String(diff);
    root.dataset.kernelMs = String(performance.now() - f.sent);
    if (same) {
      st.confirmed = { seq: f.seq, diff };
      st.disagree = null;
    } else {
      st.disagree = `the kernel's solve of request ${f.seq} differs from the page's: largest angle difference ` +
        `${fmtNumber(diff)} rad (allowed ${fmtNumber(AGREE_RAD)}), reason ${a.reason} vs ${f.mine.reason}, ` +
        `${a.iterations} vs ${f.mine.iterations} iterations`;
    }
    writeStatus();
  }, (s) => { status.dataset.warning = s; });

  // -- the panel's controls (widget models), listened to for a person's changes only
  async function connectControls() {
    const wm = model.widget_manager;
    const get = (ref) => wm.get_model(String(ref).replace(/^IPY_MODEL_/, ""));
    const refs = model.get("sliders") || [];
    for (let k = 0; k < refs.length; k++) {
      const m = await get(refs[k]);
      sliders[k] = m;
      m.on("change:value", (mm, v, options) => {
        if (!options || !options.updated_view) return;  // the kernel's value, or ours (drag)
        if (Math.abs(v - st.cur[k]) < 0.5 * mm.get("step")) return;  // a value snapped onto the grid
        st.cur[k] = v;
        onTarget();
      });
    }
    const named = model.get("controls") || {};
    for (const [name, ref] of Object.entries(named)) ctl[name] = await get(ref);
    for (const key of ["method", "step", "lam", "tol", "max_iter", "warm_start", "limits"]) {
      if (ctl[key]) good[key] = control(key);
    }
    if (good.method === undefined) good.method = "dls";
    for (const key of ["method", "step", "lam", "tol", "max_iter", "limits", "warm_start"]) {
      const m = ctl[key];
      if (!m) continue;
      m.on(key === "method" ? "change:index" : "change:value", (mm, v, options) => {
        if (!options || !options.updated_view || !solver) return;
        if (key === "warm_start") { good.warm_start = !!v; return; }
        schedule("param");
      });
    }
    if (!live && solver) {
      // no kernel: the buttons are the page's (a click is a message to the kernel otherwise)
      const actions = { solve: () => schedule("solve"), iterate: () => schedule("iterate"), reset, play };
      for (const [name, act] of Object.entries(actions)) {
        const m = ctl[name];
        if (!m) continue;
        m.send = (content) => { if (content && content.event === "click") act(); };
      }
    }
  }

  function reset() {
    st.theta = Array.from(model.get("theta0"));
    st.result = null;
    st.shown = "page";
    clip.frames = null;
    st.points = solver.points(st.theta);
    view.setPose(st.points);
    view.draw("pose");
    setWidget("readout", "value", readoutHtml([], "reset to the start pose"));
    root.dataset.readout = "reset to the start pose";
    setWidget("curve", "value", errorCurveSvg([], good.tol, model.get("unit") || "m"));
    for (const name of ["player", "frame"]) if (ctl[name]) { ctl[name].set("value", 0); ctl[name].set("max", 0); }
    status.textContent = "reset to the start pose (in this page)";
  }

  function play() {
    const r = st.result;
    if (!r) { setWidget("readout", "value", readoutHtml([], "nothing to play yet: solve first")); return; }
    const poses = solver.clip(r);
    const stride = 3 * (model.get("segs").length + 1);
    const f = new Float32Array(poses.length * stride);
    poses.forEach((p, i) => f.set(p, i * stride));
    clip.frames = poses.length ? f : null;
    clip.stride = stride;
    clip.count = poses.length;
    clip.targets = null;
    clip.page = true;
    if (ctl.frame) ctl.frame.set("value", 0);
    if (ctl.player) { ctl.player.set("value", 0); ctl.player.set("playing", true); }
  }

  // -- a target move: the slider, the dragged ball, an arrow key
  function onTarget() {
    view.setTarget(st.cur);
    if (solver) schedule("target");
    else if (live) link.request({ type: "target", t: st.cur.slice() }, null);
    view.draw("target");
  }

  // -- what the kernel draws: its own solves (code, buttons, the kernel-solved rules) and clips
  function onPose() {
    const f = model.get("frame");
    if (clip.frames && f >= 0 && f < clip.count) {
      view.setPose(clip.frames.subarray(f * clip.stride, (f + 1) * clip.stride));
      if (clip.targets) view.setTarget(Array.from(clip.targets.subarray(3 * f, 3 * f + 3)));
      if (clip.page && st.result) setWidget("curve", "value", errorCurveSvg(st.result.errors, good.tol, model.get("unit") || "m", f));
    } else if (st.points.length) {
      view.setPose(st.points);  // the pose shown: the page's last solve, or the kernel's
      view.setTarget(st.cur);
    }
    view.setJacobian(model.get("jac"), model.get("show_jac"), model.get("arrow_scale"));
    view.setEllipsoid(model.get("ell"), model.get("show_ell"), model.get("arrow_scale"));
    view.draw("pose");
  }
  function onKernelPose() {
    if (model.get("pose_by") === "page" && solver) return;  // an answer to the page: compared in acked()
    const th = model.get("theta") || [];
    if (th.length) st.theta = Array.from(th);
    st.points = Array.from(model.get("points") || []);
    if (st.shown !== "saved" || !solver) { st.shown = solver ? "kernel" : st.shown; st.kernelNote = ""; }
    clip.frames = null;
    onPose();
    writeStatus();
  }

  function onFrames() {
    const f = decodeF32(model.get("frames"));
    const stride = 3 * (model.get("segs").length + 1);
    clip.frames = f.length ? f : null;
    clip.stride = stride;
    clip.count = f.length / stride;
    clip.page = false;
    const ft = decodeF32(model.get("frame_targets"));
    clip.targets = ft.length ? ft : null;
    onPose();
  }

  // -- dragging the target in the plane facing the camera
  let dragging = null;
  const moveTo = (t) => {
    const a = Array.from(t || [], Number);
    if (a.length !== 3 || !a.every(Number.isFinite)) {  // not three numbers: say so, keep the pose
      try { checkTarget(a, box()); } catch (e) { setMsg("target", e.message); showMessages(); }
      return;
    }
    t = a;
    const b = box();
    for (let k = 0; k < 3; k++) st.cur[k] = Math.min(Math.max(t[k], b[k]), b[k + 3]);
    sliders.forEach((m, k) => { m.set("value", st.cur[k]); m.save_changes(); });
    onTarget();
  };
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
    if (p) moveTo([p.x, p.y, p.z]);
  });
  const endDrag = (ev) => {
    if (!dragging) return;
    dragging = null;
    view.controls.enabled = true;
    root.dataset.dragging = "";
    if (textTimer) { clearTimeout(textTimer); textTimer = 0; flushResult(); }  // the last solve's text now
    try { host.releasePointerCapture(ev.pointerId); } catch (e) { /* already released */ }
  };
  host.addEventListener("pointerup", endDrag);
  host.addEventListener("pointercancel", endDrag);
  // the keyboard: arrow keys move the target in the view's plane, 1 % of the skeleton's size a press
  host.addEventListener("keydown", (ev) => {
    const dir = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[ev.key];
    if (!dir) return;
    ev.preventDefault();
    const [right, up] = view.screenAxes();
    const d = 0.01 * size() * (ev.shiftKey ? 10 : 1);
    moveTo([0, 1, 2].map((k) => st.cur[k] + d * (dir[0] * right.getComponent(k) + dir[1] * up.getComponent(k))));
  });

  model.on("change:gen", () => {  // code in the kernel moved the target
    const s = model.get("solved_target");
    if (s.length === 3 && !dragging) { for (let k = 0; k < 3; k++) st.cur[k] = s[k]; view.setTarget(st.cur); view.draw("target"); }
  });
  model.on("change:points", onKernelPose);
  model.on("change:chain_model change:page_solve", () => { makeSolver(); writeStatus(); });
  model.on("change:frame", onPose);
  model.on("change:frames", onFrames);
  for (const key of ["jac", "show_jac", "ell", "show_ell"]) model.on(`change:${key}`, onPose);
  model.on("change:ack", () => { root.dataset.ack = String(model.get("ack")); link.acked(); });

  connectControls().then(() => { root.dataset.controls = "ready"; })
    .catch((e) => console.warn("ikteach: the panel's controls are not connected", e));
  onFrames();
  view.setTarget(st.cur);
  writeStatus();
  // for tests and benchmarks: where the target ball is on screen (client pixels), the state
  const targetScreen = () => {
    const v = view.target.position.clone().project(view.camera);
    const r = view.canvas.getBoundingClientRect();
    return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height };
  };
  root.__ikteach = { view, solver, link, model, st, targetScreen, moveTo, settings };
  const ro = new ResizeObserver((entries) => {
    const w = entries[0].contentRect.width;
    view.resize(Math.min(w, model.get("width")));
  });
  ro.observe(root);
  view.resize(Math.min(root.clientWidth || model.get("width"), model.get("width")));
  return () => { ro.disconnect(); unwatch(); view.dispose(); };
}

export default { render };
