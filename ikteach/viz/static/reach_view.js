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

// The kernel link: at most one request in flight, the newest one pending (`ack` answers it), and
// while `gap` (ms) is set, requests at least that far apart (a drag: see DRAG_ASK_MS).
class KernelLink {
  constructor(model, onAnswer, onStatus) {
    this.model = model;
    this.seq = model.get("ack");
    this.inflight = null;
    this.next = null;
    this.timer = null;
    this.gap = 0;
    this.lastSent = -Infinity;
    this.gapTimer = 0;
    this.onAnswer = onAnswer;
    this.onStatus = onStatus;
  }

  // `msg`: {type: "solve", t, theta0, settings, max_iter} with the page's result (`mine`), or
  // {type: "target", t} (the kernel solves; no result of the page's)
  // `now`: sent before this function returns (when it may go: nothing in flight, no gap), so that
  // it is ahead of the widget updates the same frame saves; else at the end of this task (several
  // requests in one task: the newest).
  request(msg, mine, now = false) {
    // `gen` counts the kernel's own target changes (code in a cell): a request made before the
    // latest of them is stale, and the kernel drops it
    this.next = { msg: { ...msg, gen: this.model.get("gen") }, mine };
    if (now) this.pump();
    else queueMicrotask(() => this.pump());
  }

  // `ms` apart at least from now on (0: as soon as the last one is answered); the pending request
  // goes out when it may
  setGap(ms) {
    this.gap = ms;
    clearTimeout(this.gapTimer);
    this.gapTimer = 0;
    this.pump();
  }

  // the view is gone: no timer of the link may fire after it
  dispose() {
    clearTimeout(this.timer);
    clearTimeout(this.gapTimer);
    this.timer = null;
    this.gapTimer = 0;
  }

  pump() {
    if (this.inflight || this.next === null) return;
    const wait = this.gap - (performance.now() - this.lastSent);
    if (wait > 0) {
      if (!this.gapTimer) this.gapTimer = setTimeout(() => { this.gapTimer = 0; this.pump(); }, wait);
      return;
    }
    const { msg, mine } = this.next;
    this.next = null;
    if (msg.type === "target") {
      const solved = this.model.get("solved_target");
      const tol = this.model.get("same_within");
      if (solved.length === 3 && [0, 1, 2].every((k) => Math.abs(msg.t[k] - solved[k]) <= tol)) return;
    }
    this.seq += 1;
    this.inflight = { seq: this.seq, mine, sent: performance.now() };
    this.lastSent = this.inflight.sent;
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

// While a drag goes on, the readout, the status line and the error curve are written at most this
// often (ms), and once more on release: the pose follows every frame; text changing 60 times a
// second cannot be read, and the live regions (aria-live) would flood a screen reader.
const DRAG_TEXT_MS = 500;
// While a drag goes on, the kernel is asked to repeat the page's newest solve at most this often
// (ms), and once more for the release's pose (when the kernel solves each move itself, a rule the
// page has not got, it is asked as fast as it answers: its answers are the poses drawn). Every
// message to a kernel comes back as two status messages, and JupyterLab shows each one (the tab's
// icon, the status bar): at one a frame they cost the page a third of its frames on two cores.
// A single move is asked at once.
const DRAG_ASK_MS = 250;
const RANK = { target: 0, solve: 1, iterate: 2, param: 3 };  // the strongest request of a frame wins

// `el.dataset[key] = value`, only when it changes (a write restyles the view).
function setData(el, key, value) {
  if (el.dataset[key] !== value) el.dataset[key] = value;
}

// The view's state at the start: the pose the kernel saved, its target, no page solve yet.
function initialState(model) {
  const th = (model.get("theta") || []).length ? model.get("theta") : model.get("theta0") || [];
  const solved = model.get("solved_target");
  return {
    theta: Array.from(th), cur: (solved.length === 3 ? solved : [0, 0, 0]).slice(),
    points: Array.from(model.get("points") || []), result: null, msgs: {}, shown: "saved", kernelNote: "",
    confirmed: null, disagree: null, solves: 0,
  };
}

// The reach view: the scene, the page's solver, the panel's controls, the kernel link. Each method
// is one thing the view does; `render` below makes one per widget view.
class ReachView {
  constructor(model, el) {
    Object.assign(this, makeDom(el));
    this.model = model;
    this.live = hasKernel(model);
    this.scene = new SkeletonScene(model, this.host);
    this.unwatch = watchPanel(el);
    this.solver = null;
    this.noPage = "";
    this.makeSolver();
    this.root.dataset.mode = this.live ? "live" : "static";
    this.st = initialState(model);     // what is shown: the pose, its points, the target `cur`
    this.ctl = {};                     // the panel's widget models by role (SkeletonView.controls)
    this.good = {};                    // the last good value of each setting
    this.sliders = [];                 // the target's x, y, z sliders
    this.clip = { frames: null };      // the poses *play* and the frame slider show
    this.want = null;                  // the strongest solve asked for in this frame
    this.raf = 0;
    this.dragging = null;
    this.text = { timer: 0, last: 0, next: null };  // the readout waiting to be written
    this.link = new KernelLink(model, (f, a) => this.onAnswer(f, a), (s) => { this.status.dataset.warning = s; });
  }

  box() { return this.model.get("box"); }

  size() { const b = this.box(); return Math.max(b[3] - b[0], b[4] - b[1], b[5] - b[2]) || 1; }

  unit() { return this.model.get("unit") || "m"; }

  // -- who solves: the page (ik.js on the chain model), unless the kernel must (`page_solve`)
  makeSolver() {
    this.noPage = this.model.get("page_solve") || "";
    this.solver = null;
    try {
      if (!this.noPage) this.solver = new PageSolver(this.model.get("chain_model"));
    } catch (e) {
      this.noPage = `the page cannot read the chain model (${e.message})`;
    }
    this.root.dataset.solver = this.solver ? "page" : "kernel";
  }

  setWidget(name, key, value) {
    const m = this.ctl[name];
    if (m && m.get(key) !== value) m.set(key, value);
  }

  setMsg(key, text) {
    if (text) this.st.msgs[key] = text;
    else delete this.st.msgs[key];
  }

  showMessages() {
    this.setWidget("message", "value", messagesHtml(this.st.msgs));
    setData(this.root, "message", Object.values(this.st.msgs).join(" | "));
  }

  // -- the status line under the view: who solved what is shown, and whether the kernel agrees
  statusText() {
    const { st, live, noPage } = this;
    let s;
    if (!this.solver) {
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
    return st.disagree ? `${s}; ERROR: ${st.disagree}` : s;
  }

  writeStatus() {
    const s = this.statusText();
    if (this.status.textContent !== s) this.status.textContent = s;
    setData(this.root, "shown", this.st.shown);
    setData(this.root, "disagree", this.st.disagree ? "1" : "");
  }

  // -- the settings, read from the panel's controls and checked as the kernel checks them
  control(key) {
    const m = this.ctl[key];
    if (!m) return this.good[key];
    if (key === "method") { const labels = m.get("_options_labels") || []; return labels[m.get("index")]; }
    return m.get("value");
  }

  settings() {
    const { good, ctl } = this;
    for (const key of ["method", "step", "lam", "tol", "max_iter"]) {
      try {
        good[key] = checkParam(key, this.control(key), good[key], this.size(), this.solver ? this.solver.methods : []);
        this.setMsg(key, null);
      } catch (e) {
        this.setMsg(key, e.message);
      }
    }
    for (const key of ["warm_start", "limits"]) if (ctl[key]) good[key] = !!ctl[key].get("value");
    return { ...good, extra: this.model.get("solve_extra") || {} };
  }

  // -- once per animation frame: the page solves the newest target, the sliders follow it
  schedule(kind) {
    if (kind && (!this.want || RANK[kind] >= RANK[this.want])) this.want = kind;
    if (!this.raf) this.raf = requestAnimationFrame(() => this.onFrame());
  }

  onFrame() {
    this.raf = 0;
    const kind = this.want;
    this.want = null;
    if (kind && this.solver) this.solveNow(kind);
    this.syncSliders();  // (after the pose is drawn: the pose first)
  }

  // the x, y, z sliders show the target (only those that changed); while a drag goes on they
  // follow with the text (every DRAG_TEXT_MS: `force`; with a kernel only at the release, see
  // flushResult), not in every frame: setting a slider makes its view snap the value onto its grid
  // and send it to the kernel, which answers with two status messages (up to nine messages a
  // frame, and the CPU the page's frames need; the kernel only keeps the sliders: it solves the
  // page's requests)
  syncSliders(force = false) {
    if (this.dragging && !force) return;
    let changed = false;
    this.sliders.forEach((m, k) => {
      if (m.get("value") !== this.st.cur[k]) { m.set("value", this.st.cur[k]); m.save_changes(); changed = true; }
    });
    if (changed) setData(this.root, "sliderSyncs", String(+(this.root.dataset.sliderSyncs || 0) + 1));
  }

  // the checked target, or null (and a message: the pose stays)
  checkedTarget() {
    try {
      const t = checkTarget(this.st.cur, this.box());
      this.setMsg("target", null);
      return t;
    } catch (e) {
      this.setMsg("target", e.message);
      this.showMessages();
      return null;
    }
  }

  // The page's solve of `kind` (a target move, the solve button, one iteration, a setting) and its
  // pose drawn in this frame; the kernel gets the same request when there is one.
  solveNow(kind) {
    const s = this.settings();
    const t = this.checkedTarget();
    if (!t) return;
    const fromStart = kind === "param" && !s.warm_start;
    const theta0 = fromStart ? Array.from(this.model.get("theta0")) : this.st.theta;
    let r;
    try {
      r = this.solver.solve(t, theta0, s, kind === "iterate" ? 1 : undefined);
      this.setMsg("solve", null);
    } catch (e) {
      this.setMsg("solve", `the solve failed: ${e.message}; keeping the last good pose`);
      this.showMessages();
      return;
    }
    this.showPageSolve(r, t);
    // the kernel's request first: the kernel handles its messages in order, and the sliders, the
    // play widget and the iteration slider that writeResult saves are each one (with two status
    // messages back); after them, a single move's confirmation waited for all of those
    if (this.live) this.askKernel(r, t, theta0, s, kind);
    this.writeResult(r, fromStart ? COMPARE_MODE_NOTE : "");
    this.showMessages();
  }

  showPageSolve(r, t) {
    const st = this.st;
    st.theta = r.theta;
    st.result = r;
    st.shown = "page";
    st.solves += 1;
    this.root.dataset.solves = String(st.solves);
    this.clip.frames = null;
    st.points = r.points;
    this.scene.setPose(r.points);
    this.scene.setTarget(t);
    this.scene.draw("pose", true);  // in this animation frame: the new pose is on screen with it
  }

  askKernel(r, t, theta0, s, kind) {
    this.link.request({ type: "solve", t, theta0, max_iter: kind === "iterate" ? 1 : s.max_iter,
                        settings: { method: s.method, step: s.step, lam: s.lam, tol: s.tol, max_iter: s.max_iter,
                                    limits: s.limits, warm_start: s.warm_start } }, r, true);
  }

  // The readout, the curve and the status line of a solve: at once, or while a drag goes on every
  // DRAG_TEXT_MS at most (see there), and at the release.
  writeResult(r, note) {
    const q = this.text;
    q.next = [r, note];
    const wait = this.dragging ? DRAG_TEXT_MS - (performance.now() - q.last) : 0;
    if (wait <= 0) { clearTimeout(q.timer); q.timer = 0; this.flushResult(); }
    else if (!q.timer) q.timer = setTimeout(() => { q.timer = 0; this.flushResult(); }, wait);
  }

  flushResult() {
    const q = this.text;
    if (!q.next) return;
    const [r, note] = q.next;
    q.next = null;
    q.last = performance.now();
    const parts = [["iterations", String(r.iterations)], ["error", fmtNumber(r.error)], ["reason", String(r.reason)],
                   ["method", r.method], ["time", `${r.ms.toFixed(1)} ms`]];
    this.setWidget("readout", "value", readoutHtml(parts, note));
    setData(this.root, "readout", readoutText(parts, note));
    this.setWidget("curve", "value", errorCurveSvg(r.errors, this.good.tol, this.unit()));
    this.writeStatus();
    // with a kernel, the widgets it keeps (the sliders, the play widget and the iteration slider:
    // each set is a message to it) follow a drag at its release only (endDrag)
    if (this.dragging && this.live) return;
    this.setIterations(Math.max(r.errors.length - 1, 0));
    this.syncSliders(true);
  }

  // the play widget and the iteration slider span the iterations 0 … n of the last solve, at n.
  // With a kernel they are saved to it (it plays the last solve when *play* is pressed), each in
  // one message with its max and its value (the kernel sets both before it checks value ≤ max;
  // two messages would let it clamp the value to the old max and send that back): the slider's
  // max is set first, unsaved, so that the save of its value by the page's jslink (from the play
  // widget) carries it. The kernel's answers to page solves leave them alone.
  setIterations(n) {
    const { player, frame } = this.ctl;
    if (player && player.get("playing")) player.set("playing", false);
    const before = frame ? frame.get("value") : null;
    let unsaved = false;
    if (frame && frame.get("max") !== n) { frame.set("max", n); unsaved = true; }
    if (player && (player.get("max") !== n || player.get("value") !== n)) {
      player.set({ max: n, value: n });
      if (this.live) player.save_changes();
    }
    if (frame && before !== n && frame.get("value") === n) unsaved = false;  // the jslink set it and saved
    else if (frame && frame.get("value") !== n) { frame.set("value", n); unsaved = true; }
    if (unsaved && this.live) frame.save_changes();
  }

  // -- the kernel's answer to a page solve: compared with the page's solve of the same request
  onAnswer(f, a) {
    const st = this.st, root = this.root;
    root.dataset.ack = String(this.model.get("ack"));
    if (!f.mine || a.seq !== f.seq) return;
    if (!a.theta) { st.disagree = null; st.kernelNote = a.message || ""; this.writeStatus(); return; }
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
    if (!this.text.timer) this.writeStatus();  // (while a drag's text waits, it is written with it)
  }

  // -- the panel's controls (widget models), listened to for a person's changes only
  async connectControls() {
    const wm = this.model.widget_manager;
    const get = (ref) => wm.get_model(String(ref).replace(/^IPY_MODEL_/, ""));
    const refs = this.model.get("sliders") || [];
    for (let k = 0; k < refs.length; k++) this.listenSlider(k, await get(refs[k]));
    const named = this.model.get("controls") || {};
    for (const [name, ref] of Object.entries(named)) this.ctl[name] = await get(ref);
    this.listenSettings();
    if (!this.live && this.solver) { this.takeButtons(); this.watchPlayer(); }
  }

  listenSlider(k, m) {
    this.sliders[k] = m;
    m.on("change:value", (mm, v, options) => {
      if (!options || !options.updated_view) return;  // the kernel's value, or ours (drag)
      if (Math.abs(v - this.st.cur[k]) < 0.5 * mm.get("step")) return;  // a value snapped onto the grid
      this.st.cur[k] = v;
      this.onTarget();
    });
  }

  listenSettings() {
    const { ctl, good } = this;
    for (const key of ["method", "step", "lam", "tol", "max_iter", "warm_start", "limits"]) {
      if (ctl[key]) good[key] = this.control(key);
    }
    if (good.method === undefined) good.method = "dls";
    for (const key of ["method", "step", "lam", "tol", "max_iter", "limits", "warm_start"]) {
      const m = ctl[key];
      if (!m) continue;
      m.on(key === "method" ? "change:index" : "change:value", (mm, v, options) => {
        if (!options || !options.updated_view || !this.solver) return;
        if (key === "warm_start") { good.warm_start = !!v; return; }
        this.schedule("param");
      });
    }
  }

  // no kernel: the buttons are the page's (a click is a message to the kernel otherwise)
  takeButtons() {
    const actions = { solve: () => this.schedule("solve"), iterate: () => this.schedule("iterate"),
                      reset: () => this.reset(), play: () => this.play() };
    for (const [name, act] of Object.entries(actions)) {
      const m = this.ctl[name];
      if (!m) continue;
      m.send = (content) => { if (content && content.event === "click") act(); };
    }
  }

  reset() {
    const st = this.st;
    st.theta = Array.from(this.model.get("theta0"));
    st.result = null;
    st.shown = "page";
    this.clip.frames = null;
    st.points = this.solver.points(st.theta);
    this.scene.setPose(st.points);
    this.scene.draw("pose");
    this.setWidget("readout", "value", readoutHtml([], "reset to the start pose"));
    this.root.dataset.readout = "reset to the start pose";
    this.setWidget("curve", "value", errorCurveSvg([], this.good.tol, this.unit()));
    for (const name of ["player", "frame"]) if (this.ctl[name]) { this.ctl[name].set("value", 0); this.ctl[name].set("max", 0); }
    this.status.textContent = "reset to the start pose (in this page)";
  }

  // *play*: the last solve's clip, from its first iteration
  play() {
    const ctl = this.ctl;
    if (!this.st.result) { this.setWidget("readout", "value", readoutHtml([], "nothing to play yet: solve first")); return; }
    this.makeClip(this.st.result);
    if (ctl.frame) ctl.frame.set("value", 0);
    if (ctl.player) { ctl.player.set("value", 0); ctl.player.set("playing", true); }
  }

  // the play widget's own ▶ (no kernel to send the clip): the clip of the last solve is made when
  // it starts, unless *play* made it (a new solve drops it: showPageSolve)
  watchPlayer() {
    const player = this.ctl.player;
    if (!player) return;
    player.on("change:playing", (m, playing) => {
      if (!playing || this.clip.frames || !this.st.result) return;
      this.makeClip(this.st.result);
      this.onPose();  // (the frame the index is at)
    });
  }

  // the joint points of every iteration of solve `r`, which the frame index shows
  makeClip(r) {
    const clip = this.clip;
    const poses = this.solver.clip(r);
    const stride = 3 * (this.model.get("segs").length + 1);
    const f = new Float32Array(poses.length * stride);
    poses.forEach((p, i) => f.set(p, i * stride));
    clip.frames = poses.length ? f : null;
    clip.stride = stride;
    clip.count = poses.length;
    clip.targets = null;
    clip.page = true;
  }

  // -- a target move: the slider, the dragged ball, an arrow key
  onTarget() {
    this.scene.setTarget(this.st.cur);
    if (this.solver) this.schedule("target");
    else {
      this.schedule(null);  // (the sliders)
      if (this.live) this.link.request({ type: "target", t: this.st.cur.slice() }, null);
    }
    this.scene.draw("target");
  }

  // a move to `t` (clamped to the box); not three finite numbers: a message, the pose stays
  moveTo(t) {
    const a = Array.from(t || [], Number);
    if (a.length !== 3 || !a.every(Number.isFinite)) {
      try { checkTarget(a, this.box()); } catch (e) { this.setMsg("target", e.message); this.showMessages(); }
      return;
    }
    const b = this.box();
    for (let k = 0; k < 3; k++) this.st.cur[k] = Math.min(Math.max(a[k], b[k]), b[k + 3]);
    this.onTarget();
  }

  // -- what the kernel draws: its own solves (code, buttons, the kernel-solved rules) and clips
  onPose() {
    const { model, scene, clip, st } = this;
    const f = model.get("frame");
    if (clip.frames && f >= 0 && f < clip.count) {
      scene.setPose(clip.frames.subarray(f * clip.stride, (f + 1) * clip.stride));
      if (clip.targets) scene.setTarget(Array.from(clip.targets.subarray(3 * f, 3 * f + 3)));
      if (clip.page && st.result) this.setWidget("curve", "value", errorCurveSvg(st.result.errors, this.good.tol, this.unit(), f));
    } else if (st.points.length) {
      scene.setPose(st.points);  // the pose shown: the page's last solve, or the kernel's
      scene.setTarget(st.cur);
    }
    scene.setJacobian(model.get("jac"), model.get("show_jac"), model.get("arrow_scale"));
    scene.setEllipsoid(model.get("ell"), model.get("show_ell"), model.get("arrow_scale"));
    scene.draw("pose");
  }

  onKernelPose() {
    const { model, st } = this;
    if (model.get("pose_by") === "page" && this.solver) return;  // an answer to the page: compared in acked()
    const th = model.get("theta") || [];
    if (th.length) st.theta = Array.from(th);
    st.points = Array.from(model.get("points") || []);
    if (st.shown !== "saved" || !this.solver) { st.shown = this.solver ? "kernel" : st.shown; st.kernelNote = ""; }
    this.clip.frames = null;
    this.onPose();
    this.writeStatus();
  }

  onFrames() {
    const { model, clip } = this;
    const f = decodeF32(model.get("frames"));
    const stride = 3 * (model.get("segs").length + 1);
    clip.frames = f.length ? f : null;
    clip.stride = stride;
    clip.count = f.length / stride;
    clip.page = false;
    const ft = decodeF32(model.get("frame_targets"));
    clip.targets = ft.length ? ft : null;
    this.onPose();
  }

  onKernelTarget() {  // code in the kernel moved the target
    const s = this.model.get("solved_target");
    if (s.length === 3 && !this.dragging) {
      for (let k = 0; k < 3; k++) this.st.cur[k] = s[k];
      this.scene.setTarget(this.st.cur);
      this.scene.draw("target");
    }
  }

  // -- dragging the target in the plane facing the camera: a pointer move only records where to;
  // the solve, the sliders and the drawing follow once per animation frame
  onPointerDown(ev) {
    if (ev.button !== 0 || !this.scene.hitsTarget(ev)) return;
    this.dragging = { id: ev.pointerId };  // (hitsTarget read the canvas's box: the drag uses it)
    this.scene.controls.enabled = false;
    try { this.host.setPointerCapture(ev.pointerId); } catch (e) { /* a pointer no longer active */ }
    this.root.dataset.dragging = "1";
    if (this.solver) this.link.setGap(DRAG_ASK_MS);  // (the kernel solving each move: as fast as it answers)
    ev.preventDefault();
  }

  onPointerMove(ev) {
    if (!this.dragging || ev.pointerId !== this.dragging.id) return;
    const p = this.scene.pointOnPlane(ev, this.scene.target.position, true);
    if (p) this.moveTo([p.x, p.y, p.z]);
  }

  endDrag(ev) {
    if (!this.dragging) return;
    this.dragging = null;
    this.scene.controls.enabled = true;
    this.root.dataset.dragging = "";
    this.link.setGap(0);  // (the release's solve, in the next frame, is asked at once)
    const q = this.text;
    if (q.timer) { clearTimeout(q.timer); q.timer = 0; this.flushResult(); }  // the last solve's text now
    if (this.st.result) this.setIterations(Math.max(this.st.result.errors.length - 1, 0));
    this.syncSliders();
    try { this.host.releasePointerCapture(ev.pointerId); } catch (e) { /* already released */ }
  }

  // the keyboard: arrow keys move the target in the view's plane, 1 % of the skeleton's size a press
  onKey(ev) {
    const dir = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[ev.key];
    if (!dir) return;
    ev.preventDefault();
    const [right, up] = this.scene.screenAxes();
    const d = 0.01 * this.size() * (ev.shiftKey ? 10 : 1);
    const cur = this.st.cur;
    this.moveTo([0, 1, 2].map((k) => cur[k] + d * (dir[0] * right.getComponent(k) + dir[1] * up.getComponent(k))));
  }

  listen() {
    const { host, model } = this;
    host.addEventListener("pointerdown", (ev) => this.onPointerDown(ev), { capture: true });
    host.addEventListener("pointermove", (ev) => this.onPointerMove(ev));
    host.addEventListener("pointerup", (ev) => this.endDrag(ev));
    host.addEventListener("pointercancel", (ev) => this.endDrag(ev));
    host.addEventListener("keydown", (ev) => this.onKey(ev));
    this.onScroll = () => { this.scene.rectStale = true; };
    window.addEventListener("scroll", this.onScroll, { capture: true, passive: true });
    model.on("change:gen", () => this.onKernelTarget());
    model.on("change:points", () => this.onKernelPose());
    model.on("change:chain_model change:page_solve", () => { this.makeSolver(); this.writeStatus(); });
    // (the frame index follows the iteration slider by a jslink, also when the page or the kernel
    // only moves that slider to the end of a new solve: that pose is drawn already)
    model.on("change:frame", () => { if (this.clip.frames) this.onPose(); });
    model.on("change:frames", () => this.onFrames());
    for (const key of ["jac", "show_jac", "ell", "show_ell"]) model.on(`change:${key}`, () => this.onPose());
    model.on("change:ack", () => { this.root.dataset.ack = String(model.get("ack")); this.link.acked(); });
  }

  // for tests and benchmarks: where the target ball is on screen (client pixels)
  targetScreen() {
    const v = this.scene.target.position.clone().project(this.scene.camera);
    const r = this.scene.canvas.getBoundingClientRect();
    return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height };
  }

  // the canvas follows the width of the cell (at most the view's own width): the width inside the
  // frame (its 1-px border is part of the view's box), so that the frame fits the box and the
  // canvas the frame
  fitWidth() {
    const width = this.model.get("width");
    this.ro = new ResizeObserver((entries) => this.scene.resize(Math.min(entries[0].contentRect.width, width)));
    this.ro.observe(this.host);
    this.scene.resize(Math.min(this.host.clientWidth || width, width));
  }

  start() {
    this.listen();
    this.connectControls().then(() => { this.root.dataset.controls = "ready"; })
      .catch((e) => console.warn("ikteach: the panel's controls are not connected", e));
    this.onFrames();
    this.scene.setTarget(this.st.cur);
    this.writeStatus();
    const self = this;
    this.root.__ikteach = {
      view: this.scene, get solver() { return self.solver; }, link: this.link, model: this.model, st: this.st,
      targetScreen: () => this.targetScreen(), moveTo: (t) => this.moveTo(t), settings: () => this.settings(),
    };
    this.fitWidth();
  }

  dispose() {
    if (this.raf) cancelAnimationFrame(this.raf);
    clearTimeout(this.text.timer);
    this.link.dispose();
    if (this.ro) this.ro.disconnect();
    window.removeEventListener("scroll", this.onScroll, { capture: true });
    this.unwatch();
    this.scene.dispose();
  }
}

function render({ model, el }) {
  const v = new ReachView(model, el);
  v.start();
  return () => v.dispose();
}

export default { render };
