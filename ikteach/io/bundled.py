"""The bundled humanoid (authored by the project, CMU-compatible bone names) and its short motion."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from ..model.skeleton import Motion, Skeleton
from .amc import load_amc
from .asf import load_asf


def default_paths() -> tuple[Path, Path]:
    """``(asf, amc)`` paths of the bundled humanoid and its motion."""
    base = Path(str(resources.files("ikteach") / "data"))
    return base / "humanoid.asf", base / "humanoid_walk.amc"


def load_default(scale: float = 1.0) -> tuple[Skeleton, Motion]:
    """The bundled humanoid skeleton and its short motion (metres, 3 s at 60 fps)."""
    asf, amc = default_paths()
    motion = load_amc(amc, load_asf(asf, scale=scale), frame_time=1.0 / 60.0)
    return motion.skeleton, motion
