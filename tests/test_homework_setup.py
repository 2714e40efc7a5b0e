"""ikteach.homework_setup(): the homework's problem from the files shipped with the package — the
same skeleton, pose, chain and target as course_setup() on the course files, byte-for-byte copies
of them, and the homework's numbers (13 iterations at step 0.5)."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest

import ikteach
from ikteach.course.setup import HOMEWORK_TARGET

DATA = Path(__file__).resolve().parent / "data"  # course files ship here (CMU: mocap.cs.cmu.edu, NSF EIA-0196217)


def test_shipped_files_match_their_recorded_sha256() -> None:
    asf, amc = ikteach.homework_paths()
    readme = (asf.parent / "README.md").read_text()
    for p in (asf, amc):
        digest = hashlib.sha256(p.read_bytes()).hexdigest()
        assert f"{digest}  {p.name}" in readme, p.name
    assert "mocap.cs.cmu.edu" in readme and "NSF EIA-0196217" in readme


def test_homework_setup_is_the_homework() -> None:
    c = ikteach.homework_setup()
    assert c.homework and c.scale == 0.4
    assert (c.start, c.end) == ("lowerback", "rfingers")
    assert np.array_equal(c.target, HOMEWORK_TARGET)
    assert c.chain.n_dof == 19 and len(c.chain.bones) == 9
    r = ikteach.solve(c.sk, c.pose, c.target, chain=c.chain, method="pinv", step=0.5, tol=1e-3,
                      max_iter=10000)
    assert r.success and r.iterations == 13


@pytest.mark.skipif(not (DATA / "asf" / "nycu_skeleton.asf").is_file(), reason="no tests/data/asf/nycu_skeleton.asf")
def test_homework_setup_equals_course_setup_on_the_course_files(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("IKTEACH_ASF", str(DATA / "asf" / "nycu_skeleton.asf"))
    monkeypatch.setenv("IKTEACH_AMC", str(DATA / "amc" / "nycu_IK.amc"))
    monkeypatch.setenv("IKTEACH_SCALE", "0.4")
    for k in ("IKTEACH_START", "IKTEACH_END", "IKTEACH_TARGET", "IKTEACH_FRAME"):
        monkeypatch.delenv(k, raising=False)
    a, b = ikteach.homework_setup(), ikteach.course_setup()
    assert b.homework
    assert np.array_equal(a.pose.theta, b.pose.theta) and np.array_equal(a.target, b.target)
    assert a.sk.names == b.sk.names
    assert np.array_equal(ikteach.jacobian(a.sk, a.pose, a.chain), ikteach.jacobian(b.sk, b.pose, b.chain))


def test_missing_files_are_an_ikfileerror(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    from ikteach.course import homework

    monkeypatch.setattr(homework, "homework_paths", lambda: (tmp_path / "a.asf", tmp_path / "b.amc"))
    with pytest.raises(ikteach.IKFileError, match="not installed"):
        homework.homework_setup()
