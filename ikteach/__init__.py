"""ikteach: inverse kinematics for motion-capture skeletons, taught step by step.

The flat public API: load a skeleton and a motion (ASF/AMC, BVH, or the bundled
humanoid), compute forward kinematics, build chains and Jacobians, and solve IK.
"""

from typing import TYPE_CHECKING, Any

from .analysis.benchmark import BenchmarkRow, benchmark, distance_from_start
from .analysis.columns import dof_axes, with_all_rotations
from .analysis.conditioning import condition_number, manipulability, singular_values
from .analysis.convergence import ConvergenceOrder, convergence_order
from .analysis.damping import DampingSweep, damping_sweep
from .analysis.targets import random_reachable_targets
from .analysis.tracking import TrackResult, track
from .course.homework import homework_paths, homework_setup
from .course.setup import CourseSetup, course_setup
from .errors import (
    BoneNameError,
    ChainError,
    FrameIndexError,
    IKFileError,
    IKFileWarning,
    IKTeachError,
    InputError,
    ParameterError,
    PoseError,
    TargetError,
    UnknownMethodError,
)
from .ik.batch import BatchResult, solve_batch
from .ik.linesearch import Armijo
from .ik.motion import (
    MotionIKResult,
    blend_weights,
    extremities,
    hold_motion,
    pick_bone,
    reach_in_motion,
    smoothstep,
)
from .ik.params import Param
from .ik.registry import DEFAULT_METHOD, METHODS, REGISTRY, SOLVERS, Method, MethodSetting, method, register, unregister
from .ik.result import IKResult
from .ik.rules import SingularJacobianError, pinv_matrix
from .ik.settings import Stepping
from .ik.solve import solve
from .ik.step_size import overshoot, path_length, predicted_iterations
from .ik.stopping import REASONS, Reason, Stop
from .ik.trace import IKHistory
from .io.amc import load_amc, save_amc
from .io.asf import load_asf, save_asf
from .io.bundled import default_paths, load_default
from .io.bvh import load_bvh, save_bvh
from .kinematics.chain import Chain, tree_path
from .kinematics.fk import FKResult, forward_kinematics
from .kinematics.jacobian import effector_points, jacobian, numerical_jacobian
from .kinematics.kernel import ChainKinematics
from .model.builders import planar_arm, serial_chain
from .model.rotation import Rx, Ry, Rz
from .model.skeleton import Bone, Motion, Pose, Skeleton

if TYPE_CHECKING:  # drawing and widgets load matplotlib / ipywidgets only when first used
    from .viz.animate import animate_motion, animate_solve, save_animation, to_html
    from .viz.draw import SkeletonArtist, length_unit, new_figure
    from .viz.page_model import page_model
    from .viz.plots import plot_damping_sweep, plot_error_curves, plot_joint_trajectories, plot_step_sweep
    from .viz.style import lecture_style, smallest_text_px
    from .viz.widgets import ReachPanel

_LAZY = {
    "animate_motion": "viz.animate",
    "animate_solve": "viz.animate",
    "save_animation": "viz.animate",
    "to_html": "viz.animate",
    "SkeletonArtist": "viz.draw",
    "length_unit": "viz.draw",
    "new_figure": "viz.draw",
    "page_model": "viz.page_model",
    "plot_damping_sweep": "viz.plots",
    "plot_error_curves": "viz.plots",
    "plot_joint_trajectories": "viz.plots",
    "plot_step_sweep": "viz.plots",
    "lecture_style": "viz.style",
    "smallest_text_px": "viz.style",
    "ReachPanel": "viz.widgets",
}


def __getattr__(name: str) -> Any:
    """Import the drawing, animation, plotting and widget names on first use (faster ``import ikteach``)."""
    import importlib

    if name in _LAZY:
        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    if name == "exercises":  # the course's checkers: ``from ikteach import exercises``
        return importlib.import_module(".course.exercises", __name__)
    raise AttributeError(f"module 'ikteach' has no attribute {name!r}")


__version__ = "0.1.0"

__all__ = [
    "Armijo",
    "BatchResult",
    "BenchmarkRow",
    "Bone",
    "BoneNameError",
    "Chain",
    "ChainError",
    "ChainKinematics",
    "ConvergenceOrder",
    "CourseSetup",
    "DEFAULT_METHOD",
    "DampingSweep",
    "FKResult",
    "FrameIndexError",
    "IKFileError",
    "IKFileWarning",
    "IKHistory",
    "IKResult",
    "IKTeachError",
    "InputError",
    "METHODS",
    "Method",
    "MethodSetting",
    "Motion",
    "MotionIKResult",
    "Param",
    "ParameterError",
    "Pose",
    "PoseError",
    "REASONS",
    "REGISTRY",
    "ReachPanel",
    "Reason",
    "Rx",
    "Ry",
    "Rz",
    "SOLVERS",
    "SingularJacobianError",
    "Skeleton",
    "SkeletonArtist",
    "Stepping",
    "Stop",
    "TargetError",
    "TrackResult",
    "UnknownMethodError",
    "animate_motion",
    "animate_solve",
    "benchmark",
    "blend_weights",
    "condition_number",
    "convergence_order",
    "course_setup",
    "damping_sweep",
    "default_paths",
    "distance_from_start",
    "dof_axes",
    "effector_points",
    "extremities",
    "forward_kinematics",
    "hold_motion",
    "homework_paths",
    "homework_setup",
    "jacobian",
    "lecture_style",
    "length_unit",
    "load_amc",
    "load_asf",
    "load_bvh",
    "load_default",
    "manipulability",
    "method",
    "new_figure",
    "numerical_jacobian",
    "overshoot",
    "page_model",
    "path_length",
    "pick_bone",
    "pinv_matrix",
    "planar_arm",
    "plot_damping_sweep",
    "plot_error_curves",
    "plot_joint_trajectories",
    "plot_step_sweep",
    "predicted_iterations",
    "random_reachable_targets",
    "reach_in_motion",
    "register",
    "save_amc",
    "save_animation",
    "save_asf",
    "save_bvh",
    "serial_chain",
    "singular_values",
    "smallest_text_px",
    "smoothstep",
    "solve",
    "solve_batch",
    "to_html",
    "track",
    "tree_path",
    "unregister",
    "with_all_rotations",
]
