"""The ``ikteach`` command line (also ``python -m ikteach``).

Subcommands::

    ikteach info [FILE] [--amc AMC] [--scale S] [--json]
    ikteach fk [ASF [AMC] | BVH] [--frame N] [--scale S] [--json | --csv]
    ikteach solve [ASF | BVH] [--amc AMC --frame N] [--scale S] --start B --end B --target X Y Z
                  [--method M --step S --tol T --max-iter N --lam L --param K=V --limits] [--json]
    ikteach course [FOLDER] [--asf ASF [--amc AMC]] [--scale S] [--force]

With no file, the bundled humanoid and its motion are used. ``--json`` prints exactly one JSON
object on stdout. Problems (a bad file, a bone or frame that does not exist) are printed to stderr
as ``ikteach: error: …`` and the exit status is 2.

Adding a subcommand: write ``_args_<name>(p)`` (its arguments) and ``_cmd_<name>(args) -> int``
(what it does; print, return the exit status), then add one row to :data:`COMMANDS`. Raise an
:class:`ikteach.IKTeachError` or ``ValueError`` for user errors; :func:`main` reports them.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import sys
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .errors import FrameIndexError, IKFileError, IKFileWarning, IKTeachError, InputError
from .io.amc import load_amc
from .io.asf import load_asf
from .io.bundled import default_paths, load_default
from .io.bvh import load_bvh
from .io.text import sniff_encoding
from .kinematics.clip import clip_bounds
from .kinematics.fk import forward_kinematics
from .model.skeleton import Motion, Pose, Skeleton

EXIT_USER_ERROR = 2

# -- shared helpers (for every subcommand) ------------------------------------------------------


@dataclass(frozen=True)
class Loaded:
    """What :func:`load_inputs` found: the skeleton, the motion (or ``None``) and where they came from."""

    skeleton: Skeleton
    motion: Motion | None
    file: str
    amc: str | None
    fmt: str


def file_kind(path: str | Path) -> str:
    """``"asf"``, ``"amc"`` or ``"bvh"`` from the suffix (or, failing that, the first word of the file)."""
    p = Path(path)
    suffix = p.suffix.lower().lstrip(".")
    if suffix in ("asf", "amc", "bvh"):
        return suffix
    try:
        with p.open("rb") as fh:
            raw = fh.read(4096)
    except OSError:
        return "asf"  # the ASF reader then reports the missing/unreadable file properly
    codec, bom = sniff_encoding(raw)  # the readers' rule: BOM, UTF-16 without one, else UTF-8
    head = raw[bom:].decode(codec if codec != "utf-8" else "latin-1", errors="replace")
    words = [w for ln in head.splitlines() if not ln.lstrip().startswith("#") for w in ln.split()]
    return "bvh" if words[:1] and words[0].upper() == "HIERARCHY" else "asf"


def load_inputs(file: str | None, amc: str | None = None, scale: float = 1.0) -> Loaded:
    """Load ``file`` (ASF or BVH; ``None``: the bundled humanoid) and, for ASF, the optional AMC."""
    if file is None:
        asf_path, amc_path = default_paths()
        if amc is None:
            sk, motion = load_default(scale=scale)
            return Loaded(sk, motion, str(asf_path), str(amc_path), "asf")
        file = str(asf_path)
    kind = file_kind(file)
    if kind == "amc":
        raise InputError(f"{file}: an AMC file needs its skeleton; give the ASF first (e.g. 'ikteach fk SKEL.asf "
                         f"{Path(file).name}')")
    if kind == "bvh":
        if amc is not None:
            raise InputError(f"{file}: a BVH file holds its own motion; an AMC file cannot be added to it")
        sk, motion = load_bvh(file, scale=scale)
        return Loaded(sk, motion, str(file), None, "bvh")
    sk = load_asf(file, scale=scale)
    clip: Motion | None = load_amc(amc, sk) if amc is not None else None
    if clip is not None:
        sk = clip.skeleton  # the ASF's, with mocapPlayer's added DOF under :FORCE-ALL-JOINTS-BE-3DOF
    return Loaded(sk, clip, str(file), None if amc is None else str(amc), "asf")


def frame_index(motion: Motion, number: int | None) -> int:
    """0-based index of the frame whose *file* frame number is ``number`` (``None``: the first)."""
    if motion.n_frames == 0:
        raise FrameIndexError(f"the motion has no frames, so no frame {number if number is not None else 1}")
    if number is None:
        return 0
    assert motion.frame_numbers is not None
    hits = np.flatnonzero(motion.frame_numbers == number)
    if len(hits) == 0:
        lo, hi = int(motion.frame_numbers[0]), int(motion.frame_numbers[-1])
        raise InputError(f"frame {number} is not in the motion (its frames are numbered {lo}..{hi})")
    return int(hits[0])


def start_pose(ld: Loaded, number: int | None) -> tuple[Pose, int | None]:
    """The pose at the file's frame ``number`` (default the first) and that frame number; the rest
    pose (and ``None``) when no motion was loaded."""
    motion = ld.motion
    if motion is None:
        if number is not None:
            raise InputError("--frame needs a motion (an AMC file with the ASF, or a BVH file)")
        return ld.skeleton.rest_pose(), None
    i = frame_index(motion, number)
    assert motion.frame_numbers is not None
    return motion.pose(i), int(motion.frame_numbers[i])


def units_of(sk: Skeleton) -> dict[str, Any]:
    """The length / angle / mass units as the file gives them, and the scale applied on loading."""
    if sk.fmt == "asf":
        raw = sk.meta.get("units")
        u = raw if isinstance(raw, dict) else {}
        return {"length": u.get("length", 1.0), "angle": sk.meta.get("angle_unit", "deg"),
                "mass": u.get("mass", 1.0), "scale": sk.scale}
    return {"length": 1.0, "angle": "deg", "scale": sk.scale}


def print_json(obj: Any) -> None:
    """Exactly one JSON object on stdout (no NaN/Infinity)."""
    sys.stdout.write(json.dumps(obj, indent=2, allow_nan=False) + "\n")


def _vec(v: np.ndarray) -> list[float]:
    return [float(x) for x in v]


def _add_load_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scale", type=float, default=1.0,
                   help="multiply lengths and the root translation (the course used 0.4; default 1)")


# -- info -----------------------------------------------------------------------------------------


def _add_start_args(p: argparse.ArgumentParser) -> None:
    """The skeleton file, its motion and the start frame, shared by ``solve`` and ``reach``."""
    p.add_argument("file", nargs="?", help="ASF or BVH file (default: the bundled humanoid)")
    p.add_argument("--amc", help="AMC motion for the ASF; the solve starts from its frame --frame")
    p.add_argument("--frame", type=int, default=None,
                   help="the file's frame number to start from (AMC numbering; BVH from 1); default the first")
    _add_load_args(p)


def _methods_help() -> str:
    from .ik.registry import DEFAULT_METHOD, REGISTRY

    parts = [f"{m.name}" + (f" ({', '.join(m.param_names)})" if m.params else "") for m in REGISTRY.values()]
    return f"IK method, one of: {'; '.join(parts)} (default {DEFAULT_METHOD})"


def _add_solver_args(p: argparse.ArgumentParser) -> None:
    """The IK settings shared by ``solve`` and ``reach`` (the methods and their parameters come
    from the registry, :data:`ikteach.REGISTRY`)."""
    from .ik.registry import DEFAULT_METHOD, METHODS

    p.add_argument("--method", default=DEFAULT_METHOD, choices=list(METHODS), metavar="M", help=_methods_help())
    p.add_argument("--step", type=float, default=1.0, help="θ ← θ + step·Δθ (default 1; Jacobian methods)")
    p.add_argument("--tol", type=float, default=1e-3, help="stop when |e| < tol, length units (default 1e-3)")
    p.add_argument("--max-iter", type=int, default=200, help="at most this many iterations (default 200)")
    p.add_argument("--lam", type=float, default=None, help="damping λ of dls / dls_svd, length units (default 0.1)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="a parameter of the method (e.g. wbar=0.01 for lm, mu=2 for lm_chan); repeatable")
    p.add_argument("--limits", action="store_true", help="keep every angle inside the ASF limits")


def _params(items: Sequence[str]) -> dict[str, float]:
    out = {}
    for item in items:
        name, eq, value = item.partition("=")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise InputError(f"--param wants NAME=VALUE with a number, got {item!r}") from None
        if not eq or not name.strip():
            raise InputError(f"--param wants NAME=VALUE, got {item!r}")
    return out


def _solver_kw(args: argparse.Namespace) -> dict[str, Any]:
    kw: dict[str, Any] = {"method": args.method, "step": args.step, "tol": args.tol, "max_iter": args.max_iter,
                          "limits": args.limits, **_params(args.param)}
    if args.lam is not None:
        kw["lam"] = args.lam
    return kw


def _args_info(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", nargs="?", help="ASF or BVH file (default: the bundled humanoid and its motion)")
    p.add_argument("--amc", help="AMC motion for the ASF skeleton")
    _add_load_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _finite_or_error(file: str, what: str, *arrays: np.ndarray) -> None:
    """No nan/inf is ever printed: a non-finite result is an error naming the file."""
    if not all(np.isfinite(a).all() for a in arrays):
        raise IKFileError(file, None, f"{what} is not finite (the values in the file overflow 64-bit floats)")


def _bounds(ld: Loaded) -> tuple[np.ndarray, np.ndarray, str]:
    """The bounding box over all frames (in blocks: a fixed memory budget), or of the rest pose."""
    sk, motion = ld.skeleton, ld.motion
    if motion is None or motion.n_frames == 0:
        lo, hi = forward_kinematics(sk, sk.rest_pose()).bounding_box()
        over = "rest pose"
    else:
        lo, hi = clip_bounds(sk, motion.frames)
        over = "all frames"
    _finite_or_error(ld.amc or ld.file, "the bounding box", lo, hi)
    return lo, hi, over


def _info_dict(ld: Loaded, lo: np.ndarray, hi: np.ndarray, over: str) -> dict[str, Any]:
    sk, motion = ld.skeleton, ld.motion
    n_rot = int(np.count_nonzero(sk.dof_is_rot))
    return {
        "file": ld.file,
        "format": ld.fmt,
        "name": sk.name,
        "bones": sk.n_bones,
        "dof": sk.n_dof,
        "rotational_dof": n_rot,
        "translational_dof": sk.n_dof - n_rot,
        "root": sk.root,
        "units": units_of(sk),
        "motion": None if motion is None else ld.amc or ld.file,
        "frames": None if motion is None else motion.n_frames,
        "frame_time": None if motion is None else motion.frame_time,
        "duration": None if motion is None else motion.n_frames * motion.frame_time,
        "bounding_box": {"min": _vec(lo), "max": _vec(hi), "over": over},
        "hierarchy": [{"bone": b.name, "parent": b.parent, "depth": sk.depth(b.name), "dof": list(b.dof)}
                      for b in sk.bones],
    }


def _cmd_info(args: argparse.Namespace) -> int:
    ld = load_inputs(args.file, args.amc, args.scale)
    sk, motion = ld.skeleton, ld.motion
    lo, hi, over = _bounds(ld)
    info = _info_dict(ld, lo, hi, over)
    if args.json:
        print_json(info)
        return 0
    u = info["units"]
    unit_text = ", ".join(f"{k} {v}" for k, v in u.items())
    print(f"file:      {ld.file} ({ld.fmt.upper()})")
    print(f"name:      {sk.name}")
    print(f"bones:     {sk.n_bones}")
    print(f"DOF:       {sk.n_dof} ({info['rotational_dof']} rotational, {info['translational_dof']} translational)")
    print(f"units:     {unit_text}")
    if motion is None:
        print("frames:    - (no motion; give --amc AMC)")
    elif motion.n_frames == 0:
        print(f"motion:    {info['motion']}")
        print("frames:    0 (a skeleton without motion)")
    else:
        print(f"motion:    {info['motion']}")
        print(f"frames:    {motion.n_frames} ({1.0 / motion.frame_time:g} fps, {info['duration']:.3f} s)")
    print(f"bounding box ({over}):")
    print("  min " + " ".join(f"{v:12.6g}" for v in lo))
    print("  max " + " ".join(f"{v:12.6g}" for v in hi))
    print("hierarchy:")
    for line in sk.tree_lines():
        print("  " + line)
    return 0


# -- fk -------------------------------------------------------------------------------------------


def _args_fk(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", nargs="?", help="ASF (then AMC) or BVH file (default: the bundled humanoid)")
    p.add_argument("amc", nargs="?", help="AMC motion for the ASF (without it: the rest pose)")
    p.add_argument("--frame", type=int, default=None,
                   help="the file's frame number (AMC numbering; BVH frames count from 1); default the first")
    _add_load_args(p)
    out = p.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="print one JSON object")
    out.add_argument("--csv", action="store_true", help="print CSV: bone,x,y,z")


def _fk_pose(ld: Loaded, number: int | None) -> tuple[Pose, int | None]:
    """The frame to show; for a motion of zero frames the rest pose (and no ``--frame``)."""
    if ld.motion is not None and ld.motion.n_frames == 0:
        if number is not None:
            raise FrameIndexError(f"{ld.amc or ld.file}: there is no frame {number}: the motion has 0 frames "
                                  f"(a skeleton without motion); leave out --frame for the rest pose")
        return ld.skeleton.rest_pose(), None
    return start_pose(ld, number)


def _cmd_fk(args: argparse.Namespace) -> int:
    ld = load_inputs(args.file, args.amc, args.scale)
    sk = ld.skeleton
    pose, frame = _fk_pose(ld, args.frame)
    fk = forward_kinematics(sk, pose)
    _finite_or_error(ld.amc or ld.file, "forward kinematics", fk.start, fk.end)
    if args.json:
        print_json({
            "file": ld.file, "amc": ld.amc, "format": ld.fmt, "frame": frame, "units": units_of(sk),
            "bones": list(sk.names),
            "end": {n: _vec(fk.end[i]) for i, n in enumerate(sk.names)},
            "start": {n: _vec(fk.start[i]) for i, n in enumerate(sk.names)},
        })
    elif args.csv:
        w = csv.writer(sys.stdout, lineterminator="\n")
        w.writerow(["bone", "x", "y", "z"])
        for i, n in enumerate(sk.names):
            w.writerow([n, *(repr(float(v)) for v in fk.end[i])])
    else:
        what = "rest pose" if frame is None else f"frame {frame}"
        print(f"end points of every bone, {what} of {ld.amc or ld.file}:")
        width = max(len(n) for n in sk.names)
        print(f"{'bone':<{width}} {'x':>12} {'y':>12} {'z':>12}")
        for i, n in enumerate(sk.names):
            x, y, z = fk.end[i]
            print(f"{n:<{width}} {x:12.6f} {y:12.6f} {z:12.6f}")
    return 0


def _args_app(p: argparse.ArgumentParser) -> None:
    p.add_argument("notebook", nargs="?", help="notebook to serve with Voilà (default: the reach page, solved in "
                                               "the browser, without kernels)")
    p.add_argument("--port", type=int, default=8866, help="TCP port (default 8866; 0 picks a free one)")
    p.add_argument("--ip", default="127.0.0.1", help="address to listen on (default 127.0.0.1; 0.0.0.0: a classroom)")
    p.add_argument("--open", action="store_true", help="open the page in the default browser")
    p.add_argument("--asf", help="the class's skeleton (sets IKTEACH_ASF; default the bundled humanoid)")
    p.add_argument("--amc", help="its motion, for the start pose (sets IKTEACH_AMC)")
    p.add_argument("--scale", type=float, help="length scale of the ASF (sets IKTEACH_SCALE, e.g. 0.4)")
    p.add_argument("--voila", action="store_true",
                   help="serve the packaged reach page with Voilà (a kernel per visitor)")
    p.add_argument("--cull-idle", type=int, default=40, metavar="S",
                   help="Voilà: shut a kernel without a connection down after S seconds (default 40)")


def _cmd_app(args: argparse.Namespace) -> int:
    from .app import serve  # Voila is an extra: imported only in that mode

    for name, value in (("IKTEACH_ASF", args.asf), ("IKTEACH_AMC", args.amc)):
        if value is not None:
            if not Path(value).is_file():
                raise InputError(f"--{name[8:].lower()} {value}: no such file")
            os.environ[name] = str(Path(value).resolve())
    if args.scale is not None:
        os.environ["IKTEACH_SCALE"] = repr(float(args.scale))
    return serve(args.notebook, port=args.port, ip=args.ip, open_browser=args.open, cull_idle_s=args.cull_idle,
                 voila=args.voila)


# -- reach / play (animations) --------------------------------------------------------------------

ANIMATION_SUFFIXES = (".gif", ".html", ".mp4")


def _check_out(out: str) -> Path:
    """The output path, after checking its suffix (and that ffmpeg exists for .mp4) before any work."""
    from .viz.animate import ffmpeg_available

    path = Path(out)
    if path.suffix.lower() not in ANIMATION_SUFFIXES:
        raise InputError(f"--out {out}: choose a .gif, .html or .mp4 file")
    if path.suffix.lower() == ".mp4" and not ffmpeg_available():
        raise InputError(f"--out {out}: MP4 needs the ffmpeg program, which was not found on PATH; "
                         "install ffmpeg or write a .gif or .html instead")
    if not path.parent.exists():
        raise InputError(f"--out {out}: the folder {path.parent} does not exist")
    return path


def _args_reach(p: argparse.ArgumentParser) -> None:
    _add_start_args(p)
    p.add_argument("--start", help="first bone of the chain (default lowerback, or the root's child on the "
                                   "way to the deepest bone)")
    p.add_argument("--end", help="end bone whose end point reaches the target (default rfingers, or the "
                                 "deepest bone)")
    p.add_argument("--target", type=float, nargs=3, metavar=("X", "Y", "Z"),
                   help="target point in skeleton units (default: a reachable point near the end bone)")
    _add_solver_args(p)
    p.add_argument("--max-frames", type=int, default=200,
                   help="animate at most this many iterations, evenly spread, first and last kept (default 200)")
    p.add_argument("--fps", type=float, default=None, help="frames per second of the output (default 8)")
    p.add_argument("--out", required=True, help="output animation: FILE.gif, FILE.html or FILE.mp4")


def _cmd_reach(args: argparse.Namespace) -> int:
    from .analysis.targets import reachable_target
    from .ik.solve import solve
    from .kinematics.chain import Chain, default_chain_bones
    from .viz.animate import animate_solve, save_animation

    out = _check_out(args.out)
    if args.max_frames < 2:
        raise InputError("--max-frames must be at least 2")
    ld = load_inputs(args.file, args.amc, args.scale)
    sk = ld.skeleton
    pose, _ = start_pose(ld, args.frame)
    start, end = default_chain_bones(sk, args.start or "lowerback", args.end or "rfingers")
    chain = Chain(sk, start=args.start or start, end=args.end or end)  # a bad name lists the valid ones
    target = (np.array(args.target, dtype=float) if args.target is not None
              else reachable_target(sk, pose, chain.start, chain.end))
    res = solve(sk, pose, target, chain=chain, record_poses=True, **_solver_kw(args))
    anim = animate_solve(res, max_frames=args.max_frames, interval=1000.0 / (args.fps or 8.0))
    n = anim.n_frames  # type: ignore[attr-defined]
    if n < res.iterations + 1:
        print(f"ikteach: note: {res.iterations + 1} recorded poses, animating {n} of them (--max-frames)",
              file=sys.stderr)
    save_animation(anim, out)
    print(f"{out}: {n} frames; {chain.start} -> {chain.end}, {res.method}: {res.reason} after "
          f"{res.iterations} iterations, |e| = {res.error:.6g}")
    return 0


# -- solve ------------------------------------------------------------------------------------------


def _args_solve(p: argparse.ArgumentParser) -> None:
    _add_start_args(p)
    p.add_argument("--start", required=True, help="first bone of the chain (e.g. lowerback)")
    p.add_argument("--end", required=True, help="end bone whose end point reaches the target (e.g. rfingers)")
    p.add_argument("--target", type=float, nargs=3, metavar=("X", "Y", "Z"), required=True,
                   help="target point in skeleton units (after --scale)")
    _add_solver_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _cmd_solve(args: argparse.Namespace) -> int:
    from .ik.solve import solve
    from .kinematics.chain import Chain

    ld = load_inputs(args.file, args.amc, args.scale)
    sk = ld.skeleton
    pose, frame = start_pose(ld, args.frame)
    chain = Chain(sk, start=args.start, end=args.end)  # a bad name lists the valid ones
    res = solve(sk, pose, np.array(args.target, dtype=float), chain=chain, **_solver_kw(args))
    end = forward_kinematics(sk, res.pose).end_of(chain.end)
    if args.json:
        print_json({
            "file": ld.file, "amc": ld.amc, "frame": frame, "scale": sk.scale,
            "chain": {"start": chain.start, "end": chain.end, "bones": list(chain.bones), "n_dof": chain.n_dof,
                      "reach": chain.reach},
            "method": res.method, "step": args.step, "tol": args.tol, "max_iter": args.max_iter,
            "lam": args.lam, "params": _params(args.param), "limits": args.limits,
            "success": bool(res.success), "reason": res.reason, "message": res.message,
            "iterations": int(res.iterations), "error": float(res.error),
            "target": _vec(res.target[0]), "end_point": _vec(end),
            "seconds": res.seconds, "pose": res.pose.as_dict(),
        })
    else:
        print(f"{chain.start} -> {chain.end} ({chain.n_dof} DOF), {res.method}: {res.reason} after "
              f"{res.iterations} iterations, |e| = {res.error:.6g}")
        print(f"end point {' '.join(f'{v:.6g}' for v in end)}; target {' '.join(f'{v:.6g}' for v in res.target[0])}")
        if not res.success:
            print(f"({res.message})")
    return 0  # a finished solve, converged or not (see success / reason); errors exit 2


def _args_play(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", nargs="?", help="ASF (then AMC) or BVH file (default: the bundled humanoid and its motion)")
    p.add_argument("amc", nargs="?", help="AMC motion for the ASF")
    _add_load_args(p)
    p.add_argument("--skip", type=int, default=1, help="draw every K-th frame (default 1: all)")
    p.add_argument("--fps", type=float, default=None,
                   help="frames per second of the output (default: real time, the clip's rate / skip)")
    p.add_argument("--out", required=True, help="output animation: FILE.gif, FILE.html or FILE.mp4")


def _cmd_play(args: argparse.Namespace) -> int:
    from .viz.animate import animate_motion, save_animation

    out = _check_out(args.out)
    if args.skip < 1:
        raise InputError(f"--skip must be a positive integer, got {args.skip}")
    ld = load_inputs(args.file, args.amc, args.scale)
    if ld.motion is None:
        raise InputError(f"{ld.file}: play needs a motion: give the AMC file after the ASF")
    interval = None if args.fps is None else 1000.0 / args.fps
    anim = animate_motion(ld.skeleton, ld.motion, skip=args.skip, interval=interval)
    save_animation(anim, out)
    n = anim.n_frames  # type: ignore[attr-defined]
    print(f"{out}: {n} frames of {ld.motion.n_frames} (every {args.skip}), {ld.amc or ld.file}")
    return 0


# -- course (the notebooks, for people who installed the package) --------------------------------


def _args_course(p: argparse.ArgumentParser) -> None:
    p.add_argument("folder", nargs="?", default="ikteach-course",
                   help="where to put the notebooks (default ./ikteach-course; created if missing)")
    p.add_argument("--asf", help="the class's skeleton (.asf or .bvh): copied into FOLDER/data, and the "
                                 "printed command uses it")
    p.add_argument("--amc", help="the class's motion (.amc) for --asf, copied likewise")
    p.add_argument("--scale", type=float, help="IKTEACH_SCALE for the printed command (the course files: 0.4)")
    p.add_argument("--force", action="store_true", help="replace course notebooks already in FOLDER")


def _cmd_course(args: argparse.Namespace) -> int:
    import importlib.util

    from .course.copy import copy_course

    if args.amc and not args.asf:
        raise ValueError("--amc needs --asf (the skeleton the motion belongs to)")
    done = copy_course(args.folder, asf=args.asf, amc=args.amc, scale=args.scale, force=args.force)
    data = ", ".join(p.relative_to(done.folder).as_posix() for p in done.data)
    print(f"ikteach course: {len(done.notebooks)} notebooks and {data} copied into {done.folder}")
    print("Open the course (from this folder) with:\n")
    print(f"    {done.command}\n")
    if done.homework_command and not done.env:
        print("or, on the course homework files (scale 0.4, lowerback → rfingers, the homework's target):\n")
        print(f"    {done.homework_command}\n")
    if importlib.util.find_spec("jupyterlab") is None:
        print('JupyterLab is not installed here: pip install "ikteach[lab]" first.')
    return 0


# -- the table of subcommands ---------------------------------------------------------------------


@dataclass(frozen=True)
class Command:
    """One subcommand: its help line, its arguments and what it does."""

    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


COMMANDS: dict[str, Command] = {
    "info": Command("bones, DOF, frames, units, bounding box and hierarchy", _args_info, _cmd_info),
    "fk": Command("forward kinematics: every bone's end point for one frame", _args_fk, _cmd_fk),
    "app": Command("the classroom app: the reach page, solved in each browser, served by one process "
                   "without kernels (a NOTEBOOK argument or --voila: Voilà; Ctrl-C stops it)",
                   _args_app, _cmd_app),
    "reach": Command("solve IK and render the iterations as an animation (.gif, .html or .mp4)",
                     _args_reach, _cmd_reach),
    "play": Command("render a motion clip as an animation (.gif, .html or .mp4)", _args_play, _cmd_play),
    "course": Command("copy the course notebooks (and the bundled skeleton) into a folder and say how to open "
                      "them", _args_course, _cmd_course),
    "solve": Command("solve IK for one target: the final pose, end point, reason and error", _args_solve,
                     _cmd_solve),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="ikteach",
        description="Inverse kinematics on motion-capture skeletons (ASF/AMC, BVH), taught step by step.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, cmd in COMMANDS.items():
        p = sub.add_parser(name, help=cmd.help, description=cmd.help)
        cmd.add_arguments(p)
        p.set_defaults(_run=cmd.run)
    return parser


def _version() -> str:
    from . import __version__

    return __version__


def _show_warning(message: Warning | str, category: type[Warning], filename: str, lineno: int,
                  file: Any = None, line: str | None = None) -> None:
    """A file warning as one line, ``ikteach: warning: FILE:LINE: what was assumed`` (others as usual)."""
    if issubclass(category, IKFileWarning):
        print(f"ikteach: warning: {message}", file=sys.stderr)
    else:
        sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line (file warnings printed as ``ikteach: warning: …`` lines)."""
    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        return _main(argv)


def _main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (0 ok, 2 for a user error)."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help / --version (0) or a usage error (2), already printed
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else EXIT_USER_ERROR)
    try:
        return int(args._run(args))
    except (IKTeachError, ValueError) as exc:
        print(f"ikteach: error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR
    except MemoryError:
        print("ikteach: error: not enough memory for this file (try a machine with more memory, or a shorter "
              "clip)", file=sys.stderr)
        return EXIT_USER_ERROR
    except BrokenPipeError:  # e.g. `ikteach fk ... | head`
        return 0


if __name__ == "__main__":
    sys.exit(main())
