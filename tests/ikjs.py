"""Helpers of ``tests/test_ik_js.py``: the skeletons and problems that pin ``ik.js`` to
``ikteach.solve``, and one Node process per batch of solves (``tests/js/solve_batch.mjs``, JSON
over stdin/stdout).

Every problem is ``(case, target, options)``; the options use the keyword names of
:func:`ikteach.solve`, which ``ik.js`` shares. The cases span the bundled humanoid, the course
files, CMU's ASF and BVH, a Bandai-style BVH with six channels on every joint (written here: the
Bandai-Namco files are CC BY-NC, read from ``../shared/data`` only when present), files of other
writers (``tests/data/wild``), a chain with two ends, a pinned bone, root translation and a chain
that starts straight (a singular Jacobian).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from conftest import DATA, SHARED

import ikteach
from ikteach.kinematics.chain import default_chain_bones

REPO = Path(__file__).resolve().parents[1]
IK_JS = REPO / "ikteach" / "viz" / "static" / "ik.js"
RUNNER = Path(__file__).resolve().parent / "js" / "solve_batch.mjs"
REQUIRE = os.environ.get("IKTEACH_REQUIRE_BROWSER", "") not in ("", "0")


def node_or_reason() -> tuple[str | None, str]:
    """``(path of node, "")`` or ``(None, why not)`` (Node ≥ 18 is needed for ES modules + fetch-free JSON)."""
    exe = shutil.which("node")
    if exe is None:
        return None, "node is not installed (apt-get install nodejs)"
    out = subprocess.run([exe, "--version"], capture_output=True, text=True, check=False).stdout.strip()
    major = int(out.lstrip("v").split(".")[0]) if out.startswith("v") else 0
    if major < 18:
        return None, f"node {out} is too old (ik.js needs 18 or newer)"
    return exe, ""


def _encode(v: object) -> object:
    """Non-finite floats as the strings the runner turns back into numbers (JSON has none)."""
    if isinstance(v, float) and not math.isfinite(v):
        return "NaN" if math.isnan(v) else ("Infinity" if v > 0 else "-Infinity")
    if isinstance(v, (list, tuple)):
        return [_encode(x) for x in v]
    return v


def _options(problem: dict[str, object]) -> dict[str, object]:
    opts = problem.get("options") or {}
    assert isinstance(opts, dict)
    return opts


def run_node(node: str, models: dict[str, dict[str, object]], problems: list[dict[str, object]],
             ik_js: Path = IK_JS, repeat: int = 1) -> dict[str, object]:
    """Solve ``problems`` (``{model, target, options}``) with ``ik_js`` in one Node process."""
    doc = {"ik": str(ik_js), "models": models, "repeat": repeat,
           "problems": [{**p, "target": _encode(p["target"]),
                         "options": {k: _encode(v) for k, v in _options(p).items()}}
                        for p in problems]}
    proc = subprocess.run([node, str(RUNNER)], input=json.dumps(doc, allow_nan=False), capture_output=True,
                          text=True, timeout=600, check=False)
    if proc.returncode != 0:
        raise RuntimeError(f"node failed ({proc.returncode}): {proc.stderr.strip()[-2000:]}")
    out: dict[str, object] = json.loads(proc.stdout)
    return out


# -- the skeletons -----------------------------------------------------------------------------------

BANDAI_CHANNELS = "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
_BANDAI_TREE = [  # (joint, parent, offset): the Bandai-Namco layout, made-up lengths (cm)
    ("joint_Root", None, (0, 0, 0)), ("Hips", "joint_Root", (0.8, 94.0, -4.5)), ("Spine", "Hips", (0, 15.7, 0)),
    ("Chest", "Spine", (0, 9.0, -0.4)), ("Neck", "Chest", (0, 16.4, 0)), ("Head", "Neck", (0, 6.5, 0)),
    ("Shoulder_L", "Chest", (4.9, 13.0, -0.2)), ("UpperArm_L", "Shoulder_L", (5.3, 0, 0)),
    ("LowerArm_L", "UpperArm_L", (27.0, 0, 0)), ("Hand_L", "LowerArm_L", (23.0, 0, 0)),
    ("Shoulder_R", "Chest", (-4.9, 13.0, -0.2)), ("UpperArm_R", "Shoulder_R", (-5.3, 0, 0)),
    ("LowerArm_R", "UpperArm_R", (-27.0, 0, 0)), ("Hand_R", "LowerArm_R", (-23.0, 0, 0)),
    ("UpperLeg_L", "Hips", (9.0, -3.0, 0)), ("LowerLeg_L", "UpperLeg_L", (0, -42.0, 0)),
    ("Foot_L", "LowerLeg_L", (0, -40.0, 0)), ("UpperLeg_R", "Hips", (-9.0, -3.0, 0)),
    ("LowerLeg_R", "UpperLeg_R", (0, -42.0, 0)), ("Foot_R", "LowerLeg_R", (0, -40.0, 0)),
]
_BANDAI_ENDS = {"Head": (0, 10.0, 0), "Hand_L": (9.0, 0, 0), "Hand_R": (-9.0, 0, 0), "Foot_L": (0, -4.0, 12.0),
                "Foot_R": (0, -4.0, 12.0)}


def bandai_style_bvh(path: Path) -> Path:
    """A BVH laid out like the Bandai-Namco Research Motiondataset: six channels on every joint
    (``Xposition Yposition Zposition Zrotation Xrotation Yrotation``; the positions hold the joint's
    local translation), two frames with rotations on every joint."""
    children: dict[str | None, list[tuple[str, tuple[float, float, float]]]] = {}
    for name, parent, off in _BANDAI_TREE:
        children.setdefault(parent, []).append((name, off))
    lines: list[str] = ["HIERARCHY"]

    def joint(name: str, off: tuple[float, float, float], depth: int, root: bool) -> None:
        pad = "  " * depth
        lines.append(f"{pad}{'ROOT' if root else 'JOINT'} {name}")
        lines.append(f"{pad}{{")
        lines.append(f"{pad}  OFFSET {off[0]:g} {off[1]:g} {off[2]:g}")
        lines.append(f"{pad}  {BANDAI_CHANNELS}")
        for child, coff in children.get(name, []):
            joint(child, coff, depth + 1, False)
        if name in _BANDAI_ENDS:
            e = _BANDAI_ENDS[name]
            lines.extend([f"{pad}  End Site", f"{pad}  {{", f"{pad}    OFFSET {e[0]:g} {e[1]:g} {e[2]:g}",
                          f"{pad}  }}"])
        lines.append(f"{pad}}}")

    joint(_BANDAI_TREE[0][0], _BANDAI_TREE[0][2], 0, True)
    rng = np.random.default_rng(16)
    order = [n for n, _, _ in _BANDAI_TREE]  # the file's order is depth first, which is this list's
    offsets = {n: off for n, _, off in _BANDAI_TREE}
    frames = []
    for _ in range(2):
        row: list[float] = []
        for n in order:
            row += [float(v) for v in offsets[n]] + rng.uniform(-25, 25, 3).round(3).tolist()
        frames.append(" ".join(f"{v:g}" for v in row))
    lines += ["MOTION", "Frames: 2", "Frame Time: 0.033333", *frames]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


@dataclass
class Case:
    """A chain of a skeleton at a start pose, with the problems' defaults."""

    name: str
    chain: ikteach.Chain
    pose: np.ndarray
    limits_ok: bool = True       # the file has finite joint limits on the chain (limits=True means something)
    size: float = field(init=False)

    def __post_init__(self) -> None:
        lo, hi = ikteach.forward_kinematics(self.chain.skeleton, self.pose).bounding_box()
        self.size = float(np.linalg.norm(hi - lo))


def _chain(sk: ikteach.Skeleton, start: str | None = None, end: str | None = None, **kw: object) -> ikteach.Chain:
    s, e = default_chain_bones(sk, start or "lowerback", end or "rfingers")
    return ikteach.Chain(sk, start=s, end=e, **kw)  # type: ignore[arg-type]


def _straight_arm(sk: ikteach.Skeleton) -> ikteach.Chain:
    """A chain of the last bones above the deepest leaf, long enough to have three DOF."""
    deepest = max(sk.names, key=sk.depth)
    anc = sk.ancestors(deepest)
    for k in range(2, len(anc)):
        ch = ikteach.Chain(sk, start=anc[k], end=deepest)
        if ch.n_dof >= 4:
            return ch
    return ikteach.Chain(sk, start=anc[-1], end=deepest)


def cases(tmp: Path) -> list[Case]:
    """Every skeleton and chain the equality test runs on."""
    out: list[Case] = []
    sk, m = ikteach.load_default()
    out.append(Case("humanoid", _chain(sk), m.pose(0).theta))
    out.append(Case("humanoid two ends", ikteach.Chain(sk, start="lowerback", end=["rfingers", "lfingers"]),
                    m.pose(10).theta))
    out.append(Case("humanoid pinned", ikteach.Chain(sk, start="root", end="rfingers", pin=["lfoot"]), m.pose(5).theta))
    out.append(Case("humanoid root translation", ikteach.Chain(sk, start="root", end="lfingers", root_translation=True),
                    m.pose(20).theta, limits_ok=False))
    sk = ikteach.load_asf(REPO / "ikteach/data/homework/nycu_skeleton.asf", scale=0.4)
    m = ikteach.load_amc(REPO / "ikteach/data/homework/nycu_IK.amc", sk)
    out.append(Case("course nycu", _chain(sk), m.pose(0).theta))
    out.append(Case("course nycu rest (straight arm)", ikteach.Chain(sk, start="rhumerus", end="rfingers"),
                    np.zeros(sk.n_dof)))
    sk = ikteach.load_asf(DATA / "asf/07-walk.asf")
    m = ikteach.load_amc(DATA / "amc/07_05-walk.amc", sk)
    out.append(Case("cmu 07 asf", _chain(sk), m.pose(100).theta))
    sk, m = ikteach.load_bvh(DATA / "bvh/02_01.bvh")
    out.append(Case("cmu 02_01 bvh", _chain(sk), m.pose(50).theta, limits_ok=False))
    sk, m = ikteach.load_bvh(bandai_style_bvh(tmp / "bandai_style.bvh"))
    out.append(Case("bandai-style 6-channel bvh", ikteach.Chain(sk, start="Chest", end="Hand_R"), m.pose(1).theta,
                    limits_ok=False))
    out.append(Case("bandai-style rest (straight arm)", ikteach.Chain(sk, start="Shoulder_L", end="Hand_L"),
                    np.where(np.array([not r for r in sk.dof_is_rot]), m.pose(0).theta, 0.0), limits_ok=False))
    shared_bandai = SHARED / "wild/bvh/bandai1_bow_active_001.bvh"
    if shared_bandai.is_file():
        sk, m = ikteach.load_bvh(shared_bandai)
        out.append(Case("shared bandai1", ikteach.Chain(sk, start="Chest", end="Hand_R"), m.pose(30).theta,
                        limits_ok=False))
    wild = DATA / "wild"
    sk, m = ikteach.load_bvh(wild / "bvh/pymo_AV_8Walk_Meredith_HVHA_Rep1.bvh")
    out.append(Case("pymo bvh", _chain(sk), m.pose(40).theta, limits_ok=False))
    sk, m = ikteach.load_bvh(wild / "bvh/sl_opencollar_stiffneck_bento.bvh")
    out.append(Case("second life bento bvh", _chain(sk), m.pose(0).theta, limits_ok=False))
    sk, m = ikteach.load_bvh(wild / "bvh/mixamo_bvhpython_test_freebvh.bvh")
    out.append(Case("mixamo bvh", _straight_arm(sk), m.pose(0).theta, limits_ok=False))
    with warnings.catch_warnings():  # its ":units" words are read as numbers, with a warning
        warnings.simplefilter("ignore", ikteach.IKFileWarning)
        sk = ikteach.load_asf(wild / "asfamc/pyasfamc_test.asf")
    m = ikteach.load_amc(wild / "asfamc/pyasfamc_test.amc", sk)
    out.append(Case("pyasfamc asf", _chain(sk), m.pose(3).theta))
    sk = ikteach.load_asf(wild / "asfamc/mocapplayer_131-dance.asf")
    out.append(Case("mocapplayer 131 asf", _chain(sk), np.zeros(sk.n_dof)))
    sk = ikteach.planar_arm([1.0, 0.8, 0.6, 0.4])
    out.append(Case("planar arm straight", ikteach.Chain(sk, end=sk.names[-1]), np.zeros(sk.n_dof), limits_ok=False))
    return out


# -- the problems ------------------------------------------------------------------------------------

#: option sets that each method runs with, besides the defaults (keyword names of ikteach.solve)
VARIANTS: list[dict[str, object]] = [
    {"step": 0.5, "lam": 0.3},
    {"clamp_angle": 0.1, "clamp_error": 0.05, "tol": 1e-6, "patience": None, "max_iter": 60},
    {"line_search": True, "step": 1.5},
    {"max_iter": 3},
    {"step": 1.9, "patience": 3, "max_iter": 40},
    {"pinv_tol": 0.5, "max_iter": 20},
]


STEP_KEYS = ("step", "clamp_angle", "clamp_error", "line_search")
METHOD_KEYS = ("lam", "pinv_tol", "wbar", "mu", "gamma_max")


def taken(method: str, variant: dict[str, object]) -> dict[str, object]:
    """The settings of ``variant`` that ``method`` takes (the registry says which; ikteach.solve
    refuses the others): its own parameters, the step settings only for a Jacobian method."""
    m = ikteach.REGISTRY[method]
    return {k: v for k, v in variant.items()
            if not (k in METHOD_KEYS and m.param(k) is None) and not (k in STEP_KEYS and not m.stepping)}


def far_target(case: Case, factor: float = 1.6) -> list[float]:
    """A point ``factor × reach`` from the first pivot, away from the end point: out of reach."""
    kin = case.chain
    sk = kin.skeleton
    fk = ikteach.forward_kinematics(sk, case.pose)
    p = fk.start_of(kin.first_pivot)
    d = fk.end_of(kin.end) - p
    d = d / (np.linalg.norm(d) or 1.0) + np.array([0.3, 0.2, 0.1])
    return (p + factor * kin.reach * d / np.linalg.norm(d)).tolist()


def problems(case: Case, methods: list[str], seed: int, n_reach: int = 2) -> list[tuple[object, dict[str, object]]]:
    """``(target, options)`` for one case: reachable, unreachable, limited, and the variants."""
    sk, ch = case.chain.skeleton, case.chain
    T = ikteach.random_reachable_targets(sk, case.pose, ch, n_reach + 2, seed=seed, spread=0.6)
    n_eff_targets = len(ch.ends)
    def target(t: np.ndarray) -> object:  # two ends: the second end's target is where it stands, moved a bit
        if n_eff_targets == 1:
            return t.tolist()
        x = ikteach.effector_points(sk, case.pose, ch)
        return [t.tolist()] + [(x[i] + 0.05 * ch.reach).tolist() for i in range(1, n_eff_targets)]
    far = far_target(case)
    just_beyond = far_target(case, 1.0 + 2e-4)  # beyond by 2e-4 × reach: unreachable all the same
    out: list[tuple[object, dict[str, object]]] = []
    for meth in methods:
        for t in T[:n_reach]:
            out.append((target(t), {"method": meth}))
        out.append((target(np.array(far)), {"method": meth}))
        out.append((target(np.array(just_beyond)), {"method": meth, "max_iter": 50}))
        if case.limits_ok:
            Tl = ikteach.random_reachable_targets(sk, case.pose, ch, 1, seed=seed + 1)
            out.append((target(Tl[0]), {"method": meth, "limits": True}))
        for k, v in enumerate(VARIANTS):
            out.append((target(T[n_reach + k % 2]), {"method": meth, **taken(meth, v)}))
    return out


BAD_TARGETS: list[object] = [[math.nan, 0.0, 0.0], [0.0, math.inf, 0.0], [1.0, 2.0], "here", [[0, 0, 0, 0]],
                             [0.0, -math.inf, 1.0]]
BAD_OPTIONS: list[dict[str, object]] = [{"method": "no_such_method"}, {"step": 0.0}, {"tol": -1.0},
                                        {"lam": -0.1}, {"max_iter": -2}, {"step": math.inf}]
