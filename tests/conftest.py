"""Shared test helpers: where the real mocap files live and how to count them.

``DATA`` is ``tests/data``: real CMU / course files (and ``wild/``: files from other writers) that
ship with the repository, so a fresh clone runs the real-file tests. ``SHARED`` is
``../shared/data`` next to the repository when it is there: it only adds further cases (files
whose licence does not allow redistribution); :func:`data_path` looks in ``DATA`` first, then in
``SHARED``, and skips with the reason when a file is in neither.

The CMU files: the data used in these tests was obtained from mocap.cs.cmu.edu. The database was
created with funding from NSF EIA-0196217.
"""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
DATA = REPO / "tests" / "data"
SHARED = (REPO / ".." / "shared" / "data").resolve()
DATA_MISSING_REASON = f"real mocap test data not found at {DATA} (it ships with the repository)"
SHARED_MISSING_REASON = f"optional extra test data not found at {SHARED} (../shared/data next to the repository)"

needs_data = pytest.mark.skipif(not DATA.is_dir(), reason=DATA_MISSING_REASON)

# Which AMC goes with which ASF (from ../shared/data/README.md).
AMC_ASF = {
    "amc/nycu_IK.amc": "asf/nycu_skeleton.asf",
    "amc/nycu_walk.amc": "asf/nycu_skeleton.asf",
    "amc/07_05-walk.amc": "asf/07-walk.asf",
    "amc/09_06-run.amc": "asf/09-run.asf",
}
ASF_FILES = sorted({*AMC_ASF.values()})
AMC_FILES = sorted(AMC_ASF)
BVH_FILES = ["bvh/02_01.bvh"]


@pytest.fixture(scope="session")
def data() -> Path:
    """The shipped real data folder (``tests/data``)."""
    if not DATA.is_dir():
        pytest.skip(DATA_MISSING_REASON)
    return DATA


def data_path(rel: str) -> Path:
    """``rel`` in ``tests/data``, else in ``../shared/data``; skips the calling test (saying why)
    when the file is in neither."""
    for base in (DATA, SHARED):
        if (base / rel).is_file():
            return base / rel
    pytest.skip(f"{rel}: not in {DATA} and {SHARED_MISSING_REASON}")


def shared_files(pattern: str) -> list[str]:
    """Files of ``../shared/data`` matching ``pattern`` that ``tests/data`` does not have (extra cases)."""
    if not SHARED.is_dir():
        return []
    found = (p.relative_to(SHARED) for p in SHARED.glob(pattern))
    return sorted(str(rel) for rel in found if not (DATA / rel).exists())


# -- independent plain-text readers (tests only; deliberately not the library's parsers) ---------

def asf_text(path: Path) -> dict:
    """A minimal ASF reader written for the tests: per-bone fields as in the file, in file order."""
    bones: list[dict] = []
    hierarchy: list[tuple[str, list[str]]] = []
    root_order: list[str] = []
    root: dict[str, list] = {"position": [0.0] * 3, "orientation": [0.0] * 3, "axis": ["XYZ"]}
    units: dict[str, str] = {}
    section = None
    cur: dict | None = None
    for raw in path.read_text().splitlines():
        line = raw.split("#")[0].strip()
        if not line:
            continue
        if line.startswith(":"):
            section = line.split()[0]
            continue
        toks = line.split()
        if section == ":units":
            units[toks[0]] = toks[1]
        elif section == ":root" and toks[0] == "order":
            root_order = [t.lower() for t in toks[1:]]
        elif section == ":root" and toks[0] in ("position", "orientation"):
            root[toks[0]] = [float(t) for t in toks[1:4]]
        elif section == ":root" and toks[0] == "axis":
            root["axis"] = [toks[1]]
        elif section == ":bonedata":
            if toks[0] == "begin":
                cur = {"dof": [], "limits": 0, "axis": [0.0, 0.0, 0.0], "order": "XYZ"}
            elif toks[0] == "end":
                bones.append(cur)  # type: ignore[arg-type]
                cur = None
            elif cur is not None:
                if toks[0] == "name":
                    cur["name"] = toks[1]
                elif toks[0] == "direction":
                    cur["direction"] = [float(t) for t in toks[1:4]]
                elif toks[0] == "length":
                    cur["length"] = float(toks[1])
                elif toks[0] == "axis":
                    cur["axis"] = [float(t) for t in toks[1:4]]
                    cur["order"] = toks[4]
                elif toks[0] == "dof":
                    cur["dof"] = [t.lower() for t in toks[1:]]
                if "(" in line:
                    cur["limits"] += line.count("(")
        elif section == ":hierarchy" and toks[0] not in ("begin", "end"):
            hierarchy.append((toks[0], toks[1:]))
    return {"bones": bones, "hierarchy": hierarchy, "root_order": root_order, "root": root, "units": units}


def amc_text(path: Path) -> list[tuple[int, dict[str, list[float]]]]:
    """A minimal AMC reader for the tests: ``[(frame_number, {bone: [values as in the file]})]``."""
    frames: list[tuple[int, dict[str, list[float]]]] = []
    for raw in path.read_text().splitlines():
        line = raw.strip()
        if not line or line.startswith("#") or line.startswith(":"):
            continue
        toks = line.split()
        if len(toks) == 1 and toks[0].isdigit():
            frames.append((int(toks[0]), {}))
        else:
            frames[-1][1][toks[0]] = [float(t) for t in toks[1:]]
    return frames


def bvh_text(path: Path) -> dict:
    """A minimal BVH reader for the tests: joints (file order), channels, offsets, frame rows."""
    lines = path.read_text().splitlines()
    joints: list[str] = []
    channels: dict[str, list[str]] = {}
    offsets: dict[str, list[float]] = {}
    k = 0
    last = None
    in_end = False
    while lines[k].strip() != "MOTION":
        toks = lines[k].split()
        if toks and toks[0] in ("ROOT", "JOINT"):
            last = toks[1]
            joints.append(last)
        elif toks and toks[0] == "End":
            in_end = True
        elif toks and toks[0] == "OFFSET" and not in_end:
            offsets[last] = [float(t) for t in toks[1:]]  # type: ignore[index]
        elif toks and toks[0] == "OFFSET":
            in_end = False
        elif toks and toks[0] == "CHANNELS":
            channels[last] = toks[2:]  # type: ignore[index]
            assert int(toks[1]) == len(toks) - 2
        k += 1
    n_frames = int(lines[k + 1].split()[1])
    frame_time = float(lines[k + 2].split()[2])
    rows = [[float(t) for t in ln.split()] for ln in lines[k + 3:] if ln.strip()]
    return {"joints": joints, "channels": channels, "offsets": offsets, "n_frames": n_frames,
            "frame_time": frame_time, "rows": rows}
