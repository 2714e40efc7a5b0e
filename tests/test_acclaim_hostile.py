"""Hostile ASF/AMC files, beyond ``test_bad_input.py``: each either loads correctly (checked against
the untouched file) or raises :class:`ikteach.IKFileError` naming the file, the line and the
problem; the command line (``info``, ``fk``) exits 2 with that message and no traceback, or 0 when
the file loads. A hypothesis test mutates real files of every writer and never sees another
exception.

Made from real files in ``tests/data`` (CMU: the data used here was obtained from
mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from conftest import data_path
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ikteach
from ikteach import cli

ASF = "asf/09-run.asf"
AMC = "amc/09_06-run.amc"
L = list[str]


def _asf() -> L:
    return data_path(ASF).read_text().splitlines()


def _amc(frames: int = 6) -> L:
    lines = data_path(AMC).read_text().splitlines()
    starts = [i for i, s in enumerate(lines) if s.strip().isdigit()]
    return lines[: starts[frames]]


def _mp(frames: int = 6) -> L:
    """The first frames of the AMC written by mocapPlayer (:FORCE-ALL-JOINTS-BE-3DOF; same bones as CMU 09)."""
    lines = data_path("wild/asfamc/mocapplayer_131_04-dance-be-N20_b_q.amc").read_text().splitlines()
    starts = [i for i, s in enumerate(lines) if s.strip().isdigit()]
    return lines[: starts[frames]]


def at(lines: L, prefix: str, nth: int = 0) -> int:
    return [i for i, s in enumerate(lines) if s.strip().startswith(prefix)][nth]


def sub(lines: L, i: int, new: str | list[str]) -> L:
    return lines[:i] + ([new] if isinstance(new, str) else new) + lines[i + 1 :]


def text(lines: L) -> bytes:
    return ("\n".join(lines) + "\n").encode()


@dataclass(frozen=True)
class Case:
    """``make() -> (content, line)``: ``line`` None and ``phrase`` None for a file that loads; ``check``
    then compares the result to the untouched file."""

    kind: str
    make: Callable[[], tuple[bytes, int | None]]
    phrase: str | None = None
    check: Callable[[object], None] | None = None


def _same_skeleton(sk: object) -> None:
    ref = ikteach.load_asf(data_path(ASF))
    assert isinstance(sk, ikteach.Skeleton) and sk.names == ref.names and sk.dof_names == ref.dof_names
    np.testing.assert_allclose(sk.vector, ref.vector, atol=1e-12)
    np.testing.assert_allclose(sk.C, ref.C, atol=1e-15)


def _same_motion(motion: object) -> None:
    ref = ikteach.load_amc(data_path(AMC), ikteach.load_asf(data_path(ASF)))
    assert isinstance(motion, ikteach.Motion)
    np.testing.assert_array_equal(motion.frames, ref.frames[: motion.n_frames])


def _deep(n: int) -> bytes:
    out = [":version 1.10", ":name deep", ":units", "  angle deg", ":root", "  order TX TY TZ RX RY RZ", ":bonedata"]
    for i in range(n):
        out += ["  begin", f"    name b{i}", "    direction 0 1 0", "    length 1", "    dof rx", "  end"]
    out += [":hierarchy", "  begin", "    root b0"] + [f"    b{i} b{i + 1}" for i in range(n - 1)] + ["  end"]
    return text(out)


def _wide(n: int) -> bytes:
    out = [":root", ":bonedata"]
    for i in range(n):
        out += ["begin", f"name b{i}", f"direction {math.cos(i)} {math.sin(i)} 0", "length 1", "dof rz", "end"]
    return text(out + [":hierarchy", "begin", "root " + " ".join(f"b{i}" for i in range(n)), "end"])


def _upper_keywords() -> tuple[bytes, None]:
    out = []
    for s in _asf():
        toks = s.split()
        if toks and (
            toks[0].startswith(":")
            or toks[0]
            in (
                "begin",
                "end",
                "name",
                "direction",
                "length",
                "axis",
                "dof",
                "limits",
                "order",
                "position",
                "orientation",
            )
        ):
            s = s.replace(toks[0], toks[0].upper(), 1)
        if toks and toks[0] == "dof":
            s = s.upper()
        out.append(s)
    return text(out), None


def _hierarchy_upper() -> tuple[bytes, None]:
    lines = _asf()
    h = at(lines, ":hierarchy")
    return text(lines[:h] + [s.upper() if s.strip() not in ("begin", "end") else s for s in lines[h:]]), None


def _sections_swapped() -> tuple[bytes, None]:
    lines = _asf()
    b, h = at(lines, ":bonedata"), at(lines, ":hierarchy")
    return text(lines[:b] + lines[h:] + lines[b:h]), None


def _amc_missing(strict_line: bool = False) -> tuple[bytes, int | None]:
    lines = _amc()
    k = at(lines, "lhumerus", 2)
    return text(lines[:k] + lines[k + 1 :]), None


def _frame_line(lines: L, number: str) -> int:
    return next(i for i, s in enumerate(lines) if s.strip() == number)


CASES: dict[str, Case] = {
    # ---- ASF: encodings and case -----------------------------------------------------------------
    "asf-utf8-bom": Case("asf", lambda: (b"\xef\xbb\xbf" + text(_asf()), None), check=_same_skeleton),
    "asf-utf16-bom": Case("asf", lambda: ("\n".join(_asf()).encode("utf-16"), None), check=_same_skeleton),
    "asf-utf16le-no-bom": Case("asf", lambda: ("\n".join(_asf()).encode("utf-16-le"), None), check=_same_skeleton),
    "asf-keywords-upper-case": Case("asf", _upper_keywords, check=_same_skeleton),
    "asf-hierarchy-names-upper-case": Case("asf", _hierarchy_upper, check=_same_skeleton),
    "asf-hierarchy-before-bonedata": Case("asf", _sections_swapped, check=_same_skeleton),
    "asf-crlf-and-tabs": Case(
        "asf", lambda: ("\r\n".join(s.replace("  ", "\t") for s in _asf()).encode(), None), check=_same_skeleton
    ),
    # ---- ASF: structure ----------------------------------------------------------------------------
    "asf-section-twice": Case(
        "asf", lambda: (text(_asf() + [":root", "  order TX TY TZ"]), len(_asf()) + 1), "section :root appears twice"
    ),
    "asf-own-parent": Case(
        "asf",
        lambda: (
            text(sub(_asf(), at(_asf(), "lhipjoint lfemur"), "    lfemur lfemur")),
            at(_asf(), "lhipjoint lfemur") + 1,
        ),
        "bone 'lfemur' is its own parent",
    ),
    "asf-root-as-child": Case(
        "asf",
        lambda: (
            text(sub(_asf(), at(_asf(), "lfemur ltibia"), "    lfemur ltibia root")),
            at(_asf(), "lfemur ltibia") + 1,
        ),
        "the root cannot be a child",
    ),
    "asf-bone-not-in-hierarchy": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "lfoot ltoes"), [])), at(_asf(), "name ltoes") - 1),
        "bone 'ltoes' is not in the :hierarchy",
    ),
    "asf-truncated-in-limits": Case(
        "asf",
        lambda: (text(_asf()[: at(_asf(), "limits", 3) + 1]), at(_asf(), "limits", 3) - 6),
        "bone block has no 'end'",
    ),
    "asf-deep-2000": Case(
        "asf",
        lambda: (_deep(2000), None),
        check=lambda sk: (
            (isinstance(sk, ikteach.Skeleton) and sk.n_bones == 2001 and sk.depth("b1999") == 2000)
            or pytest.fail("deep")
        ),
    ),
    "asf-wide-20000": Case(
        "asf",
        lambda: (_wide(20000), None),
        check=lambda sk: (isinstance(sk, ikteach.Skeleton) and sk.n_dof == 20006) or pytest.fail("wide"),
    ),
    # ---- ASF: numbers ------------------------------------------------------------------------------
    "asf-zero-direction-leaf": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "direction", 4), "  direction 0 0 0")), at(_asf(), "direction", 4) + 1),
        "bone 'ltoes' has a zero direction but length",
    ),
    "asf-zero-direction-inner": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "direction", 1), "  direction 0 0 0")), at(_asf(), "direction", 1) + 1),
        "bone 'lfemur' has a zero direction but length",
    ),
    "asf-zero-direction-zero-length": Case(
        "asf",
        lambda: (
            text(
                sub(sub(_asf(), at(_asf(), "direction", 4), "  direction 0 0 0"), at(_asf(), "length", 5), "  length 0")
            ),
            None,
        ),  # length 0 is :units
        check=lambda sk: isinstance(sk, ikteach.Skeleton) and sk.bone("ltoes").length == 0.0 or pytest.fail("len"),
    ),
    "asf-direction-1e200": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "direction", 1), "  direction 1e200 -1e200 0")), None),
        check=lambda sk: np.testing.assert_allclose(sk.bone("lfemur").direction, (2**-0.5, -(2**-0.5), 0), rtol=1e-15),
    ),  # type: ignore[attr-defined]
    "asf-direction-1e-320": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "direction", 1), "  direction 0 1e-320 0")), None),
        check=lambda sk: np.testing.assert_array_equal(sk.bone("lfemur").direction, (0, 1, 0)),
    ),  # type: ignore[attr-defined]
    "asf-length-overflows-fk": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "length", 2), "  length 1e308")), at(_asf(), "length", 2) + 1),
        "forward kinematics would overflow",
    ),
    "asf-length-1e400": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "length", 2), "  length 1e400")), at(_asf(), "length", 2) + 1),
        "infinite value '1e400' in length",
    ),
    "asf-nan-direction": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "direction", 2), "  direction nan 0 1")), at(_asf(), "direction", 2) + 1),
        "NaN is not a valid value in direction",
    ),
    "asf-root-position-overflow": Case(
        "asf",
        lambda: (text(sub(_asf(), at(_asf(), "position"), "   position 1e300 0 0")), at(_asf(), ":root") + 1),
        "too far out to compute with",
    ),
    # ---- AMC: encodings and case -------------------------------------------------------------------
    "amc-utf8-bom": Case("amc", lambda: (b"\xef\xbb\xbf" + text(_amc()), None), check=_same_motion),
    "amc-utf16-bom": Case("amc", lambda: ("\n".join(_amc()).encode("utf-16"), None), check=_same_motion),
    "amc-keywords-lower-case": Case(
        "amc", lambda: (text([s.lower() if s.startswith(":") else s for s in _amc()]), None), check=_same_motion
    ),
    "amc-bone-names-upper-case": Case("amc", lambda: (text([s.upper() for s in _amc()]), None), check=_same_motion),
    "amc-cr-line-ends": Case("amc", lambda: ("\r".join(_amc()).encode(), None), check=_same_motion),
    "amc-tabs": Case("amc", lambda: (text([s.replace(" ", "\t") for s in _amc()]), None), check=_same_motion),
    # ---- AMC: frames -------------------------------------------------------------------------------
    "amc-frame-duplicated": Case(
        "amc",
        lambda: (text(sub(_amc(), _frame_line(_amc(), "3"), "2")), _frame_line(_amc(), "3") + 1),
        "frame number 2 does not follow frame 2",
    ),
    "amc-frame-number-too-large": Case(
        "amc",
        lambda: (text(sub(_amc(), _frame_line(_amc(), "3"), "99999999999999999999999")), _frame_line(_amc(), "3") + 1),
        "frame number",
    ),
    "amc-frames-with-gaps": Case(
        "amc",
        lambda: (text(sub(_amc(), _frame_line(_amc(), "6"), "60")), None),
        check=lambda m: list(m.frame_numbers) == [1, 2, 3, 4, 5, 60] or pytest.fail("gap"),
    ),  # type: ignore[attr-defined]
    "amc-only-comments": Case(
        "amc", lambda: (b"# nothing\n:FULLY-SPECIFIED\n:DEGREES\n# still nothing\n", None), "no frames"
    ),
    "amc-missing-bone-keeps-previous": Case(
        "amc",
        _amc_missing,
        check=lambda m: np.testing.assert_array_equal(
            m.pose(2).theta[[m.skeleton.dof_index("lhumerus", d) for d in ("rx", "ry", "rz")]],  # type: ignore[attr-defined]
            m.pose(1).theta[[m.skeleton.dof_index("lhumerus", d) for d in ("rx", "ry", "rz")]],
        ),
    ),  # type: ignore[attr-defined]
    "amc-truncated-after-frame-number": Case(
        "amc", lambda: (text(_amc() + ["7"]), None), check=lambda m: m.n_frames == 7 or pytest.fail("7")
    ),  # type: ignore[attr-defined]
    # ---- AMC: values -------------------------------------------------------------------------------
    "amc-nan-root": Case(
        "amc",
        lambda: (text(sub(_amc(), at(_amc(), "root", 3), "root nan 0 0 0 0 0")), at(_amc(), "root", 3) + 1),
        "NaN is not a valid value in bone 'root'",
    ),
    "amc-1e400": Case(
        "amc",
        lambda: (text(sub(_amc(), at(_amc(), "lfemur", 1), "lfemur 1e400 0 0")), at(_amc(), "lfemur", 1) + 1),
        "infinite value '1e400' in bone 'lfemur'",
    ),
    "amc-translation-overflows-fk": Case(
        "amc",
        lambda: (text(sub(_amc(), at(_amc(), "root", 4), "root 1e300 0 0 0 0 0")), at(_amc(), "root", 4) + 1),
        "too far out to compute with",
    ),
    "amc-huge-angle-loads": Case(
        "amc",
        lambda: (text(sub(_amc(), at(_amc(), "lfemur", 1), "lfemur 1e300 0 0")), None),
        check=lambda m: (
            np.isfinite(ikteach.forward_kinematics(m.skeleton, m.pose(1)).end).all() or pytest.fail("FK not finite")
        ),
    ),  # type: ignore[attr-defined]
    "amc-values-for-bone-without-dof": Case(
        "amc",
        lambda: (
            text(sub(_amc(), at(_amc(), "lfemur", 1), ["lhipjoint 1 2 3", _amc()[at(_amc(), "lfemur", 1)]])),
            at(_amc(), "lfemur", 1) + 1,
        ),
        "bone 'lhipjoint' has 0 DOF (no DOF) but the line has 3 values",
    ),
    "amc-3dof-short-line": Case(
        "amc",
        lambda: (text(sub(_mp(), at(_mp(), "ltibia", 1), "ltibia 10 0")), at(_mp(), "ltibia", 1) + 1),
        "bone 'ltibia' has 1 DOF (rx), so 3 values under :FORCE-ALL-JOINTS-BE-3DOF",
    ),
    "amc-3dof-loads": Case(
        "amc",
        lambda: (text(_mp()), None),
        check=lambda m: (
            m.n_frames == 6
            and m.pose(0)["ltibia", "rx"]
            == pytest.approx(  # type: ignore[attr-defined]
                math.radians(35.927)
            )
            or pytest.fail("3dof")
        ),
    ),
    "amc-latin1-bone-name": Case(
        "amc",
        lambda: (text(_amc()).replace(b"lfemur", b"lf\xe9mur", 1), at(_amc(), "lfemur") + 1),
        "bone 'lfémur' is not in the skeleton",
    ),
}


def _write(tmp_path: Path, case_id: str) -> tuple[Path, int | None, Case]:
    case = CASES[case_id]
    content, line = case.make()
    path = tmp_path / f"{case_id}.{case.kind}"
    path.write_bytes(content)
    return path, line, case


def _load(kind: str, path: Path) -> object:
    if kind == "asf":
        return ikteach.load_asf(path)
    return ikteach.load_amc(path, ikteach.load_asf(data_path(ASF)))


def test_at_least_40_hostile_cases_of_both_kinds() -> None:
    assert len(CASES) >= 40
    assert {c.kind for c in CASES.values()} == {"asf", "amc"}


@pytest.mark.parametrize("case_id", sorted(CASES))
def test_hostile_file_loads_right_or_names_file_line_problem(tmp_path: Path, case_id: str) -> None:
    path, line, case = _write(tmp_path, case_id)
    if case.phrase is None:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ikteach.IKFileWarning)
            got = _load(case.kind, path)
        assert case.check is not None
        case.check(got)
        return
    with pytest.raises(ikteach.IKFileError) as info:
        _load(case.kind, path)
    err = info.value
    assert err.path == str(path) and err.line == line, f"{case_id}: expected line {line}: {err}"
    where = f"{path}:{line}: " if line is not None else f"{path}: "
    assert str(err).startswith(where) and case.phrase in err.problem, str(err)


@pytest.mark.parametrize("case_id", sorted(CASES))
def test_cli_exits_2_with_the_message_or_0_and_never_a_traceback(tmp_path: Path, capsys, case_id: str) -> None:
    path, line, case = _write(tmp_path, case_id)
    argv = ["fk", str(data_path(ASF)), str(path)] if case.kind == "amc" else ["info", str(path)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ikteach.IKFileWarning)
        rc = cli.main(argv)
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    if case.phrase is None:
        assert rc == 0 and "nan" not in out.lower().split(), err
    else:
        where = f"{path}:{line}: " if line is not None else f"{path}: "
        assert rc == 2 and out == "" and err.startswith("ikteach: error: " + where) and case.phrase in err, err


def test_missing_bone_under_fully_specified_is_a_warning_naming_file_line_bone(tmp_path: Path) -> None:
    path, _, _ = _write(tmp_path, "amc-missing-bone-keeps-previous")
    sk = ikteach.load_asf(data_path(ASF))
    line = _frame_line(path.read_text().splitlines(), "3") + 1
    with pytest.warns(ikteach.IKFileWarning, match=rf"{path.name}:{line}: frame 3 has no line for bone\(s\) lhumerus"):
        ikteach.load_amc(path, sk)
    with pytest.raises(ikteach.IKFileError, match=rf"{path.name}:{line}: frame 3 has no line for bone\(s\) lhumerus"):
        ikteach.load_amc(path, sk, strict=True)


def test_unit_words_warn_naming_file_and_line(tmp_path: Path) -> None:
    lines = _asf()
    k = at(lines, "mass")
    p = tmp_path / "units.asf"
    p.write_bytes(text(sub(lines, k, "  mass kg")))
    with pytest.warns(ikteach.IKFileWarning, match=rf"units.asf:{k + 1}: units mass 'kg' is a word"):
        sk = ikteach.load_asf(p)
    assert sk.meta["units"]["mass"] == 1.0


# -- random mutations of real files of every writer ------------------------------------------------

SOURCES = {
    "cmu": ("asf/09-run.asf", "amc/09_06-run.amc"),
    "nycu": ("asf/nycu_skeleton.asf", "amc/nycu_IK.amc"),
    "mocapplayer": ("wild/asfamc/mocapplayer_131-dance.asf", "wild/asfamc/mocapplayer_131_04-dance-be-N20_b_q.amc"),
    "pyasfamc": ("wild/asfamc/pyasfamc_test.asf", "wild/asfamc/pyasfamc_test.amc"),
}
JUNK = [
    "",
    "x",
    "(",
    ")",
    "nan",
    "inf",
    "-inf",
    "1e400",
    "1e308",
    "1e-320",
    "0x1F",
    "1.2.3",
    "١٢",
    "#",
    ":",
    "begin",
    "end",
    "root",
    "ROOT",
    "dof",
    "limits",
    ":FORCE-ALL-JOINTS-BE-3DOF",
    ":RADIANS",
    "99999999999999999999999",
    "-1",
    "0",
    "\t",
    "\x00",
    "\ufeff",
    "lfemur",
    "Head",
    "rx",
    "XYZ",
    "1e200",
    "-1e200",
]


def _cut(blob: bytes, frames: int = 4) -> bytes:
    lines = blob.split(b"\n")
    starts = [i for i, s in enumerate(lines) if s.strip().isdigit()]
    return b"\n".join(lines[: starts[frames]] if len(starts) > frames else lines) + b"\n"


@st.composite
def mutated(draw) -> tuple[str, str, bytes]:
    writer = draw(st.sampled_from(sorted(SOURCES)))
    kind = draw(st.sampled_from(["asf", "amc"]))
    blob = data_path(SOURCES[writer][0 if kind == "asf" else 1]).read_bytes()
    lines = (_cut(blob) if kind == "amc" else blob).split(b"\n")
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, max(0, len(lines) - 1)))
        op = draw(st.sampled_from(["delete", "duplicate", "swap", "token", "upper", "truncate", "bom"]))
        if not lines:
            break
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "token":
            toks = lines[i].split() or [b""]
            toks[draw(st.integers(0, len(toks) - 1))] = draw(st.sampled_from(JUNK)).encode("utf-8")
            lines[i] = b" ".join(toks)
        elif op == "upper":
            lines[i] = lines[i].upper()
        elif op == "truncate":
            blob2 = b"\n".join(lines)
            lines = blob2[: draw(st.integers(0, len(blob2)))].split(b"\n")
        else:
            lines[0] = b"\xef\xbb\xbf" + lines[0]
    return writer, kind, b"\n".join(lines)


@settings(
    max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow]
)
@given(case=mutated())
def test_mutated_files_of_every_writer_only_ever_raise_ikfileerror(
    tmp_path_factory, case: tuple[str, str, bytes]
) -> None:
    writer, kind, blob = case
    path = tmp_path_factory.mktemp("mut") / f"m.{kind}"
    path.write_bytes(blob)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ikteach.IKFileWarning)
        try:
            if kind == "asf":
                sk = ikteach.load_asf(path)
                fk = ikteach.forward_kinematics(sk, None)
            else:
                sk = ikteach.load_asf(data_path(SOURCES[writer][0]))
                motion = ikteach.load_amc(path, sk)
                assert np.isfinite(motion.frames).all()
                fk = ikteach.forward_kinematics(motion.skeleton, motion.pose(motion.n_frames - 1))
            assert np.isfinite(fk.end).all() and np.isfinite(fk.start).all()
        except ikteach.IKFileError as exc:
            assert str(exc).startswith(str(path)) and exc.problem
            assert exc.line is None or exc.line >= 1


def test_cli_prints_file_warnings_as_one_line_each(tmp_path: Path, capsys) -> None:
    lines = _asf()
    k = at(lines, "mass")
    p = tmp_path / "units.asf"
    p.write_bytes(text(sub(lines, k, "  mass kg")))
    assert cli.main(["info", str(p)]) == 0
    out, err = capsys.readouterr()
    assert f"ikteach: warning: {p}:{k + 1}: units mass 'kg' is a word" in err.splitlines()[0]
    assert "Traceback" not in err and "warnings.warn" not in err and out.startswith("file:")
