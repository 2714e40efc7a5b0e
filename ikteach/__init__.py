"""ikteach: inverse kinematics for motion-capture skeletons, taught step by step.

The flat public API (DESIGN.md §5): load a skeleton and a motion (ASF/AMC, BVH, or the bundled
humanoid), compute forward kinematics, build chains and Jacobians, and solve IK.
"""

from .amc import load_amc, save_amc
from .analysis import (
    BenchmarkRow, DampingSweep, TrackResult, benchmark, condition_number, damping_sweep, dof_axes, manipulability,
    random_reachable_targets, singular_values, track, with_all_rotations,
)
from .animate import animate_motion, animate_solve, save_animation, to_html
from .asf import load_asf, save_asf
from .batch import BatchResult, solve_batch
from .builders import planar_arm, serial_chain
from .bundled import default_paths, load_default
from .bvh import load_bvh, save_bvh
from .chain import Chain, tree_path
from .course import CourseSetup, course_setup
from .draw import SkeletonArtist
from .driver import IKHistory, IKResult, solve
from .errors import BoneNameError, FrameIndexError, IKFileError, IKTeachError
from .fk import FKResult, forward_kinematics
from .jacobian import ChainKinematics, effector_points, jacobian, numerical_jacobian
from .motion_ik import (
    MotionIKResult, blend_weights, extremities, hold_motion, pick_bone, reach_in_motion, smoothstep,
)
from .plots import plot_damping_sweep, plot_error_curves, plot_joint_trajectories, plot_step_sweep
from .rotation import Rx, Ry, Rz
from .skeleton import Bone, Motion, Pose, Skeleton
from .solvers import METHODS, SOLVERS, SingularJacobianError
from .widgets import ReachPanel

__version__ = "0.1.0"

__all__ = [
    "BatchResult", "solve_batch",
    "BenchmarkRow", "DampingSweep", "TrackResult", "benchmark", "condition_number", "damping_sweep", "manipulability",
    "random_reachable_targets", "singular_values", "track", "dof_axes", "with_all_rotations",
    "MotionIKResult", "blend_weights", "extremities", "hold_motion", "pick_bone", "reach_in_motion", "smoothstep",
    "METHODS", "SOLVERS", "Chain", "CourseSetup", "course_setup", "ChainKinematics", "IKHistory", "IKResult", "SingularJacobianError",
    "effector_points", "jacobian", "numerical_jacobian", "solve", "tree_path",
    "Bone", "BoneNameError", "FKResult", "FrameIndexError", "IKFileError", "IKTeachError", "Motion", "Pose",
    "Rx", "Ry", "Rz", "Skeleton", "default_paths", "forward_kinematics", "load_amc", "load_asf", "load_bvh",
    "load_default", "planar_arm", "save_amc", "save_asf", "save_bvh", "serial_chain",
    "ReachPanel", "SkeletonArtist", "animate_motion", "animate_solve", "plot_damping_sweep", "plot_error_curves",
    "plot_joint_trajectories", "plot_step_sweep", "save_animation", "to_html",
]
