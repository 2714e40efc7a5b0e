"""Numbers by the formats' own grammar, in every reader (ASF, AMC, BVH), on every path.

A number is an optional sign, ASCII digits with an optional point, an optional exponent
(``ikteach.io.text.NUMBER``). Python's ``float`` also reads ``1_0`` (as 10), full-width ``１.５``
and Arabic-Indic ``٣`` (as 1.5 and 3), ``inf`` and ``nan``: each reader must refuse them with an
:class:`ikteach.IKFileError` naming the file, the line and the token, on its careful path (a line
read alone) and on its bulk path (a block converted in one call). Every accepted spelling
(``+.5``, ``2.``, ``-1E+02``) reads as the same double ``float`` gives.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import data_path

import ikteach
from ikteach.io.text import is_number, plain

GOOD = ["0", "-0", "+1", "1.", ".5", "-.5e-3", "2.5E+2", "1e5", "007", "-1E+02", "3.14159265358979"]
BAD = ["1_0", "１.５", "١٢", "1e", "e5", ".", "+", "1.2.3", "0x10", "1,5", "1e5.0", "--1", "+-1", "1e+-2",
       "inf", "-inf", "Infinity", "nan", "NaN", "1d5", "½", "1.5\u0301"]
REFUSED = ["1_0", "１.５", "١٢", "inf", "nan", "0x10"]  # each reader is tried with these tokens


@pytest.mark.parametrize("tok", GOOD)
def test_the_grammar_accepts_the_formats_numbers(tok: str) -> None:
    assert is_number(tok) and plain(tok)


@pytest.mark.parametrize("tok", BAD)
def test_the_grammar_refuses_what_python_float_would_also_read(tok: str) -> None:
    assert not is_number(tok)


@pytest.mark.parametrize("tok", ["1_0", "１.５", "١٢"])
def test_the_bulk_screen_refuses_what_numpy_would_read(tok: str) -> None:
    assert not plain(f"1.0 {tok} 2.0")
    np.array([tok], dtype=float)  # numpy (and float) read it: only the screen stands in the way


# -- BVH ------------------------------------------------------------------------------------------


def _bvh(frames: list[str], offset: str = "0 1 0", frame_time: str = "0.1") -> str:
    return "\n".join(["HIERARCHY", "ROOT hips", "{", "OFFSET 0 0 0",
                      "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                      "JOINT knee", "{", f"OFFSET {offset}", "CHANNELS 3 Zrotation Xrotation Yrotation",
                      "End Site", "{", "OFFSET 0 1 0", "}", "}", "}", "MOTION", f"Frames: {len(frames)}",
                      f"Frame Time: {frame_time}", *frames]) + "\n"


FRAME_LINE = 19  # line number of the first frame in _bvh


def _refused(path: Path, line: int, *phrases: str) -> ikteach.IKFileError:
    with pytest.raises(ikteach.IKFileError) as info:
        if path.suffix == ".bvh":
            ikteach.load_bvh(path)
        else:
            ikteach.load_amc(path, ikteach.load_asf(data_path("asf/09-run.asf")))
    err = info.value
    assert Path(err.path) == path and err.line == line, str(err)
    for p in phrases:
        assert p in err.problem, err.problem
    return err


@pytest.mark.parametrize("tok", REFUSED)
@pytest.mark.parametrize("row", [0, 5000])  # 0: the first block; 5000: after a whole block parsed in bulk
def test_bvh_frame_value_refused_naming_line_and_token(tmp_path: Path, tok: str, row: int) -> None:
    rows = ["0 0 0 0 0 0 1.5 2.5 3.5"] * 6000
    rows[row] = f"0 0 0 0 0 0 1.5 {tok} 3.5"
    p = tmp_path / "v.bvh"
    p.write_text(_bvh(rows), encoding="utf-8")
    _refused(p, FRAME_LINE + row, repr(tok), f"frame {row + 1}")


@pytest.mark.parametrize("tok", REFUSED)
def test_bvh_offset_and_frame_time_refused_naming_line_and_token(tmp_path: Path, tok: str) -> None:
    p = tmp_path / "o.bvh"
    p.write_text(_bvh(["0"] * 9, offset=f"0 {tok} 0"), encoding="utf-8")
    _refused(p, 8, "OFFSET", *([repr(tok)] if tok != "nan" else ["NaN"]))
    p.write_text(_bvh(["0 " * 9], frame_time=tok), encoding="utf-8")
    _refused(p, FRAME_LINE - 1, "Frame Time", *([repr(tok)] if tok != "nan" else ["NaN"]))


def test_bvh_every_spelling_of_the_grammar_reads_as_float_does(tmp_path: Path) -> None:
    vals = (GOOD * 2)[:9]
    p = tmp_path / "g.bvh"
    p.write_text(_bvh([" ".join(vals), " ".join(reversed(vals))], offset="+.5 2. -1E+02"), encoding="utf-8")
    sk, m = ikteach.load_bvh(p)
    assert tuple(sk.offset[1]) == (0.5, 2.0, -100.0)
    raw = np.array([[float(v) for v in vals], [float(v) for v in reversed(vals)]])
    np.testing.assert_array_equal(m.frames[:, sk.dof_is_rot], np.radians(raw[:, 3:]))


# -- AMC ------------------------------------------------------------------------------------------


def _amc_lines() -> list[str]:
    return data_path("amc/09_06-run.amc").read_text().splitlines()


def _amc_line(L: list[str], bone: str, frame: int) -> int:
    """0-based index of ``bone``'s line in the ``frame``-th frame (1-based count of frames)."""
    seen = 0
    for i, s in enumerate(L):
        if s.strip().isdigit():
            seen += 1
        elif seen == frame and s.split()[:1] == [bone]:
            return i
    raise AssertionError(bone)


@pytest.mark.parametrize("tok", REFUSED)
@pytest.mark.parametrize("frame", [1, 100])  # 1: the careful path; 100: inside a run of template frames
def test_amc_value_refused_naming_line_and_token(tmp_path: Path, tok: str, frame: int) -> None:
    L = _amc_lines()
    i = _amc_line(L, "lfemur", frame)
    v = L[i].split()
    L[i] = " ".join([v[0], v[1], tok, v[3]])
    p = tmp_path / "v.amc"
    p.write_text("\n".join(L) + "\n", encoding="utf-8")
    err = _refused(p, i + 1, "bone 'lfemur'")
    assert repr(tok) in err.problem or (tok == "nan" and "NaN" in err.problem), err.problem


def test_amc_a_bone_name_with_underscore_or_accent_still_takes_the_bulk_path(tmp_path: Path) -> None:
    """The screen looks at the values, not the names: renamed bones read the same numbers."""
    asf = data_path("asf/09-run.asf").read_text().replace("lfemur", "l_fémur")
    L = [s.replace("lfemur", "l_fémur") for s in _amc_lines()]
    (tmp_path / "s.asf").write_text(asf, encoding="utf-8")
    (tmp_path / "m.amc").write_text("\n".join(L) + "\n", encoding="utf-8")
    m = ikteach.load_amc(tmp_path / "m.amc", ikteach.load_asf(tmp_path / "s.asf"))
    ref = ikteach.load_amc(data_path("amc/09_06-run.amc"), ikteach.load_asf(data_path("asf/09-run.asf")))
    np.testing.assert_array_equal(m.frames, ref.frames)


# -- ASF ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("tok", REFUSED)
@pytest.mark.parametrize("key", ["length", "direction", "axis", "limits"])
def test_asf_number_refused_naming_line_and_token(tmp_path: Path, tok: str, key: str) -> None:
    L = data_path("asf/09-run.asf").read_text().splitlines()
    i = next(k for k, s in enumerate(L) if s.split()[:1] == [key])
    toks = L[i].split()
    if key == "limits":
        L[i] = f"    limits ({tok} 20.0)"
    else:
        L[i] = " ".join([toks[0], tok, *toks[2:]])
    p = tmp_path / "n.asf"
    p.write_text("\n".join(L) + "\n", encoding="utf-8")
    if key == "limits" and tok == "inf":
        with pytest.raises(ikteach.IKFileError, match="min is greater than max"):
            ikteach.load_asf(p)
        return
    with pytest.raises(ikteach.IKFileError) as info:
        ikteach.load_asf(p)
    err = info.value
    assert Path(err.path) == p and err.line == i + 1, str(err)
    assert repr(tok) in err.problem or (tok == "nan" and "NaN" in err.problem), err.problem


def test_asf_limits_keep_inf_as_no_limit(tmp_path: Path) -> None:
    L = data_path("asf/09-run.asf").read_text().splitlines()
    i = next(k for k, s in enumerate(L) if s.split()[:1] == ["limits"])
    L[i] = "    limits (-inf +inf)"
    p = tmp_path / "i.asf"
    p.write_text("\n".join(L) + "\n", encoding="utf-8")
    sk = ikteach.load_asf(p)
    assert np.isinf(sk.lower).any() and np.isinf(sk.upper).any()
