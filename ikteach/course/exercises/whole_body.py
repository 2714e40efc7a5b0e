"""Exercises of notebook 8 (whole body): the null-space step and the reach blend weights."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ...ik.rules import pinv_matrix
from ._check import Check, Hint, array, call, close, verdict

__all__ = ["check_nullspace_step", "check_blend_weights"]


def check_nullspace_step(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(J, e, phi) → Δθ = J⁺ e + (I − J⁺ J) φ`` (Buss 2004, eq. 9)."""

    def run() -> str:
        rng = np.random.default_rng(8)
        for m, n in [(3, 7), (6, 10)]:
            J, e, phi = rng.normal(size=(m, n)), rng.normal(size=m), rng.normal(size=n)
            got = array(call(fn, J.copy(), e.copy(), phi.copy()), (n,), f"Δθ, {n} joint changes")
            P = pinv_matrix(J)
            want = P @ e + phi - P @ (J @ phi)
            if close(got, want, rtol=1e-6):
                continue
            if close(got, P @ e + phi, rtol=1e-6):
                raise Hint("you added φ as it is: it also moves the end point. Project it first with (I − J⁺J) φ")
            if close(got, P @ e + P @ (J @ phi), rtol=1e-6):
                raise Hint("J⁺J φ is the part of φ that DOES move the end point; the null-space part is (I − J⁺J) φ")
            if close(got, P @ e, rtol=1e-6):
                raise Hint("φ has no effect in your step: add the projected secondary goal (I − J⁺J) φ")
            if np.linalg.norm(J @ got - e) > 1e-6 * max(1.0, float(np.linalg.norm(e))):
                raise Hint(f"J Δθ should equal e exactly (the secondary goal must not disturb the primary one); "
                           f"yours misses by {np.linalg.norm(J @ got - e):.3g}")
            raise Hint("your Δθ reaches the target but differs from J⁺e + (I − J⁺J)φ by "
                       f"{np.linalg.norm(got - want):.3g}")
        return "J⁺e + (I − J⁺J)φ for a 3×7 and a 6×10 Jacobian"

    return verdict("check_nullspace_step", run, quiet)


def check_blend_weights(fn: Callable[..., Any], quiet: bool = False) -> Check:
    """``fn(n_frames, start, stop, ramp) → w``: 0 outside ``(start, stop)``, rising over ``ramp``
    frames to 1, holding 1, falling back to 0 at ``stop``; smooth: the ramps start and end with
    zero slope, so the reach eases in and out (any monotone ramp with ``w[start] = 0``,
    ``w[start + ramp] = 1`` whose first and last steps are under half the mean step ``1/ramp``
    passes, e.g. ``3u² − 2u³`` as the library uses, or ``(1 − cos πu)/2``)."""

    def run() -> str:
        for n, a, b, r in [(100, 20, 80, 10), (60, 0, 60, 15), (50, 5, 30, 3)]:
            w = array(call(fn, n, a, b, r), (n,), f"{n} weights, one per frame")
            if np.any(w < -1e-12) or np.any(w > 1 + 1e-12):
                raise Hint("weights must stay between 0 (recorded motion) and 1 (full reach)")
            outside = np.r_[np.arange(0, a + 1), np.arange(b, n)]
            if np.any(np.abs(w[outside]) > 1e-12):
                raise Hint(f"w must be 0 up to and including frame start={a} and from frame stop={b} on "
                           "(outside the stretch the recorded motion is kept)")
            hold = np.arange(a + r, b - r + 1)
            if np.any(np.abs(w[hold] - 1) > 1e-12):
                raise Hint(f"w must be 1 from frame start+ramp={a + r} to stop−ramp={b - r} (the full reach)")
            if np.any(np.diff(w[a:a + r + 1]) < -1e-12) or np.any(np.diff(w[b - r:b + 1]) > 1e-12):
                raise Hint("the ramp in must rise and the ramp out must fall, without wobbles")
            if np.any(np.abs(np.diff(w)) > 0.999):
                raise Hint("w jumps from 0 to 1 in one frame: spread the change over ramp frames")
            steps = np.diff(np.r_[w, 0.0])          # w is 0 after the clip, too
            ends = np.abs(steps[[a, a + r - 1, b - r, b - 1]])
            if r >= 10 and np.any(ends > 0.5 / r):
                raise Hint("your ramp is not smooth: it starts and stops with a kink (a linear ramp's slope "
                           "jumps from 0 to 1/ramp). Ease in and out, e.g. u = (frame − start)/ramp, "
                           "w = 3u² − 2u³, whose slope is 0 at both ends")
        return "zero outside the stretch, one in the middle, smooth monotone ramps in and out"

    return verdict("check_blend_weights", run, quiet)
