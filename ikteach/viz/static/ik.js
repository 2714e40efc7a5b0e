// ik.js: the course's IK solver in the page (a plain ES module: no DOM, no dependency; it runs in
// the browser and under Node). It is `ikteach.solve` written again in JavaScript, so that the
// reach view solves on every animation frame without a kernel; tests/test_ik_js.py pins it to the
// Python reference (same reason, same iteration count, the pose to 1e-9 rad).
//
// Read it beside the Python, section by section (same names, same order):
//   model/rotation.py      axisRotation
//   kinematics/fk.py       jointRotation, localRotation, translations, forwardKinematics
//   kinematics/kernel.py   chainFrames, pointRows   (FK of the chain's effectors, J's rows)
//   kinematics/chain.py    treePath, makeChain
//   ik/rules.py            transpose, pinv, lstsq, numpy_pinv, normal, dls, dls_svd, sdls, lm, lm_chan,
//                          pinv_nullspace (Δθ = rule(J, e, params)); svd (one-sided Jacobi)
//   ik/ccd.py              ccdSweep
//   ik/fabrik.py           turnAngle, fabrikTree, forwardReach, backwardReach, fabrikRecover, fabrikIteration
//   ik/step.py             jacobianStep, ccdStep, fabrikStep (sizing, clamps, limits, line search)
//   ik/stopping.py         StopRule: atStart, afterStep, stuck
//   ik/trace.py            Trace
//   ik/problem.py, solve.py  problem, iterate, solve
//
// The model is the JSON of `ikteach.page_model(chain, pose)` (docs/design.md, "the page's side").
// Conventions (docs/conventions.md): column vectors, matrices as arrays of rows, Euler angles in
// matrix order M_i = R(o_0, θ_o0) R(o_1, θ_o1) …, W_i = W_p C_i M_i C_i⁻¹. Lengths in skeleton
// units, angles in radians.

export const MODEL_FORMAT = "ikteach.page_model";
export const MODEL_VERSION = 1;

/** Every input problem is thrown as an IKError with a one-line message (ParameterError,
 * TargetError, PoseError, ChainError in Python). `kind` says which. */
export class IKError extends Error {
  constructor(kind, message) {
    super(String(message).split("\n")[0]);
    this.name = "IKError";
    this.kind = kind;
  }
}

const fail = (kind, message) => { throw new IKError(kind, message); };
const isNum = (v) => typeof v === "number";
const fmt = (v) => (Array.isArray(v) ? `[${v.map(fmt).join(", ")}]` : typeof v === "string" ? `'${v}'` : String(v));

// ---- model/rotation.py ----------------------------------------------------------------------------

const I3 = () => [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
// W_p and start_p of the root. Not frozen: V8 keeps frozen arrays in another elements kind, and
// the kernel's loops that read them and the bones' own arrays alike ran at half speed (a 12-DOF
// solve took 0.09 ms instead of 0.05 ms under Node). Nothing writes to them.
const IDENTITY = I3();
const ORIGIN = [0, 0, 0];

/** R(axis, angle): the right-handed rotation about coordinate axis 0/1/2 = x/y/z (axis_rotation). */
export function axisRotation(axis, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  const R = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  const i = (axis + 1) % 3, j = (axis + 2) % 3;
  R[axis][axis] = 1;
  R[i][i] = c; R[j][j] = c;
  R[i][j] = -s; R[j][i] = s;
  return R;
}

/** A @ B for 3×3 matrices (arrays of rows), each entry summed over k = 0, 1, 2 in that order. */
export function matmul3(A, B) {
  const C = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  }
  return C;
}

/** start + W t, summed as the kernel does: ((p_0 + W_00 t_0) + W_01 t_1) + W_02 t_2. */
function affine(p, W, t) {
  return [p[0] + W[0][0] * t[0] + W[0][1] * t[1] + W[0][2] * t[2],
    p[1] + W[1][0] * t[0] + W[1][1] * t[1] + W[1][2] * t[2],
    p[2] + W[2][0] * t[0] + W[2][1] * t[1] + W[2][2] * t[2]];
}

/** G ← G R(axis, θ): only the two other columns change (kernel.py, _run), e.g. for x
 * g_y ← c g_y + s g_z, g_z ← c g_z − s g_y. The same numbers as matmul3(G, axisRotation(axis, θ)). */
function turnColumns(G, axis, angle) {
  const cs = Math.cos(angle), sn = Math.sin(angle);
  const i = (axis + 1) % 3, j = (axis + 2) % 3;
  for (const row of G) {
    const gi = row[i], gj = row[j];
    row[i] = gi * cs + gj * sn;
    row[j] = gj * cs - gi * sn;
  }
}

const column = (G, k) => [G[0][k], G[1][k], G[2][k]];
const isIdentity = (C) => C.every((row, i) => row.every((v, j) => v === (i === j ? 1 : 0)));

// ---- the model: checked once, kept with its derived tables ------------------------------------------

const PREPARED = new WeakMap();

function checkMatrices(what, list, n) {
  if (!Array.isArray(list) || list.length !== n) fail("model", `model.bones.${what} must hold ${n} entries`);
  for (const M of list) {
    if (!Array.isArray(M) || M.length !== 3 || !M.every((r) => Array.isArray(r) && r.length === 3
      && r.every((v) => isNum(v) && Number.isFinite(v)))) {
      fail("model", `model.bones.${what}: every entry must be a 3×3 matrix of finite numbers`);
    }
  }
}

function checkVectors(what, list, n) {
  if (!Array.isArray(list) || list.length !== n || !list.every((v) => Array.isArray(v) && v.length === 3
    && v.every((x) => isNum(x) && Number.isFinite(x)))) {
    fail("model", `model.bones.${what} must hold ${n} points of three finite numbers`);
  }
}

function checkBones(bones) {
  if (!bones || !Array.isArray(bones.names) || bones.names.length === 0) fail("model", "model.bones.names is missing");
  const n = bones.names.length;
  if (!Array.isArray(bones.parent) || bones.parent.length !== n
    || !bones.parent.every((p, i) => Number.isInteger(p) && p >= -1 && p < i && (p >= 0 || i === 0))) {
    fail("model", "model.bones.parent must give each bone's parent index (parents first, -1 for the root only)");
  }
  checkVectors("offset", bones.offset, n);
  checkVectors("vector", bones.vector, n);
  checkMatrices("C", bones.C, n);
  checkMatrices("Cinv", bones.Cinv, n);
}

function checkDofs(dof, nBones) {
  if (!dof || !Array.isArray(dof.names)) fail("model", "model.dof.names is missing");
  const n = dof.names.length;
  for (const key of ["rot_idx", "rot_axes", "trans_idx", "trans_axes"]) {
    const v = dof[key];
    if (!Array.isArray(v) || v.length !== nBones || !v.every((a) => Array.isArray(a) && a.every(Number.isInteger))) {
      fail("model", `model.dof.${key} must hold one list of integers per bone`);
    }
  }
  const bad = (idx, axes) => idx.some((k, j) => k < 0 || k >= n || axes[j] < 0 || axes[j] > 2) || idx.length !== axes.length;
  for (let b = 0; b < nBones; b++) {
    if (bad(dof.rot_idx[b], dof.rot_axes[b]) || bad(dof.trans_idx[b], dof.trans_axes[b])) {
      fail("model", `model.dof: bone ${b} has a DOF index or axis out of range`);
    }
  }
  for (const key of ["lower", "upper"]) {
    if (!Array.isArray(dof[key]) || dof[key].length !== n || !dof[key].every((v) => v === null || isNum(v))) {
      fail("model", `model.dof.${key} must hold ${n} numbers (null: no limit)`);
    }
  }
}

/** The limits as numbers: JSON has no infinity, so the model writes null for "no limit". */
const limitsOf = (list, inf) => list.map((v) => (v === null ? inf : v));

/** The model checked, with the tables every solve uses (cached per model object). A model that does
 * not parse throws an IKError of kind "model". */
export function prepare(model) {
  if (model === null || typeof model !== "object") fail("model", "the model must be the object of ikteach.page_model");
  const cached = PREPARED.get(model);
  if (cached) return cached;
  if (model.format !== MODEL_FORMAT || model.version !== MODEL_VERSION) {
    fail("model", `the model is not an ${MODEL_FORMAT} of version ${MODEL_VERSION} (format ${fmt(model.format)}, version ${fmt(model.version)})`);
  }
  checkBones(model.bones);
  const nBones = model.bones.names.length;
  checkDofs(model.dof, nBones);
  const nDof = model.dof.names.length;
  const theta = checkTheta(model.theta, nDof, "model.theta");
  const bones = model.bones;
  const isRot = new Array(nDof).fill(false);
  const dofBone = new Array(nDof).fill(-1);
  for (let b = 0; b < nBones; b++) {
    for (const k of model.dof.rot_idx[b]) { isRot[k] = true; dofBone[k] = b; }
    for (const k of model.dof.trans_idx[b]) dofBone[k] = b;
  }
  const children = bones.names.map(() => []);
  bones.parent.forEach((p, i) => { if (p >= 0) children[p].push(i); });
  const prep = {
    model, nBones, nDof, theta, isRot, dofBone, children,
    names: bones.names, index: new Map(bones.names.map((n, i) => [n, i])),
    parent: bones.parent, offset: bones.offset, vector: bones.vector, C: bones.C, Cinv: bones.Cinv,
    plainC: bones.C.map(isIdentity),
    rotIdx: model.dof.rot_idx, rotAxes: model.dof.rot_axes, transIdx: model.dof.trans_idx,
    transAxes: model.dof.trans_axes,
    lower: limitsOf(model.dof.lower, -Infinity), upper: limitsOf(model.dof.upper, Infinity),
    chains: new Map(), byChain: new WeakMap(),
  };
  PREPARED.set(model, prep);
  return prep;
}

function checkTheta(theta, nDof, what) {
  if (!Array.isArray(theta) && !(theta instanceof Float64Array)) fail("pose", `${what} must be a list of ${nDof} numbers`);
  if (theta.length !== nDof) fail("pose", `${what} must hold ${nDof} numbers, got ${theta.length}`);
  for (const v of theta) {
    if (!isNum(v) || !Number.isFinite(v)) fail("pose", `${what} must be finite numbers (no NaN or inf), got ${fmt(v)}`);
  }
  return Array.from(theta);
}

// ---- kinematics/fk.py: every bone -----------------------------------------------------------------

/** M_i = R(o_0, θ_o0) · R(o_1, θ_o1) · … for bone i (the identity without rotational DOF). */
export function jointRotation(prep, i, theta) {
  const axes = prep.rotAxes[i], idx = prep.rotIdx[i];
  if (axes.length === 0) return I3();
  let M = axisRotation(axes[0], theta[idx[0]]);
  for (let j = 1; j < axes.length; j++) M = matmul3(M, axisRotation(axes[j], theta[idx[j]]));
  return M;
}

/** L_i = C_i M_i C_i⁻¹: bone i's rotation relative to its parent. */
export function localRotation(prep, i, theta) {
  return matmul3(matmul3(prep.C[i], jointRotation(prep, i, theta)), prep.Cinv[i]);
}

/** t_i + τ_i of bone i: its offset plus its translation DOF. */
export function translation(prep, i, theta) {
  const t = prep.offset[i].slice();
  const axes = prep.transAxes[i], idx = prep.transIdx[i];
  for (let j = 0; j < axes.length; j++) t[axes[j]] += theta[idx[j]];
  return t;
}

/** World rotation and start/end point of every bone at `theta` (fk.py, forward_kinematics):
 *   W_i = W_p C_i M_i C_i⁻¹,   start_i = start_p + W_p (t_i + τ_i),   end_i = start_i + W_i v_i. */
export function forwardKinematics(model, theta) {
  const prep = prepare(model);
  const th = theta === undefined ? prep.theta : checkTheta(theta, prep.nDof, "theta");
  const W = [], start = [], end = [];
  for (let i = 0; i < prep.nBones; i++) {  // topological order: the parent is done before its children
    const p = prep.parent[i];
    const Wp = p >= 0 ? W[p] : I3();
    const startP = p >= 0 ? start[p] : [0, 0, 0];
    W.push(matmul3(Wp, localRotation(prep, i, th)));                  // W_i = W_p C_i M_i C_i⁻¹
    start.push(affine(startP, Wp, translation(prep, i, th)));         // start_i = start_p + W_p (t_i + τ_i)
    end.push(affine(start[i], W[i], prep.vector[i]));                 // end_i = start_i + W_i v_i
  }
  return { rotation: W, start, end };
}

/** The points the skeleton view draws (reach_state.py, joint_points): the root's start, then every
 * bone's end; bone i is the segment from point parent(i) + 1 (0 for the root) to point i + 1. */
export function jointPoints(model, theta) {
  const fk = forwardKinematics(model, theta);
  return [fk.start[0], ...fk.end];
}

// ---- kinematics/chain.py --------------------------------------------------------------------------

function ancestors(prep, i) {
  const out = [];
  for (let b = i; b >= 0; b = prep.parent[b]) out.push(b);
  return out;
}

function boneIndex(prep, name) {
  const i = prep.index.get(name);
  if (i === undefined) fail("chain", `no bone ${fmt(name)} in this skeleton`);
  return i;
}

/** Bones on the tree path from `end` up to `start` (indices, end first; tree_path). */
export function treePath(prep, start, end) {
  const upEnd = ancestors(prep, end), upStart = ancestors(prep, start);
  const common = upEnd.find((b) => upStart.includes(b));
  return [...upEnd.slice(0, upEnd.indexOf(common) + 1), ...upStart.slice(0, upStart.indexOf(common)).reverse()];
}

/** |end of `end` − first pivot| ≤ the offsets from the first movable pivot down to `end` plus its own
 * bone vector (chain.py, _reach). */
function reachOf(prep, end, movable) {
  const anc = ancestors(prep, end);
  const onPath = anc.filter((b) => movable.has(b));
  const top = onPath.length ? onPath[onPath.length - 1] : end;
  const norm = (v) => Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  let sum = 0;
  for (const b of anc.slice(0, anc.indexOf(top))) sum += norm(prep.offset[b]);
  return sum + norm(prep.vector[end]);
}

/** The chain from `start` to `end` (bone names; `end` one name or a list) as page_model writes it:
 * every rotation of the path bones, and with root_translation the root's translations (Chain). */
export function makeChain(model, start, end, { root_translation = false } = {}) {
  const prep = prepare(model);
  const ends = (Array.isArray(end) ? end : [end]).map((e) => boneIndex(prep, e));
  if (ends.length === 0) fail("chain", "a chain needs at least one end bone");
  const s = start === null || start === undefined ? 0 : boneIndex(prep, start);
  const bones = [];
  for (const e of ends) for (const b of treePath(prep, s, e)) if (!bones.includes(b)) bones.push(b);
  const chosen = new Set();
  for (const b of bones) for (const k of prep.rotIdx[b]) chosen.add(k);
  if (root_translation) for (const k of prep.transIdx[0]) chosen.add(k);
  const dof = [...chosen].sort((a, b) => a - b);
  if (dof.length === 0) fail("chain", `the chain ${prep.names[s]} → ${ends.map((e) => prep.names[e]).join(", ")} has no DOF to move`);
  const moving = new Set(dof.map((k) => prep.dofBone[k]));
  const onPath = ancestors(prep, ends[0]).filter((b) => moving.has(b));
  const reach = Math.max(...ends.map((e) => reachOf(prep, e, new Set(bones))));
  return {
    start: prep.names[s], ends: ends.map((e) => prep.names[e]), pinned: [],
    effectors: ends.map((e) => prep.names[e]), dof, root_translation: Boolean(root_translation), reach,
    first_pivot: prep.names[onPath.length ? onPath[onPath.length - 1] : ends[0]],
  };
}

function checkChain(prep, chain) {
  if (!chain || !Array.isArray(chain.dof) || !Array.isArray(chain.effectors) || !Array.isArray(chain.ends)) {
    fail("model", "the chain must give dof, ends and effectors (as page_model writes it)");
  }
  if (chain.dof.length === 0 || !chain.dof.every((k) => Number.isInteger(k) && k >= 0 && k < prep.nDof)) {
    fail("chain", "chain.dof must be indices into theta");
  }
  if (!isNum(chain.reach) || !(chain.reach >= 0)) fail("model", "chain.reach must be a number >= 0");
  const effectors = chain.effectors.map((n) => boneIndex(prep, n));
  boneIndex(prep, chain.first_pivot);
  if (chain.ends.length === 0 || chain.ends.length > effectors.length) fail("chain", "chain.ends must be the first effectors");
  return effectors;
}

/** The pose-independent tables of a chain (kernel.py, _compile): the bones to visit (the effectors
 * and their ancestors, parents first), which effectors each moves, the column of each chain DOF. */
function program(prep, chain) {
  const mine = prep.byChain.get(chain);
  if (mine) return mine;
  const key = JSON.stringify([chain.dof, chain.effectors, chain.ends]);
  const cached = prep.chains.get(key);
  if (cached) { prep.byChain.set(chain, cached); return cached; }
  const effectors = checkChain(prep, chain);
  const need = new Set();
  for (const e of effectors) for (const b of ancestors(prep, e)) need.add(b);
  const visit = [...need].sort((a, b) => a - b);
  const col = new Map(chain.dof.map((k, c) => [k, c]));
  const drives = [];   // drives[b][l]: bone b is an ancestor of effector l (or l itself)
  for (const b of visit) drives[b] = new Uint8Array(effectors.length);
  effectors.forEach((e, l) => { for (const b of ancestors(prep, e)) drives[b][l] = 1; });
  const fixed = visit.filter((b) => prep.rotIdx[b].every((k) => !col.has(k)));  // no chain DOF turns them
  const dofs = (idx, axes) => idx.map((k, j) => [k, axes[j], col.has(k) ? col.get(k) : -1]);  // [θ index, axis, column]
  const rot = [], trans = [];
  for (const b of visit) { rot[b] = dofs(prep.rotIdx[b], prep.rotAxes[b]); trans[b] = dofs(prep.transIdx[b], prep.transAxes[b]); }
  const prog = { chain, effectors, visit, col, drives, fixed, rot, trans, n: chain.dof.length, m: 3 * effectors.length };
  prep.chains.set(key, prog);
  prep.byChain.set(chain, prog);
  return prog;
}

// ---- kinematics/kernel.py: the chain's effectors and Jacobian -----------------------------------------

/** The local rotations C_i M_i C_i⁻¹ of the bones no chain DOF turns, at the base pose `th` (the
 * kernel computes them once per solve; the identity for a bone without rotations). */
function fixedRotations(prep, prog, th) {
  const out = new Map();
  for (const b of prog.fixed) out.set(b, prep.rotIdx[b].length ? localRotation(prep, b, th) : null);
  return out;
}

/** For the full pose `th`: the effector points `xs`, the rotation axes [(column, bone, a_k, pivot)],
 * the translation axes [(column, bone, W_p e_k)] and every visited bone's start P (kernel.py, frames):
 *   start_i = start_p + W_p (t_i + τ_i);   G = W_p C_i, a_k = G e_axis, G ← G R(axis, θ_k);   W_i = G C_i⁻¹
 * (jacobian.py, world_axes: each axis is the column of G just before its own rotation). */
export function chainFrames(prep, prog, th, fixed, jac = true) {
  const W = new Array(prep.nBones), P = new Array(prep.nBones), axes = [], taxes = [];
  for (const b of prog.visit) {
    const p = prep.parent[b];
    const Wp = p >= 0 ? W[p] : IDENTITY;
    const t = prep.offset[b].slice();                          // t_i + τ_i
    for (const [k, axis, c] of prog.trans[b]) {
      t[axis] += th[k];
      if (jac && c >= 0) taxes.push([c, b, column(Wp, axis)]);  // W_p e_k
    }
    const pivot = affine(p >= 0 ? P[p] : ORIGIN, Wp, t);       // start_i = start_p + W_p (t_i + τ_i)
    P[b] = pivot;
    if (fixed.has(b)) {
      const L = fixed.get(b);
      W[b] = L === null ? Wp : matmul3(Wp, L);                 // W_i = W_p (C_i M_i C_i⁻¹)
      continue;
    }
    const G = prep.plainC[b] ? [Wp[0].slice(), Wp[1].slice(), Wp[2].slice()] : matmul3(Wp, prep.C[b]);
    for (const [k, axis, c] of prog.rot[b]) {
      if (jac && c >= 0) axes.push([c, b, column(G, axis), pivot]);  // a_k = G e_axis
      turnColumns(G, axis, th[k]);                             // G ← G R(axis, θ_k)
    }
    W[b] = prep.plainC[b] ? G : matmul3(G, prep.Cinv[b]);      // W_i = G C_i⁻¹
  }
  const xs = prog.effectors.map((e) => affine(P[e], W[e], prep.vector[e]));  // x_l = start_e + W_e v_e
  return { xs, axes, taxes, P };
}

/** x (3·n_eff numbers) and the rows of J (kernel.py, point_rows): column k of effector l is
 *   a_k × (x_l − p_i)   (a rotation DOF of bone i that moves l),   W_p e_k   (a translation DOF),
 * and zero when bone i is not an ancestor of the effector (jacobian.py, jacobian). */
export function pointRows(prep, prog, th, fixed, jac = true) {
  const { xs, axes, taxes } = chainFrames(prep, prog, th, fixed, jac);
  const x = [];
  for (const xl of xs) x.push(xl[0], xl[1], xl[2]);
  if (!jac) return { x, J: null };
  const J = [];
  for (let r = 0; r < prog.m; r++) J.push(new Array(prog.n).fill(0));
  for (let l = 0; l < xs.length; l++) {
    const xl = xs[l], J0 = J[3 * l], J1 = J[3 * l + 1], J2 = J[3 * l + 2];
    for (const [c, b, u, p] of axes) {
      if (!prog.drives[b][l]) continue;
      const r0 = xl[0] - p[0], r1 = xl[1] - p[1], r2 = xl[2] - p[2];   // lever arm x − p_i
      J0[c] = u[1] * r2 - u[2] * r1;                                     // a × r
      J1[c] = u[2] * r0 - u[0] * r2;
      J2[c] = u[0] * r1 - u[1] * r0;
    }
    for (const [c, b, u] of taxes) {
      if (prog.drives[b][l]) { J0[c] = u[0]; J1[c] = u[1]; J2[c] = u[2]; }
    }
  }
  return { x, J };
}

/** The analytic Jacobian of the model's chain (or `chain`) at the full pose `theta`: m × n rows. */
export function jacobian(model, theta, chain) {
  const prep = prepare(model);
  const th = theta === undefined ? prep.theta : checkTheta(theta, prep.nDof, "theta");
  const prog = program(prep, chain || model.chain);
  return pointRows(prep, prog, th, fixedRotations(prep, prog, th)).J;
}

// ---- small linear algebra ---------------------------------------------------------------------------

const dot = (a, b) => { let s = 0; for (let i = 0; i < a.length; i++) s += a[i] * b[i]; return s; };
const matVec = (A, v) => A.map((row) => dot(row, v));                     // A v
const matTVec = (A, v) => {                                               // Aᵀ v
  const out = new Array(A[0].length).fill(0);
  A.forEach((row, i) => { for (let j = 0; j < row.length; j++) out[j] += row[j] * v[i]; });
  return out;
};
const gram = (J) => J.map((a) => J.map((b) => dot(a, b)));              // J Jᵀ
const hypot = (v) => Math.hypot(...v);
const maxAbs = (v) => v.reduce((m, x) => Math.max(m, Math.abs(x)), 0);

/** Thin SVD J = U Σ Vᵀ by one-sided (Hestenes) Jacobi rotations: columns of U (m-vectors), σ in
 * decreasing order, columns of V (n-vectors); k = min(m, n) triples. Plane rotations orthogonalise
 * the columns of the tall one of J and Jᵀ until every pair is orthogonal to rounding (Demmel &
 * Veselić 1992: small σ come out to high relative accuracy). Signs and the order within a repeated
 * σ are free, as in LAPACK; pinv, dls_svd, lstsq and sdls do not depend on them. */
export function svd(J) {
  const m = J.length, n = J[0].length;
  const wide = m <= n;
  const L = wide ? n : m, k = wide ? m : n;
  const A = [];                                     // k columns of length L: Jᵀ's columns (J's rows) or J's
  for (let c = 0; c < k; c++) A.push(wide ? J[c].slice() : J.map((row) => row[c]));
  const R = Array.from({ length: k }, (_, i) => Array.from({ length: k }, (_, j) => (i === j ? 1 : 0)));
  for (let sweep = 0; sweep < 80; sweep++) {
    let rotated = false;
    for (let p = 0; p < k - 1; p++) {
      for (let q = p + 1; q < k; q++) {
        const a = dot(A[p], A[p]), b = dot(A[q], A[q]), g = dot(A[p], A[q]);
        if (g === 0 || Math.abs(g) <= Number.EPSILON * Math.sqrt(a * b)) continue;
        rotated = true;
        const zeta = (b - a) / (2 * g);
        const t = Math.sign(zeta || 1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
        const c = 1 / Math.sqrt(1 + t * t), s = c * t;
        for (const X of [A, R]) {
          const xp = X[p], xq = X[q];
          for (let i = 0; i < xp.length; i++) {
            const u = xp[i], v = xq[i];
            xp[i] = c * u - s * v;
            xq[i] = s * u + c * v;
          }
        }
      }
    }
    if (!rotated) break;
  }
  const sigma = A.map((a) => Math.sqrt(dot(a, a)));
  const order = sigma.map((_, i) => i).sort((i, j) => sigma[j] - sigma[i]);
  const unit = (a, s) => a.map((v) => (s > 0 ? v / s : 0));
  const s = order.map((i) => sigma[i]);
  const long = order.map((i) => unit(A[i], sigma[i]));   // the L-vectors
  const short = order.map((i) => R[i]);                  // the k-vectors (columns of the rotation)
  return wide ? { U: short, s, V: long } : { U: long, s, V: short };
}

/** y = A⁻¹ e for a symmetric 3×3 A (its upper triangle) by Cholesky A = L Lᵀ (rules.py,
 * cholesky_solve3); null when A is not (numerically) positive definite. */
export function choleskySolve3(a00, a01, a02, a11, a12, a22, e0, e1, e2) {
  if (!(a00 > 0)) return null;
  const l00 = Math.sqrt(a00);
  const l10 = a01 / l00, l20 = a02 / l00;
  const s11 = a11 - l10 * l10;
  if (!(s11 > 1e-14 * a11)) return null;
  const l11 = Math.sqrt(s11);
  const l21 = (a12 - l20 * l10) / l11;
  const s22 = a22 - l20 * l20 - l21 * l21;
  if (!(s22 > 1e-14 * a22)) return null;
  const l22 = Math.sqrt(s22);
  const y0 = e0 / l00;                  // L y' = e
  const y1 = (e1 - l10 * y0) / l11;
  const y2 = (e2 - l20 * y0 - l21 * y1) / l22;
  const z2 = y2 / l22;                  // Lᵀ y = y'
  const z1 = (y1 - l21 * z2) / l11;
  return [(y0 - l10 * z1 - l20 * z2) / l00, z1, z2];
}

/** A⁻¹ e by Gaussian elimination with partial pivoting (LAPACK's gesv); throws Singular when a
 * pivot is exactly zero (numpy.linalg.solve raises LinAlgError there). */
function luSolve(A0, e0) {
  const n = A0.length, A = A0.map((r) => r.slice()), e = e0.slice();
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(A[r][c]) > Math.abs(A[p][c])) p = r;
    if (A[p][c] === 0 || !Number.isFinite(A[p][c])) throw new Singular("Singular matrix");
    [A[c], A[p]] = [A[p], A[c]];
    [e[c], e[p]] = [e[p], e[c]];
    for (let r = c + 1; r < n; r++) {
      const f = A[r][c] / A[c][c];
      for (let j = c; j < n; j++) A[r][j] -= f * A[c][j];
      e[r] -= f * e[c];
    }
  }
  for (let r = n - 1; r >= 0; r--) {
    let s = e[r];
    for (let j = r + 1; j < n; j++) s -= A[r][j] * e[j];
    e[r] = s / A[r][r];
  }
  return e;
}

/** A rule's formula does not exist at this J (rules.py, SingularJacobianError): the solve stops as `singular`. */
export class Singular extends Error {}

/** y = (J Jᵀ + d I)⁻¹ e (rules.py, solve_damped): Cholesky for one effector, else elimination. */
function solveDamped(J, e, d) {
  const A = gram(J);
  if (d) A.forEach((row, i) => { row[i] += d; });
  if (A.length === 3) {
    const y = choleskySolve3(A[0][0], A[0][1], A[0][2], A[1][1], A[1][2], A[2][2], e[0], e[1], e[2]);
    if (y !== null) return y;
  }
  return luSolve(A, e);
}

/** Δθ = Jᵀ (J Jᵀ + d I)⁻¹ e for one effector (rules.py, damped_step3: |J_r|² as hypot², the
 * products summed left to right); null when the matrix is not positive definite. */
export function dampedStep3(J, e, d) {
  const [J0, J1, J2] = J;
  const y = choleskySolve3(Math.hypot(...J0) ** 2 + d, dot(J0, J1), dot(J0, J2),
    Math.hypot(...J1) ** 2 + d, dot(J1, J2), Math.hypot(...J2) ** 2 + d, e[0], e[1], e[2]);
  if (y === null) return null;
  const [y0, y1, y2] = y;
  return J0.map((a, j) => a * y0 + J1[j] * y1 + J2[j] * y2);
}

/** Σ_i w_i (u_iᵀ e) v_i over the singular triples, for the weights w(σ). */
function svdApply(f, e, weight) {
  const out = new Array(f.V.length ? f.V[0].length : 0).fill(0);
  f.s.forEach((s, i) => {
    const w = weight(s) * dot(f.U[i], e);
    if (w !== 0) f.V[i].forEach((v, j) => { out[j] += w * v; });
  });
  return out;
}

// ---- ik/rules.py: Δθ = rule(J, e, params) -------------------------------------------------------------

/** Jacobian transpose with Buss's step length (Buss 2004, eq. 6): Δθ = α Jᵀ e,
 * α = ⟨e, J Jᵀ e⟩ / ⟨J Jᵀ e, J Jᵀ e⟩; Δθ = 0 when J Jᵀ e = 0. */
export function transpose(J, e) {
  const g = matTVec(J, e);
  const JJe = matVec(J, g);
  const den = dot(JJe, JJe);
  if (den <= 0) return new Array(g.length).fill(0);
  const alpha = dot(e, JJe) / den;
  return g.map((v) => alpha * v);
}

/** Pseudoinverse Δθ = J⁺ e = V Σ⁺ Uᵀ e; Σ⁺ inverts σ_i > tol (absolute, default 1e-6) and zeroes the
 * rest (Buss 2004, eq. 8). */
export function pinv(J, e, { tol = 1e-6 } = {}) {
  return svdApply(svd(J), e, (s) => (s > tol ? 1 / s : 0));
}

/** Minimum-norm least squares (scipy.linalg.lstsq, gelsd): σ_i ≤ ε σ_max count as zero. */
export function lstsq(J, e) {
  const f = svd(J);
  const cut = Number.EPSILON * (f.s[0] || 0);
  return svdApply(f, e, (s) => (s > cut ? 1 / s : 0));
}

/** numpy.linalg.pinv(J) @ e: the cut-off is relative, σ_i > 1e-15 σ_max. */
export function numpy_pinv(J, e) {
  const f = svd(J);
  const cut = 1e-15 * (f.s[0] || 0);
  return svdApply(f, e, (s) => (s > cut ? 1 / s : 0));
}

/** Right pseudoinverse from the normal equations: Δθ = Jᵀ (J Jᵀ)⁻¹ e; singular when cond(J Jᵀ) > 1e12. */
export function normal(J, e) {
  const A = gram(J);
  const f = A.every((r) => r.every(Number.isFinite)) ? svd(A) : null;
  const cond = f && f.s[f.s.length - 1] > 0 ? f.s[0] / f.s[f.s.length - 1] : Infinity;  // numpy.linalg.cond
  if (cond > 1e12) {
    const sJ = svd(J).s;
    const rank = sJ.filter((s) => s > sJ[0] * Math.max(J.length, J[0].length) * Number.EPSILON).length;
    throw new Singular(`J Jᵀ is singular (rank of J is ${rank} < ${J.length}): Jᵀ(JJᵀ)⁻¹ does not exist here; use 'pinv', 'lstsq' or 'dls'`);
  }
  return matTVec(J, luSolve(A, e));
}

/** Damped least squares (Wampler 1986; Buss 2004, eq. 10–11): Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e. */
export function dls(J, e, { lam = 0.1 } = {}) {
  return matTVec(J, solveDamped(J, e, lam * lam));
}

/** The SVD form of dls: Σ σ_i / (σ_i² + λ²) v_i u_iᵀ e (same numbers). */
export function dls_svd(J, e, { lam = 0.1 } = {}) {
  return svdApply(svd(J), e, (s) => s / (s * s + lam * lam));
}

function clampMaxAbs(w, d) {
  const m = maxAbs(w);
  return m <= d ? w : w.map((v) => v * (d / m));
}

/** Selectively damped least squares (Buss & Kim 2005, §3): per singular triple with σ_i > 0,
 *   α_i = u_iᵀ e,  N_i = Σ_ℓ |u_i,ℓ|,  M_i = σ_i⁻¹ Σ_j |v_ji| Σ_ℓ |J_ℓj|,  γ_i = γ_max min(1, N_i / M_i),
 *   φ_i = ClampMaxAbs(σ_i⁻¹ α_i v_i, γ_i),   Δθ = ClampMaxAbs(Σ_i φ_i, γ_max)
 * (ℓ over effectors: 3-blocks; ClampMaxAbs scales w so that its largest component is at most d). */
export function sdls(J, e, { gamma_max = Math.PI / 4 } = {}) {
  const m = J.length, n = J[0].length, k = m / 3;
  const f = svd(J);
  const norm3 = (a, b, c) => Math.sqrt(a * a + b * b + c * c);      // numpy.linalg.norm of a 3-block
  const block = (v, l) => norm3(v[3 * l], v[3 * l + 1], v[3 * l + 2]);
  const rho = new Array(n).fill(0);                                   // Σ_ℓ |J_ℓj|
  for (let j = 0; j < n; j++) for (let l = 0; l < k; l++) rho[j] += norm3(J[3 * l][j], J[3 * l + 1][j], J[3 * l + 2][j]);
  let out = new Array(n).fill(0);
  const smax = f.s.length ? f.s[0] : 0;
  f.s.forEach((si, i) => {
    if (si <= 1e-12 * Math.max(smax, 1)) return;
    const u = f.U[i], v = f.V[i];
    const alpha = dot(u, e);
    let N = 0;
    for (let l = 0; l < k; l++) N += block(u, l);
    const M = dot(v.map(Math.abs), rho) / si;
    const gamma = M > 0 ? gamma_max * Math.min(1, N / M) : gamma_max;
    const phi = clampMaxAbs(v.map((x) => (alpha / si) * x), gamma);
    out = out.map((x, j) => x + phi[j]);
  });
  return clampMaxAbs(out, gamma_max);
}

/** The d of lm_chan: μ E_k with E_k = ½ eᵀe (e2 = eᵀe; μ a pure number, `lam` its old name). */
export const lm_chan_damping = (e2, { mu = 1, lam = null } = {}) => (lam ?? mu) * (0.5 * e2);
/** The d of dls: λ². */
export const dls_damping = (e2, { lam = 0.1 } = {}) => lam * lam;
/** The d of lm (Sugihara): E_k + w̄ with E_k = ½ eᵀe. */
export const lm_sugihara_damping = (e2, { wbar = 1e-3 } = {}) => 0.5 * e2 + wbar;

/** Levenberg–Marquardt with Chan & Lawrence's error damping (1988): Δθ = Jᵀ (J Jᵀ + μ E_k I)⁻¹ e. */
export function lm_chan(J, e, params = {}) {
  return matTVec(J, solveDamped(J, e, lm_chan_damping(dot(e, e), params)));
}

/** Levenberg–Marquardt with Sugihara's damping (2011): Δθ = Jᵀ (J Jᵀ + (E_k + w̄) I)⁻¹ e. */
export function lm_sugihara(J, e, params = {}) {
  return matTVec(J, solveDamped(J, e, lm_sugihara_damping(dot(e, e), params)));
}

/** Pseudoinverse with a secondary goal in the null space (Buss 2004, eq. 9): J⁺ e + (I − J⁺ J) φ;
 * the page has no secondary goal (φ = 0), so it is J⁺ e. */
export function pinv_nullspace(J, e, { tol = 1e-6 } = {}) {
  return pinv(J, e, { tol });
}

/** Name → rule, with the damping d(eᵀe, params) of the rules of the form Jᵀ (J Jᵀ + d I)⁻¹ e (the
 * driver's one-effector fast path). Which names the page offers comes from the model (the Python
 * registry), not from here; `supports` says whether this file can run one. */
export const RULES = {
  transpose: { fn: transpose },
  pinv: { fn: pinv },
  lstsq: { fn: lstsq },
  numpy_pinv: { fn: numpy_pinv },
  normal: { fn: normal },
  dls: { fn: dls, damping: dls_damping },
  dls_svd: { fn: dls_svd },
  sdls: { fn: sdls },
  lm: { fn: lm_sugihara, damping: lm_sugihara_damping },
  lm_chan: { fn: lm_chan, damping: lm_chan_damping },
  pinv_nullspace: { fn: pinv_nullspace },
};

/** The methods that are a step of their own, not a Δθ rule (step.py, JACOBIAN_FREE). */
const JACOBIAN_FREE = ["ccd", "fabrik"];

/** Whether ik.js can run `method` (a Jacobian rule of RULES, "ccd" or "fabrik"). */
export const supports = (method) => JACOBIAN_FREE.includes(method) || Object.prototype.hasOwnProperty.call(RULES, method);

// ---- ik/ccd.py -----------------------------------------------------------------------------------------

export const CCD_NOISE = 1e-9;  // δ = 0 when |(num, den)| ≤ this × Σ |r_e| |r_t| (the axis along the lever arms)

/** δ = atan2(Σ a·(r_e × r_t), Σ r_e⊥·r_t⊥), r_e = x − p, r_t = t − p (⊥: the part perpendicular to a);
 * 0 when both sums are rounding noise (ccd.py, rotation_delta). */
export function rotationDelta(a, p, pairs) {
  let num = 0, den = 0, scale = 0;
  for (const [x, t] of pairs) {
    let re = [x[0] - p[0], x[1] - p[1], x[2] - p[2]];
    let rt = [t[0] - p[0], t[1] - p[1], t[2] - p[2]];
    scale += Math.hypot(...re) * Math.hypot(...rt);
    const ae = dot(re, a), at = dot(rt, a);
    re = re.map((v, i) => v - ae * a[i]);
    rt = rt.map((v, i) => v - at * a[i]);
    num += a[0] * (re[1] * rt[2] - re[2] * rt[1]) + a[1] * (re[2] * rt[0] - re[0] * rt[2]) + a[2] * (re[0] * rt[1] - re[1] * rt[0]);
    den += dot(re, rt);
  }
  if (Math.hypot(num, den) <= CCD_NOISE * scale) return 0;
  return Math.atan2(num, den);
}

/** The mean error (t − x)·a along the axis a (0 when the DOF moves no effector). */
export function translationDelta(a, pairs) {
  if (!pairs.length) return 0;
  let s = 0;
  for (const [x, t] of pairs) s += (t[0] - x[0]) * a[0] + (t[1] - x[1]) * a[1] + (t[2] - x[2]) * a[2];
  return s / pairs.length;
}

/** One CCD sweep (Wang & Chen 1991; Buss 2004, §6): each DOF from the end of the chain to its start
 * is set to the angle that brings the effectors it moves closest to their targets (clipped into its
 * limits with `limits`). */
function ccdSweep(P, q0) {
  const q = q0.slice();
  for (let c = P.prog.n - 1; c >= 0; c--) {
    const { xs, axes, taxes, P: pivots } = P.frames(q);
    const rot = axes.find((ax) => ax[0] === c), tr = taxes.find((ax) => ax[0] === c);
    if (!rot && !tr) continue;   // a bone on the path that moves no effector (start on another branch)
    const b = rot ? rot[1] : tr[1], a = rot ? rot[2] : tr[2];
    const drives = P.prog.drives[b];
    const pairs = xs.map((x, l) => [x, P.target[l]]).filter((_, l) => drives[l]);
    q[c] += rot ? rotationDelta(a, pivots[b], pairs) : translationDelta(a, pairs);
    if (P.limits) q[c] = Math.min(Math.max(q[c], P.lo[c]), P.hi[c]);
  }
  return q;
}

// ---- ik/fabrik.py --------------------------------------------------------------------------------------

// FABRIK (Aristidou & Lasenby 2011), fabrik.py line by line: nodes are the pivots of the bones with a
// chain DOF (parents first) and then the effector points; a node's parent is the pivot of the nearest
// DOF bone above it; L_n = |p_n − p_parent| is measured once at the start pose. One iteration: forward
// reaching (effectors onto their targets, each pivot at the mean over its children of
// p'_c + L_c (p_n − p'_c)/|p_n − p'_c|), backward reaching (a base back where it is, a translating root
// base stays at p'_n; every other node at L_n from its parent's new place towards p'_n), then each DOF,
// bone after bone from the root (translations first, then rotations in matrix order), set so that the
// nodes below the bone come closest to their reached places (clipped into its limits with `limits`).

const norm3 = (d0, d1, d2) => Math.sqrt(d0 * d0 + d1 * d1 + d2 * d2);
const distance3 = (a, b) => norm3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);

/** δ = atan2(Σ a·(r_x × r_t), Σ r_x⊥·r_t⊥), r_x = x − p, r_t = t − p: the turn about the unit axis a
 * through p that minimises Σ |x − t|²; 0 when both sums are rounding noise (fabrik.py, turn_angle). */
export function turnAngle(a, p, pairs) {
  const [a0, a1, a2] = a;
  let num = 0, den = 0, size = 0;
  for (const [x, t] of pairs) {
    const r0 = x[0] - p[0], r1 = x[1] - p[1], r2 = x[2] - p[2];
    const s0 = t[0] - p[0], s1 = t[1] - p[1], s2 = t[2] - p[2];
    num += a0 * (r1 * s2 - r2 * s1) + a1 * (r2 * s0 - r0 * s2) + a2 * (r0 * s1 - r1 * s0);
    den += (r0 * s0 + r1 * s1 + r2 * s2) - (a0 * r0 + a1 * r1 + a2 * r2) * (a0 * s0 + a1 * s1 + a2 * s2);
    size += norm3(r0, r1, r2) * norm3(s0, s1, s2);
  }
  if (Math.hypot(num, den) <= CCD_NOISE * size) return 0;
  return Math.atan2(num, den);
}

/** The joints FABRIK moves (fabrik.py, fabrik_tree): per node its bone (−1: an effector point), its
 * effector (−1: a pivot), parent node (−1: a base), length L_n, children, the nodes below it, whether a
 * base may move, and its bone's chain columns [column, is a rotation] in the order they are recovered. */
function fabrikTree(P) {
  const { prep, prog } = P;
  const fr = P.frames(P.q0);
  const moving = new Map();
  const add = (b, entry) => { if (!moving.has(b)) moving.set(b, []); moving.get(b).push(entry); };
  for (const [c, b] of fr.taxes) add(b, [c, false]);
  for (const [c, b] of fr.axes) add(b, [c, true]);
  const above = (b) => { while (b >= 0 && !moving.has(b)) b = prep.parent[b]; return b; };
  const owner = prog.effectors.map((e) => above(e));            // each effector point's parent bone
  const pivots = new Set();
  for (let b of owner) while (b >= 0) { pivots.add(b); b = above(prep.parent[b]); }
  const bones = [...pivots].sort((x, y) => x - y);
  const nodeOf = new Map(bones.map((b, n) => [b, n]));
  const effs = owner.map((b, l) => [b, l]).filter(([b]) => b >= 0).map(([, l]) => l);
  const parent = bones.map((b) => { const u = above(prep.parent[b]); return u >= 0 ? nodeOf.get(u) : -1; });
  const free = bones.map((b, n) => parent[n] < 0 && moving.get(b).some(([, rot]) => !rot));
  for (const l of effs) parent.push(nodeOf.get(owner[l]));
  const where = [...bones.map((b) => fr.P[b]), ...effs.map((l) => fr.xs[l])];
  const length = parent.map((p, n) => (p < 0 ? 0 : distance3(where[p], where[n])));
  const children = parent.map((_, n) => parent.map((p, c) => [p, c]).filter(([p]) => p === n).map(([, c]) => c));
  const below = parent.map(() => []);
  for (let k = 0; k < parent.length; k++) for (let n = parent[k]; n >= 0; n = parent[n]) below[n].push(k);
  return {
    bone: [...bones, ...effs.map(() => -1)], effector: [...bones.map(() => -1), ...effs], parent, length,
    children, below, free: [...free, ...effs.map(() => false)], dofs: [...bones.map((b) => moving.get(b)), ...effs.map(() => [])],
  };
}

const fabrikPositions = (tree, fr) => tree.bone.map((b, n) => (b >= 0 ? fr.P[b] : fr.xs[tree.effector[n]]));

/** The point at distance L from a towards b (along `fallback` when b = a). */
function toward(a, b, L, fallback) {
  let d0 = b[0] - a[0], d1 = b[1] - a[1], d2 = b[2] - a[2];
  const r = norm3(d0, d1, d2);
  if (r > 0) { d0 /= r; d1 /= r; d2 /= r; } else [d0, d1, d2] = fallback;
  return [a[0] + L * d0, a[1] + L * d1, a[2] + L * d2];
}

/** (b − a) / |b − a|, or zero when b = a. */
function unit3(a, b) {
  const d0 = b[0] - a[0], d1 = b[1] - a[1], d2 = b[2] - a[2];
  const r = norm3(d0, d1, d2);
  return r > 0 ? [d0 / r, d1 / r, d2 / r] : [0, 0, 0];
}

/** Forward reaching, nodes last to first (fabrik.py, forward_reach). */
function forwardReach(tree, p, target) {
  const out = p.slice();
  for (let n = tree.parent.length - 1; n >= 0; n--) {
    if (tree.effector[n] >= 0) { out[n] = target[tree.effector[n]].slice(); continue; }
    let sx = 0, sy = 0, sz = 0;
    for (const c of tree.children[n]) {
      const x = toward(out[c], p[n], tree.length[c], unit3(p[c], p[n]));
      sx += x[0]; sy += x[1]; sz += x[2];
    }
    const k = tree.children[n].length;
    out[n] = [sx / k, sy / k, sz / k];
  }
  return out;
}

/** Backward reaching, nodes first to last (fabrik.py, backward_reach). */
function backwardReach(tree, p, fwd) {
  const out = p.slice();
  tree.parent.forEach((par, n) => {
    if (par < 0) out[n] = tree.free[n] ? fwd[n] : p[n];
    else out[n] = toward(out[par], fwd[n], tree.length[n], unit3(p[par], p[n]));
  });
  return out;
}

/** Rotation recovery (fabrik.py, recover): each DOF set to bring the nodes below its bone (its own
 * pivot, for a translation) closest to their reached places. */
function fabrikRecover(P, tree, q, fr, reached) {
  let stale = false;   // whether q changed since `fr` was computed
  tree.dofs.forEach((cols, n) => {
    for (const [c, rot] of cols) {
      if (stale) fr = P.frames(q);
      const now = fabrikPositions(tree, fr);
      if (rot) {
        const a = fr.axes.find((ax) => ax[0] === c)[2];
        q[c] += turnAngle(a, fr.P[tree.bone[n]], tree.below[n].map((k) => [now[k], reached[k]]));
      } else {
        const a = fr.taxes.find((ax) => ax[0] === c)[2], x = now[n], t = reached[n];
        q[c] += (t[0] - x[0]) * a[0] + (t[1] - x[1]) * a[1] + (t[2] - x[2]) * a[2];
      }
      if (P.limits) q[c] = Math.min(Math.max(q[c], P.lo[c]), P.hi[c]);
      stale = true;
    }
  });
  return q;
}

/** One FABRIK iteration from q (fabrik.py, fabrik_iteration): forward, backward, recovery. */
function fabrikIteration(P, tree, q0) {
  const q = q0.slice();
  const fr = P.frames(q);
  const p = fabrikPositions(tree, fr);
  return fabrikRecover(P, tree, q, fr, backwardReach(tree, p, forwardReach(tree, p, P.target)));
}

// ---- ik/linesearch.py ------------------------------------------------------------------------------

/** Backtracking (Armijo) line search (Nocedal & Wright 2006, Alg. 3.1): the first of s0, shrink·s0, …
 * with f(s) ≤ f0 + c s slope; gives up below min_step. */
export function backtracking(f, f0, slope, s0, { shrink = 0.5, c = 1e-4, min_step = 1e-8 } = {}) {
  let s = s0;
  for (;;) {
    const fs = f(s);
    if (Number.isFinite(fs) && fs <= f0 + c * s * slope) return { s, f: fs, accepted: true };
    if (s * shrink < min_step) return { s, f: fs, accepted: false };
    s *= shrink;
  }
}

// ---- ik/step.py ----------------------------------------------------------------------------------------

/** The step cannot be taken: `reason` (null: no step lowers the error; the stop rule says why). */
class Halt extends Error {
  constructor(reason, message) { super(message); this.reason = reason; }
}

const clip = (q, lo, hi) => q.map((v, i) => Math.min(Math.max(v, lo[i]), hi[i]));
const dist = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

/** One CCD sweep per iteration: (q_new, |q_new − q|, 1). */
function ccdStep(P) {
  return { name: "ccd", needsJacobian: false, step(q) { const qn = ccdSweep(P, q); return [qn, dist(qn, q), 1]; } };
}

/** One FABRIK iteration per iteration (fabrik.py, FABRIKStep; the tree is built once): (q_new, |q_new − q|, 1). */
function fabrikStep(P) {
  const tree = fabrikTree(P);
  return { name: "fabrik", needsJacobian: false, step(q) { const qn = fabrikIteration(P, tree, q); return [qn, dist(qn, q), 1]; } };
}

/** θ ← clip(θ + s Δθ) with Δθ = rule(J, e, params) (step.py, JacobianStep):
 *   e ← e · min(1, D_max / |e|),   s = step · min(1, clamp_angle / max_k |step Δθ_k|),
 * or s from the line search; the damped rules of one effector on the 3×3 fast path. */
function jacobianStep(P, method, o) {
  const rule = RULES[method];
  const damping = P.prog.effectors.length === 1 ? rule.damping : undefined;
  const plain = o.clamp_angle === null && !o.line_search && !P.limits;
  const delta = (J, e) => {
    try {
      const out = rule.fn(J, e, o.params);
      if (out.length !== P.prog.n) fail("parameter", `the solver returned Δθ of ${out.length} numbers; expected ${P.prog.n}`);
      return out;
    } catch (exc) {
      if (exc instanceof Singular) throw new Halt("singular", exc.message);
      throw exc;
    }
  };
  const errorAfter = (q, dq, s) => {   // |t − x(clip(θ + s Δθ))|
    let qn = q.map((v, i) => v + s * dq[i]);
    if (P.limits) qn = clip(qn, P.lo, P.hi);
    const x = P.points(qn);
    return Math.hypot(...P.t.map((v, i) => v - x[i]));
  };
  const backtrack = (q, e, err, J, dq, s) => {   // slope g = −eᵀ J Δθ / |e|
    const slope = -dot(e, J.map((row) => dot(row, dq))) / err;
    if (!(slope < 0)) throw new Halt(null, "Δθ is not a descent direction for |e| (slope ≥ 0)");
    const ls = backtracking((s_) => errorAfter(q, dq, s_), err, slope, s, o.armijo);
    if (!ls.accepted) throw new Halt(null, `no step ≥ ${o.armijo.min_step} decreases the error enough (Armijo condition)`);
    return ls.s;
  };
  const sized = (q, e, err, J, dq) => {
    if (!Number.isFinite(hypot(dq))) throw new Halt("numerical", "the solver returned NaN or inf");
    let s = o.step;
    if (o.clamp_angle !== null && s * maxAbs(dq) > o.clamp_angle) s *= o.clamp_angle / (s * maxAbs(dq));
    if (o.line_search) s = backtrack(q, e, err, J, dq, s);
    const qn = q.map((v, i) => v + s * dq[i]);
    if (P.limits) { const qc = clip(qn, P.lo, P.hi); return [qc, dist(qc, q), s]; }
    return [qn, Math.abs(s) * hypot(dq), s];
  };
  const step = (q, e, err, J) => {
    const ce = o.clamp_error;
    const eRule = ce === null || err <= ce ? e : e.map((v) => v * (ce / err));
    let dq = null;
    if (damping) dq = dampedStep3(J, eRule, damping(eRule[0] * eRule[0] + eRule[1] * eRule[1] + eRule[2] * eRule[2], o.params));
    if (dq === null) dq = delta(J, eRule);
    if (!plain) return sized(q, e, err, J, dq);
    const size = hypot(dq);                              // θ ← θ + step · Δθ
    if (!Number.isFinite(size)) throw new Halt("numerical", "the solver returned NaN or inf");
    const s = o.step;
    return [s === 1 ? q.map((v, i) => v + dq[i]) : q.map((v, i) => v + s * dq[i]), Math.abs(s) * size, s];
  };
  return { name: method + (o.line_search ? " + backtracking" : ""), needsJacobian: true, step };
}

// ---- ik/stopping.py --------------------------------------------------------------------------------

export const LIMIT_EPS = 1e-12;                 // radians (or length units): "at its limit"
export const BEST_REL = 1e-9, BEST_ABS = 1e-15; // a new best must beat the old one by this much
export const STILL_CAP = 1e6;                   // the stall test's scale 1 + |θ| is capped here
export const BEYOND_REL = 1e-9;                 // beyond reach: gap > 10⁻⁹ · reach

/** Whether some DOF of q is within 10⁻¹² of its lower or upper limit. */
export const atLimit = (q, lo, hi) => q.some((v, i) => v <= lo[i] + LIMIT_EPS || v >= hi[i] - LIMIT_EPS);
const held = (q, bounds) => bounds !== null && atLimit(q, bounds[0], bounds[1]);
/** Whether err is a new best: err < best (1 − 10⁻⁹) − 10⁻¹⁵. */
export const improves = (err, best) => err < best * (1 - BEST_REL) - BEST_ABS;

/** Why a solve that stopped moving (or improving) ended where it did. */
export function stuck(beyond, isHeld, err, err0) {
  if (beyond) return "unreachable";
  if (isHeld) return "limits";
  return err > err0 ? "diverged" : "stalled";
}

/** The stop settings (StopRule): tol (length units), max_iter, stall_tol (radians), patience
 * (iterations without a new best; null: never), window and progress_tol (the slow test). */
export class StopRule {
  constructor({ tol, max_iter, stall_tol, patience, window, progress_tol }) {
    Object.assign(this, { tol, max_iter, stall_tol, patience, window, progress_tol });
  }

  /** Before the first step: converged, the time-out when max_iter = 0, or null. */
  atStart(err, beyond) {
    if (err < this.tol) return "converged";
    if (this.max_iter <= 0) return beyond ? "unreachable" : "max_iter";
    return null;
  }

  /** The reason to stop after step `it` (from 1), or null (stopping.py, after_step):
   * slow: |e_{k−window}| − |e_k| ≤ progress_tol |e_k|;  still: |Δθ| ≤ stall_tol min(10⁶, 1 + |θ|). */
  afterStep(err, it, errAgo, gap, beyond, sinceBest, moved, q, bounds, err0) {
    if (!Number.isFinite(err)) return "numerical";
    if (err < this.tol) return "converged";
    const slow = errAgo - err <= this.progress_tol * err;
    if (beyond && (err - gap < this.tol || slow)) return "unreachable";
    if (slow && held(q, bounds)) return "limits";
    const still = moved <= this.stall_tol * STILL_CAP && moved <= this.stall_tol * (1 + hypot(q));
    if (still || (this.patience !== null && sinceBest >= this.patience)) return stuck(beyond, held(q, bounds), err, err0);
    if (it >= this.max_iter) return beyond ? "unreachable" : "max_iter";
    return null;
  }
}

export const REASONS = {
  converged: "the end point is within tol of the target",
  max_iter: "stopped after max_iter iterations without reaching tol",
  stalled: "the pose stopped changing before reaching tol (a local minimum or too small a step)",
  diverged: "the error grew and did not come back down (the step is too large for this method?)",
  unreachable: "the target is beyond the chain's reach; the pose found is the closest one",
  limits: "the joint limits hold the chain away from the target",
  singular: "the solver's formula does not exist at this Jacobian",
  numerical: "the solver returned a non-finite Δθ; the last finite pose is returned",
};

// ---- ik/trace.py -------------------------------------------------------------------------------------

/** The record a running solve writes: |e_k| of every finite iteration, |Δθ_k|, |e_{k−window}| for the
 * slow test, the best pose seen (and with record_poses every pose). */
class Trace {
  constructor(q0, err0, window, record) {
    this.window = window;
    this.errorAgo = Infinity;
    this.errors = [err0];
    this.moved = [];
    this.poses = record ? [q0] : null;
    this.bestQ = q0; this.bestErr = err0; this.sinceBest = 0;
  }

  record(q, err, moved) {
    this.moved.push(moved);
    if (!Number.isFinite(err)) return;
    this.errors.push(err);
    const k = this.errors.length - 1;
    if (k >= this.window) this.errorAgo = this.errors[k - this.window];
    if (this.poses) this.poses.push(q);
    if (improves(err, this.bestErr)) { this.bestQ = q; this.bestErr = err; this.sinceBest = 0; } else this.sinceBest += 1;
  }

  convergedAt(q, err) { this.bestQ = q; this.bestErr = err; }   // a converged solve returns its last pose
}

// ---- ik/problem.py: the checked problem ------------------------------------------------------------------

function finitePoint(v) {
  return Array.isArray(v) && v.length === 3 && v.every((x) => isNum(x));
}

/** The target(s) as n_eff points (check_target): one point [x, y, z] for one effector (or for the
 * ends of a chain with pinned bones, whose start positions complete it), else one per effector. */
function checkTarget(target, nEff, nEnd, pinnedAt) {
  let t;
  if (finitePoint(target)) t = [target];
  else if (Array.isArray(target) && target.length > 0 && target.every(finitePoint)) t = target;
  else fail("target", `target must be numbers (x, y, z), got ${fmt(target)}`);
  if (t.length === nEnd && nEnd !== nEff) t = [...t, ...pinnedAt()];
  if (t.length !== nEff) fail("target", `target must have shape (${nEff}, 3) for ${nEff} effector(s); got (${t.length}, 3)`);
  if (!t.every((p) => p.every(Number.isFinite))) fail("target", `target must be finite (no NaN or inf), got ${fmt(target)}`);
  return t.map((p) => p.slice());
}

const positive = (name, v) => {
  if (!(isNum(v) && Number.isFinite(v) && v > 0)) fail("parameter", `${name} must be a positive finite number, got ${fmt(v)}`);
  return v;
};
const count = (name, v, nullable = false) => {
  if (nullable && v === null) return v;
  if (!(Number.isInteger(v) && v >= 0)) fail("parameter", `${name} must be ${nullable ? "None or " : ""}a non-negative integer, got ${fmt(v)}`);
  return v;
};
const optional = (name, v) => {
  if (v === null || v === undefined) return null;
  return positive(name, v);
};
const atLeastZero = (name, v) => {
  if (!(isNum(v) && v >= 0)) fail("parameter", `${name} must be a number >= 0, got ${fmt(v)}`);
  return v;
};

/** The options with the defaults and checks of ikteach.solve (keyword names as in Python). */
export function checkOptions(options = {}) {
  const o = { method: "dls", step: 1.0, tol: 1e-3, max_iter: 200, lam: null, clamp_error: null, clamp_angle: null,
    limits: false, record_poses: false, stall_tol: 1e-12, patience: 20, window: 10, progress_tol: 1e-4,
    line_search: false, armijo: 1e-4, shrink: 0.5, min_step: 1e-8, ...options };
  if (typeof o.method !== "string" || !supports(o.method)) {
    fail("parameter", `unknown method ${fmt(o.method)}; choose one of ${[...Object.keys(RULES), ...JACOBIAN_FREE].join(", ")}`);
  }
  positive("step", o.step);
  const params = {};
  for (const k of ["gamma_max", "wbar", "mu"]) if (o[k] !== undefined) params[k] = o[k];
  if (o.pinv_tol !== undefined) params.tol = o.pinv_tol;
  if (o.lam !== null && o.lam !== undefined) {
    if (!(isNum(o.lam) && Number.isFinite(o.lam) && o.lam >= 0)) fail("parameter", `lam must be a finite number >= 0, got ${fmt(o.lam)}`);
    params.lam = o.lam;
  }
  if (![false, null, true, "backtracking"].includes(o.line_search)) {
    fail("parameter", `line_search must be False, True or 'backtracking', got ${fmt(o.line_search)}`);
  }
  if (o.line_search && JACOBIAN_FREE.includes(o.method)) {
    fail("parameter", `line_search needs a Jacobian method (Δθ along which to search), not '${o.method}'`);
  }
  if (!(0 < o.shrink && o.shrink < 1 && 0 < o.armijo && o.armijo < 1 && o.min_step > 0)) {
    fail("parameter", `need 0 < shrink < 1, 0 < armijo < 1, min_step > 0; got ${o.shrink}, ${o.armijo}, ${o.min_step}`);
  }
  positive("tol", o.tol);
  const stop = new StopRule({ tol: o.tol, max_iter: count("max_iter", o.max_iter), stall_tol: atLeastZero("stall_tol", o.stall_tol),
    patience: count("patience", o.patience, true), window: count("window", o.window),
    progress_tol: atLeastZero("progress_tol", o.progress_tol) });
  // (`o` is a copy of the caller's options: completed in place, a second copy of its ~20 keys
  // cost a 12-DOF solve under Node about a tenth of its time)
  o.params = params;
  o.stop = stop;
  o.clamp_error = optional("clamp_error", o.clamp_error);
  o.clamp_angle = optional("clamp_angle", o.clamp_angle);
  o.limits = Boolean(o.limits);
  o.line_search = Boolean(o.line_search);
  o.armijo = { c: o.armijo, shrink: o.shrink, min_step: o.min_step };
  return o;
}

/** A checked problem (ik_problem): the full start pose, its chain DOF q0 (clipped into the limits
 * with `limits`), the targets t, gap = |t_0 − p_0| − reach (−∞ when the root translates), beyond. */
function problem(model, target, o) {
  const prep = prepare(model);
  const chain = o.chain || model.chain;
  const prog = program(prep, chain);
  const theta = o.pose === undefined || o.pose === null ? prep.theta.slice() : checkTheta(o.pose, prep.nDof, "the start pose");
  const fixed = fixedRotations(prep, prog, theta);
  const dofs = chain.dof;
  const lo = dofs.map((k) => prep.lower[k]), hi = dofs.map((k) => prep.upper[k]);
  const full = (q) => { const th = theta.slice(); for (let c = 0; c < dofs.length; c++) th[dofs[c]] = q[c]; return th; };
  let q0 = dofs.map((k) => theta[k]);
  if (o.limits) q0 = clip(q0, lo, hi);
  const P = { prep, prog, theta, fixed, lo, hi, limits: o.limits, full };
  P.frames = (q, jac = true) => chainFrames(prep, prog, full(q), fixed, jac);
  P.rows = (q, jac) => pointRows(prep, prog, full(q), fixed, jac);
  P.points = (q) => P.rows(q, false).x;
  const nEnd = chain.ends.length, nEff = prog.effectors.length;
  P.target = checkTarget(target, nEff, nEnd, () => {
    const x = P.points(q0);
    const out = [];
    for (let l = nEnd; l < nEff; l++) out.push(x.slice(3 * l, 3 * l + 3));
    return out;
  });
  P.t = P.target.flat();
  P.q0 = q0;
  if (chain.root_translation) P.gap = -Infinity;
  else {
    const pivot = chainFrames(prep, prog, theta, fixed, false).P[boneIndex(prep, chain.first_pivot)];
    P.gap = Math.hypot(P.target[0][0] - pivot[0], P.target[0][1] - pivot[1], P.target[0][2] - pivot[2]) - chain.reach;
  }
  P.beyond = P.gap > chain.reach * BEYOND_REL;
  return P;
}

// ---- ik/solve.py ---------------------------------------------------------------------------------------

/** The loop (solve.py, iterate): e = t − x(θ); θ ← step(θ, e, J(θ)) until a stop rule ends it. */
function iterate(P, mover, stop, record) {
  const bounds = P.limits ? [P.lo, P.hi] : null;
  const jac = mover.needsJacobian;
  let q = P.q0;
  let { x, J } = P.rows(q, jac);
  let e = P.t.map((v, i) => v - x[i]);
  let err = hypot(e);
  const trace = new Trace(q, err, stop.window, record);
  let it = 0;
  const err0 = err;
  let reason = stop.atStart(err, P.beyond);
  while (reason === null) {
    let moved;
    try {
      [q, moved] = mover.step(q, e, err, J);
    } catch (exc) {
      if (!(exc instanceof Halt)) throw exc;
      if (exc.reason !== null) return { reason: exc.reason, message: exc.message, it, trace };
      const why = stuck(P.beyond, held(q, bounds), err, err0);
      return { reason: why, message: why === "stalled" ? exc.message : "", it, trace };
    }
    it += 1;
    ({ x, J } = P.rows(q, jac));
    e = P.t.map((v, i) => v - x[i]);
    err = hypot(e);
    trace.record(q, err, moved);
    reason = stop.afterStep(err, it, trace.errorAgo, P.gap, P.beyond, trace.sinceBest, moved, q, bounds, err0);
  }
  if (reason === "numerical") return { reason, message: "the pose became non-finite", it, trace };
  if (reason === "converged") trace.convergedAt(q, err);
  return { reason, message: "", it, trace };
}

/** Solve IK in the page, as ikteach.solve does: move the chain's DOF so that its end point(s) reach
 * `target` ([x, y, z], or one point per effector).
 *
 * `model` is ikteach.page_model(chain, pose) (its chain and start pose are the defaults); `options`
 * has the keyword names of ikteach.solve: method ("dls"), step (1), tol (1e-3), max_iter (200), lam,
 * clamp_error, clamp_angle, limits (false), stall_tol, patience, window, progress_tol, line_search,
 * armijo, shrink, min_step, pinv_tol, gamma_max, wbar, record_poses; and pose (the full start theta)
 * and chain (a chain of makeChain) in place of the model's.
 *
 * Returns {theta (the full best pose), q (its chain DOF), points (jointPoints of theta), reason,
 * message, converged, iterations, error (|e| of theta), errors (|e| before each iteration, the
 * finite ones), moved (|Δθ| of each), poses (chain DOF per iteration with record_poses), method}.
 * Bad input throws an IKError with a one-line message. */
export function solve(model, target, options = {}) {
  const o = checkOptions(options);
  const P = problem(model, target, o);
  const mover = o.method === "ccd" ? ccdStep(P) : o.method === "fabrik" ? fabrikStep(P) : jacobianStep(P, o.method, o);
  const { reason, message, it, trace } = iterate(P, mover, o.stop, o.record_poses);
  const theta = P.full(trace.bestQ);   // the start pose with the chain DOF of the best pose found
  return {
    theta, q: trace.bestQ, points: jointPoints(model, theta), reason, message: message || REASONS[reason],
    converged: reason === "converged", iterations: it, error: trace.bestErr, errors: trace.errors,
    moved: trace.moved, poses: trace.poses, method: mover.name, target: P.target,
  };
}
