"""Malformed files: each raises :class:`ikteach.IKFileError` naming the file, the exact line and the problem.

Every broken file is made in ``tmp_path`` from a real file in ``tests/data``; the expected line is
found in the mutated text itself. The command line prints the same message to stderr and exits 2.
A hypothesis test mutates the real files at random: the readers raise nothing but IKFileError and
never return a NaN.
"""

from __future__ import annotations

import gc
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from conftest import DATA, DATA_MISSING_REASON, data_path
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ikteach
from ikteach import cli

ASF = "asf/09-run.asf"
AMC = "amc/09_06-run.amc"
BVH = "bvh/02_01.bvh"
SOURCE = {"asf": ASF, "amc": AMC, "bvh": BVH}

Lines = list[str]


def at(lines: Lines, prefix: str, nth: int = 0) -> int:
    """0-based index of the ``nth`` line whose stripped text starts with ``prefix``."""
    hits = [i for i, ln in enumerate(lines) if ln.strip().startswith(prefix)]
    return hits[nth]


def replace(lines: Lines, i: int, new: str) -> Lines:
    return lines[:i] + [new] + lines[i + 1:]


def insert(lines: Lines, i: int, new: str) -> Lines:
    return lines[:i] + [new] + lines[i:]


@dataclass(frozen=True)
class Bad:
    """A broken file: ``make(lines) -> (content, expected 1-based line or None)`` and a phrase of the message."""

    kind: str
    make: Callable[[Lines], tuple[bytes | Lines, int | None]]
    phrase: str


def _asf_truncated(L: Lines) -> tuple[Lines, int]:
    k = at(L, "name ltibia")  # cut inside the ltibia block, after 'name ltibia'
    begin = k - 2  # 0-based index of the ltibia block's 'begin'
    assert L[begin].strip() == "begin"
    return L[: k + 2], begin + 1  # the block opened there has no end


def _asf_cycle(L: Lines) -> tuple[Lines, int]:
    k = at(L, "lhipjoint lfemur")
    return replace(L, k, "    ltoes lfemur"), k + 1  # lfemur -> ltoes -> lfoot -> ltibia -> lfemur


def _asf_limits_mismatch(L: Lines) -> tuple[Lines, int]:
    k = at(L, "name lfemur")
    lim = k + at(L[k:], "limits")
    return L[: lim + 1] + L[lim + 2:], lim + 1  # drop one continuation line: 3 DOF, 2 limits


def _asf_crlf_bad_number(L: Lines) -> tuple[bytes, int]:
    k = at(L, "length 7.71864")
    L2 = replace(L, k, "     length 7.7l864")
    return "\r\n".join(L2).encode(), k + 1


def _amc_truncated_bytes(L: Lines) -> tuple[bytes, int]:
    k = at(L, "lfemur -7.00586")
    text = "\n".join(L[:k]) + "\nlfemur -7.00586 -1.73"  # the file ends in the middle of a line
    return text.encode(), k + 1


def _bvh_truncated(L: Lines) -> tuple[Lines, int]:
    k = at(L, "JOINT LeftUpLeg")
    return L[: k + 2], k + 2  # file ends after '{'


def _bvh_row(f: int) -> Callable[[Lines], int]:
    def row(L: Lines) -> int:
        return at(L, "Frame Time") + 1 + f

    return row


def _bvh_drop_value(L: Lines) -> tuple[Lines, int]:
    r = _bvh_row(4)(L)
    return replace(L, r, " ".join(L[r].split()[:-1])), r + 1


def _bvh_bad_value(L: Lines) -> tuple[Lines, int]:
    r = _bvh_row(10)(L)
    toks = L[r].split()
    toks[7] = "1.2.3"
    return replace(L, r, " ".join(toks)), r + 1


def _bvh_nan_value(L: Lines) -> tuple[Lines, int]:
    r = _bvh_row(20)(L)
    toks = L[r].split()
    toks[3] = "nan"
    return replace(L, r, " ".join(toks)), r + 1


def _bvh_extra_row(L: Lines) -> tuple[Lines, int]:
    return L + [L[-1]], len(L) + 1


BAD: dict[str, Bad] = {
    # ---- ASF -----------------------------------------------------------------------------------
    "asf-empty": Bad("asf", lambda L: (b"", None), "the file is empty; expected an ASF file"),
    "asf-whitespace-only": Bad("asf", lambda L: (b"  \n\t\n\n", None), "the file is empty"),
    "asf-binary-nul": Bad("asf", lambda L: (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", 3),
                          "binary data (NUL byte): this is not an ASF text file"),
    "asf-binary-junk": Bad("asf", lambda L: (bytes(range(128, 256)) * 4, 1), "before the first section"),
    "asf-truncated": Bad("asf", _asf_truncated, "bone block has no 'end' (file truncated?)"),
    "asf-no-hierarchy": Bad("asf", lambda L: (L[: at(L, ":hierarchy")], None), "no :hierarchy"),
    "asf-hierarchy-no-end": Bad("asf", lambda L: (L[: at(L, "end", -1)], at(L, "end", -1)),
                                ":hierarchy has no 'end' (file truncated?)"),
    "asf-unknown-section": Bad("asf", lambda L: (insert(L, at(L, ":bonedata"), ":skin"), at(L, ":bonedata") + 1),
                               "unknown section ':skin'"),
    "asf-bad-number": Bad("asf", lambda L: (replace(L, at(L, "direction", 3), "  direction 0.3 -0.9x 0"),
                                            at(L, "direction", 3) + 1), "bad number '-0.9x' in direction"),
    "asf-bad-number-crlf": Bad("asf", _asf_crlf_bad_number, "bad number '7.7l864' in length"),
    "asf-nan-length": Bad("asf", lambda L: (replace(L, at(L, "length", 2), "  length nan"), at(L, "length", 2) + 1),
                          "NaN is not a valid value in length"),
    "asf-direction-count": Bad("asf", lambda L: (replace(L, at(L, "direction", 1), "  direction 1 0"),
                                                 at(L, "direction", 1) + 1), "direction needs 3 numbers, got 2"),
    "asf-undefined-bone": Bad("asf", lambda L: (replace(L, at(L, "ltibia lfoot"), "    ltibia lfooot"),
                                                at(L, "ltibia lfoot") + 1),
                              "hierarchy names undefined bone 'lfooot'"),
    "asf-undefined-parent": Bad("asf", lambda L: (replace(L, at(L, "lfoot ltoes"), "    lfot ltoes"),
                                                  at(L, "lfoot ltoes") + 1), "hierarchy names undefined bone 'lfot'"),
    "asf-cycle": Bad("asf", _asf_cycle, "the hierarchy has a cycle through 'lfemur'"),
    "asf-two-parents": Bad("asf", lambda L: (insert(L, at(L, "rfemur rtibia") + 1, "    rtibia ltibia"),
                                             at(L, "rfemur rtibia") + 2), "bone 'ltibia' already has parent 'lfemur'"),
    "asf-dof-limits-mismatch": Bad("asf", _asf_limits_mismatch, "bone 'lfemur' has 3 DOF but 2 limits"),
    "asf-bad-limits": Bad("asf", lambda L: (replace(L, at(L, "limits"), "    limits (-160.0 20.0"),
                                            at(L, "limits") + 1), "bad limits '(-160.0 20.0'"),
    "asf-limits-min-max": Bad("asf", lambda L: (replace(L, at(L, "limits"), "    limits (20.0 -160.0)"),
                                                at(L, "limits") + 1), "min is greater than max"),
    "asf-unknown-dof": Bad("asf", lambda L: (replace(L, at(L, "dof rx ry rz"), "    dof rx ry rw"),
                                             at(L, "dof rx ry rz") + 1), "unknown DOF 'rw'"),
    "asf-bad-axis-order": Bad("asf", lambda L: (replace(L, at(L, "axis 0 0 20"), "     axis 0 0 20 XYQ"),
                                                at(L, "axis 0 0 20") + 1), "bad axis order 'XYQ'"),
    "asf-bone-twice": Bad("asf", lambda L: (replace(L, at(L, "name ltibia"), "     name lfemur"),
                                            at(L, "name ltibia") - 1), "bone 'lfemur' defined twice"),
    "asf-unknown-bone-entry": Bad("asf", lambda L: (insert(L, at(L, "name lfemur") + 1, "     colour red"),
                                                    at(L, "name lfemur") + 2), "unknown bone entry 'colour'"),
    "asf-bad-angle-unit": Bad("asf", lambda L: (replace(L, at(L, "angle deg"), "  angle grad"),
                                                at(L, "angle deg") + 1), "angle unit must be 'deg' or 'rad'"),
    "asf-bad-root-order": Bad("asf", lambda L: (replace(L, at(L, "order TX"), "   order TX TY TZ RX RY RQ"),
                                                at(L, "order TX") + 1), "bad :root order"),
    "asf-missing-file": Bad("asf", lambda L: (None, None), "no such ASF file"),  # type: ignore[arg-type, return-value]
    # ---- AMC -----------------------------------------------------------------------------------
    "amc-empty": Bad("amc", lambda L: (b"", None), "the file is empty; expected an AMC file"),
    "amc-binary-junk": Bad("amc", lambda L: (b"\x7fELF\x02\x01\x01\x00\x00\x00", 1), "binary data (NUL byte)"),
    "amc-wrong-value-count": Bad("amc", lambda L: (replace(L, at(L, "ltibia"), "ltibia 41.1896 3.5"),
                                                   at(L, "ltibia") + 1),
                                 "bone 'ltibia' has 1 DOF (rx) but the line has 2 values"),
    "amc-too-few-root-values": Bad("amc", lambda L: (replace(L, at(L, "root", 2), "root 1 2 3 4 5"),
                                                     at(L, "root", 2) + 1), "bone 'root' has 6 DOF"),
    "amc-unknown-bone": Bad("amc", lambda L: (replace(L, at(L, "lfemur", 5), "lfemr 1 2 3"), at(L, "lfemur", 5) + 1),
                            "bone 'lfemr' is not in the skeleton"),
    "amc-bad-number": Bad("amc", lambda L: (replace(L, at(L, "rtibia", 1), "rtibia 108.2x36"),
                                            at(L, "rtibia", 1) + 1), "bad number '108.2x36' in bone 'rtibia'"),
    "amc-inf": Bad("amc", lambda L: (replace(L, at(L, "rtibia", 2), "rtibia inf"), at(L, "rtibia", 2) + 1),
                   "infinite value 'inf' in bone 'rtibia'"),
    "amc-nan": Bad("amc", lambda L: (replace(L, at(L, "head", 3), "head nan 0 0"), at(L, "head", 3) + 1),
                   "NaN is not a valid value in bone 'head'"),
    "amc-truncated-mid-line": Bad("amc", _amc_truncated_bytes, "bone 'lfemur' has 3 DOF (rx ry rz) but the line has 2"),
    "amc-frame-order": Bad("amc", lambda L: (replace(L, at(L, "3"), "2"), at(L, "3") + 1),
                           "frame number 2 does not follow frame 2"),
    "amc-bone-twice": Bad("amc", lambda L: (insert(L, at(L, "head") + 1, L[at(L, "head")]), at(L, "head") + 2),
                          "bone 'head' appears twice in frame 1"),
    "amc-before-first-frame": Bad("amc", lambda L: (insert(L, at(L, "1"), "root 0 0 0 0 0 0"), at(L, "1") + 1),
                                  "before the first frame number"),
    "amc-unknown-keyword": Bad("amc", lambda L: (insert(L, at(L, ":DEGREES") + 1, ":COLOURS"), at(L, ":DEGREES") + 2),
                               "unknown AMC keyword ':COLOURS'"),
    "amc-no-frames": Bad("amc", lambda L: (L[: at(L, "1")], None), "no frames"),
    # ---- BVH -----------------------------------------------------------------------------------
    "bvh-empty": Bad("bvh", lambda L: (b"\n", None), "the file is empty; expected a BVH file"),
    "bvh-binary-junk": Bad("bvh", lambda L: (b"PK\x03\x04\x14\x00\x00\x00\x08\x00", 1), "binary data (NUL byte)"),
    "bvh-not-bvh": Bad("bvh", lambda L: (b"hello world\n", 1), "expected 'HIERARCHY', got 'hello'"),
    "bvh-truncated-hierarchy": Bad("bvh", _bvh_truncated, "(truncated?)"),
    "bvh-no-motion": Bad("bvh", lambda L: (L[: at(L, "MOTION")], at(L, "MOTION")), "no MOTION section"),
    "bvh-channel-count-more": Bad("bvh", lambda L: (replace(L, at(L, "CHANNELS 3", 4),
                                                            "\t\tCHANNELS 4 Zrotation Yrotation Xrotation"),
                                                    at(L, "CHANNELS 3", 4) + 1),
                                  "CHANNELS 4 but 3 channel names follow"),
    "bvh-channel-count-fewer": Bad("bvh", lambda L: (replace(L, at(L, "CHANNELS 3", 7),
                                                             "\t\tCHANNELS 2 Zrotation Yrotation Xrotation"),
                                                     at(L, "CHANNELS 3", 7) + 1),
                                   "CHANNELS 2 but 3 channel names follow"),
    "bvh-unknown-channel": Bad("bvh", lambda L: (replace(L, at(L, "CHANNELS 3", 2),
                                                         "\t\tCHANNELS 3 Zrotation Wrotation Xrotation"),
                                                 at(L, "CHANNELS 3", 2) + 1), "unknown channel 'Wrotation'"),
    "bvh-frame-count-more": Bad("bvh", lambda L: (replace(L, at(L, "Frames:"), "Frames: 345"), at(L, "Frames:") + 1),
                                "'Frames: 345' but only 344 frame lines follow"),
    "bvh-frame-count-fewer": Bad("bvh", lambda L: (replace(L, at(L, "Frames:"), "Frames: 343"),
                                                   at(L, "Frame Time") + 1 + 343 + 1),
                                 "frame line 344 is beyond 'Frames: 343'"),
    "bvh-extra-row": Bad("bvh", _bvh_extra_row, "frame line 345 is beyond 'Frames: 344'"),
    "bvh-row-value-count": Bad("bvh", _bvh_drop_value, "frame 5 has 95 values; the hierarchy has 96 channels"),
    "bvh-bad-value": Bad("bvh", _bvh_bad_value, "bad number '1.2.3' in frame 11"),
    "bvh-nan-value": Bad("bvh", _bvh_nan_value, "non-finite value in frame 21"),
    "bvh-bad-frame-time": Bad("bvh", lambda L: (replace(L, at(L, "Frame Time"), "Frame Time: fast"),
                                                at(L, "Frame Time") + 1), "bad number 'fast' in Frame Time"),
    "bvh-bad-offset": Bad("bvh", lambda L: (replace(L, at(L, "OFFSET", 3), "OFFSET 1 2 z"), at(L, "OFFSET", 3) + 1),
                          "bad number 'z' in OFFSET"),
    "bvh-duplicate-joint": Bad("bvh", lambda L: (replace(L, at(L, "JOINT LeftLeg"), "JOINT LeftUpLeg"),
                                                 at(L, "JOINT LeftLeg") + 1), "joint name 'LeftUpLeg' used twice"),
    "bvh-unexpected-token": Bad("bvh", lambda L: (replace(L, at(L, "JOINT LeftLeg"), "JIONT LeftLeg"),
                                                  at(L, "JOINT LeftLeg") + 1),
                                "unexpected 'JIONT' in joint 'LeftUpLeg'"),
}


def _write(tmp_path: Path, case_id: str) -> tuple[Path, int | None, Bad]:
    bad = BAD[case_id]
    src = data_path(SOURCE[bad.kind])
    content, line = bad.make(src.read_text().splitlines())
    out = tmp_path / f"{case_id}.{bad.kind}"
    if content is None:
        return tmp_path / f"missing.{bad.kind}", line, bad
    out.write_bytes(content if isinstance(content, bytes) else ("\n".join(content) + "\n").encode())
    return out, line, bad


def _load(kind: str, path: Path):
    if kind == "asf":
        return ikteach.load_asf(path)
    if kind == "amc":
        return ikteach.load_amc(path, ikteach.load_asf(data_path(ASF)))
    return ikteach.load_bvh(path)


def test_there_are_at_least_20_cases_of_each_shape() -> None:
    assert len(BAD) >= 20
    assert {b.kind for b in BAD.values()} == {"asf", "amc", "bvh"}


@pytest.mark.parametrize("case_id", sorted(BAD))
def test_malformed_file_raises_ikfileerror_naming_file_line_problem(tmp_path: Path, case_id: str) -> None:
    path, line, bad = _write(tmp_path, case_id)
    with pytest.raises(ikteach.IKFileError) as info:
        _load(bad.kind, path)
    err = info.value
    assert isinstance(err, ikteach.IKTeachError) and isinstance(err, ValueError)
    assert err.path == str(path)
    assert err.line == line, f"{case_id}: expected line {line}, got {err.line}: {err}"
    msg = str(err)
    where = f"{path}:{line}: " if line is not None else f"{path}: "
    assert msg.startswith(where), msg
    assert bad.phrase in msg, msg
    assert bad.phrase in err.problem


@pytest.mark.parametrize("case_id", sorted(BAD))
def test_cli_prints_the_error_and_exits_nonzero(tmp_path: Path, capsys, case_id: str) -> None:
    path, line, bad = _write(tmp_path, case_id)
    argv = ["fk", str(data_path(ASF)), str(path)] if bad.kind == "amc" else ["info", str(path)]
    # objects an earlier test in this worker left (an unrendered matplotlib Animation warns when it is
    # collected) are collected before stderr is captured: only what this command prints is read
    gc.collect()
    capsys.readouterr()
    rc = cli.main(argv)
    out, err = capsys.readouterr()
    assert rc == 2
    assert out == ""
    where = f"{path}:{line}: " if line is not None else f"{path}: "
    assert err.startswith("ikteach: error: " + where) and bad.phrase in err, err


def test_the_real_files_are_untouched_and_still_load() -> None:
    for rel in (ASF, AMC, BVH):
        _load(rel.split("/")[0], data_path(rel))


# -- random mutations of the real files ------------------------------------------------------------

JUNK = ["", "x", "-", "(", ")", "((", "nan", "inf", "-inf", "1e999", "1e-999", "0x1F", "1.2.3", "1,5", "²", "١٢",
        "#", ":", ":root", ":bonedata", "begin", "end", "root", "dof", "limits", "{", "}", "JOINT", "End", "Site",
        "CHANNELS", "OFFSET", "MOTION", "Frames:", "99999999999999999999", "-0", "1_0", "\t", "\x00", "\x0c",
        "\x85", "\u2028", "\r", "é", "lfemur", "Hips", "Xrotation", "rx", "XYZ", "-160.0", "1e308", "-1e308"]


def _small_sources() -> dict[str, bytes]:
    """The real files, cut short where they are long (so each example stays fast)."""
    if not DATA.is_dir():
        return {}
    out = {"asf": (DATA / ASF).read_bytes(), "asf-nycu": (DATA / "asf/nycu_skeleton.asf").read_bytes(),
           "amc": b"\n".join((DATA / AMC).read_bytes().split(b"\n")[:3 + 30 * 4]) + b"\n",
           "amc-nycu": (DATA / "amc/nycu_IK.amc").read_bytes()}
    L = (DATA / BVH).read_bytes().split(b"\n")
    m = L.index(b"MOTION")
    out["bvh"] = b"\n".join(L[: m + 1] + [b"Frames: 4", L[m + 2]] + L[m + 3: m + 7]) + b"\n"
    return out


SOURCES = _small_sources()


@st.composite
def mutated(draw) -> tuple[str, bytes]:
    key = draw(st.sampled_from(sorted(SOURCES)))
    lines = SOURCES[key].split(b"\n")
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["delete", "duplicate", "swap", "token", "text", "truncate", "bytes"]))
        n = len(lines)
        if n == 0:
            break
        i = draw(st.integers(0, n - 1))
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "swap":
            j = draw(st.integers(0, n - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif op in ("token", "text"):
            toks = lines[i].split()
            junk = draw(st.sampled_from(JUNK)) if op == "token" else draw(st.text(max_size=8))
            if toks:
                toks[draw(st.integers(0, len(toks) - 1))] = junk.encode("utf-8", "surrogatepass")
            else:
                toks = [junk.encode("utf-8", "surrogatepass")]
            lines[i] = b" ".join(toks)
        elif op == "truncate":
            blob = b"\n".join(lines)
            cut = draw(st.integers(0, len(blob)))
            lines = blob[:cut].split(b"\n")
        else:
            lines[i] = lines[i] + draw(st.binary(max_size=6))
    return key, b"\n".join(lines)


@pytest.mark.skipif(not DATA.is_dir(), reason=DATA_MISSING_REASON)
@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                   HealthCheck.too_slow])
@given(case=mutated())
def test_mutated_real_files_only_ever_raise_ikfileerror(tmp_path_factory, case: tuple[str, bytes]) -> None:
    key, blob = case
    kind = key.split("-")[0]
    path = tmp_path_factory.mktemp("mut") / f"m.{kind}"
    path.write_bytes(blob)
    try:
        if kind == "asf":
            sk = ikteach.load_asf(path)
            assert np.all(np.isfinite(sk.vector)) and np.all(np.isfinite(sk.offset)) and np.all(np.isfinite(sk.C))
        elif kind == "amc":
            asf = DATA / ("asf/nycu_skeleton.asf" if key == "amc-nycu" else ASF)
            motion = ikteach.load_amc(path, ikteach.load_asf(asf))
            assert not np.isnan(motion.frames).any() and np.all(np.isfinite(motion.frames))
        else:
            sk, motion = ikteach.load_bvh(path)
            assert not np.isnan(motion.frames).any() and np.all(np.isfinite(motion.frames))
            assert np.all(np.isfinite(sk.offset))
    except ikteach.IKFileError as exc:
        assert str(exc).startswith(str(path))
        n_lines = len(blob.replace(b"\r\n", b"\n").replace(b"\r", b"\n").split(b"\n"))
        assert exc.line is None or (isinstance(exc.line, int) and 1 <= exc.line <= n_lines)
        assert exc.problem and not math.isnan(len(exc.problem))


def test_absurdly_deep_bvh_nesting_is_a_file_error_not_a_recursion_error(tmp_path: Path) -> None:
    n = 3000
    L = ["HIERARCHY", "ROOT r", "{", "OFFSET 0 0 0", "CHANNELS 0"]
    for i in range(n):
        L += [f"JOINT j{i}", "{", "OFFSET 0 1 0", "CHANNELS 1 Xrotation"]
    L += ["}"] * (n + 1) + ["MOTION", "Frames: 1", "Frame Time: 0.1", " ".join(["0"] * n)]
    p = tmp_path / "deep.bvh"
    p.write_text("\n".join(L) + "\n")
    with pytest.raises(ikteach.IKFileError, match="nested more than") as info:
        ikteach.load_bvh(p)
    assert info.value.line == 5 + 4 * 400 + 1


def test_splitting_only_on_real_line_ends(tmp_path: Path) -> None:
    """A form feed or \\x85 inside a line does not shift the line numbers of later errors."""
    L = data_path(AMC).read_text().splitlines()
    k = at(L, "rtibia", 1)
    L[2] = L[2] + " \x0c"
    L[3] = L[3] + " \x85\u2028"
    L[k] = "rtibia oops"
    p = tmp_path / "ff.amc"
    p.write_text("\n".join(L) + "\n", encoding="utf-8")
    with pytest.raises(ikteach.IKFileError) as info:
        ikteach.load_amc(p, ikteach.load_asf(data_path(ASF)))
    assert info.value.line == k + 1
