"""No test asserts a duration: CI runs on a busy machine, where a test that passes only when the
machine is quiet is a coin toss. Speed is measured by ``benchmarks/`` (medians and ratios)."""

from __future__ import annotations

import re
from pathlib import Path

TESTS = Path(__file__).resolve().parent

# an assert that bounds a time from above (or a rate from below): what a slow machine breaks
_TIME = r"(?:\w*(?:elapsed|seconds|secs|took|duration|latency|wall)\w*|\bdt|\btimes|\w+_(?:s|ms))"
_RATE = r"\w*(?:fps|per_s|per_second|poses_per)\w*"
TIMED = re.compile(rf"assert\b.*(?:{_TIME}\)?\s*<=?\s*[\w.]|{_RATE}\)?\s*>=?\s*(?!0\b)[\w.])")


def timed_asserts(text: str) -> list[str]:
    return [f"{i}: {ln.strip()}" for i, ln in enumerate(text.splitlines(), 1)
            if TIMED.search(ln) and "noqa: timed" not in ln]


def test_the_pattern_finds_a_timed_assert() -> None:
    assert timed_asserts("    assert dt < 20.0, 'slow'")
    assert timed_asserts("    assert min(times_s) <= FIRST_VIEW_S")
    assert timed_asserts("assert fps >= 30")
    assert not timed_asserts("assert len(frames) == 100")
    assert not timed_asserts("assert res.seconds > 0 and res.message")  # a record's field, not a bound
    assert not timed_asserts("assert r.seconds_per_solve > 0")  # positive, not a bound


def test_no_test_asserts_a_duration() -> None:
    found = {p.relative_to(TESTS).as_posix(): hits for p in sorted(TESTS.rglob("*.py"))
             if p.name != Path(__file__).name and (hits := timed_asserts(p.read_text(encoding="utf-8")))}
    assert not found, f"tests that assert a duration (move the timing to benchmarks/): {found}"
