"""Author the bundled humanoid (ikteach/data/humanoid.asf) and its short walk-and-wave clip.

Written by the project (not derived from any capture): human proportions for a 1.6 m adult in
metres, CMU-compatible bone names and DOF sets, y up, facing +z. Run from the repository root:
``python tools/make_humanoid.py``. The clip is procedural (sinusoids); the root height is set per
frame so that the lower foot touches the ground (y = 0).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

import ikteach

OUT = Path(__file__).resolve().parents[1] / "ikteach" / "data"

# name, parent, direction, length (m), axis (deg, XYZ), dof, limits (deg)
S = 1.0
BONES = []


def bone(name, parent, direction, length, axis=(0, 0, 0), dof=(), limits=()):
    BONES.append((name, parent, direction, length, axis, dof, limits))


for side, sx in (("l", 1.0), ("r", -1.0)):
    bone(f"{side}hipjoint", "root", (0.8 * sx, -0.55, 0.12), 0.11)
    bone(f"{side}femur", f"{side}hipjoint", (0.05 * sx, -1.0, 0.0), 0.43, (0, 0, 3 * sx), ("rx", "ry", "rz"),
         ((-160, 20), (-70, 70), (-60, 70) if sx > 0 else (-70, 60)))
    bone(f"{side}tibia", f"{side}femur", (0.03 * sx, -1.0, 0.0), 0.42, (0, 0, 2 * sx), ("rx",), ((-10, 170),))
    bone(f"{side}foot", f"{side}tibia", (0.05 * sx, -0.25, 0.97), 0.14, (-90, 0, 2 * sx), ("rx", "rz"),
         ((-45, 90), (-70, 20) if sx > 0 else (-20, 70)))
    bone(f"{side}toes", f"{side}foot", (0.0, 0.0, 1.0), 0.06, (-90, 0, 2 * sx), ("rx",), ((-90, 20),))
bone("lowerback", "root", (0.0, 1.0, 0.0), 0.11, (0, 0, 0), ("rx", "ry", "rz"), ((-20, 45), (-30, 30), (-30, 30)))
bone("upperback", "lowerback", (0.0, 1.0, 0.0), 0.11, (0, 0, 0), ("rx", "ry", "rz"), ((-20, 45), (-30, 30), (-30, 30)))
bone("thorax", "upperback", (0.0, 1.0, 0.0), 0.11, (0, 0, 0), ("rx", "ry", "rz"), ((-20, 45), (-30, 30), (-30, 30)))
bone("lowerneck", "thorax", (0.0, 1.0, 0.02), 0.085, (0, 0, 0), ("rx", "ry", "rz"), ((-20, 45), (-30, 30), (-30, 30)))
bone("upperneck", "lowerneck", (0.0, 1.0, 0.02), 0.085, (0, 0, 0), ("rx", "ry", "rz"),
     ((-20, 45), (-30, 30), (-30, 30)))
bone("head", "upperneck", (0.0, 1.0, 0.05), 0.13, (0, 0, 0), ("rx", "ry", "rz"), ((-20, 45), (-30, 30), (-30, 30)))
for side, sx in (("l", 1.0), ("r", -1.0)):
    bone(f"{side}clavicle", "thorax", (sx, 0.12, 0.0), 0.17, (0, 0, 0), ("ry", "rz"),
         ((-20, 10), (-20, 0)) if sx > 0 else ((-10, 20), (0, 20)))
    bone(f"{side}humerus", f"{side}clavicle", (sx, 0.0, 0.0), 0.29, (0, 0, 90 * sx), ("rx", "ry", "rz"),
         ((-60, 90), (-90, 90), (-90, 90)))
    bone(f"{side}radius", f"{side}humerus", (sx, 0.0, 0.0), 0.25, (0, 0, 90 * sx), ("rx",), ((-10, 170),))
    bone(f"{side}wrist", f"{side}radius", (sx, 0.0, 0.0), 0.06, (0, 0, 90 * sx), ("ry",), ((-90, 90),))
    bone(f"{side}hand", f"{side}wrist", (sx, 0.0, 0.0), 0.07, (0, 0, 90 * sx), ("rx", "rz"), ((-90, 90), (-20, 20)))
    bone(f"{side}fingers", f"{side}hand", (sx, 0.0, 0.0), 0.06, (0, 0, 90 * sx), ("rx",), ((0, 90),))
    bone(f"{side}thumb", f"{side}wrist", (0.707 * sx, 0.0, 0.707), 0.04, (-90, -45 * sx, 0), ("rx", "rz"),
         ((-45, 45), (-45, 45)))

ORDER = ["lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes", "rhipjoint", "rfemur", "rtibia", "rfoot", "rtoes",
         "lowerback", "upperback", "thorax", "lowerneck", "upperneck", "head",
         "lclavicle", "lhumerus", "lradius", "lwrist", "lhand", "lfingers", "lthumb",
         "rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rfingers", "rthumb"]


def f(v: float) -> str:
    return f"{v:.6g}"


def write_asf(path: Path) -> None:
    by = {b[0]: b for b in BONES}
    L = ["# ikteach bundled humanoid: authored by the ikteach project (procedural, not captured).",
         "# Units: metres and degrees. y is up, the character faces +z, left is +x.",
         ":version 1.10", ":name ikteach-humanoid", ":units", "  mass 1.0", "  length 1.0", "  angle deg",
         ":documentation", "  A 1.6 m adult with CMU-compatible bone names and DOF sets,",
         "  authored for the ikteach course. Licence: same as ikteach.",
         ":root", "  order TX TY TZ RX RY RZ", "  axis XYZ", "  position 0 0 0", "  orientation 0 0 0",
         ":bonedata"]
    for k, n in enumerate(ORDER, start=1):
        name, parent, d, length, axis, dof, lim = by[n]
        d = np.asarray(d, float)
        d = d / np.linalg.norm(d)
        L += ["  begin", f"    id {k}", f"    name {name}", "    direction " + " ".join(f(v) for v in d),
              f"    length {f(length * S)}", "    axis " + " ".join(f(v) for v in axis) + " XYZ"]
        if dof:
            L.append("    dof " + " ".join(dof))
            L.append(f"    limits ({f(lim[0][0])} {f(lim[0][1])})")
            L += [f"           ({f(lo)} {f(hi)})" for lo, hi in lim[1:]]
        L.append("  end")
    L += [":hierarchy", "  begin"]
    kids: dict[str, list[str]] = {}
    for n in ORDER:
        kids.setdefault(by[n][1], []).append(n)
    for p in ["root"] + ORDER:
        if p in kids:
            L.append(f"    {p} {' '.join(kids[p])}")
    L += ["  end"]
    path.write_text("\n".join(L) + "\n", encoding="utf-8")


def write_amc(asf: Path, path: Path, fps: int = 60, seconds: float = 3.0) -> None:
    sk = ikteach.load_asf(asf)
    n = int(fps * seconds)
    t = np.arange(n) / fps
    w = 2 * math.pi / 1.2  # one stride cycle in 1.2 s
    d = {}

    def put(bone, dof, deg):
        d.setdefault(bone, {})[dof] = deg

    frames = []
    for ti in t:
        d.clear()
        ph = w * ti
        s1, s2 = math.sin(ph), math.sin(ph + math.pi)
        put("lfemur", "rx", -25 * s1 - 5)
        put("rfemur", "rx", -25 * s2 - 5)
        put("ltibia", "rx", 30 * max(0.0, math.sin(ph - 1.2)) + 5)
        put("rtibia", "rx", 30 * max(0.0, math.sin(ph + math.pi - 1.2)) + 5)
        put("lfoot", "rx", 8 * math.sin(ph - 0.5))
        put("rfoot", "rx", 8 * math.sin(ph + math.pi - 0.5))
        put("lowerback", "rx", 5.0)
        put("lowerback", "ry", 4 * math.sin(ph))
        put("thorax", "ry", -4 * math.sin(ph))
        put("head", "rx", -5.0)
        # left arm swings down by the side; right arm raises and waves (lifts in over the first second)
        put("lhumerus", "rz", -80.0)
        put("lhumerus", "rx", 20 * s2)
        put("lradius", "rx", 20.0)
        lift = min(1.0, ti / 1.0)
        put("rhumerus", "rz", 80.0 - lift * 150.0)
        put("rhumerus", "rx", -lift * 30.0)
        put("rradius", "rx", 20.0 + lift * (60 + 25 * math.sin(2 * math.pi * 1.5 * ti)))
        put("rhand", "rz", lift * 10 * math.sin(2 * math.pi * 1.5 * ti))
        put("root", "tz", 0.55 * ti)
        put("root", "ry", 0.0)
        frames.append(ikteach.Pose.from_dict(sk, d).theta)
    F = np.array(frames)
    # keep the lower foot on the ground
    fk = ikteach.forward_kinematics(sk, F)
    feet = [sk.index(b) for b in ("ltoes", "rtoes", "lfoot", "rfoot")]
    low = np.minimum(fk.end[:, feet, 1].min(axis=1), fk.start[:, feet, 1].min(axis=1))
    F[:, sk.dof_index("root", "ty")] = -low
    assert np.all(F >= sk.lower - 1e-9) and np.all(F <= sk.upper + 1e-9), "motion violates limits"
    ikteach.save_amc(path, sk, ikteach.Motion(sk, F))
    txt = path.read_text().replace("# written by ikteach",
                                   "# ikteach bundled clip: 3 s at 60 fps, walk and wave (procedural)")
    txt = txt.replace(f"#!OML:ASF {asf}", "#!OML:ASF humanoid.asf")
    path.write_text(txt)


if __name__ == "__main__":
    OUT.mkdir(exist_ok=True)
    write_asf(OUT / "humanoid.asf")
    write_amc(OUT / "humanoid.asf", OUT / "humanoid_walk.amc")
    print("wrote", OUT)
