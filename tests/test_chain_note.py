"""course_setup() says which end bone the chain took, why, and how to choose another: on a BVH
skeleton without ``rfingers`` the default chain ends at the first of the deepest bones (CMU 02_01:
the LEFT hand's ``LeftHandIndex1``), and the first cell's print must say so."""

from __future__ import annotations

from pathlib import Path

import pytest

import ikteach

DATA = Path(__file__).resolve().parent / "data"  # CMU data: mocap.cs.cmu.edu, NSF EIA-0196217


def _setup(monkeypatch: pytest.MonkeyPatch, **env: str) -> ikteach.CourseSetup:
    for k in ("IKTEACH_ASF", "IKTEACH_AMC", "IKTEACH_SCALE", "IKTEACH_START", "IKTEACH_END",
              "IKTEACH_TARGET", "IKTEACH_FRAME"):
        monkeypatch.delenv(k, raising=False)
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    return ikteach.course_setup()


def test_the_bundled_chain_is_the_courses_right_hand(monkeypatch: pytest.MonkeyPatch) -> None:
    c = _setup(monkeypatch)
    text = str(c)
    assert text.splitlines()[0] == repr(c)
    assert "end bone rfingers: the course's default (the right hand's fingers)" in text
    assert "IKTEACH_END=lfingers" in text


BVH = DATA / "bvh" / "02_01.bvh"


@pytest.mark.skipif(not BVH.is_file(), reason=f"no {BVH}")
def test_on_a_bvh_the_print_says_the_chain_took_the_left_hand_and_how_to_change_it(
        monkeypatch: pytest.MonkeyPatch) -> None:
    c = _setup(monkeypatch, IKTEACH_ASF=str(BVH))
    assert c.end == "LeftHandIndex1"
    assert "end bone LeftHandIndex1: no 'rfingers'" in c.chain_note
    assert "first in the file of the 2 at depth 9 (LeftHandIndex1, RightHandIndex1)" in c.chain_note
    assert "IKTEACH_END=RightHandIndex1" in str(c)
    right = _setup(monkeypatch, IKTEACH_ASF=str(BVH), IKTEACH_END="RightHandIndex1")
    assert right.end == "RightHandIndex1" and "set by IKTEACH_END" in right.chain_note
    assert "IKTEACH_END=LeftHandIndex1" in right.chain_note


def test_a_chosen_start_is_named(monkeypatch: pytest.MonkeyPatch) -> None:
    c = _setup(monkeypatch, IKTEACH_START="rclavicle")
    assert "start bone rclavicle: set by IKTEACH_START" in c.chain_note


def test_homework_setup_still_builds_without_a_note() -> None:
    c = ikteach.homework_setup()
    assert str(c) == repr(c) or "rfingers" in c.chain_note


WILD = DATA / "wild" / "bvh" / "pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh"


@pytest.mark.skipif(not WILD.is_file(), reason=f"no {WILD}")
def test_the_suggested_other_end_is_the_mirror_image(monkeypatch: pytest.MonkeyPatch) -> None:
    c = _setup(monkeypatch, IKTEACH_ASF=str(WILD))
    assert c.end == "LeftHandThumb1" and "IKTEACH_END=RightHandThumb1" in c.chain_note
    assert "the 4 at depth 6" in c.chain_note
