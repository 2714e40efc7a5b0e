"""``ReachPanel``: drag a target, watch the skeleton reach for it.

The panel's numbers live in a widget-free :class:`~ikteach.viz.reach_state.ReachState` (target,
settings, the last :class:`ikteach.IKResult`); this module adds the controls (ipywidgets) and one of
two views:

* ``view="browser"`` (the default): :class:`~ikteach.viz.skeleton_view.SkeletonView`, drawn by the
  browser with three.js, **solved in the page** by ``static/ik.js`` (the course's solver in
  JavaScript, pinned to :func:`ikteach.solve`): every target move (sliders, the red ball dragged in
  3D, the arrow keys) and every settings change is solved and drawn there, once per animation
  frame, with or without a kernel (the static site, ``ikteach app``). With a kernel the kernel
  repeats each page solve (the request carries target, start pose and settings; at most one in
  flight, the newest pending) and the page compares the two poses; code in a cell and the buttons
  solve in the kernel, and the page draws that. A rule only Python has (a Python function as
  ``method``, your own ``jacobian=``) is solved by the kernel on every move, and the panel says so
  (:mod:`ikteach.viz.page_link`).
* ``view="matplotlib"``: the :class:`~ikteach.viz.reach_mpl.MatplotlibView` fallback (an ipympl
  canvas or PNG images), also the way to make figures, GIF and MP4 of the same state. It is chosen
  when ``live`` is given or the ipympl backend is active (``%matplotlib widget``).

Target moves solve from the pose shown (warm start). A change of method, ``step``, ``λ``, ``tol``,
``max_iter`` or the joint-limits toggle solves again — by default from the **start pose** (compare
mode: the readout and error curve show the new method's own run), or from the pose shown when
*warm start* is ticked (the matplotlib view's default, as before). Headless use is the same
object: setting a control's ``value`` in Python runs the same callback; ``set_target``, ``solve``,
``iterate``, ``reset``, ``play`` are the buttons. A bad value shows a message and keeps the pose.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, Literal

import ipywidgets as W
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..ik.registry import DEFAULT_METHOD
from ..ik.result import IKResult
from ..kinematics.chain import Chain, default_chain_bones
from ..kinematics.jacobian import jacobian
from ..model.skeleton import Pose, Skeleton
from .draw import SkeletonArtist, length_unit
from .error_curve import error_curve_svg
from .reach_controls import MESSAGE_CLASS, READOUT_CLASS, show_unused
from .reach_mpl import MatplotlibView, is_ipympl
from .reach_state import PARAM_KEYS, ParamKey, ReachState, fmt_number

__all__ = ["MESSAGE_CLASS", "READOUT_CLASS", "ReachPanel", "default_chain_bones", "error_curve_svg", "fmt_number"]

ViewName = Literal["browser", "matplotlib"]
_VIEWS: tuple[str, ...] = ("browser", "matplotlib")


def _choose_view(view: ViewName | None, live: bool | None) -> ViewName:
    if view is None:
        return "matplotlib" if live is not None or is_ipympl() else "browser"
    if view not in _VIEWS:  # a caller without type checking may pass anything
        from ..errors import ParameterError

        raise ParameterError(f"view must be 'browser' or 'matplotlib', got {view!r}")
    return view


def _put(w: W.Widget, value: str) -> None:
    """Set an HTML widget's value, and send it even when the kernel holds it already (a page that
    solves writes these widgets itself, so the page may show another value)."""
    if w.value == value:
        w.send_state("value")
    else:
        w.value = value


def _from_frontend(w: W.Widget, names: tuple[str, ...] = ("value",)) -> bool:
    """The change now being notified came from the page (ipywidgets holds ``_property_lock`` then;
    a dropdown's page sends its ``index``)."""
    lock = getattr(w, "_property_lock", {})
    return any(n in lock for n in names)


class ReachPanel:
    """The reach widget: ``ReachPanel(sk, pose, start="lowerback", end="rfingers")``.

    Parameters
    ----------
    sk, pose
        Skeleton and start pose (default the rest pose). ``reset`` returns to this pose.
    start, end
        Chain bones; when the skeleton has no such bones, :func:`default_chain_bones` picks them.
    method
        A name in :data:`ikteach.METHODS` (every rule in :data:`ikteach.SOLVERS`, and ``ccd``), or a
        Python function ``rule(J, e, **params)`` (then the kernel solves, also in the browser view).
    target
        Initial target (skeleton units); default a reachable point near the end bone.
    step, lam, tol, max_iter
        Initial solver settings (``θ ← θ + step·Δθ``; damping λ in length units; stop at
        ``|e| < tol`` length units; at most ``max_iter`` iterations per change).
    view
        ``"browser"`` (three.js in the page) or ``"matplotlib"``; default ``"browser"`` unless
        ``live`` is given or the ipympl backend is active.
    live
        Matplotlib view only: ``True`` ipympl canvas and continuous slider updates, ``False`` PNG
        images updated on release, ``None`` ``True`` exactly when the ipympl backend is active.
    warm_start
        Settings changes solve from the pose shown (``True``) or from the start pose (``False``,
        compare mode). Default ``False`` in the browser view, ``True`` in the matplotlib view.
    figsize, dpi
        Size of the matplotlib view; the browser view is ``figsize[0] · dpi`` pixels wide at most.
    solve_kw
        More keyword arguments for :func:`ikteach.solve` (``limits=True``, ``clamp_angle=…``).
    """

    def __init__(self, sk: Skeleton, pose: Pose | ArrayLike | None = None, start: str | None = "lowerback",
                 end: str | None = "rfingers", method: str | Callable[..., NDArray[np.float64]] = DEFAULT_METHOD, *,
                 target: ArrayLike | None = None,
                 step: float = 1.0, lam: float = 0.1, tol: float = 1e-3, max_iter: int = 100,
                 view: ViewName | None = None, live: bool | None = None, warm_start: bool | None = None,
                 figsize: tuple[float, float] = (5.0, 4.6), dpi: float = 80, names: bool = False,
                 **solve_kw: object) -> None:
        self.view_name = _choose_view(view, live)
        browser = self.view_name == "browser"
        self.state = ReachState.build(sk, pose, start, end, method, target=target, step=step, lam=lam, tol=tol,
                                      max_iter=max_iter, warm_start=(not browser) if warm_start is None else warm_start,
                                      solve_kw=solve_kw)
        self.sk = sk
        self.unit = length_unit(sk)
        self.live = browser or (is_ipympl() if live is None else bool(live))
        self._quiet = 0
        self.readout_text = ""
        self.errors: NDArray[np.float64] = np.zeros(0)
        self._shown = np.array(self.state.pose.theta)
        self._offscreen: MatplotlibView | None = None
        self._make_controls()
        self.mpl: MatplotlibView | None = None
        if browser:
            self._make_browser_view(int(figsize[0] * dpi))
        else:
            self.mpl = MatplotlibView(self.state, self.live, figsize, dpi, names)
            assert self.mpl.widget is not None
            self.view: W.DOMWidget = self.mpl.widget
        self._wire()
        self._write_readout(None)
        self._show_errors(np.zeros(0))
        self._show_pose()
        self.widget = self._layout()

    # -- the state, under the names the panel always had ----------------------------------------
    @property
    def pose0(self) -> Pose:
        return self.state.pose0

    @property
    def pose(self) -> Pose:
        return self.state.pose

    @pose.setter
    def pose(self, p: Pose) -> None:
        self.state.pose = p

    @property
    def result(self) -> IKResult | None:
        return self.state.result

    @property
    def chain(self) -> Chain:
        return self.state.chain

    @property
    def n_solves(self) -> int:
        return self.state.n_solves

    @property
    def last_solve_ms(self) -> float:
        return self.state.last_solve_ms

    @property
    def size(self) -> float:
        return self.state.size

    @property
    def bounds(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        return self.state.box

    @property
    def solve_kw(self) -> dict[str, object]:
        """Keyword arguments every solve passes to :func:`ikteach.solve` (``limits`` follows the toggle)."""
        return {**self.state.solve_kw, "limits": self.state.settings.limits}

    @property
    def settings(self) -> dict[str, Any]:
        """The settings the next solve uses (the last good value of each control): ``step``, ``lam``,
        ``tol``, ``max_iter``, ``method``, ``warm_start``, ``limits`` and ``target``."""
        s = self.state.settings
        return {"step": s.step, "lam": s.lam, "tol": s.tol, "max_iter": s.max_iter, "method": s.method,
                "warm_start": s.warm_start, "limits": s.limits, "target": np.array(self.state.target)}

    @property
    def target(self) -> NDArray[np.float64]:
        """The target now used (skeleton units)."""
        return np.array(self.state.target)

    @property
    def message_text(self) -> str:
        """The messages now shown (plain text; empty when all values are good)."""
        return self.state.message_text

    @property
    def artist(self) -> SkeletonArtist:
        """The matplotlib artist showing the pose on screen (off-screen, drawn on demand, in the browser view)."""
        if self.mpl is not None:
            return self.mpl.artist
        if self._offscreen is None:
            self._offscreen = MatplotlibView(self.state, False, offscreen=True)
        self._offscreen.show(self._shown, self.state.target, redraw=False)
        self._offscreen.set_chain(self.state.chain)
        return self._offscreen.artist

    @property
    def fig(self) -> Any:
        """The matplotlib figure of the skeleton (the off-screen one in the browser view)."""
        return self.mpl.fig if self.mpl is not None else (self.artist.ax.figure)

    # -- construction ---------------------------------------------------------------------------
    def _make_controls(self) -> None:
        from .reach_controls import make_controls

        c = make_controls(self.state, self.unit, continuous=self.live, browser=self.view_name == "browser")
        self.x, self.y, self.z = c.x, c.y, c.z
        self.start_w, self.end_w, self.method_w = c.start, c.end, c.method
        self.step_w, self.lam_w, self.tol_w, self.max_iter_w = c.step, c.lam, c.tol, c.max_iter
        self.warm_w, self.limits_w, self.jac_w, self.ell_w = c.warm, c.limits, c.jac, c.ell
        self.solve_button, self.iterate_button, self.reset_button, self.play_button = c.buttons
        self.player, self.frame_w = c.player, c.frame
        self.readout, self.message, self.error_curve = c.readout, c.message, c.error_curve
        self.controls: dict[str, W.ValueWidget] = {
            "x": self.x, "y": self.y, "z": self.z, "start": self.start_w, "end": self.end_w,
            "method": self.method_w, "step": self.step_w, "lam": self.lam_w, "tol": self.tol_w,
            "max_iter": self.max_iter_w, "warm_start": self.warm_w, "limits": self.limits_w,
        }
        self._parts = c

    def _make_browser_view(self, width: int) -> None:
        from .page_link import PAGE_OPTIONS
        from .skeleton_view import SkeletonView

        c = self._parts
        controls = {"method": c.method, "step": c.step, "lam": c.lam, "tol": c.tol, "max_iter": c.max_iter,
                    "warm_start": c.warm, "limits": c.limits, "solve": c.buttons[0], "iterate": c.buttons[1],
                    "reset": c.buttons[2], "play": c.buttons[3], "player": c.player, "frame": c.frame,
                    "readout": c.readout, "message": c.message, "curve": c.error_curve}
        extra = {k: v for k, v in self.state.solve_kw.items() if k in PAGE_OPTIONS and not callable(v)}
        v = SkeletonView(self.sk, self.state.chain, self.state.box, width=width, same_within=0.5 * self.x.step,
                         sliders=[self.x, self.y, self.z], controls=controls, unit=self.unit, solve_extra=extra,
                         theta0=[float(a) for a in self.state.pose0.theta])
        W.jslink((self.frame_w, "value"), (v, "frame"))
        v.on_msg(self._on_view_msg)
        self._last_seq = 0
        self.view = v
        self.browser_view = v
        self._set_page_model()

    def _set_page_model(self) -> None:
        """The chain the page solves on (``ikteach.page_model``) and whether it can (``page_solve``)."""
        from .page_link import why_kernel
        from .page_model import page_model

        v = self.browser_view
        with v.hold_sync():
            v.chain_model = page_model(self.state.chain, self.state.pose0)
            v.page_solve = why_kernel(self.state.method_arg(), self.state.solve_kw)

    @property
    def page_solves(self) -> bool:
        """The browser view solves in the page (ik.js), the kernel repeating each page solve."""
        return self.mpl is None and not self.browser_view.page_solve

    def _wire(self) -> None:
        for w in (self.x, self.y, self.z):
            w.observe(self._on_target, names="value")
        self.start_w.observe(self._on_chain, names="value")
        self.end_w.observe(self._on_chain, names="value")
        for key in PARAM_KEYS:
            self.controls[key].observe(lambda ch, key=key: self._on_param(key, ch["new"]), names="value")
        self.warm_w.observe(lambda ch: self.state.set_option(warm_start=ch["new"]), names="value")  # no solve
        self.limits_w.observe(self._on_limits, names="value")
        self.jac_w.observe(lambda ch: self._show_pose(), names="value")
        self.ell_w.observe(lambda ch: self._show_pose(), names="value")
        self.frame_w.observe(self._on_frame, names="value")
        self.player.observe(self._on_player, names="value")
        self.solve_button.on_click(lambda _: self.solve())
        self.iterate_button.on_click(lambda _: self.iterate())
        self.reset_button.on_click(lambda _: self.reset())
        self.play_button.on_click(lambda _: self.play())

    def _layout(self) -> W.Widget:
        from .reach_controls import layout

        return layout(self._parts, self.view)

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)  # type: ignore[no-untyped-call]  # IPython's display is untyped

    # -- drawing --------------------------------------------------------------------------------
    def _show_errors(self, errs: NDArray[np.float64], k: int | None = None) -> None:
        self.errors = np.asarray(errs, dtype=float)
        _put(self.error_curve, error_curve_svg(self.errors, self.state.settings.tol, self.unit, marker=k))

    def _show_pose(self, theta: ArrayLike | None = None, ack: int | None = None, new_gen: bool = False,
                   by: str = "kernel", answer: dict[str, Any] | None = None) -> None:
        """Show ``theta`` (default the state's pose) with the target, in whichever view."""
        self._shown = np.array(self.state.pose.theta if theta is None else theta, dtype=float)
        if self.mpl is not None:
            self.mpl.show(self._shown, self.state.target)
            return
        v = self.browser_view
        want_j = bool(self.jac_w.value or self.ell_w.value)
        J = jacobian(self.sk, self._shown, self.state.chain) if want_j else None
        with v.hold_sync():
            v.show_jac, v.show_ell = bool(self.jac_w.value), bool(self.ell_w.value)
            v.show(self._shown, self.state.target, ack=ack, J=J, new_gen=new_gen, by=by, answer=answer)

    def render(self) -> NDArray[np.uint8]:
        """Draw the skeleton with Agg now and return its pixels ``(h, w, 4)`` (for tests and figures)."""
        art = self.artist
        return art.render()

    # -- messages -------------------------------------------------------------------------------
    def _set_message(self, key: str, text: str | None) -> None:
        self.state.set_message(key, text)
        self._show_messages()

    def _show_messages(self) -> None:
        msgs = self.state.messages
        if msgs:
            items = "".join(f"<div>{html.escape(m)}</div>" for m in msgs.values())
            self.message.value = f'<div style="color:#b00020">{items}</div>'
        else:
            self.message.value = ""

    def _write_readout(self, res: IKResult | None, note: str = "", *, widget: bool = True) -> None:
        """The readout of ``res`` (``readout_text``, and the widget unless ``widget=False``: the
        page wrote its own for the solve the kernel repeated)."""
        parts = self.state.readout_parts() if res is not None else []
        if not parts:
            text = note or "move the target (sliders or the red ball) or press solve"
            self.readout_text = text
            value = f'<span class="ikteach-readout-text">{html.escape(text)}</span>'
        else:
            self.readout_text = " | ".join(f"{k}: {v}" for k, v in parts) + (f" | {note}" if note else "")
            spans = " | ".join(f'{k}: <span class="ikteach-{k}">{html.escape(v)}</span>' for k, v in parts)
            value = f'<span class="ikteach-readout-text">{spans}{" | " + html.escape(note) if note else ""}</span>'
        if widget:
            _put(self.readout, value)

    @contextmanager
    def _hold(self) -> Iterator[None]:
        self._quiet += 1
        try:
            yield
        finally:
            self._quiet -= 1

    # -- callbacks ------------------------------------------------------------------------------
    def _on_target(self, change: Any) -> None:
        if self._quiet or (self.mpl is None and _from_frontend(change["owner"])):
            return  # the browser view asks for this target itself (coalesced), see _on_view_msg
        t = [self.x.value, self.y.value, self.z.value]
        if self.state.same_target(t, self._half_step):
            return  # a browser snapping the value onto the slider grid
        if self.state.set_target(t):
            self._solve(new_gen=True)
        self._show_messages()

    def _on_view_msg(self, _w: Any, content: dict[str, Any], _buffers: Any) -> None:
        """A request of the browser view: ``{"type": "solve", …}`` (repeat the page's solve, see
        :mod:`ikteach.viz.page_link`) or ``{"type": "target", "seq": n, "t": [x, y, z]}`` (the
        kernel solves: a rule the page has not got)."""
        if not isinstance(content, dict) or content.get("type") not in ("target", "solve"):
            return
        try:
            seq = int(content.get("seq", 0))
        except (TypeError, ValueError):
            return
        if seq <= self._last_seq:
            return  # older than one already answered: drop it
        self._last_seq = seq
        if content["type"] == "solve":
            self._on_page_solve(seq, content)
            return
        t = content.get("t") or []
        if self.browser_view.is_stale(content) or self.state.same_target(t, self._half_step) \
                or not self.state.set_target(t):
            self._show_messages()
            self.browser_view.ack = seq
            return
        self._solve(ack=seq)

    def _answer(self, seq: int, message: str) -> None:
        """Acknowledge page request ``seq`` without a pose (stale, or rejected: ``message``)."""
        v = self.browser_view
        with v.hold_sync():
            v.answer = {"seq": seq, "message": message}
            v.ack = seq

    def _on_page_solve(self, seq: int, content: dict[str, Any]) -> None:
        """Repeat a page's solve with :func:`ikteach.solve`: same target, start pose and settings."""
        from ..errors import ParameterError, TargetError
        from .page_link import parse_request

        try:
            req = parse_request(content, self.sk.n_dof)
        except (ParameterError, TargetError) as exc:
            self._set_message("page", str(exc))
            self._answer(seq, str(exc))
            return
        if self.browser_view.is_stale(content):
            self._answer(seq, "code in a cell moved the target since the page asked")
            return
        s = req.settings
        ok = all(self.state.set_param(key, s[key]) for key in PARAM_KEYS if key in s)
        self.state.set_option(warm_start=bool(s.get("warm_start", self.state.settings.warm_start)),
                              limits=bool(s.get("limits", self.state.settings.limits)))
        if not ok or not self.state.set_target(req.t):
            self._show_messages()
            self._answer(seq, self.state.message_text)
            return
        self.state.pose = Pose(self.sk, req.theta0)
        res = self.state.solve(req.max_iter)
        self._show_messages()
        if res is None:
            self._answer(seq, self.state.message_text)
            return
        answer = {"seq": seq, "theta": [float(a) for a in res.pose.theta], "reason": str(res.reason),
                  "iterations": int(res.iterations), "error": float(res.error), "ms": self.state.last_solve_ms}
        # the page shows its own solve (newer than this one by now): the kernel keeps the numbers;
        # the play widget and the iteration slider are the page's (it saves them with its text)
        self._show_pose(ack=seq, by="page", answer=answer)
        self.errors = np.asarray(res.history.error, dtype=float)
        self._write_readout(res, "", widget=False)

    def _on_param(self, key: ParamKey, value: Any) -> None:
        if self._quiet:
            return
        ok = self.state.set_param(key, value)
        self._show_messages()
        if key == "method" and self.mpl is None:
            self._set_page_model()  # the page may not have this rule, or have it again
        if ok and key == "method":
            show_unused(self._parts, self.state, self.unit)
        if ok and self._page_does(key):
            return  # the page solves this change and sends it as a request
        if ok:
            self._solve(from_start=not self.state.settings.warm_start)

    def _page_does(self, key: str) -> bool:
        """The change of control ``key`` now notified came from a page that solves it itself."""
        return self.page_solves and _from_frontend(self.controls[key], ("value", "index"))

    def _on_limits(self, change: Any) -> None:
        self.state.set_option(limits=bool(change["new"]))
        if not self._quiet and not self._page_does("limits"):
            self._solve(from_start=not self.state.settings.warm_start)

    def _on_chain(self, change: Any) -> None:
        if self._quiet:
            return
        if self.state.set_chain(self.start_w.value, self.end_w.value):
            if self.mpl is not None:
                self.mpl.set_chain(self.state.chain)
            else:
                self.browser_view.set_chain(self.state.chain)
                self._set_page_model()
            self._solve()
        self._show_messages()

    def _on_frame(self, change: Any) -> None:
        """Show iteration ``k`` of the last solve (the play button / scrubber; not a new solve)."""
        if self._quiet or self.state.result is None or self.state.result.history.poses is None:
            return
        k = int(change["new"])
        if self._page_keeps_frame(k):
            return
        self._shown = self.state.frame_theta(k)
        self._show_errors(self.state.result.history.error, k)
        if self.mpl is not None:
            self.mpl.show(self._shown, self.state.target)
        elif not self.browser_view.frames:
            self._send_frames()  # the page shows frame k from these, with no round trip per frame

    def _page_keeps_frame(self, k: int) -> bool:
        """A page that solves moved the iteration slider to the end of its own solve (``k`` = its
        max, no clip shown): the pose it shows already, nothing for the kernel to draw or send."""
        return (self.page_solves and _from_frontend(self.frame_w) and k == self.frame_w.max
                and not self.browser_view.frames)

    def _send_frames(self) -> None:
        res = self.state.result
        if res is not None and res.history.poses is not None:
            self.browser_view.show_clip(res.history.poses)

    def _set_frames(self, n: int, k: int) -> None:
        """Play widget and iteration slider to ``k`` of ``0 … n``, stopped, quietly; max and value in one
        message each (a page clamping the value to an old max would write it back)."""
        with self._hold():
            for w in (self.player, self.frame_w):
                with w.hold_sync():
                    if isinstance(w, W.Play):
                        w.playing = False
                    if n >= w.max:
                        w.max, w.value = n, k
                    else:
                        w.value, w.max = k, n

    def _on_player(self, change: Any) -> None:
        # jslink drives the slider in the browser (and the page sends its value too); in plain
        # Python keep them together here
        if self.frame_w.value != change["new"] and not _from_frontend(self.player):
            self.frame_w.value = change["new"]

    # -- actions (also the public API) ----------------------------------------------------------
    def _solve(self, max_iter: int | None = None, *, from_start: bool = False, ack: int | None = None,
               new_gen: bool = False) -> IKResult | None:
        res = self.state.solve(max_iter, from_start=from_start)
        self._show_messages()
        if res is None:
            if ack is not None and self.mpl is None:
                self.browser_view.ack = ack
            return None
        # the pose first: its message acknowledges the page's request, so the page can send the next
        # target while the readout, the curve and the player follow
        self._show_pose(ack=ack, new_gen=new_gen)
        self._show_errors(res.history.error)
        n = len(res.history.error) - 1
        self._set_frames(n, n)
        note = "" if not from_start else "solved from the start pose (compare mode; tick warm start to continue)"
        self._write_readout(res, note)
        return res

    def set_target(self, x: float, y: float, z: float) -> IKResult | None:
        """Move the target sliders to ``(x, y, z)`` and solve once (the sliders' own callback path).

        Returns the new ``IKResult``, or ``None`` when the point is not finite or outside the slider
        ranges (then the panel shows a message and keeps the last good pose). The solve uses the
        exact point; in the browser view the sliders show it rounded to their step.
        """
        if not self.state.set_target([x, y, z]):
            self._show_messages()
            return None
        res = self._solve(new_gen=True)  # the view gets the pose first; then the sliders follow quietly
        # browser view: values the page's sliders keep as they are (a slider snapping a value onto its
        # grid writes it back, and ipywidgets then ignores the kernel's newer values until its echo)
        t = self._on_grid(self.state.target) if self.mpl is None else list(self.state.target)
        with self._hold(), self.x.hold_trait_notifications(), self.y.hold_trait_notifications(), \
                self.z.hold_trait_notifications():
            self.x.value, self.y.value, self.z.value = (float(v) for v in t)
        return res

    @property
    def _half_step(self) -> float:
        return 0.5 * float(self.x.step)

    def _on_grid(self, t: NDArray[np.float64]) -> list[float]:
        """``t`` rounded to the sliders' grids (what a browser's slider would snap it to)."""
        out = []
        for v, s in zip(t, (self.x, self.y, self.z), strict=True):
            k = round((float(v) - s.min) / s.step)
            out.append(float(min(max(s.min + k * s.step, s.min), s.max)))
        return out

    def solve(self) -> IKResult | None:
        """Solve from the current pose with the current settings (the *solve* button)."""
        return self._solve()

    def iterate(self) -> IKResult | None:
        """One iteration from the current pose (the *1 iteration* button)."""
        return self._solve(max_iter=1)

    def reset(self) -> None:
        """Back to the start pose; forget the last solve (the *reset* button)."""
        self.state.reset()
        self._set_frames(0, 0)
        self._show_errors(np.zeros(0))
        self._write_readout(None, "reset to the start pose")
        self._show_pose()

    def play(self) -> bool:
        """Replay the last solve iteration by iteration in the same view (the *play* button);
        ``False`` if there is none yet."""
        if self.state.result is None:
            self._write_readout(None, "nothing to play yet: solve first")
            return False
        if self.mpl is None:
            self._send_frames()
        # (a page that solves set the iteration count of its own solve: the kernel's is this one's)
        self._set_frames(len(self.state.result.history.error) - 1, 0)
        self._on_frame({"new": 0})
        self.player.playing = True
        return True

    def show_clip(self, thetas: ArrayLike, targets: ArrayLike | None = None) -> None:
        """Browser view: a clip of poses (``(frames, n_dof)``, e.g. a drag) that the *play* widget and
        the *iteration* slider step through in the page — also in a static page, as numbers."""
        if self.mpl is not None:
            from ..errors import ParameterError

            raise ParameterError("show_clip needs the browser view (view='browser')")
        th = np.atleast_2d(np.asarray(thetas, dtype=float))
        self._set_frames(len(th) - 1, 0)
        self.browser_view.show_clip(th, targets)

    def __repr__(self) -> str:
        kind = "browser view" if self.mpl is None else ("ipympl" if self.live else "static images")
        return (f"ReachPanel({self.sk.name!r}, {self.chain.start} → {self.chain.end}, "
                f"method {self.state.settings.method!r}, {kind})")

