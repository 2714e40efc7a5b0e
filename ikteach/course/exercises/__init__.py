"""Exercise checkers: ``check_<name>(fn)`` passes a student's function or says what is wrong.

Reference solutions live in :mod:`ikteach.exercises.solutions` (notebooks 1–5) and
:mod:`ikteach.exercises.solutions_b` (notebooks 6–10) and :mod:`ikteach.exercises.solutions_homework`
(notebook 11); the notebooks never import them.
"""

from .benchmark import check_ranking, check_success_rate  # noqa: F401
from .catalogue import MISTAKES, Mistake, mistake, mistakes_markdown  # noqa: F401
from .damping import check_dls, check_manipulability  # noqa: F401
from .fk import check_error_vector, check_local_rotation, check_world_rotation  # noqa: F401
from .homework_jacobian import check_chain_jacobian  # noqa: F401
from .homework_loop import check_ik_loop  # noqa: F401
from .homework_pinv import check_homework_pinv  # noqa: F401
from .interactive import check_reachable, check_step_converges  # noqa: F401
from .jacobian import check_euler_axes, check_jacobian_column, check_planar_jacobian  # noqa: F401
from .mistakes import check_central_difference, check_update_degrees  # noqa: F401
from .pinv import check_pinv, check_right_pinv  # noqa: F401
from .step import check_backtracking, check_clamp_error  # noqa: F401
from .whole_body import check_blend_weights, check_nullspace_step  # noqa: F401
