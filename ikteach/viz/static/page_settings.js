// The panel's settings as the page reads them from its controls, checked as the kernel checks
// them (ikteach/viz/reach_state.py, ReachState.check / check_target): the same ranges and the
// same one-line messages; a rejected value keeps the last good one.

import { fmtNumber } from "./page_readout.js";

export const PARAM_NAMES = { method: "method", step: "step", lam: "damping λ", tol: "tol", max_iter: "max iter" };

// `v` as the setting `key` takes it, or throws Error(message); `good` is the value kept, `size`
// the skeleton's size (length units), `methods` the rules this page can run.
export function checkParam(key, v, good, size, methods) {
  if (key === "method") {
    if (!methods.includes(v)) throw new Error(`unknown method '${v}'`);
    return String(v);
  }
  const f = typeof v === "number" ? v : (typeof v === "string" && v.trim() !== "" ? Number(v) : NaN);
  if (typeof v !== "number" && Number.isNaN(f)) throw new Error(`${PARAM_NAMES[key]} must be a number, got ${JSON.stringify(v)}`);
  if (!Number.isFinite(f)) throw new Error(`${PARAM_NAMES[key]} must be a finite number, got ${fmtNumber(f)}; keeping ${good}`);
  const [lo, hi, closed] = { step: [0, 10, false], lam: [0, 10 * size, true], tol: [0, 0.5 * size, false],
    max_iter: [1, 100000, true] }[key];
  if (!((closed ? lo <= f : lo < f) && f <= hi)) {
    const loS = closed ? `[${fmtNumber(lo)}` : `(${fmtNumber(lo)}`;
    throw new Error(`${PARAM_NAMES[key]} = ${fmtNumber(f)} is out of range ${loS}, ${fmtNumber(hi)}]; keeping ${fmtNumber(good)}`);
  }
  return key === "max_iter" ? Math.trunc(f) : f;
}

// `t` as three finite numbers inside the box `[lo…, hi…]`, or throws Error(message).
export function checkTarget(t, box) {
  if (!Array.isArray(t) && !(t && typeof t.length === "number")) throw new Error("the target must be three numbers; keeping the last good pose");
  const a = Array.from(t, Number);
  if (a.length !== 3) throw new Error(`the target must be three numbers, got ${a.length}; keeping the last good pose`);
  if (!a.every(Number.isFinite)) {
    throw new Error(`the target must be finite numbers, got (${a.map(fmtNumber).join(", ")}); keeping the last good pose`);
  }
  for (let k = 0; k < 3; k++) {
    if (a[k] < box[k] - 1e-12 || a[k] > box[k + 3] + 1e-12) {
      throw new Error(`target ${"xyz"[k]} = ${fmtNumber(a[k])} is outside the slider range ` +
                      `[${fmtNumber(box[k])}, ${fmtNumber(box[k + 3])}]; keeping the last good pose`);
    }
  }
  return a;
}
