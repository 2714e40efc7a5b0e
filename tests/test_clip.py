"""FK of a whole clip in blocks (``kinematics/clip.py``) gives the reference FK's numbers."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import data_path

import ikteach
from ikteach.kinematics.clip import block_points, clip_bounds


def _clips() -> list[tuple[str, ikteach.Skeleton, np.ndarray]]:
    out = []
    sk, m = ikteach.load_default()
    out.append(("bundled", sk, m.frames))
    sk, m = ikteach.load_bvh(data_path("bvh/02_01.bvh"))
    out.append(("bvh", sk, m.frames))
    arm = ikteach.serial_chain([1.0, 0.5, 2.0, 0.7])
    out.append(("arm", arm, np.random.default_rng(3).normal(0, 1, (50, arm.n_dof))))
    return out


@pytest.mark.parametrize("case", _clips(), ids=lambda c: c[0])
def test_block_points_equal_forward_kinematics(case) -> None:
    _, sk, frames = case
    fk = ikteach.forward_kinematics(sk, frames)
    start, end = block_points(sk, frames)
    size = float(np.ptp(fk.end.reshape(-1, 3), axis=0).max()) or 1.0
    np.testing.assert_allclose(start.transpose(2, 0, 1), fk.start, rtol=0, atol=1e-12 * size)
    np.testing.assert_allclose(end.transpose(2, 0, 1), fk.end, rtol=0, atol=1e-12 * size)


@pytest.mark.parametrize("case", _clips(), ids=lambda c: c[0])
@pytest.mark.parametrize("budget", [1, 10_000, 64 * 2**20])
def test_clip_bounds_equal_the_bounding_box_whatever_the_block(case, budget: int) -> None:
    _, sk, frames = case
    lo, hi = ikteach.forward_kinematics(sk, frames).bounding_box()
    lo2, hi2 = clip_bounds(sk, frames, budget=budget)
    np.testing.assert_allclose(lo2, lo, rtol=0, atol=1e-12 * float(np.max(hi - lo)))
    np.testing.assert_allclose(hi2, hi, rtol=0, atol=1e-12 * float(np.max(hi - lo)))
