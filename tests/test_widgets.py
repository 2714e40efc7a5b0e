"""ReachPanel in plain Python: every control re-solves from the current pose and redraws.

Setting a widget's ``value`` fires its observers synchronously (TOOLCHAIN.md), so these tests run
the same callbacks the browser would. Pixels come from the Agg canvas of the skeleton view.
"""

from __future__ import annotations

import importlib.util
import os

os.environ["MPLBACKEND"] = "Agg"

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import re  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402

import ipywidgets as W  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import ikteach  # noqa: E402
from ikteach.viz.widgets import READOUT_CLASS, ReachPanel, default_chain_bones, fmt_number  # noqa: E402


@pytest.fixture(scope="module")
def humanoid():
    return ikteach.load_default()


def make_panel(sk, pose, **kw):
    """A panel that moves visibly on every change: far target, one small iteration per change."""
    e = ikteach.forward_kinematics(sk, pose).end_of("rfingers")
    kw.setdefault("target", e + [0.25, 0.35, 0.2])
    kw.setdefault("step", 0.3)
    kw.setdefault("max_iter", 1)
    return ReachPanel(sk, pose, live=False, **kw)


@pytest.fixture()
def panel(humanoid):
    sk, motion = humanoid
    p = make_panel(sk, motion.pose(0))
    p.solve()
    return p


def snapshot(p):
    return (np.array(p.pose.theta), np.nan_to_num(p.artist.data("chain")).copy(),
            np.nan_to_num(p.artist.data("bones")).copy(), p.render(), p.n_solves)


CHANGES = [
    ("x", lambda p: p.x.value + 0.05),
    ("y", lambda p: p.y.value - 0.05),
    ("z", lambda p: p.z.value + 0.05),
    ("start", lambda p: "upperback"),
    ("end", lambda p: "rhand"),
    ("method", lambda p: "pinv"),
    ("step", lambda p: 0.5),
    ("lam", lambda p: 0.2),
    ("tol", lambda p: 2e-4),
    ("max_iter", lambda p: 2),
]


@pytest.mark.parametrize("key,value", CHANGES, ids=[c[0] for c in CHANGES])
def test_each_control_resolves_and_redraws(panel, key, value):
    before = snapshot(panel)
    prev_pose = panel.pose
    w = panel.controls[key]
    w.value = value(panel)
    theta, chain_pts, bone_pts, px, n = snapshot(panel)
    assert n == before[4] + 1, "the change did not solve"
    assert not np.allclose(theta, before[0]), "the solved pose did not change"
    assert not (np.array_equal(chain_pts, before[1]) and np.array_equal(bone_pts, before[2])), \
        "the drawn lines did not move"
    assert (px != before[3]).any(), "the canvas pixels did not change"
    # warm start: the solve began at the pose shown before the change
    np.testing.assert_allclose(panel.result.history.poses[0], prev_pose.theta)
    assert panel.message_text == ""
    assert panel.view.value[:8] == b"\x89PNG\r\n\x1a\n"  # the image the inline path shows


def test_switching_method_or_bones_resolves(panel):
    panel.method_w.value = "transpose"
    assert panel.result.method == "transpose"
    panel.method_w.value = "ccd"
    assert panel.result.method == "ccd"
    panel.end_w.value = "lhand"
    assert panel.result.chain.end == "lhand" and panel.chain.end == "lhand"
    assert panel.artist.end_bone == "lhand"
    np.testing.assert_allclose(panel.artist.data("end")[0],
                               ikteach.forward_kinematics(panel.sk, panel.pose).end_of("lhand"))
    panel.start_w.value = "thorax"
    assert panel.result.chain.start == "thorax"


def test_every_method_is_offered(panel):
    assert set(ikteach.SOLVERS) <= set(panel.method_w.options)


@pytest.mark.parametrize("key,bad", [("step", float("nan")), ("step", 50.0), ("step", -1.0),
                                     ("lam", float("nan")), ("lam", -0.5), ("tol", float("inf")), ("tol", 0.0),
                                     ("max_iter", 0), ("x", float("nan"))])
def test_bad_values_show_a_message_and_keep_the_pose(panel, key, bad):
    theta, chain_pts, _, px, n = snapshot(panel)
    panel.controls[key].value = bad
    assert panel.message_text, "no message for a bad value"
    assert panel.message.value and "keeping" in panel.message_text
    assert panel.n_solves == n
    np.testing.assert_array_equal(panel.pose.theta, theta)
    np.testing.assert_array_equal(np.nan_to_num(panel.artist.data("chain")), chain_pts)
    # other changes keep working with the last good value; a good value clears the message
    good = {"step": 0.4, "lam": 0.15, "tol": 5e-4, "max_iter": 3, "x": panel.x.min + 0.6 * (panel.x.max - panel.x.min)}
    panel.controls[key].value = good[key]
    assert panel.message_text == ""
    assert panel.n_solves == n + 1


def test_set_target_and_out_of_range(panel):
    t = panel.target + [0.02, -0.03, 0.01]
    res = panel.set_target(*t)
    assert res is panel.result and res is not None
    np.testing.assert_allclose(res.target[0], t)
    np.testing.assert_allclose([panel.x.value, panel.y.value, panel.z.value], t)
    theta = np.array(panel.pose.theta)
    n = panel.n_solves
    assert panel.set_target(1e6, 0.0, 0.0) is None
    assert "outside the slider range" in panel.message_text
    assert panel.set_target(float("nan"), 1.0, 0.0) is None
    assert "finite" in panel.message_text
    assert panel.n_solves == n
    np.testing.assert_array_equal(panel.pose.theta, theta)


def test_solve_converges_and_readout(humanoid):
    sk, motion = humanoid
    p = ReachPanel(sk, motion.pose(0), live=False)  # defaults: dls, step 1, 100 iterations
    assert p.chain.start == "lowerback" and p.chain.end == "rfingers"
    res = p.solve_button.click() or p.result
    assert res.success and res.reason == "converged"
    e = ikteach.forward_kinematics(sk, p.pose).end_of("rfingers")
    assert np.linalg.norm(e - p.target) < 1e-3
    assert READOUT_CLASS in p.readout._dom_classes
    text = p.readout_text
    assert f"iterations: {res.iterations}" in text and "reason: converged" in text
    assert f"error: {fmt_number(res.error)}" in text
    assert text.isascii()
    m = re.search(r'class="ikteach-error">([^<]*)<', p.readout.value)
    assert m and float(m.group(1)) == pytest.approx(res.error, rel=1e-3)
    # the error curve has one point per recorded error
    pts = re.search(r'<polyline points="([^"]*)"', p.error_curve.value).group(1).split()
    assert len(pts) == max(len(res.history.error), 2)


def test_buttons_iterate_reset_play(panel):
    panel.iterate_button.click()
    assert panel.result.iterations == 1
    panel.max_iter_w.value = 30
    res = panel.result
    assert res.iterations > 1 and res.history.poses is not None
    assert panel.play() is True
    assert panel.player.playing and panel.frame_w.max == res.iterations
    np.testing.assert_allclose(panel.artist.theta, res.history.poses[0])
    panel.frame_w.value = 3
    np.testing.assert_allclose(panel.artist.theta, res.history.poses[3])
    panel.player.value = 5  # the Play widget drives the scrubber
    assert panel.frame_w.value == 5
    np.testing.assert_allclose(panel.artist.theta, res.history.poses[5])
    assert panel.pose is res.pose  # playback does not change the pose the next solve starts from
    panel.reset_button.click()
    np.testing.assert_array_equal(panel.pose.theta, panel.pose0.theta)
    np.testing.assert_allclose(panel.artist.theta, panel.pose0.theta)
    assert panel.result is None
    assert panel.play() is False and "solve first" in panel.readout_text


def test_widget_tree_and_display(panel):
    assert isinstance(panel.widget, W.VBox)
    assert hasattr(panel, "_ipython_display_")

    def walk(w):
        yield w
        for c in getattr(w, "children", ()):
            yield from walk(c)

    inside = list(walk(panel.widget))
    for w in (panel.x, panel.y, panel.z, panel.start_w, panel.end_w, panel.method_w, panel.step_w, panel.lam_w,
              panel.tol_w, panel.max_iter_w, panel.solve_button, panel.iterate_button, panel.reset_button,
              panel.play_button, panel.readout, panel.view, panel.error_curve):
        assert any(w is v for v in inside)
    assert not panel.x.continuous_update  # inline fallback: update on release


def test_slider_ranges_hold_the_skeleton_and_the_reach(humanoid):
    sk, motion = humanoid
    p = ReachPanel(sk, motion.pose(0), live=False)
    lo, hi = ikteach.forward_kinematics(sk, motion.pose(0)).bounding_box()
    for k, s in enumerate((p.x, p.y, p.z)):
        assert s.min <= lo[k] and hi[k] <= s.max
        assert s.min <= p.target[k] <= s.max


def test_default_bones_when_missing(data):
    sk, motion = ikteach.load_bvh(data / "bvh" / "02_01.bvh")
    s, e = default_chain_bones(sk)
    assert sk.parent[sk.index(s)] == 0  # the root's child ...
    assert not sk.children(e) and sk.depth(e) == max(sk.depth(n) for n in sk.names)  # ... to the deepest leaf
    assert s in sk.ancestors(e)
    p = ReachPanel(sk, motion.pose(0), live=False)
    assert (p.chain.start, p.chain.end) == (s, e)
    res = p.solve()
    assert res.success


def test_course_files(data):
    sk = ikteach.load_asf(data / "asf" / "nycu_skeleton.asf", scale=0.4)
    motion = ikteach.load_amc(data / "amc" / "nycu_IK.amc", sk)
    p = ReachPanel(sk, motion.pose(0), target=[-0.0692501, 3.85358, -1.63441], method="pinv", step=0.1,
                   max_iter=10000, live=False)
    res = p.solve()
    assert res.success and res.error < 1e-3
    assert p.chain.n_dof == 19


def test_live_path_uses_ipympl_canvases():
    # find, not import: importing ipympl makes it matplotlib's backend in this process, and every
    # later panel of the same pytest worker would then default to the matplotlib view
    if importlib.util.find_spec("ipympl") is None:
        pytest.skip("ipympl is the [lab] extra's live backend")
    code = (
        "import matplotlib; matplotlib.use('module://ipympl.backend_nbagg')\n"
        "import ikteach, numpy as np\n"
        "from ipympl.backend_nbagg import Canvas\n"
        "sk, m = ikteach.load_default()\n"
        "p = ikteach.ReachPanel(sk, m.pose(0))\n"
        "assert p.live and isinstance(p.view, Canvas), type(p.view)\n"
        "assert p.x.continuous_update\n"
        "r = p.set_target(*(p.target + [0.03, 0.0, 0.0]))\n"
        "assert r is not None and r.success, r\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         env={**os.environ, "MPLBACKEND": "module://ipympl.backend_nbagg"})
    assert out.returncode == 0 and "ok" in out.stdout, out.stderr


def test_fmt_number_is_plain():
    assert fmt_number(12) == "12"
    assert fmt_number(0.00081234) == "0.0008123"
    assert fmt_number(-1.5e-7) == "-1.5e-07"


# --- the browser view (three.js in the page; the kernel sends numbers) ------------------------------
def browser_panel(humanoid, **kw):
    sk, motion = humanoid
    return ReachPanel(sk, motion.pose(0), view="browser", **kw)


def test_browser_view_sends_numbers_not_images(humanoid):
    from ikteach.viz.reach_state import joint_points

    p = browser_panel(humanoid)
    assert p.view_name == "browser" and p.live and p.x.continuous_update
    res = p.solve()
    v = p.browser_view
    pts = np.array(v.points).reshape(-1, 3)
    np.testing.assert_allclose(pts, joint_points(p.sk, res.pose.theta))
    fk = ikteach.forward_kinematics(p.sk, res.pose)
    np.testing.assert_allclose(pts[v.end_bone + 1], fk.end_of("rfingers"))
    for i, s in enumerate(v.segs):  # each bone is the segment parent's end -> its end
        np.testing.assert_allclose(pts[s], fk.start[i], atol=1e-12)
    assert {p.sk.names[i] for i in v.chain_bones} == set(p.chain.bones)
    np.testing.assert_allclose(v.solved_target, p.target)
    state = v.get_state()
    assert not any(isinstance(x, bytes | bytearray | memoryview) for x in state.values()), "no images"
    assert "three" in v._esm[:200] and len(v._esm) < 800_000


def test_browser_view_bundle_is_built_from_its_source():
    import hashlib
    from importlib import resources

    static = resources.files("ikteach.viz") / "static"
    first = (static / "reach_view.bundle.js").read_text().splitlines()[0]
    for name in ("reach_view.js", "view_scene.js", "page_readout.js", "page_settings.js", "page_a11y.js", "ik.js"):
        digest = hashlib.sha256((static / name).read_bytes()).hexdigest()
        assert f"{name} sha256 {digest}" in first, f"{name} changed: run python tools/build_view_js.py"
    body = (static / "reach_view.bundle.js").read_text()
    assert "import(" not in body.replace("import(URL", "") and "cdn" not in body.lower(), "no module from elsewhere"
    assert (static / "three.LICENSE").read_text().startswith("The MIT License")


def test_a_site_imports_the_bundle_instead_of_inlining_it(monkeypatch):
    from ikteach.viz import skeleton_view as sv

    monkeypatch.setenv("IKTEACH_VIEW_ESM", "site")
    loader = sv.view_esm()
    assert len(loader) < 500 and sv.SITE_BUNDLE in loader and sv.SITE_BASE_VAR in loader
    assert "export default" in loader and "three" not in loader
    monkeypatch.delenv("IKTEACH_VIEW_ESM")
    assert sv.view_esm() == sv.view_asset("reach_view.bundle.js")


def page_request(p, seq, t, theta0=None, **settings):
    """The message a page that solved ``t`` from ``theta0`` sends (see ikteach.viz.page_link)."""
    s = {**{k: v for k, v in p.settings.items() if k != "target"}, **settings}
    th = p.pose0.theta if theta0 is None else theta0
    return {"type": "solve", "seq": seq, "gen": p.browser_view.gen, "t": [float(v) for v in t],
            "theta0": [float(v) for v in th], "settings": s, "max_iter": s["max_iter"]}


def test_the_page_solves_and_the_kernel_repeats_its_request(humanoid):
    p = browser_panel(humanoid, method="lm", tol=1e-5)
    v = p.browser_view
    assert p.page_solves and v.page_solve == "" and v.chain_model["format"] == "ikteach.page_model"
    assert v.theta0 == list(p.pose0.theta) and set(v.controls) >= {"method", "step", "lam", "tol", "max_iter",
                                                                      "limits", "warm_start", "readout", "curve"}
    readout_before = p.readout.value
    t = p.target + [0.04, -0.03, 0.02]
    theta0 = p.pose0.theta + 0.01
    p._on_view_msg(v, page_request(p, 1, t, theta0, method="pinv", step=0.7), [])
    direct = ikteach.solve(p.sk, theta0, t, chain=p.chain, method="pinv", step=0.7, tol=1e-5, max_iter=100)
    assert v.ack == 1 and v.pose_by == "page" and v.answer["seq"] == 1
    np.testing.assert_allclose(v.answer["theta"], direct.pose.theta, atol=1e-12)
    assert v.answer["reason"] == direct.reason and v.answer["iterations"] == direct.iterations
    assert p.settings["method"] == "pinv" and p.settings["step"] == 0.7
    # the page wrote its own readout for this solve: the kernel keeps the numbers, not the widget
    assert p.readout.value == readout_before and f"iterations: {direct.iterations}" in p.readout_text
    # a bad request: a one-line message, acknowledged, the pose kept
    shown = p.pose.theta.copy()
    p._on_view_msg(v, {**page_request(p, 2, t), "t": [float("nan"), 0.0, 0.0]}, [])
    assert v.ack == 2 and "finite" in v.answer["message"] and "\n" not in v.answer["message"]
    np.testing.assert_allclose(p.pose.theta, shown)
    p._on_view_msg(v, {**page_request(p, 3, t), "t": [1.0, 2.0]}, [])
    assert v.ack == 3 and "three numbers" in v.answer["message"]
    p._on_view_msg(v, page_request(p, 4, t, method="no_such_rule"), [])
    assert v.ack == 4 and "unknown method" in v.answer["message"] and p.settings["method"] == "pinv"
    # code moved the target since the page asked: stale, acknowledged, not solved
    n = p.n_solves
    msg = page_request(p, 5, t)
    p.set_target(*(p.target + [0.0, 0.01, 0.0]))
    p._on_view_msg(v, msg, [])
    assert v.ack == 5 and "theta" not in v.answer and "moved the target" in v.answer["message"]
    assert p.n_solves == n + 1


def as_page_sends(w, **state):
    """Set ``w``'s traits as a page's update message does (ipywidgets locks them meanwhile)."""
    w.set_state(state)


def test_the_play_widget_and_iteration_slider_are_the_pages_while_it_solves(humanoid):
    """The kernel's answers to page solves do not touch the play widget or the iteration slider
    (the page sets them for its own, newer solve, and saves them with its text); the page moving
    the slider to the end of its solve draws and sends nothing; a scrub does; *play* sets the
    kernel's count of the solve it plays."""
    p = browser_panel(humanoid, method="lm", tol=1e-5)
    v = p.browser_view
    sent = []
    v.observe(lambda ch: sent.append(ch["name"]), names=["frames"])
    p.frame_w.observe(lambda ch: sent.append("frame_w." + ch["name"]), names=["max", "value"])
    p.player.observe(lambda ch: sent.append("player." + ch["name"]), names=["max", "value"])
    t = p.target + [0.05, -0.04, 0.02]
    p._on_view_msg(v, page_request(p, 1, t, max_iter=30), [])
    res = p.result
    assert v.ack == 1 and res.iterations > 2 and sent == [], sent
    curve = p.error_curve.value
    n = res.iterations - 1  # the page's own solve (newer) took another count
    as_page_sends(p.frame_w, max=n, value=n)
    as_page_sends(p.player, max=n, value=n)
    assert p.frame_w.max == n and p.player.value == n and v.frames == "" and p.error_curve.value == curve
    as_page_sends(p.frame_w, value=1)  # a person scrubs: the kernel sends its clip
    assert v.frames != "" and p.error_curve.value != curve
    assert p.play() is True and p.frame_w.max == p.player.max == res.iterations and p.frame_w.value == 0


def test_a_change_from_a_page_that_solves_is_not_solved_again(humanoid):
    p = browser_panel(humanoid)
    p.solve()
    n = p.n_solves
    with p.step_w._lock_property(value=0.5):
        p.step_w.value = 0.5  # as a page sends it
    assert p.settings["step"] == 0.5 and p.n_solves == n
    with p.method_w._lock_property(index=1):
        p.method_w.index = 1
    assert p.settings["method"] == p.method_w.value and p.n_solves == n
    p.tol_w.value = 2e-3  # code in a cell: the kernel solves
    assert p.n_solves == n + 1


def test_a_python_rule_is_solved_by_the_kernel_and_the_panel_says_so(humanoid):
    def my_rule(J, e, **_params):
        return J.T @ np.linalg.solve(J @ J.T + 1e-2 * np.eye(J.shape[0]), e)

    p = browser_panel(humanoid, method=my_rule)
    assert not p.page_solves and "my_rule is a Python function" in p.browser_view.page_solve
    assert "my_rule" in p.method_w.options
    res = p.solve()
    assert res is not None and res.iterations > 0
    p.method_w.value = "dls"  # a rule the page has: the page solves again
    assert p.page_solves
    q = browser_panel(humanoid, jacobian=lambda sk, theta, chain: ikteach.jacobian(sk, theta, chain))
    assert not q.page_solves and "jacobian=" in q.browser_view.page_solve


def test_requests_from_the_page_coalesce_and_stale_ones_drop(humanoid):
    p = browser_panel(humanoid)
    p.solve()
    v = p.browser_view
    n = p.n_solves
    t1 = p.target + [0.03, 0.0, 0.0]
    p._on_view_msg(v, {"type": "target", "seq": 1, "gen": v.gen, "t": list(t1)}, [])
    assert p.n_solves == n + 1 and v.ack == 1
    np.testing.assert_allclose(p.target, t1)
    # an older request arriving late is dropped (acknowledged, not solved)
    p._on_view_msg(v, {"type": "target", "seq": 1, "gen": v.gen, "t": list(t1 + 0.02)}, [])
    assert p.n_solves == n + 1
    # code moved the target since the page asked: the page's request is stale
    gen = v.gen
    p.set_target(*(t1 - [0.0, 0.03, 0.0]))
    assert v.gen == gen + 1
    p._on_view_msg(v, {"type": "target", "seq": 2, "gen": gen, "t": list(t1 + 0.05)}, [])
    assert p.n_solves == n + 2 and v.ack == 2
    # the same target again (a slider snapping onto its grid): acknowledged, no solve
    p._on_view_msg(v, {"type": "target", "seq": 3, "gen": v.gen, "t": list(p.target + 1e-9)}, [])
    assert p.n_solves == n + 2 and v.ack == 3
    # a bad target: a message, the pose kept, acknowledged
    p._on_view_msg(v, {"type": "target", "seq": 4, "gen": v.gen, "t": [float("nan"), 0.0, 0.0]}, [])
    assert "finite" in p.message_text and v.ack == 4 and p.n_solves == n + 2


def test_parameter_change_after_convergence_compares_from_the_start_pose(humanoid):
    p = browser_panel(humanoid, method="dls")
    p.set_target(*(p.target + [0.05, 0.02, 0.0]))
    p.solve()
    assert p.result.iterations == 0  # converged: a warm solve has nothing left to do
    p.method_w.value = "pinv"
    res = p.result
    assert res.method == "pinv" and res.iterations > 0
    np.testing.assert_allclose(res.history.poses[0], p.pose0.theta)  # from the start pose
    assert "start pose" in p.readout_text
    p.warm_w.value = True  # warm start: continue from the pose shown
    shown = p.pose.theta.copy()
    p.step_w.value = 0.5
    np.testing.assert_allclose(p.result.history.poses[0], shown)
    p.limits_w.value = True
    assert p.settings["limits"] and p.solve_kw["limits"]


def test_play_sends_the_solve_as_a_clip_of_poses(humanoid):
    import base64

    from ikteach.viz.reach_state import joint_points

    p = browser_panel(humanoid, step=0.3, max_iter=20)
    p.set_target(*(p.target + [0.1, 0.1, 0.0]))
    res = p.result
    assert p.play()
    raw = np.frombuffer(base64.b64decode(p.browser_view.frames), dtype="<f4").reshape(len(res.history.poses), -1, 3)
    np.testing.assert_allclose(raw, joint_points(p.sk, res.history.poses), atol=1e-5)
    p.frame_w.value = 3
    assert np.allclose(p.artist.theta, res.history.poses[3])
    p.show_clip(res.history.poses[::2], np.repeat(p.target[None], len(res.history.poses[::2]), axis=0))
    assert p.frame_w.max == len(res.history.poses[::2]) - 1


def test_jacobian_arrows_and_ellipsoid(humanoid):
    p = browser_panel(humanoid)
    p.solve()
    p.jac_w.value = True
    p.ell_w.value = True
    v = p.browser_view
    J = ikteach.jacobian(p.sk, p.pose, p.chain)
    np.testing.assert_allclose(np.array(v.jac).reshape(-1, 3), J[:3].T)
    axes = np.array(v.ell).reshape(3, 3)  # rows sigma_i u_i:  sum a a^T = J J^T
    np.testing.assert_allclose(axes.T @ axes, J[:3] @ J[:3].T, atol=1e-12)
    assert v.show_jac and v.show_ell


def test_course_panel_in_the_browser_view_has_whole_labels(data):
    sk = ikteach.load_asf(data / "asf" / "nycu_skeleton.asf", scale=0.4)
    p = ReachPanel(sk, ikteach.load_amc(data / "amc" / "nycu_IK.amc", sk).pose(0), view="browser")
    assert p.lam_w.description.startswith("λ (file units")
    assert p.lam_w.style.description_width == "initial"  # the label takes its own width: never cut
