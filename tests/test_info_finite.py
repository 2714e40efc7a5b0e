"""``ikteach info`` never prints a non-finite number, and ``info --json`` never fails on a file the
API loads: every file in ``tests/data`` (each ASF alone, each AMC with its ASF, each BVH), and BVH
files at the edges of the ``Frame Time`` range the reader accepts, (0, 1e6] s and normal.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest
from conftest import AMC_ASF, DATA

import ikteach
from ikteach import cli

WILD_AMC_ASF = {
    "wild/asfamc/mocapplayer_131_04-dance-be-N20_b_q.amc": "wild/asfamc/mocapplayer_131-dance.asf",
    "wild/asfamc/pyasfamc_test.amc": "wild/asfamc/pyasfamc_test.asf",
}
PAIRS = {**AMC_ASF, **WILD_AMC_ASF}
pytestmark = pytest.mark.filterwarnings("ignore::ikteach.IKFileWarning")  # PyAsfAmc unit words


def _rel(p: Path) -> str:
    return p.relative_to(DATA).as_posix()


def _inputs() -> list[list[str]]:
    """``info`` arguments for every loadable input in tests/data."""
    out = [[str(DATA / asf)] for asf in sorted(set(PAIRS.values()))]
    out += [[str(DATA / asf), "--amc", str(DATA / amc)] for amc, asf in sorted(PAIRS.items())]
    out += [[str(p)] for p in sorted(DATA.rglob("*.bvh"))]
    return out


def test_every_data_file_is_covered() -> None:
    amc = {_rel(p) for p in DATA.rglob("*.amc")}
    asf = {_rel(p) for p in DATA.rglob("*.asf")}
    assert amc == set(PAIRS) and asf == set(PAIRS.values())


def _finite(obj: object) -> bool:
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, dict):
        return all(_finite(v) for v in obj.values())
    if isinstance(obj, list):
        return all(_finite(v) for v in obj)
    return True


NON_FINITE = re.compile(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", re.IGNORECASE)


def _info(capsys: pytest.CaptureFixture[str], args: list[str]) -> tuple[dict[str, object], str]:
    rc = cli.main(["info", *args, "--json"])
    out, err = capsys.readouterr()
    assert rc == 0, err
    data = json.loads(out, parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))
    rc = cli.main(["info", *args])
    text, err = capsys.readouterr()
    assert rc == 0, err
    return data, text


@pytest.mark.parametrize("args", _inputs(), ids=lambda a: "+".join(Path(x).name for x in a if x != "--amc"))
def test_info_json_exits_0_and_is_finite_on_every_file_the_api_loads(capsys, args: list[str]) -> None:
    if "--amc" in args:
        ikteach.load_amc(args[2], ikteach.load_asf(args[0]))
    elif args[0].endswith(".bvh"):
        ikteach.load_bvh(args[0])
    else:
        ikteach.load_asf(args[0])
    data, text = _info(capsys, args)
    assert _finite(data), data
    numbers = "\n".join(ln for ln in text.splitlines() if not ln.startswith(("file:", "motion:", "name:", "  ")))
    assert NON_FINITE.search(numbers) is None, text


def _bvh(frame_time: str, frames: int = 3) -> str:
    return "\n".join(["HIERARCHY", "ROOT hips", "{", "OFFSET 0 0 0", "CHANNELS 3 Zrotation Xrotation Yrotation",
                      "End Site", "{", "OFFSET 0 1 0", "}", "}", "MOTION", f"Frames: {frames}",
                      f"Frame Time: {frame_time}", *["10 20 30"] * frames]) + "\n"


@pytest.mark.parametrize("frame_time", ["1e6", "1000000", "2.2250738585072014e-308", "1e-300"])
def test_info_is_finite_at_the_edges_of_the_frame_time_range(tmp_path: Path, capsys, frame_time: str) -> None:
    p = tmp_path / "edge.bvh"
    p.write_text(_bvh(frame_time, frames=1000))
    data, text = _info(capsys, [str(p)])
    assert _finite(data) and data["frame_time"] == float(frame_time), data
    frames_line = next(ln for ln in text.splitlines() if ln.startswith("frames:"))
    assert NON_FINITE.search(frames_line) is None, frames_line


@pytest.mark.parametrize("frame_time", ["1e308", "1e-320", "4.9e-324", "1000000.0000000002", "inf"])
def test_frame_times_outside_the_range_are_refused_by_the_api_and_info(tmp_path: Path, capsys,
                                                                       frame_time: str) -> None:
    p = tmp_path / "bad.bvh"
    p.write_text(_bvh(frame_time))
    with pytest.raises(ikteach.IKFileError) as info:
        ikteach.load_bvh(p)
    assert info.value.line == 13 and "Frame Time" in info.value.problem and frame_time in info.value.problem
    assert cli.main(["info", str(p), "--json"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and f"{p}:13: " in err


@pytest.mark.parametrize("frame_time", [1e308, 1e-320, 0.0, -1.0, math.inf, math.nan])
def test_load_amc_refuses_a_frame_time_outside_the_range(frame_time: float) -> None:
    sk = ikteach.load_asf(DATA / "asf/09-run.asf")
    with pytest.raises(ikteach.ParameterError, match="frame_time"):
        ikteach.load_amc(DATA / "amc/09_06-run.amc", sk, frame_time=frame_time)
