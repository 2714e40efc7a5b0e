"""Exercise checkers: ``check_<name>(fn)`` passes a student's function or says what is wrong.

Reference solutions live in :mod:`ikteach.exercises.solutions` (notebooks 1–5) and
:mod:`ikteach.exercises.solutions_b` (notebooks 6–10); the notebooks never import them.
"""

from .damping import check_dls, check_manipulability  # noqa: F401
