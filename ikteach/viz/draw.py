"""Drawing skeletons in matplotlib 3D: draw once, then move the existing artists.

:class:`SkeletonArtist` creates a handful of ``Line3D`` artists (all bones in one line broken by
NaNs, the highlighted chain in another, BVH connectors, markers for the end point and the target,
and the overlays) and :meth:`SkeletonArtist.update` moves them with ``set_data_3d``; it never
clears the axes. The files' vertical axis is ``y``; the view is set with ``vertical_axis="y"`` so
data coordinates stay the files' coordinates and the labels are honest.

Overlays (docs/conventions.md, "The Jacobian of an end point"): the Jacobian columns
``∂e/∂θ_k = a_k × (e − p_i)`` drawn at their pivots ``p_i``, the manipulability ellipsoid
``{J θ̇ : |θ̇| ≤ 1}`` (semi-axes ``σ_i u_i`` from the SVD of ``J``, i.e. the eigen-decomposition of
``J Jᵀ``) centred at the end point, and the error vector ``t − e``.

Speed (measured by ``benchmarks/bench_slider.py``): the cost of a redraw is the 3D axes' panes,
grid and tick labels, so the lean mode (``lean=True``) turns the chrome off; use it for
interaction and animations.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, cast

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from numpy.typing import ArrayLike, NDArray

from ..errors import ParameterError
from ..kinematics.chain import Chain, tree_path
from ..kinematics.fk import FKResult, forward_kinematics
from ..model.skeleton import Motion, Pose, Skeleton, theta_of
from .style import DPI, LABEL, LEGEND, MIN_FONT, TICK, TITLE

#: what a figure accepts as the chain to highlight: a Chain, ``(start, end)`` bone names, bone names
ChainLike = Chain | tuple[str, str] | Sequence[str] | str | None

__all__ = ["SkeletonArtist", "chain_bones", "length_unit", "new_figure", "manipulability_ellipsoid"]

COLORS = {
    "bones": "#4d4d4d",
    "chain": "#d95f02",
    "connectors": "#9e9e9e",
    "pivots": "#d95f02",
    "end": "#c51b1b",
    "target": "#1b9e3a",
    "error": "#c51b1b",
    "jacobian": "#1f5fbf",
    "ellipsoid": "#7a3fb0",
    "ground": "#d0d0d0",
}


# -- small helpers ---------------------------------------------------------------------------------
def length_unit(sk: Skeleton) -> str:
    """The length unit to print on axes: ``"m"`` for the bundled humanoid, else the file's units."""
    src = str(sk.source or "")
    if src.replace("\\", "/").endswith("ikteach/data/humanoid.asf") or sk.meta.get("length_name") == "m":
        return "m" if sk.scale == 1.0 else f"{sk.scale:g} m"
    if sk.fmt == "code":
        return "units"
    return "file units" if sk.scale == 1.0 else f"file units × {sk.scale:g}"


def new_figure(figsize: tuple[float, float] = (6.4, 4.8), dpi: float = 100, pyplot: bool = True) -> Figure:
    """A figure: through pyplot (shown by notebooks, interactive with ipympl) or a bare Agg figure."""
    if pyplot:
        import matplotlib.pyplot as plt

        return plt.figure(figsize=figsize, dpi=dpi)
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def chain_bones(sk: Skeleton, start: str, end: str) -> list[str]:
    """Bones on the tree path from ``start`` to ``end`` (both included), ``start`` first."""
    return tree_path(sk, start, end)[::-1]


def _chain_info(sk: Skeleton, chain: ChainLike) -> tuple[list[str], str | None]:
    """``(bones, end bone)`` of a chain given as an ``ikteach.Chain``, ``(start, end)`` or names."""
    if chain is None:
        return [], None
    if isinstance(chain, str):
        return [chain], chain
    if isinstance(chain, Sequence) and len(chain) == 2 and all(isinstance(c, str) for c in chain):
        return chain_bones(sk, chain[0], chain[1]), chain[1]
    start, end = getattr(chain, "start", None), getattr(chain, "end", None)
    bones = getattr(chain, "bones", None)
    if isinstance(end, str):
        if bones is None and isinstance(start, str):
            bones = chain_bones(sk, start, end)
        return [str(b) for b in (bones or [end])], end
    if isinstance(chain, Sequence):
        names = [str(c) for c in chain]
        return names, names[-1] if names else None
    raise TypeError(f"cannot read a chain from {chain!r}")


def _chain_dof_bones(sk: Skeleton, chain: Any, n_cols: int) -> NDArray[np.intp]:
    """Bone index of every Jacobian column of ``chain`` (its pivot is that bone's start)."""
    for attr in ("dof", "dof_index", "dofs", "dof_indices", "theta_index"):
        idx = getattr(chain, attr, None)
        if idx is not None and not callable(idx):
            idx = np.asarray(idx, dtype=np.intp)
            if idx.shape == (n_cols,):
                return np.asarray(sk.dof_bone[idx], dtype=np.intp)
    names = getattr(chain, "dof_names", None)
    if names is not None and len(names) == n_cols:
        return np.array([sk.index(b) for b, _ in names], dtype=np.intp)
    if n_cols == sk.n_dof:
        return sk.dof_bone.copy()
    raise ValueError(f"cannot tell which bone each of the {n_cols} Jacobian columns belongs to; pass pivots=")


def _targets(target: ArrayLike | None) -> NDArray[np.float64] | None:
    """Target point(s) as ``(k, 3)`` (one row per effector), or ``None``."""
    if target is None:
        return None
    t = np.asarray(target, dtype=float)
    if t.shape == (3,):
        t = t[None]
    if t.ndim != 2 or t.shape[1] != 3:
        raise ValueError(f"a target is (x, y, z) or one such row per effector, got shape {t.shape}")
    return t.copy()


def _segments(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Points ``a0 b0 nan a1 b1 nan …`` for one NaN-broken line of segments ``a_i → b_i``."""
    n = len(a)
    pts = np.full((3 * n, 3), np.nan)
    pts[0::3] = a
    pts[1::3] = b
    return pts


def manipulability_ellipsoid(J: ArrayLike, n: int = 24) -> NDArray[np.float64]:
    """Wireframe of the ellipsoid ``{J θ̇ : |θ̇| ≤ 1}`` around the origin, as NaN-broken points.

    Its semi-axes are ``σ_i u_i`` (``J = U Σ Vᵀ``), the square roots of the eigenvalues of ``J Jᵀ``
    along its eigenvectors; volume ∝ ``sqrt(det(J Jᵀ))`` (Yoshikawa's manipulability).
    Three principal ellipses plus two tilted rings; returns ``(k, 3)``.
    """
    Jm = np.asarray(J, dtype=float)
    U, s, _ = np.linalg.svd(Jm, full_matrices=False)
    s3 = np.zeros(3)
    s3[: len(s)] = s[:3]
    U3 = np.eye(3)
    U3[:, : U.shape[1]] = U[:, :3]
    A = U3 * s3  # columns σ_i u_i
    t = np.linspace(0.0, 2.0 * np.pi, n + 1)
    c, si = np.cos(t), np.sin(t)
    rings = []
    for i, j in ((0, 1), (1, 2), (0, 2)):
        u = np.zeros((n + 1, 3))
        u[:, i], u[:, j] = c, si
        rings.append(u)
    for lat in (-0.6, 0.6):
        u = np.zeros((n + 1, 3))
        r = np.sqrt(1 - lat**2)
        u[:, 0], u[:, 1], u[:, 2] = r * c, r * si, lat
        rings.append(u)
    out = []
    for u in rings:
        out.append(u @ A.T)
        out.append(np.full((1, 3), np.nan))
    return np.concatenate(out)


# -- the artist -------------------------------------------------------------------------------------
class SkeletonArtist:
    """A skeleton drawn once in a 3D axes; :meth:`update` moves the same artists to a new pose.

    Parameters
    ----------
    sk, pose
        The skeleton and the pose to draw (a :class:`Pose` or ``theta``; default the rest pose).
    ax
        A 3D axes to draw in; by default a new figure (``figsize``, ``dpi``; through pyplot unless
        ``pyplot=False``).
    chain
        Bones to highlight: an ``ikteach.Chain``, ``(start, end)`` bone names, or a list of names.
        The end bone's end point ``e`` is marked.
    target
        A point ``t`` to mark (skeleton units).
    lean
        Axes chrome off (no panes, ticks, labels): the fast mode for interaction (``benchmarks/bench_slider.py``).
    names
        Write each bone's name at its midpoint.
    ground
        Draw a grid on the floor (the lowest point of the framed box, ``y`` up).
    bounds
        ``(lo, hi)`` corners for the camera; by default the pose (and target) with a margin. Pass the
        box of a whole clip (or of a slider range) so the camera stays still.
    elev, azim
        The view (degrees), looking at the skeleton's front by default.
    """

    def __init__(self, sk: Skeleton, pose: Pose | ArrayLike | None = None, *, ax: Axes | None = None,
                 chain: ChainLike = None, target: ArrayLike | None = None, lean: bool = False, names: bool = False,
                 ground: bool = True, bounds: tuple[ArrayLike, ArrayLike] | None = None,
                 elev: float = 12.0, azim: float = -60.0, title: str | None = None,
                 figsize: tuple[float, float] = (6.4, 4.8), dpi: float = DPI, pyplot: bool = True,
                 linewidth: float = 2.0) -> None:
        self.sk = sk
        self.lean = lean
        self.theta = theta_of(sk, pose)
        if ax is None:
            ax = new_figure(figsize, dpi, pyplot=pyplot).add_subplot(projection="3d")
        self.ax: Any = cast(Any, ax)  # a 3D axes (Axes3D: view_init, set_zlim, …)
        self.fig: Figure = ax.get_figure(root=True)  # type: ignore[assignment]  # never None here
        self.ax.view_init(elev=elev, azim=azim, vertical_axis="y")
        self.ax.computed_zorder = False
        self.target: NDArray[np.float64] | None = _targets(target)
        self._chain_bones, self.end_bone = _chain_info(sk, chain)
        self.chain = chain
        self._show_error = False
        self._jac: dict[str, Any] | None = None
        self._ell: dict[str, Any] | None = None
        self._texts: list[Any] = []
        self._text_bones: list[int] = []
        self.fk: FKResult = forward_kinematics(sk, self.theta)
        self._connector_idx = self._connectors()
        self.lines: dict[str, Any] = self._make_lines(ax, linewidth)
        self._ground = ground
        self._unit = length_unit(sk)
        self._bounds: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None
        self._decorate(title)
        self._apply_chain()
        self.frame(bounds)
        self._move()
        if names:
            self.show_names(True)

    @staticmethod
    def _make_lines(ax: Any, linewidth: float) -> dict[str, Any]:
        """One ``Line3D`` per kind of mark, empty (NaN) until :meth:`_move` fills it."""
        nan3 = (np.array([np.nan]), np.array([np.nan]), np.array([np.nan]))
        style: dict[str, dict[str, Any]] = {
            "ground": {"lw": 0.6, "zorder": 0},
            "connectors": {"lw": 1.0, "ls": (0, (2, 2)), "zorder": 1},
            "bones": {"lw": linewidth, "solid_capstyle": "round", "zorder": 2, "label": "skeleton"},
            "chain": {"lw": linewidth * 1.6, "solid_capstyle": "round", "zorder": 3, "label": "chain"},
            "pivots": {"ls": "none", "marker": "o", "ms": 3.5, "zorder": 4},
            "jacobian": {"lw": 1.6, "zorder": 5, "label": "Jacobian columns"},
            "ellipsoid": {"lw": 1.0, "zorder": 5, "label": "manipulability ellipsoid"},
            "error": {"lw": 1.4, "ls": "--", "zorder": 6, "label": "error t − e"},
            "end": {"ls": "none", "marker": "o", "ms": 7, "zorder": 7, "label": "end point e"},
            "target": {"ls": "none", "marker": "X", "ms": 11, "mec": "white", "mew": 0.6, "zorder": 8,
                       "label": "target t"},
        }
        lines = {k: ax.plot(*nan3, color=COLORS[k], **kw)[0] for k, kw in style.items()}
        for k in ("jacobian", "ellipsoid", "error"):
            lines[k].set_visible(False)
        return lines

    def _decorate(self, title: str | None) -> None:
        """Axes labels with units and the title (lean mode: no chrome, a smaller title)."""
        ax = self.ax
        if self.lean:
            ax.set_axis_off()
            self.fig.subplots_adjust(left=0, right=1, bottom=0, top=1)
        else:
            from matplotlib.ticker import MaxNLocator

            u = self._unit
            ax.set_xlabel(f"x ({u})")
            ax.set_ylabel(f"y, up ({u})")
            ax.set_zlabel(f"z ({u})")
            for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
                axis.set_major_locator(MaxNLocator(4))
                axis.label.set_size(LABEL)
            ax.tick_params(labelsize=TICK)
        text = title if title is not None else ("" if self.lean else self.sk.name)
        self.title = ax.set_title(text, fontsize=MIN_FONT if self.lean else TITLE, y=0.97 if self.lean else 1.0)

    # -- geometry ---------------------------------------------------------------------------------
    def _connectors(self) -> NDArray[np.intp]:
        """Bones whose start is not their parent's end (BVH branches): drawn parent start → start."""
        st, en, par = self.fk.start, self.fk.end, self.sk.parent
        idx = [i for i in range(1, self.sk.n_bones)
               if np.linalg.norm(st[i] - en[par[i]]) > 1e-9 * (1 + np.abs(st).max())]
        return np.array(idx, dtype=np.intp)

    def _apply_chain(self) -> None:
        cset = {self.sk.index(b) for b in self._chain_bones}
        self._chain_idx = np.array(sorted(cset), dtype=np.intp)
        self._other_idx = np.array([i for i in range(self.sk.n_bones) if i not in cset], dtype=np.intp)
        self._end_idx = self.sk.index(self.end_bone) if self.end_bone is not None else None
        effs = getattr(self.chain, "effectors", None)
        if effs is None:
            effs = [self.end_bone] if self.end_bone is not None else []
        self._eff_idx = np.array([self.sk.index(b) for b in effs], dtype=np.intp)

    def set_chain(self, chain: ChainLike) -> None:
        """Highlight another chain (``ikteach.Chain``, ``(start, end)`` or bone names) and redraw data."""
        self._chain_bones, self.end_bone = _chain_info(self.sk, chain)
        self.chain = chain
        self._apply_chain()
        self._move()

    @property
    def end_point(self) -> NDArray[np.float64] | None:
        """``e``: the end point of the chain's end bone in the drawn pose."""
        return None if self._end_idx is None else self.fk.end[self._end_idx].copy()

    def frame(self, bounds: tuple[ArrayLike, ArrayLike] | None = None, margin: float = 0.08) -> None:
        """Point the camera at a cube around ``bounds`` (default: the drawn pose and target)."""
        if bounds is None:
            lo, hi = self.fk.bounding_box()
            if self.target is not None:
                lo, hi = np.minimum(lo, self.target.min(0)), np.maximum(hi, self.target.max(0))
        else:
            lo, hi = (np.asarray(b, dtype=float).reshape(3) for b in bounds)
        lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
        self._bounds = (lo.copy(), hi.copy())
        half = 0.5 * float(np.max(hi - lo)) * (1 + 2 * margin)
        half = half if half > 0 else 1.0
        c = 0.5 * (lo + hi)
        self.ax.set_xlim(c[0] - half, c[0] + half)
        self.ax.set_ylim(c[1] - half, c[1] + half)
        self.ax.set_zlim(c[2] - half, c[2] + half)
        self.ax.set_box_aspect((1, 1, 1), zoom=1.25 if self.lean else 1.0)
        self._draw_ground(lo[1], c, half)

    def _draw_ground(self, floor: float, c: NDArray[np.float64], half: float, n: int = 8) -> None:
        g = self.lines["ground"]
        if not self._ground:
            g.set_visible(False)
            return
        ticks = np.linspace(-half, half, n + 1)
        a, b = [], []
        for t in ticks:
            a.append([c[0] + t, floor, c[2] - half])
            b.append([c[0] + t, floor, c[2] + half])
            a.append([c[0] - half, floor, c[2] + t])
            b.append([c[0] + half, floor, c[2] + t])
        p = _segments(np.array(a), np.array(b))
        g.set_data_3d(p[:, 0], p[:, 1], p[:, 2])

    @staticmethod
    def _set(line: Any, pts: NDArray[np.float64]) -> None:
        if len(pts) == 0:
            nan = np.array([np.nan])
            line.set_data_3d(nan, nan, nan)
        else:
            line.set_data_3d(pts[:, 0], pts[:, 1], pts[:, 2])

    # -- moving -----------------------------------------------------------------------------------
    def update(self, pose: Pose | ArrayLike, target: ArrayLike | None = None, *, J: ArrayLike | None = None,
               title: str | None = None) -> None:
        """Move the drawn skeleton to ``pose`` (and the target marker to ``target``); no redraw call.

        The caller redraws: ``artist.fig.canvas.draw_idle()`` (coalesced) or ``draw()``; animations
        redraw by themselves. ``J`` refreshes the Jacobian/ellipsoid overlays (else they are computed
        from the chain, when shown).
        """
        self.theta = theta_of(self.sk, pose)
        if target is not None:
            self.target = _targets(target)
        if title is not None:
            self.title.set_text(title)
        self.fk = forward_kinematics(self.sk, self.theta)
        self._move(J)

    def set_target(self, target: ArrayLike | None) -> None:
        self.target = _targets(target)
        self._move()

    def _move(self, J: ArrayLike | None = None) -> None:
        st, en = self.fk.start, self.fk.end
        L = self.lines
        self._set(L["bones"], _segments(st[self._other_idx], en[self._other_idx]))
        self._set(L["chain"], _segments(st[self._chain_idx], en[self._chain_idx]))
        ci = self._connector_idx
        self._set(L["connectors"], _segments(st[self.sk.parent[ci]], st[ci]))
        self._set(L["pivots"], st[self._chain_idx])
        ends = en[self._eff_idx]
        self._set(L["end"], ends)
        self._set(L["target"], np.empty((0, 3)) if self.target is None else self.target)
        if len(ends) and self.target is not None:
            k = min(len(ends), len(self.target))
            self._set(L["error"], _segments(ends[:k], self.target[:k]))
        else:
            self._set(L["error"], np.empty((0, 3)))
        L["error"].set_visible(self._show_error)
        if self._jac is not None or self._ell is not None:
            self._move_overlays(J)
        for i, txt in zip(self._text_bones, self._texts, strict=True):
            txt.set_position_3d(0.5 * (st[i] + en[i]))

    def _jacobian_now(self, J: ArrayLike | None) -> NDArray[np.float64]:
        if J is not None:
            return np.asarray(J, dtype=np.float64)
        if not isinstance(self.chain, Chain):
            raise ParameterError("the Jacobian overlays need an ikteach.Chain (or pass J=)")
        from ..kinematics.jacobian import jacobian

        return np.asarray(jacobian(self.sk, Pose(self.sk, self.theta), self.chain), dtype=np.float64)

    def _move_overlays(self, J: ArrayLike | None) -> None:
        need = (self._jac is not None and self._jac["auto"]) or (self._ell is not None and self._ell["auto"])
        Jn = self._jacobian_now(J) if (J is not None or need) else None
        e = self.end_point
        if self._jac is not None:
            if Jn is not None:
                self._jac["J"] = Jn
            Jc = self._jac["J"]
            piv = self._jac["pivots"]
            if piv is None:
                piv = self.fk.start[_chain_dof_bones(self.sk, self.chain, Jc.shape[1])]
            s = self._jac["scale"]
            self._set(self.lines["jacobian"], _segments(piv, piv + s * Jc.T))
        if self._ell is not None and e is not None:
            if Jn is not None:
                self._ell["J"] = Jn
            self._set(self.lines["ellipsoid"], e + self._ell["scale"] * manipulability_ellipsoid(self._ell["J"]))

    # -- overlays ---------------------------------------------------------------------------------
    def show_jacobian(self, J: ArrayLike | None = None, *, pivots: ArrayLike | None = None, scale: float = 0.25,
                      on: bool = True) -> None:
        """Draw column ``k`` of ``J`` (``∂e/∂θ_k``, length units per radian) as a segment from its pivot.

        ``J``: ``(3, n)``; by default ``ikteach.jacobian`` of the chain at the drawn pose, recomputed on
        every :meth:`update`. ``pivots``: ``(n, 3)`` start points (default the start of each column's
        bone). ``scale`` multiplies the vectors (radians → drawn length).
        """
        if not on:
            self._jac = None
            self.lines["jacobian"].set_visible(False)
            return
        self._jac = {"auto": J is None, "J": None if J is None else np.asarray(J, float),
                     "pivots": None if pivots is None else np.asarray(pivots, float), "scale": scale}
        self.lines["jacobian"].set_visible(True)
        self._move_overlays(J)

    def show_ellipsoid(self, J: ArrayLike | None = None, *, scale: float = 0.25, on: bool = True) -> None:
        """Draw the manipulability ellipsoid of ``J Jᵀ`` (semi-axes ``σ_i u_i``, times ``scale``) at ``e``."""
        if not on:
            self._ell = None
            self.lines["ellipsoid"].set_visible(False)
            return
        if self.end_bone is None:
            raise ValueError("the ellipsoid sits at the chain's end point: give the artist a chain")
        self._ell = {"auto": J is None, "J": None if J is None else np.asarray(J, float), "scale": scale}
        self.lines["ellipsoid"].set_visible(True)
        self._move_overlays(J)

    def show_error(self, on: bool = True) -> None:
        """Draw the error vector from the end point ``e`` to the target ``t``."""
        self._show_error = on
        self.lines["error"].set_visible(on)

    def show_names(self, on: bool = True, fontsize: float = MIN_FONT, bones: Sequence[str] | None = None) -> None:
        """Write (or remove) bone names at the bones' midpoints: every bone, or only ``bones``."""
        for t in self._texts:
            t.remove()
        self._texts = []
        self._text_bones = []
        if on:
            mid = 0.5 * (self.fk.start + self.fk.end)
            idx = range(self.sk.n_bones) if bones is None else [self.sk.index(b) for b in bones]
            for i in idx:
                txt = self.ax.text(*mid[i], self.sk.names[i], fontsize=fontsize, color="#222222", zorder=9)
                self._texts.append(txt)
                self._text_bones.append(i)

    def legend(self, **kw: object) -> Legend:
        """A legend of the visible marks (skeleton, chain, end point, target, overlays)."""
        handles = [ln for k, ln in self.lines.items()
                   if ln.get_label() and not ln.get_label().startswith("_") and ln.get_visible()
                   and np.isfinite(np.asarray(ln.get_data_3d()[0], dtype=float)).any()]
        kw.setdefault("loc", "upper left")
        kw.setdefault("fontsize", LEGEND)
        leg: Legend = self.ax.legend(handles=handles, **kw)
        return leg

    # -- output -----------------------------------------------------------------------------------
    def data(self, name: str = "bones") -> NDArray[np.float64]:
        """The points of one of the artists (``"bones"``, ``"chain"``, ``"target"``, …): ``(k, 3)``."""
        x, y, z = self.lines[name].get_data_3d()
        return np.column_stack([np.asarray(x, float), np.asarray(y, float), np.asarray(z, float)])

    def render(self) -> NDArray[np.uint8]:
        """Draw the figure now and return its pixels (RGBA, ``(h, w, 4)``)."""
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba()).copy()  # type: ignore[attr-defined]  # Agg canvas

    def _repr_png_(self) -> bytes:
        import io

        buf = io.BytesIO()
        self.fig.savefig(buf, format="png")
        return buf.getvalue()


def motion_bounds(sk: Skeleton, motion: Motion | ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(lo, hi)`` over every frame of a clip (for a camera that stays still)."""
    return forward_kinematics(sk, motion).bounding_box()
