"""The streaming AMC reader: its fast path (whole frames that repeat the first frame's structure)
gives exactly the arrays of the careful line-by-line path, on every real file, with blocks cut
anywhere, and on files where only some frames follow the template.

CMU files: the data used here was obtained from mocap.cs.cmu.edu. The database was created with
funding from NSF EIA-0196217.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import AMC_ASF, data_path

import ikteach
from ikteach.io import amc as amc_module

WILD = {
    "wild/asfamc/mocapplayer_131_04-dance-be-N20_b_q.amc": "wild/asfamc/mocapplayer_131-dance.asf",
    "wild/asfamc/pyasfamc_test.amc": "wild/asfamc/pyasfamc_test.asf",
}
PAIRS = {**AMC_ASF, **WILD}


def _load(amc: Path, sk: ikteach.Skeleton, fast: bool, monkeypatch: pytest.MonkeyPatch,
          block: int | None = None) -> ikteach.Motion:
    with monkeypatch.context() as m:
        if not fast:
            m.setattr(amc_module.AmcReader, "_template", lambda self: None)
        if block is not None:
            m.setattr(amc_module, "BLOCK_LINES", block)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ikteach.IKFileWarning)
            return ikteach.load_amc(amc, sk)


def _same(a: ikteach.Motion, b: ikteach.Motion) -> None:
    np.testing.assert_array_equal(a.frames, b.frames)
    np.testing.assert_array_equal(a.frame_numbers, b.frame_numbers)
    assert a.frames.dtype == b.frames.dtype == np.float64


@pytest.mark.parametrize("amc", sorted(PAIRS))
def test_fast_path_equals_careful_path_on_real_files(amc: str, monkeypatch: pytest.MonkeyPatch) -> None:
    sk = ikteach.load_asf(data_path(PAIRS[amc])) if "pyasfamc" not in amc else _quiet_asf(data_path(PAIRS[amc]))
    path = data_path(amc)
    careful = _load(path, sk, False, monkeypatch)
    _same(_load(path, sk, True, monkeypatch), careful)
    _same(_load(path, sk, True, monkeypatch, block=37), careful)  # blocks cut in the middle of frames


def _quiet_asf(path: Path) -> ikteach.Skeleton:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ikteach.IKFileWarning)
        return ikteach.load_asf(path)


def _frames_text(path: Path) -> tuple[list[str], list[list[str]]]:
    lines = path.read_text().splitlines()
    first = next(i for i, s in enumerate(lines) if s.strip().isdigit())
    frames: list[list[str]] = []
    for s in lines[first:]:
        if s.strip().isdigit():
            frames.append([])
        frames[-1].append(s)
    return lines[:first], frames


@pytest.mark.parametrize("change", ["comment", "blank", "order", "tabs", "spaces", "renumber-gap", "inline-comment"])
def test_irregular_frames_fall_back_to_the_careful_path_and_agree(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                                   change: str) -> None:
    sk = ikteach.load_asf(data_path("asf/09-run.asf"))
    header, frames = _frames_text(data_path("amc/09_06-run.amc"))
    k = 60  # one frame in the middle changes; the frames before and after still follow the template
    f = frames[k]
    if change == "comment":
        f.insert(3, "# a comment between two bone lines")
    elif change == "blank":
        f.insert(5, "")
    elif change == "order":
        f[1], f[2] = f[2], f[1]
    elif change == "tabs":
        frames[k] = [s.replace(" ", "\t") for s in f]
    elif change == "spaces":
        frames[k] = ["   " + s.replace(" ", "    ") + "  " for s in f]
    elif change == "renumber-gap":
        for j in range(k, len(frames)):
            frames[j][0] = str(int(frames[j][0]) + 1000)
    else:
        f[4] = f[4] + "   # inline"
    path = tmp_path / f"{change}.amc"
    path.write_text("\n".join(header + [s for fr in frames for s in fr]) + "\n")
    fast, careful = _load(path, sk, True, monkeypatch), _load(path, sk, False, monkeypatch)
    _same(fast, careful)
    _same(_load(path, sk, True, monkeypatch, block=50), careful)
    plain = ikteach.load_amc(data_path("amc/09_06-run.amc"), sk)
    np.testing.assert_array_equal(fast.frames, plain.frames)  # the same numbers, however they were laid out


def test_a_bad_value_after_many_template_frames_names_its_line(tmp_path: Path) -> None:
    sk = ikteach.load_asf(data_path("asf/09-run.asf"))
    header, frames = _frames_text(data_path("amc/09_06-run.amc"))
    toks = frames[120][7].split()
    frames[120][7] = " ".join([toks[0], "2.0x"] + toks[2:])
    lines = header + [s for fr in frames for s in fr]
    bad = len(header) + sum(len(fr) for fr in frames[:120]) + 7 + 1
    path = tmp_path / "bad.amc"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ikteach.IKFileError) as info:
        ikteach.load_amc(path, sk)
    assert info.value.line == bad, str(info.value)
    assert f"bad number '2.0x' in bone {toks[0]!r}" in info.value.problem


def test_memory_is_the_motion_plus_a_constant(tmp_path: Path) -> None:
    """The frames array handed to the Motion is the one the reader filled (no second copy)."""
    sk = ikteach.load_asf(data_path("asf/09-run.asf"))
    m = ikteach.load_amc(data_path("amc/09_06-run.amc"), sk)
    base = m.frames.base if m.frames.base is not None else m.frames
    assert base.nbytes <= 1.1 * m.frames.nbytes + 16 * sk.n_dof * 8
    assert not m.frames.flags.writeable
