"""``SkeletonView``: a 3D skeleton drawn by the browser (three.js, WebGL), fed numbers by the kernel.

An `anywidget <https://anywidget.dev>`_ whose JavaScript (``static/reach_view.bundle.js``, three.js
vendored: no CDN) draws the bones as segments between joint points, the chain highlighted, the
target (a red ball you can drag in the plane facing the camera), the end point, and on request the
Jacobian columns ``∂e/∂θ_k`` (arrows at the end point, ``arrow_scale`` length units per unit of
``J``) and the ellipsoid ``{J Jᵀ}^{1/2}`` (its axes are ``σ_i u_i`` from ``J = U Σ Vᵀ``; Buss 2004,
§ 6; Yoshikawa's manipulability ellipsoid). Orbit, zoom and pan never reach the kernel.

The page solves: ``chain_model`` is the chain as :func:`ikteach.page_model` writes it, and
``static/ik.js`` (the course's solver in JavaScript, pinned to :func:`ikteach.solve`) solves every
target move and settings change in the page, once per animation frame; the page draws the pose,
the readout and the error curve itself, reading the panel's controls (``controls``: the widgets
by role). With a kernel, each page solve also goes out as a custom message ``{"type": "solve",
"seq": n, "gen": g, "t": [x, y, z], "theta0": [...], "settings": {...}, "max_iter": m}`` (at
most one in flight, the newest pending); the kernel solves exactly that and answers by setting
``ack = n`` and ``answer`` (its ``theta``, ``reason``, ``iterations``), which the page compares
with its own solve (1e-9 rad). ``page_solve`` is empty when the page can solve, else why not (a
rule only Python has): then the page sends ``{"type": "target", …}`` and draws the kernel's pose.

The kernel's own solves (code in a cell, the buttons in a kernel) send ``points`` (the root's
start and every bone's end, length units), ``theta``, ``solved_target`` and ``pose_by =
"kernel"``; ``gen`` counts its own target changes. ``frames`` holds a clip of poses (one solve's
iterations, a drag) that the ``frame`` index shows. ``_esm`` is the bundle itself, or, where a
site serves the bundle as a file (``IKTEACH_VIEW_ESM=site``: the docs build, the app), a
three-line module that imports it from there, so that a saved page does not inline it.
"""

from __future__ import annotations

import base64
import functools
import hashlib
import os
from importlib import resources
from typing import Any

import anywidget
import ipywidgets as W
import numpy as np
import traitlets as t
from numpy.typing import ArrayLike, NDArray

from ..kinematics.chain import Chain
from ..model.skeleton import Skeleton
from .reach_state import joint_points, segment_starts

__all__ = ["SkeletonView", "b64_f32", "view_asset", "view_esm"]

VIEW_CLASS = "ikteach-skeleton"


@functools.cache
def view_asset(name: str) -> str:
    """The text of a file in ``ikteach/viz/static`` (package data: works from an installed wheel)."""
    return resources.files("ikteach.viz").joinpath("static", name).read_text(encoding="utf-8")


#: where a site serves the bundle (relative to its ``_static/`` folder) and the page variable
#: that names that folder (``docs/_static/widgets-config.js`` and the app's page set it)
SITE_BUNDLE = "vendor/ikteach/reach_view.bundle.js"
SITE_BASE_VAR = "__ikteach_static__"


def view_esm() -> str:
    """The view's ES module: the bundle's text, or under ``IKTEACH_VIEW_ESM=site`` a loader that
    imports the bundle the site serves (one file, cached by the browser, not in every page)."""
    bundle = view_asset("reach_view.bundle.js")
    if os.environ.get("IKTEACH_VIEW_ESM", "") != "site":
        return bundle
    v = hashlib.sha256(bundle.encode()).hexdigest()[:12]
    return (f"// ikteach reach view: the bundle this site serves ({SITE_BUNDLE})\n"
            f"const base = globalThis.{SITE_BASE_VAR} || new URL('_static/', document.baseURI).href;\n"
            f"const m = await import(base + '{SITE_BUNDLE}?v={v}');\n"
            "export default m.default;\n")


def b64_f32(a: ArrayLike) -> str:
    """``a`` as little-endian float32 bytes in base64 (how the view receives long arrays)."""
    return base64.b64encode(np.ascontiguousarray(a, dtype="<f4").tobytes()).decode("ascii")


class SkeletonView(anywidget.AnyWidget):
    """The browser's skeleton view (see the module docstring for the traits)."""

    _esm = t.Unicode(view_esm()).tag(sync=True)
    _css = t.Unicode(view_asset("reach_view.css")).tag(sync=True)

    segs = t.List(t.Int()).tag(sync=True)
    chain_bones = t.List(t.Int()).tag(sync=True)
    end_bone = t.Int(0).tag(sync=True)
    points: t.List[float] = t.List().tag(sync=True)  # floats (not validated one by one: this goes out on every solve)
    # the target sliders: the page listens to them (a person's moves, not the kernel's values) and
    # sets them while the ball is dragged; the kernel's own target is ``solved_target`` with ``gen``
    sliders = t.List(t.Instance(W.Widget)).tag(sync=True, **W.widget_serialization)
    solved_target = t.List(t.Float()).tag(sync=True)
    same_within = t.Float(0.0).tag(sync=True)  # targets this close (per axis) count as solved
    box = t.List(t.Float(), default_value=[-1.0, -1.0, -1.0, 1.0, 1.0, 1.0]).tag(sync=True)
    ack = t.Int(0).tag(sync=True)
    gen = t.Int(0).tag(sync=True)
    jac = t.List(t.Float()).tag(sync=True)
    ell = t.List(t.Float()).tag(sync=True)
    show_jac = t.Bool(False).tag(sync=True)
    show_ell = t.Bool(False).tag(sync=True)
    arrow_scale = t.Float(0.25).tag(sync=True)
    chain_model = t.Dict().tag(sync=True)  # ikteach.page_model(chain, pose0): what ik.js solves on
    theta = t.List(t.Float()).tag(sync=True)  # the pose shown (radians, every DOF)
    theta0 = t.List(t.Float()).tag(sync=True)  # the start pose (reset, compare mode)
    controls = t.Dict().tag(sync=True, **W.widget_serialization)  # the panel's widgets by role
    page_solve = t.Unicode("").tag(sync=True)  # "" when the page solves, else why the kernel must
    solve_extra = t.Dict().tag(sync=True)  # more keyword arguments of the solves (clamp_angle, …)
    unit = t.Unicode("m").tag(sync=True)
    pose_by = t.Unicode("kernel").tag(sync=True)  # "page": the kernel's answer to a page request
    answer = t.Dict().tag(sync=True)  # the kernel's solve of request ``ack``: theta, reason, iterations
    frames = t.Unicode("").tag(sync=True)
    frame_targets = t.Unicode("").tag(sync=True)
    frame = t.Int(-1).tag(sync=True, echo_update=False)
    width = t.Int(480).tag(sync=True)
    aspect = t.Float(0.85).tag(sync=True)

    def __init__(self, sk: Skeleton, chain: Chain, box: tuple[NDArray[np.float64], NDArray[np.float64]],
                 width: int = 480, **kw: Any) -> None:
        super().__init__(segs=segment_starts(sk), box=[float(v) for v in (*box[0], *box[1])], width=int(width), **kw)
        self.sk = sk
        self.set_chain(chain)
        self.add_class(VIEW_CLASS)

    def is_stale(self, content: dict[str, Any]) -> bool:
        """A page's request made before the kernel's latest own target change (``gen``)."""
        try:
            return int(content.get("gen", -1)) < self.gen
        except (TypeError, ValueError):
            return True

    def set_chain(self, chain: Chain) -> None:
        """Highlight ``chain``'s bones; its (first) end bone carries the end point."""
        self.chain_bones = sorted(self.sk.index(b) for b in chain.bones)
        self.end_bone = self.sk.index(chain.effectors[0])

    def show(self, theta: ArrayLike, target: ArrayLike, *, ack: int | None = None,
             J: NDArray[np.float64] | None = None, new_gen: bool = False, by: str = "kernel",
             answer: dict[str, Any] | None = None) -> None:
        """Draw pose ``theta``, solved for ``target``, in one message (and acknowledge request ``ack``);
        ``J`` (``3 × n``) gives the Jacobian arrows and the ``J Jᵀ`` ellipsoid. ``new_gen``: the
        target was set by code, not by the page; requests the page made before are stale. ``by``:
        ``"page"`` when this answers a page's solve request (``answer``: what the kernel found)."""
        th = np.asarray(theta, dtype=float).reshape(-1)
        pts = joint_points(self.sk, th).reshape(-1)
        tgt = [float(v) for v in np.asarray(target, dtype=float).reshape(3)]
        with self.hold_sync():
            self.pose_by = by
            self.theta = th.tolist()
            if answer is not None:
                self.answer = answer
            self.points = pts.tolist()
            # (the sliders show the target: the kernel sets them, the page draws solved_target)
            self.solved_target = tgt
            self.frames = ""
            self.frame_targets = ""
            if J is not None:
                self.jac = np.asarray(J[:3], dtype=float).T.reshape(-1).tolist()
                self.ell = ellipsoid_axes(J[:3]).reshape(-1).tolist()
            if ack is not None:
                self.ack = int(ack)
            if new_gen:
                self.gen += 1

    def show_clip(self, thetas: ArrayLike, targets: ArrayLike | None = None) -> None:
        """A clip of poses (``(frames, n_dof)``) the ``frame`` index shows, with a target per frame."""
        pts = joint_points(self.sk, np.atleast_2d(np.asarray(thetas, dtype=float)))
        with self.hold_sync():
            self.frames = b64_f32(pts)
            self.frame_targets = "" if targets is None else b64_f32(np.asarray(targets, dtype=float).reshape(-1, 3))


def ellipsoid_axes(J: NDArray[np.float64]) -> NDArray[np.float64]:
    """The axes ``σ_i u_i`` (rows) of the ellipsoid ``{J Jᵀ}^{1/2}``: ``J = U Σ Vᵀ``, ``J Jᵀ = U Σ² Uᵀ``."""
    U, s, _ = np.linalg.svd(np.asarray(J, dtype=float), full_matrices=True)
    sig = np.zeros(3)
    sig[: len(s)] = s[:3]
    return np.asarray((U * sig[None, :]).T, dtype=float)
