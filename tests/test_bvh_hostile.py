"""Hostile BVH files: each one either loads correctly or raises an IKFileError naming file, line and
problem; the command line exits 2 with one ``ikteach: error: …`` line and no traceback; and random
mutations of real files from every writer never raise anything else.

The cases start from a real file (fairmotion's ``sinusoidal.bvh``: 4 joints, 15 channels, 120
frames; lines 1-21 the hierarchy, 22 ``MOTION``, 23 ``Frames: 120``, 24 ``Frame Time``, 25-144
the frames).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ikteach
from ikteach import cli

WILD = Path(__file__).resolve().parent / "data" / "wild" / "bvh"
BASE = WILD / "fairmotion_sinusoidal.bvh"
Lines = list[str]
MOTION, FRAMES, FRAME_TIME, FIRST = 22, 23, 24, 25  # line numbers in BASE


def base() -> Lines:
    return BASE.read_text().splitlines()


def text(L: Lines, end: str = "\n") -> bytes:
    return (end.join(L) + end).encode()


def reference() -> tuple[ikteach.Skeleton, ikteach.Motion]:
    return ikteach.load_bvh(BASE)


def _same(sk: ikteach.Skeleton, m: ikteach.Motion) -> None:
    sk0, m0 = reference()
    assert sk.names == sk0.names and sk.dof_names == sk0.dof_names
    np.testing.assert_array_equal(sk.offset, sk0.offset)
    np.testing.assert_array_equal(m.frames, m0.frames)
    assert m.frame_time == m0.frame_time


# -- files that must load ---------------------------------------------------------------------------


def _nested(n: int, wide: bool) -> bytes:
    L = ["HIERARCHY", "ROOT r", "{", "OFFSET 0 0 0", "CHANNELS 6 Xposition Yposition Zposition Zrotation "
         "Xrotation Yrotation"]
    for i in range(n):
        L += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 1 Xrotation"]
        if wide:
            L.append("}")
    L += ["}"] * ((0 if wide else n) + 1)
    L += ["MOTION", "Frames: 2", "Frame Time: 0.1", " ".join(["0"] * (n + 6)), " ".join(["1"] * (n + 6))]
    return text(L)


def _check_wide(sk: ikteach.Skeleton, m: ikteach.Motion) -> None:
    assert sk.n_bones == 2001 and m.n_frames == 2
    assert np.isfinite(ikteach.forward_kinematics(sk, m).end).all()


def _check_zero_frames(sk: ikteach.Skeleton, m: ikteach.Motion) -> None:
    assert m.n_frames == 0 and m.frames.shape == (0, sk.n_dof) and sk.n_bones == 4


def _check_huge_offset(sk: ikteach.Skeleton, m: ikteach.Motion) -> None:
    i = sk.index("child2")
    assert sk.offset[i, 0] == -1e200
    assert sk.bone("child1").length == pytest.approx(1e200)  # norm without overflow (1e200² = inf)
    fk = ikteach.forward_kinematics(sk, m)
    assert np.isfinite(fk.start).all() and np.isfinite(fk.end).all()


def _check_spaces_and_latin1(sk: ikteach.Skeleton, m: ikteach.Motion) -> None:
    assert "left upper arm" in sk.names and "coude_é" in sk.names and m.n_frames == 120


def _lower_keywords(L: Lines) -> bytes:
    words = ("HIERARCHY", "ROOT", "JOINT", "OFFSET", "CHANNELS", "MOTION", "Frames:", "Frame Time:")
    out = []
    for s in L:
        for w in words:
            s = s.replace(w, w.lower())
        out.append(s.replace("position", "POSITION").replace("rotation", "ROTATION"))
    return text(out)


def _rename(L: Lines) -> bytes:
    L = list(L)
    L[5] = "\tJOINT left upper arm"
    L[9] = "\t\tJOINT coude_é"
    return "\n".join(L).encode("latin-1") + b"\n"


def _frame_time(t: float) -> Callable[[ikteach.Skeleton, ikteach.Motion], None]:
    def check(sk: ikteach.Skeleton, m: ikteach.Motion) -> None:
        sk0, m0 = reference()
        np.testing.assert_array_equal(m.frames, m0.frames)
        assert m.frame_time == t and math.isfinite(1.0 / m.frame_time) and math.isfinite(m.n_frames * t)
    return check


@dataclass(frozen=True)
class Loads:
    make: Callable[[Lines], bytes]
    check: Callable[[ikteach.Skeleton, ikteach.Motion], None] = _same


LOADS: dict[str, Loads] = {
    "utf8-bom": Loads(lambda L: b"\xef\xbb\xbf" + text(L)),
    "utf16-le-bom": Loads(lambda L: ("\ufeff" + "\n".join(L) + "\n").encode("utf-16-le")),
    "utf16-be-bom": Loads(lambda L: ("\ufeff" + "\n".join(L) + "\n").encode("utf-16-be")),
    "utf16-le-no-bom": Loads(lambda L: ("\n".join(L) + "\n").encode("utf-16-le")),
    "utf32-bom": Loads(lambda L: ("\n".join(L) + "\n").encode("utf-32")),
    "crlf": Loads(lambda L: text(L, "\r\n")),
    "cr-only": Loads(lambda L: text(L, "\r")),
    "tabs-everywhere": Loads(lambda L: text([s.replace(" ", "\t") for s in L])),
    "lowercase-keywords-uppercase-channels": Loads(_lower_keywords),
    "braces-on-the-name-line": Loads(lambda L: text([s for s in ("\n".join(L).replace("\n\t{", " {")
                                                                 .replace("base\n{", "base {")).split("\n")])),
    "blank-lines-between-frames": Loads(lambda L: text(L[:40] + ["", "   "] + L[40:] + ["", ""])),
    "no-newline-at-the-end": Loads(lambda L: "\n".join(L).encode()),
    "zero-frames": Loads(lambda L: text(L[:FRAMES - 1] + ["Frames: 0", L[FRAME_TIME - 1]]), _check_zero_frames),
    "2000-joints-wide": Loads(lambda L: _nested(2000, wide=True), _check_wide),
    "offset-1e200": Loads(lambda L: text(L[:11] + ["\t\t\tOFFSET -1e200 0.0 0.0"] + L[12:]), _check_huge_offset),
    "names-with-spaces-and-latin1": Loads(_rename, _check_spaces_and_latin1),
    "frame-time-1e6": Loads(lambda L: text(L[:23] + ["Frame Time: 1e6"] + L[24:]), _frame_time(1e6)),
    "frame-time-smallest-normal": Loads(lambda L: text(L[:23] + ["Frame Time: 2.2250738585072014e-308"] + L[24:]),
                                        _frame_time(2.2250738585072014e-308)),
    "numbers-of-every-spelling": Loads(lambda L: text(L[:30] + [L[30].replace("-3.0", "-3.", 1)
                                                                .replace("0.0", "+.0e+0", 1)] + L[31:])),
}


# -- files that must be refused (line, phrase) --------------------------------------------------------


def _two_roots(L: Lines) -> tuple[bytes, int, str]:
    return text(L[:21] + L[1:21] + L[21:]), 22, "a second ROOT is not supported"


def _cut_frame(L: Lines) -> tuple[bytes, int, str]:
    last = L[-1]
    return text(L[:-1]) + last[: len(last) // 2].encode(), len(L), "has 8 values; the hierarchy has 15"


Fails = Callable[[Lines], tuple[bytes, "int | None", str]]

FAILS: dict[str, Fails] = {
    "two-roots": _two_roots,
    "missing-closing-brace": lambda L: (text(L[:19] + L[20:]), MOTION - 1, "unbalanced braces"),
    "extra-closing-brace": lambda L: (text(L[:21] + ["}"] + L[21:]), 22, "unexpected '}' after the hierarchy"),
    "frame-count-too-small": lambda L: (text(L[:22] + ["Frames: 119"] + L[23:]), 144, "beyond 'Frames: 119'"),
    "frame-count-too-large": lambda L: (text(L[:22] + ["Frames: 121"] + L[23:]), FRAMES,
                                        "only 120 frame lines follow"),
    "frame-count-absurd": lambda L: (text(L[:22] + ["Frames: 1000000000000"] + L[23:]), FRAMES, "has room for at most"),
    "frame-count-negative": lambda L: (text(L[:22] + ["Frames: -3"] + L[23:]), FRAMES, "expected 'Frames: N'"),
    "channel-count-mismatch": lambda L: (text(L[:4] + ["\tCHANNELS 6 Xposition Yposition Zposition Xrotation "
                                                       "Yrotation"] + L[5:]), 5, "channel count mismatch"),
    "frame-with-a-value-too-few": lambda L: (text(L[:60] + [L[60].rsplit(" ", 1)[0]] + L[61:]), 61,
                                             "frame 37 has 14 values"),
    "frame-with-a-value-too-many": lambda L: (text(L[:60] + [L[60] + " 1.0"] + L[61:]), 61, "frame 37 has 16 values"),
    "truncated-mid-frame": _cut_frame,
    "offset-1e400": lambda L: (text(L[:7] + ["\t\tOFFSET 0.0 1e400 0.0"] + L[8:]), 8, "infinite value '1e400'"),
    "offset-nan": lambda L: (text(L[:7] + ["\t\tOFFSET 0.0 nan 0.0"] + L[8:]), 8, "NaN is not a valid value"),
    "offsets-that-overflow-fk": lambda L: (text(L[:7] + ["\t\tOFFSET 0.0 1e300 1e300"] + L[8:]), 8,
                                           "too large for 64-bit forward kinematics"),
    "frame-value-1e400": lambda L: (text(L[:30] + [L[30].replace("-3.0", "1e400", 1)] + L[31:]), 31,
                                    "non-finite value in frame 7"),
    "frame-value-nan": lambda L: (text(L[:30] + [L[30].replace("-3.0", "nan", 1)] + L[31:]), 31,
                                  "non-finite value in frame 7"),
    "root-position-that-overflows-fk": lambda L: (text(L[:30] + [L[30].replace("-3.0", "1.5e300", 1)] + L[31:]), 31,
                                                  "too large for 64-bit FK"),
    "decimal-comma": lambda L: (text(L[:30] + [L[30].replace("-3.0", "-3,0", 1)] + L[31:]), 31, "bad number '-3,0'"),
    "missing-frame-time": lambda L: (text(L[:23] + L[24:]), FRAME_TIME, "expected 'Frame Time: T'"),
    "negative-frame-time": lambda L: (text(L[:23] + ["Frame Time: -0.01"] + L[24:]), FRAME_TIME,
                                      "Frame Time must be positive"),
    "zero-frame-time": lambda L: (text(L[:23] + ["Frame Time: 0"] + L[24:]), FRAME_TIME, "Frame Time must be positive"),
    "duplicate-joint-names": lambda L: (text(L[:13] + ["\t\t\tJOINT child1"] + L[14:]), 14,
                                        "joint name 'child1' used twice"),
    "unknown-channel": lambda L: (text(L[:8] + ["\t\tCHANNELS 3 Xrotation Yrotation Wrotation"] + L[9:]), 9,
                                  "unknown channel 'Wrotation'"),
    "channel-listed-twice": lambda L: (text(L[:8] + ["\t\tCHANNELS 3 Xrotation Xrotation Zrotation"] + L[9:]), 9,
                                       "lists a channel twice"),
    "no-motion-section": lambda L: (text(L[:21]), 21, "no MOTION section"),
    "no-motion-line": lambda L: (text(L[:21] + L[22:]), MOTION, "the MOTION line is missing: 'Frames:' follows"),
    "no-motion-line-nor-header": lambda L: (text(L[:21] + L[24:]), MOTION,
                                            "the MOTION line and the 'Frames: N' / 'Frame Time: T' header are missing"),
    "frame-time-1e308": lambda L: (text(L[:23] + ["Frame Time: 1e308"] + L[24:]), FRAME_TIME,
                                   "Frame Time is more than 1e+06 s per frame"),
    "frame-time-just-above-1e6": lambda L: (text(L[:23] + ["Frame Time: 1000000.0000000002"] + L[24:]), FRAME_TIME,
                                            "Frame Time is more than 1e+06 s per frame"),
    "frame-time-subnormal": lambda L: (text(L[:23] + ["Frame Time: 1e-320"] + L[24:]), FRAME_TIME,
                                       "Frame Time is subnormal"),
    "frame-time-just-below-normal": lambda L: (text(L[:23] + ["Frame Time: 2.225073858507201e-308"] + L[24:]),
                                               FRAME_TIME, "Frame Time is subnormal"),
    "frame-time-underscore": lambda L: (text(L[:23] + ["Frame Time: 0.008_3"] + L[24:]), FRAME_TIME,
                                        "bad number '0.008_3' in Frame Time"),
    "frame-value-underscore": lambda L: (text(L[:30] + [L[30].replace("-3.0", "1_0", 1)] + L[31:]), 31,
                                         "bad number '1_0' in frame 7"),
    "frame-value-full-width": lambda L: (text(L[:30] + [L[30].replace("-3.0", "\uff11.\uff15", 1)] + L[31:]), 31,
                                         "bad number '\uff11.\uff15' in frame 7"),
    "offset-underscore": lambda L: (text(L[:7] + ["\t\tOFFSET 0.0 1_0 0.0"] + L[8:]), 8, "bad number '1_0' in OFFSET"),
    "nothing-after-motion": lambda L: (text(L[:22]), 22, "'Frames: N' was expected"),
    "nul-byte": lambda L: (text(L[:3]) + b"\x00\x00" + text(L[3:]), 4, "binary data (NUL byte)"),
    "empty-file": lambda L: (b"", None, "the file is empty; expected a BVH file"),
    "only-blank-lines": lambda L: (b"\n \n\t\n", None, "the file is empty"),
    "5000-joints-nested": lambda L: (_nested(5000, wide=False), 6 + 4 * 400, "nested more than 400 levels deep"),
    "joint-without-a-name": lambda L: (text(L[:5] + ["\tJOINT"] + L[6:]), 6, "JOINT needs a name"),
    "utf16-garbage-after-bom": lambda L: (b"\xff\xfe" + b"H\x00I\x00\x00\xd8", 1, "not valid UTF-16"),
}


# -- tests -------------------------------------------------------------------------------------------------


def test_there_are_enough_hostile_cases() -> None:
    assert len(LOADS) + len(FAILS) >= 40


@pytest.mark.parametrize("name", sorted(LOADS))
def test_loads_correctly(tmp_path: Path, name: str) -> None:
    p = tmp_path / f"{name}.bvh"
    p.write_bytes(LOADS[name].make(base()))
    sk, m = ikteach.load_bvh(p)
    LOADS[name].check(sk, m)
    assert np.isfinite(m.frames).all()


@pytest.mark.parametrize("name", sorted(FAILS))
def test_is_refused_naming_file_line_and_problem(tmp_path: Path, name: str) -> None:
    blob, line, phrase = FAILS[name](base())
    p = tmp_path / f"{name}.bvh"
    p.write_bytes(blob)
    with pytest.raises(ikteach.IKFileError) as info:
        ikteach.load_bvh(p)
    err = info.value
    assert err.path == str(p) and err.line == line, str(err)
    assert phrase in err.problem, str(err)
    assert str(err).startswith(f"{p}:{line}: " if line is not None else f"{p}: ")


@pytest.mark.parametrize("name", sorted(FAILS))
@pytest.mark.parametrize("command", ["info", "fk-json", "fk-csv"])
def test_cli_exits_2_with_one_error_line(tmp_path: Path, capsys, name: str, command: str) -> None:
    blob, line, phrase = FAILS[name](base())
    p = tmp_path / f"{name}.bvh"
    p.write_bytes(blob)
    argv = {"info": ["info", str(p)], "fk-json": ["fk", str(p), "--json"], "fk-csv": ["fk", str(p), "--csv"]}[command]
    rc = cli.main(argv)
    out, err = capsys.readouterr()
    assert rc == 2 and out == ""
    assert err.startswith(f"ikteach: error: {p}") and phrase in err and "Traceback" not in err
    assert err.count("\n") == 1


@pytest.mark.parametrize("name", sorted(LOADS))
def test_cli_prints_no_nan_for_files_that_load(tmp_path: Path, capsys, name: str) -> None:
    p = tmp_path / f"{name}.bvh"
    p.write_bytes(LOADS[name].make(base()))
    for argv in (["info", str(p)], ["fk", str(p), "--csv"], ["fk", str(p), "--json"], ["info", str(p), "--json"]):
        rc = cli.main(argv)
        out, err = capsys.readouterr()
        assert rc == 0, err
        assert not re.search(r"\b(nan|inf|infinity)\b", out.replace(str(p), ""), re.IGNORECASE), out


def test_zero_frames_in_the_cli(tmp_path: Path, capsys) -> None:
    p = tmp_path / "zero.bvh"
    p.write_bytes(LOADS["zero-frames"].make(base()))
    assert cli.main(["info", str(p)]) == 0
    assert "frames:    0 (a skeleton without motion)" in capsys.readouterr().out
    assert cli.main(["fk", str(p), "--json"]) == 0
    assert '"frame": null' in capsys.readouterr().out  # the rest pose
    assert cli.main(["fk", str(p), "--frame", "1", "--json"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and f"{p}: there is no frame 1: the motion has 0 frames" in err and "Traceback" not in err


# -- mutations of real files from every writer -----------------------------------------------------------

REAL = sorted(WILD.glob("*.bvh"))


def _small(p: Path) -> bytes:
    """The file, its motion cut to 20 frames (``Frames:`` adjusted) so a mutation run stays fast."""
    L = p.read_bytes().decode("latin-1").replace("\r\n", "\n").split("\n")
    k = next(i for i, s in enumerate(L) if s.strip().upper() == "MOTION")
    rows = [s for s in L[k + 3:] if s.strip()][:20]
    return ("\n".join(L[: k + 1] + [f"Frames: {len(rows)}", L[k + 2]] + rows) + "\n").encode("latin-1")


SMALL = {p.name: _small(p) for p in REAL}
TOKENS = [b"{", b"}", b"JOINT", b"ROOT", b"End Site", b"OFFSET", b"CHANNELS 3", b"MOTION", b"Frames: 3", b"nan",
          b"1e400", b"-1e308", b"1e200", b"\x00", b"\xef\xbb\xbf", b"\r", b"\t", b"\n", b"  ", b"0", b"-", b".", b"e"]


@st.composite
def mutated(draw: st.DrawFn) -> tuple[str, bytes]:
    name = draw(st.sampled_from(sorted(SMALL)))
    blob = bytearray(SMALL[name])
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(blob)))
        kind = draw(st.sampled_from(["delete", "insert", "replace", "cut"]))
        if kind == "delete":
            del blob[i: i + draw(st.integers(1, 40))]
        elif kind == "insert":
            blob[i:i] = draw(st.sampled_from(TOKENS))
        elif kind == "replace":
            blob[i: i + 1] = draw(st.binary(min_size=1, max_size=3))
        else:
            del blob[i:]
    return name, bytes(blob)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=mutated())
def test_mutated_real_files_only_ever_raise_ikfileerror(tmp_path: Path, case: tuple[str, bytes]) -> None:
    name, blob = case
    p = tmp_path / f"mut-{name}"
    p.write_bytes(blob)
    try:
        sk, m = ikteach.load_bvh(p)
    except ikteach.IKFileError as exc:
        assert str(exc).startswith(str(p)) and exc.problem
        assert exc.line is None or 1 <= exc.line <= blob.count(b"\n") + blob.count(b"\r") + 1
        return
    assert np.isfinite(m.frames).all() and np.isfinite(sk.offset).all() and np.isfinite(sk.vector).all()
    fk = ikteach.forward_kinematics(sk, m if m.n_frames else sk.rest_pose())
    assert np.isfinite(fk.start).all() and np.isfinite(fk.end).all()
    assert all(math.isfinite(b.length) for b in sk.bones)


def test_every_writer_is_mutated() -> None:
    assert len(SMALL) == len(REAL) >= 9
