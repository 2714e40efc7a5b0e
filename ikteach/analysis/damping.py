"""A damping sweep: the tracking error against the jitter, for several damping factors ``λ``.

Buss 2004, §5: with damped least squares, small ``λ`` (length units) tracks closely but jitters
near singularities, large ``λ`` is smooth but lags. :func:`damping_sweep` runs
:func:`ikteach.track` once per ``λ`` and reports both.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..model.skeleton import Pose, Skeleton
from .tracking import TrackResult, track

Array = NDArray[np.float64]


@dataclass(frozen=True)
class DampingSweep:
    """``lams`` (length units) with the mean tracking error (length units) and the jitter
    (radians per frame²) of :func:`track` at each ``λ``."""

    lams: Array
    mean_error: Array
    jitter: Array
    max_dtheta: Array


def damping_sweep(sk: Skeleton, pose: Pose | ArrayLike, chain: Chain, targets: ArrayLike, lams: Iterable[float], *,
                  method: str | Callable[..., Array] = "dls", iterations: int = 1,
                  **solve_kw: object) -> DampingSweep:
    """Run :func:`track` along ``targets`` once per damping ``λ`` (Buss 2004, §5: error versus
    jitter)."""
    lam_arr = np.asarray(list(lams), dtype=float)
    me, ji, md = [], [], []
    run: Callable[..., TrackResult] = track  # solve_kw go to solve unchanged (it checks them)
    for lam in lam_arr:
        tr = run(sk, pose, chain, targets, method=method, iterations=iterations, lam=float(lam), **solve_kw)
        me.append(tr.mean_error)
        ji.append(tr.jitter)
        md.append(tr.max_dtheta)
    return DampingSweep(lam_arr, np.array(me), np.array(ji), np.array(md))
