"""ikteach: inverse kinematics for motion-capture skeletons, taught step by step.

The flat public API (DESIGN.md §5): load a skeleton and a motion (ASF/AMC, BVH, or the bundled
humanoid), compute forward kinematics, build chains and Jacobians, and solve IK.
"""

from typing import TYPE_CHECKING, Any

from .amc import load_amc, save_amc
from .analysis import (
    BenchmarkRow,
    DampingSweep,
    TrackResult,
    benchmark,
    condition_number,
    damping_sweep,
    dof_axes,
    manipulability,
    random_reachable_targets,
    singular_values,
    track,
    with_all_rotations,
)
from .asf import load_asf, save_asf
from .batch import BatchResult, solve_batch
from .builders import planar_arm, serial_chain
from .bundled import default_paths, load_default
from .bvh import load_bvh, save_bvh
from .chain import Chain, tree_path
from .course import CourseSetup, course_setup
from .driver import IKHistory, IKResult, solve
from .errors import BoneNameError, FrameIndexError, IKFileError, IKTeachError
from .fk import FKResult, forward_kinematics
from .jacobian import ChainKinematics, effector_points, jacobian, numerical_jacobian
from .motion_ik import (
    MotionIKResult,
    blend_weights,
    extremities,
    hold_motion,
    pick_bone,
    reach_in_motion,
    smoothstep,
)
from .rotation import Rx, Ry, Rz
from .skeleton import Bone, Motion, Pose, Skeleton
from .solvers import METHODS, SOLVERS, SingularJacobianError

if TYPE_CHECKING:  # drawing and widgets load matplotlib / ipywidgets only when first used
    from .animate import animate_motion, animate_solve, save_animation, to_html
    from .draw import SkeletonArtist
    from .plots import plot_damping_sweep, plot_error_curves, plot_joint_trajectories, plot_step_sweep
    from .widgets import ReachPanel

_LAZY = {
    "animate_motion": "animate",
    "animate_solve": "animate",
    "save_animation": "animate",
    "to_html": "animate",
    "SkeletonArtist": "draw",
    "plot_damping_sweep": "plots",
    "plot_error_curves": "plots",
    "plot_joint_trajectories": "plots",
    "plot_step_sweep": "plots",
    "ReachPanel": "widgets",
}


def __getattr__(name: str) -> Any:
    """Import the drawing, animation, plotting and widget names on first use (faster ``import ikteach``)."""
    import importlib

    if name in _LAZY:
        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    if name in set(_LAZY.values()):
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'ikteach' has no attribute {name!r}")


__version__ = "0.1.0"

__all__ = [
    "BatchResult",
    "BenchmarkRow",
    "Bone",
    "BoneNameError",
    "Chain",
    "ChainKinematics",
    "CourseSetup",
    "DampingSweep",
    "FKResult",
    "FrameIndexError",
    "IKFileError",
    "IKHistory",
    "IKResult",
    "IKTeachError",
    "METHODS",
    "Motion",
    "MotionIKResult",
    "Pose",
    "ReachPanel",
    "Rx",
    "Ry",
    "Rz",
    "SOLVERS",
    "SingularJacobianError",
    "Skeleton",
    "SkeletonArtist",
    "TrackResult",
    "animate_motion",
    "animate_solve",
    "benchmark",
    "blend_weights",
    "condition_number",
    "course_setup",
    "damping_sweep",
    "default_paths",
    "dof_axes",
    "effector_points",
    "extremities",
    "forward_kinematics",
    "hold_motion",
    "jacobian",
    "load_amc",
    "load_asf",
    "load_bvh",
    "load_default",
    "manipulability",
    "numerical_jacobian",
    "pick_bone",
    "planar_arm",
    "plot_damping_sweep",
    "plot_error_curves",
    "plot_joint_trajectories",
    "plot_step_sweep",
    "random_reachable_targets",
    "reach_in_motion",
    "save_amc",
    "save_animation",
    "save_asf",
    "save_bvh",
    "serial_chain",
    "singular_values",
    "smoothstep",
    "solve",
    "solve_batch",
    "to_html",
    "track",
    "tree_path",
    "with_all_rotations",
]
