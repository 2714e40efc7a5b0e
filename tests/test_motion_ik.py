"""ikteach.ik.motion: blend weights, held clips, limb ends, a reach blended into a clip."""

from __future__ import annotations

import numpy as np
import pytest

import ikteach
from ikteach.ik import motion as MI


def test_blend_weights_shape_and_ends():
    w = MI.blend_weights(100, 20, 80, 10)
    assert w.shape == (100,)
    assert np.all(w[:21] == 0) and np.all(w[80:] == 0)
    assert np.all(w[30:71] == 1)
    assert np.all(np.diff(w[20:31]) > 0) and np.all(np.diff(w[70:81]) < 0)
    assert w[25] == pytest.approx(0.5)


@pytest.mark.parametrize("args", [(10, 5, 8, 2), (10, -1, 8, 1), (10, 0, 8, 0)])
def test_blend_weights_rejects_bad_ranges(args):
    with pytest.raises(ValueError):
        MI.blend_weights(*args)


def test_smoothstep():
    assert MI.smoothstep([-1, 0, 0.5, 1, 2]).tolist() == [0, 0, 0.5, 1, 1]


def test_hold_motion():
    cs = ikteach.course_setup()
    m = MI.hold_motion(cs.pose, 7)
    assert m.n_frames == 7 and np.all(m.frames == cs.pose.theta)


def test_extremities_by_name_and_fallback():
    cs = ikteach.course_setup()
    ext = MI.extremities(cs.sk)
    assert ext == {"right_hand": "rfingers", "left_hand": "lfingers", "right_foot": "rtoes", "left_foot": "ltoes"}
    arm = ikteach.serial_chain([1.0, 1.0], directions=[(0, 1, 0), (0, 1, 0)])
    ext2 = MI.extremities(arm)
    assert set(ext2) == {"right_hand", "left_hand", "right_foot", "left_foot"}
    assert MI.pick_bone(cs.sk, "nope", "RHAND") == "rhand"
    assert MI.pick_bone(cs.sk, "nope") is None


def test_reach_in_motion_reaches_and_leaves_the_rest_alone():
    cs = ikteach.course_setup()
    sk, ch = cs.sk, cs.chain
    motion = cs.motion if cs.motion.n_frames >= 40 else MI.hold_motion(cs.pose, 40)
    n = min(motion.n_frames, 60)
    motion = ikteach.Motion(sk, motion.frames[:n])
    fk = ikteach.forward_kinematics(sk, motion.frames)
    pivot = fk.start_of(ch.first_pivot)
    goal = pivot + 0.6 * ch.reach * np.array([0.0, 0.3, 1.0]) / np.linalg.norm([0.0, 0.3, 1.0])
    tol = 1e-4 * ch.reach
    res = MI.reach_in_motion(sk, motion, ch, goal, start=10, stop=n - 10, ramp=8, tol=tol, max_iter=100,
                             method="lm")
    full = MI.frames_where(res.weights)
    assert len(full) > 0 and res.goal_error.shape == (len(full),)
    assert res.goal_error.max() < tol
    untouched = res.weights == 0
    assert np.array_equal(res.motion.frames[untouched], motion.frames[untouched])
    assert res.frames_solved == int((res.weights > 0).sum())
    assert np.abs(np.diff(res.motion.frames, axis=0)).max() < 0.3
    with pytest.raises(ValueError):
        MI.reach_in_motion(sk, motion, ch, np.zeros((3, 3)), start=10, stop=n - 10, ramp=8)


def test_reach_in_motion_goal_as_function():
    cs = ikteach.course_setup()
    ch = cs.chain
    motion = MI.hold_motion(cs.pose, 20)
    x0 = ikteach.forward_kinematics(cs.sk, cs.pose).end_of(ch.end)
    res = MI.reach_in_motion(cs.sk, motion, ch, lambda f: x0 + [0.0, 0.01 * ch.reach, 0.0], start=2, stop=18, ramp=4,
                             tol=1e-5 * ch.reach, method="lm")
    assert res.goal_error.max() < 1e-5 * ch.reach
