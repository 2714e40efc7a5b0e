"""Figures for the notebooks: convergence curves, step and damping sweeps, joint-angle trajectories.

Every function takes the data (``IKResult`` records, arrays, a ``Motion``) and returns the
``Figure`` it drew on; each figure has a title, axis labels with units and a legend, in the
lecture-hall style of :mod:`ikteach.viz.style` (at most 7.2 in wide at 100 dpi, no text under
10 pt, distinct colours). Pass ``ax=`` to draw into an axes of your own (the sweeps take a pair of
axes).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError
from ..ik.result import IKResult
from ..model.skeleton import Motion, Skeleton
from .draw import length_unit, new_figure
from .style import FIGURE_WIDTH, LABEL, LEGEND, PALETTE, TICK, TITLE

__all__ = ["plot_error_curves", "plot_step_sweep", "plot_damping_sweep", "plot_joint_trajectories"]


def _unit_of(results: Any, unit: str | None) -> str:
    if unit is not None:
        return unit
    for r in results:
        ch = getattr(r, "chain", None)
        if ch is not None:
            return length_unit(ch.skeleton)
    return "length units"


def _errors(r: Any) -> NDArray[np.float64]:
    hist = getattr(r, "history", None)
    e = hist.error if hist is not None else r
    return np.asarray(e, dtype=float).reshape(-1)


def _positive(y: NDArray[np.float64]) -> NDArray[np.float64]:
    """Values for a log axis: zeros (exact hits) become the smallest double so they stay visible."""
    y = np.array(y, dtype=float)
    y[y <= 0] = np.finfo(float).tiny
    return y


def _axes(ax: Axes | None, figsize: tuple[float, float], pyplot: bool) -> Axes:
    if ax is not None:
        return ax
    return new_figure(figsize, pyplot=pyplot).add_subplot()


def _figure(ax: Axes) -> Figure:
    """The top-level figure of ``ax``, laid out tight."""
    fig = ax.get_figure(root=True)
    assert isinstance(fig, Figure)
    fig.tight_layout()
    return fig


def _finish(ax: Axes, ncol: int = 1, logy: bool = False) -> None:
    """The shared look: grid, tick labels and legend at the lecture-hall sizes."""
    ax.grid(True, which="major", alpha=0.3)
    ax.tick_params(labelsize=TICK)
    ax.legend(fontsize=LEGEND, ncol=ncol)


def plot_error_curves(results: Mapping[str, IKResult | ArrayLike] | Sequence[IKResult], *, tol: float | None = None,
                      unit: str | None = None, ax: Axes | None = None, title: str | None = None,
                      pyplot: bool = True) -> Figure:
    """``|e_k| = |t − x(θ_k)|`` against iteration ``k`` for several solves, on one log axis.

    ``results``: ``{label: IKResult or error array}``, or a list of ``IKResult`` (labelled by their
    method). ``tol``: draw the stopping tolerance (default: none). ``unit``: the length unit
    (default from the results' skeleton).
    """
    items = list(results.items()) if isinstance(results, Mapping) else [
        (getattr(r, "method", f"solve {i + 1}"), r) for i, r in enumerate(results)]
    ax = _axes(ax, (FIGURE_WIDTH, 4.2), pyplot)
    u = _unit_of([r for _, r in items], unit)
    for i, (label, r) in enumerate(items):
        e = _errors(r)
        extra = f" ({r.reason}, {r.iterations} it.)" if isinstance(r, IKResult) else ""
        ls = "-" if i < len(PALETTE) else "--"
        ax.semilogy(np.arange(len(e)), _positive(e), lw=1.8, ls=ls, color=PALETTE[i % len(PALETTE)],
                    label=f"{label}{extra}")
    if tol is not None:
        ax.axhline(tol, color="0.4", ls=":", lw=1.2, label=f"tol = {tol:.3g} {u}")
    ax.set_xlabel("iteration k", fontsize=LABEL)
    ax.set_ylabel(f"error |t − x(θ_k)| ({u})", fontsize=LABEL)
    ax.set_title(title or "Convergence: error against iteration", fontsize=TITLE)
    _finish(ax)
    return _figure(ax)


def _sweep_data(x: NDArray[np.float64], results: Sequence[Any] | None, iterations: ArrayLike | None,
                errors: ArrayLike | None, converged: ArrayLike | None, unit: str | None
                ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_], str]:
    """``(iterations, final errors, converged, unit)`` of a sweep, from results or arrays."""
    if results is not None:
        it = np.array([r.iterations for r in results], dtype=float)
        err = np.array([r.error for r in results], dtype=float)
        ok = np.array([r.success for r in results], dtype=bool)
        u = _unit_of(results, unit)
    else:
        if iterations is None or errors is None:
            raise ParameterError("give results=, or iterations= and errors=")
        it = np.asarray(iterations, dtype=float)
        err = np.asarray(errors, dtype=float)
        ok = np.ones(len(x), bool) if converged is None else np.asarray(converged, dtype=bool)
        u = unit or "length units"
    if not (len(x) == len(it) == len(err) == len(ok)):
        raise ParameterError("the sweep values and the results must have the same length")
    return it, err, ok, u


def _sweep(xs: ArrayLike, results: Sequence[Any] | None, iterations: ArrayLike | None,
           errors: ArrayLike | None, converged: ArrayLike | None, xlabel: str, title: str, unit: str | None,
           tol: float | None, axes: Sequence[Axes] | None, logx: bool, pyplot: bool,
           label: str) -> Figure:
    x = np.asarray(xs, dtype=float)
    it, err, ok, u = _sweep_data(x, results, iterations, errors, converged, unit)
    if axes is None:
        fig = new_figure((FIGURE_WIDTH, 5.6), pyplot=pyplot)
        a1, a2 = fig.subplots(2, 1, sharex=True)
    else:
        a1, a2 = axes
    a1.plot(x, it, color=PALETTE[0], lw=1.6, label=f"iterations ({label})")
    a1.plot(x[ok], it[ok], "o", color=PALETTE[0], ms=6, label="converged")
    if (~ok).any():
        a1.plot(x[~ok], it[~ok], "o", mfc="white", mec=PALETTE[3], mew=1.6, ms=7, label="not converged")
    a1.set_ylabel("iterations", fontsize=LABEL)
    a1.set_title(title, fontsize=TITLE)
    _finish(a1)
    a2.semilogy(x, _positive(err), "s-", color=PALETTE[1], ms=5, lw=1.6, label="final error")
    if tol is not None:
        a2.axhline(tol, color="0.4", ls=":", lw=1.2, label=f"tol = {tol:.3g} {u}")
    a2.set_ylabel(f"final error |t − x| ({u})", fontsize=LABEL)
    a2.set_xlabel(xlabel, fontsize=LABEL)
    _finish(a2)
    if logx:
        a2.set_xscale("log")
    return _figure(a1)


def plot_step_sweep(steps: ArrayLike, results: Sequence[IKResult] | None = None, *, iterations: ArrayLike | None = None,
                    errors: ArrayLike | None = None, converged: ArrayLike | None = None, tol: float | None = None,
                    unit: str | None = None, method: str | None = None, axes: Sequence[Axes] | None = None,
                    logx: bool = True, title: str | None = None, pyplot: bool = True) -> Figure:
    """Iterations to converge (top) and final error (bottom) against the step size ``step``.

    ``θ ← θ + step · Δθ``: ``step`` is dimensionless. Give one ``IKResult`` per step, or the arrays
    ``iterations=``, ``errors=`` (and ``converged=``). Unconverged solves are drawn hollow.
    """
    m = method or (getattr(results[0], "method", "") if results else "")
    return _sweep(steps, results, iterations, errors, converged, "step size (dimensionless)",
                  title or f"Step-size sweep{' (' + m + ')' if m else ''}", unit, tol, axes, logx, pyplot,
                  m or "per step")


def plot_damping_sweep(lams: ArrayLike, results: Sequence[IKResult] | None = None, *,
                       iterations: ArrayLike | None = None,
                       errors: ArrayLike | None = None, converged: ArrayLike | None = None,
                       tol: float | None = None, unit: str | None = None, method: str | None = None,
                       axes: Sequence[Axes] | None = None, logx: bool = True, title: str | None = None,
                       pyplot: bool = True) -> Figure:
    """Iterations to converge and final error against the damping ``λ`` of ``Jᵀ (J Jᵀ + λ² I)⁻¹ e``.

    ``λ`` is in length units. Same inputs as :func:`plot_step_sweep`.
    """
    m = method or (getattr(results[0], "method", "") if results else "")
    u = _unit_of(results, unit) if results is not None else (unit or "length units")
    return _sweep(lams, results, iterations, errors, converged, f"damping λ ({u})",
                  title or f"Damping sweep{' (' + m + ')' if m else ''}", unit, tol, axes, logx, pyplot,
                  m or "per λ")


def _trajectory_data(sk: Skeleton, data: Any) -> tuple[NDArray[np.float64], NDArray[np.float64], str,
                                                      list[int] | None, str]:
    """``(theta rows, x values, x label, default DOF or None, what the rows are)`` of ``data``."""
    if isinstance(data, Motion):
        th = np.asarray(data.frames, dtype=float)
        t = np.arange(len(th), dtype=float) * float(data.frame_time)
        return th, t, "time (s)", None, "clip"
    if hasattr(data, "history"):
        if data.history.poses is None:
            raise ParameterError("this result has no recorded poses: solve with record_poses=True")
        th = np.asarray(data.history.poses, dtype=float)
        dof = [int(k) for k in data.chain.dof]
        return th, np.arange(len(th), dtype=float), "iteration k", dof, f"solve ({data.method})"
    th = np.asarray(data, dtype=float)
    if th.ndim != 2 or th.shape[1] != sk.n_dof:
        raise ParameterError(f"expected (k, {sk.n_dof}) joint values, got {th.shape}")
    return th, np.arange(len(th), dtype=float), "index", None, "poses"


def _pick_dofs(sk: Skeleton, th: NDArray[np.float64], dofs: Sequence[tuple[str, str]] | Sequence[int] | None,
               default: list[int] | None, max_dofs: int) -> list[int]:
    """Indices into ``theta``: the ones asked for, else the ``max_dofs`` rotations that vary most."""
    if dofs is not None:
        return [int(d) if isinstance(d, (int, np.integer)) else sk.dof_index(*d) for d in dofs]
    rot = [int(k) for k in np.flatnonzero(sk.dof_is_rot)]
    cand = [k for k in (default if default is not None else rot) if sk.dof_is_rot[k]]
    spread = np.ptp(th[:, cand], axis=0) if len(th) else np.zeros(len(cand))
    order = np.argsort(-spread, kind="stable")[:max_dofs]
    return sorted(cand[int(i)] for i in order)


def plot_joint_trajectories(sk: Skeleton, data: IKResult | Motion | ArrayLike,
                            dofs: Sequence[tuple[str, str]] | Sequence[int] | None = None,
                            *, ax: Axes | None = None, max_dofs: int = 10, title: str | None = None,
                            pyplot: bool = True) -> Figure:
    """Joint angles (degrees) over the iterations of a solve or the frames of a clip.

    ``data``: an ``IKResult`` solved with ``record_poses=True`` (x axis: iteration), a ``Motion``
    (x axis: time in seconds), or an array ``(k, sk.n_dof)`` of ``theta`` (x axis: index).
    ``dofs``: ``(bone, dof)`` pairs or indices into ``theta``; by default the chain's DOF for a
    result, else the ``max_dofs`` that vary most. Translations are drawn in length units on the
    same axis only if asked for explicitly.
    """
    th, x, xlabel, default, kind = _trajectory_data(sk, data)
    idx = _pick_dofs(sk, th, dofs, default, max_dofs)
    ax = _axes(ax, (FIGURE_WIDTH, 4.2), pyplot)
    for i, k in enumerate(idx):
        b, d = sk.dof_names[k]
        y = np.degrees(th[:, k]) if sk.dof_is_rot[k] else th[:, k]
        ax.plot(x, y, lw=1.8, color=PALETTE[i % len(PALETTE)], label=f"{b}.{d}")
    ax.set_xlabel(xlabel, fontsize=LABEL)
    ax.set_ylabel("joint angle (degrees)", fontsize=LABEL)
    ax.set_title(title or f"Joint angles over the {kind}", fontsize=TITLE)
    _finish(ax, ncol=2 if len(idx) > 4 else 1)
    return _figure(ax)
