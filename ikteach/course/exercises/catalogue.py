"""The course's numbered list of IK mistakes: one numbering for notebooks 10 and 11 and the checkers.

Notebook 10 measures mistakes 1–7 (its sections carry these numbers), notebook 11 looks its numbers up
here by key (the homework report's axes are mistake 3 in two readings — the columns of the bone's own
M in its listing, of its world rotation in its text — and its float32 is 21), and every checker
message that recognises a mistake starts with
its number and title (:func:`named`), so "mistake 3" means the same thing wherever a student meets
it. :func:`mistakes_markdown` prints the list (or part of it) as a table for the notebooks.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

__all__ = ["Mistake", "MISTAKES", "mistake", "named", "ref", "mistakes_markdown"]


@dataclass(frozen=True)
class Mistake:
    """One numbered mistake: its ``title``, the ``symptom`` a checker or a run shows, the ``fix``."""

    number: int
    key: str
    title: str
    symptom: str
    fix: str


MISTAKES: tuple[Mistake, ...] = (
    Mistake(1, "no_transpose", "V Σ⁺ U: the transpose of U left out",
            "J·J⁺ is a rotation U·U, not the identity; the solve turns aside and slows down",
            "J⁺ = V Σ⁺ Uᵀ (U.T)"),
    Mistake(2, "bone_lever", "the bone's own vector as the lever arm",
            "a × (end_i − p_i) is the velocity of the bone's tip, right only for the last bone",
            "the lever arm runs from the pivot to the chain's end point: a_k × (e − p_i)"),
    Mistake(3, "matrix_columns", "the columns of a rotation matrix as Euler axes",
            "columns of R = W_p·C·M: each bone's first-applied angle is right, the others wrong wherever "
            "an earlier angle is non-zero; columns of the bone's own M: not even turned into the world",
            "a_z = G·e_z, a_y = G·Rz(γ)·e_y, a_x = G·Rz(γ)·Ry(β)·e_x (G = W_p·C)"),
    Mistake(4, "degrees", "degrees for radians",
            "each step moves π/180 (or 180/π) of the intended amount: 57 × too slow, or overshooting",
            "keep radians inside the code; convert with np.degrees only when writing an AMC file"),
    Mistake(5, "normal_equations", "(JᵀJ)⁻¹Jᵀ for a wide J",
            "JᵀJ is n × n of rank m < n: singular, huge entries or a refusal to invert",
            "J⁺ = V Σ⁺ Uᵀ (or Jᵀ(JJᵀ)⁻¹ while J has full row rank)"),
    Mistake(6, "stale_jacobian", "J computed once, not at every iteration",
            "the first step is right, then each step uses the slope at the start (a chord method)",
            "recompute J(θ) inside the loop, after every update"),
    Mistake(7, "three_per_bone", "three columns per bone, for DOF the bone lacks",
            "a 3 × 3·bones J: the least-squares step spreads motion over joints that do not exist",
            "one column per entry of chain.dof_names"),
    Mistake(8, "target_for_error", "the target for the error",
            "e = t instead of t − x: the step aims from the origin, not from the end point",
            "e = t − x(θ), the vector from the end point to the target"),
    Mistake(9, "error_sign", "the sign of the error",
            "e = x − t points away from the target: the error grows",
            "e = t − x(θ); the update is θ ← θ + step · J⁺ e"),
    Mistake(10, "one_joint", "one joint only",
            "only one angle of the chain changes: the end point moves on a circle and stops short",
            "update every chain angle: theta[chain.dof] += step * dtheta"),
    Mistake(11, "right_pinv_no_tol", "Jᵀ(JJᵀ)⁻¹ without a tolerance",
            "right while J has full row rank; at a singular J (σ ≈ 0) JJᵀ is singular and the "
            "entries explode",
            "the SVD with the cut: 1/σ_i only for σ_i > tol (V Σ⁺ Uᵀ)"),
    Mistake(12, "sigma_squared", "the tolerance on σ² instead of σ",
            "the cut acts on the singular values of JᵀJ (σ²) and drops σ > tol",
            "compare σ_i of J itself with tol: σ_i > tol"),
    Mistake(13, "relative_rcond", "a relative cut-off (rcond)",
            "σ ≤ tol·σ_max is zeroed (np.linalg.pinv(J, rcond=tol)), not σ ≤ tol",
            "tol is absolute, in the units of σ (those of J, length per radian): σ_i > tol"),
    Mistake(14, "reversed_cross", "the cross product reversed",
            "(e − p) × a = −a × (e − p): every column has the wrong sign",
            "a_k × (e − p_i), the velocity ω × r"),
    Mistake(15, "pivot_off_by_one", "the pivot off by one bone",
            "the lever arm starts at the next (or the previous) bone's start point",
            "the pivot of a DOF is the start of its own bone: p_i = fk.start_of(bone)"),
    Mistake(16, "column_order", "the columns in the wrong order",
            "every column is some DOF's column, but not the DOF of its place in chain.dof_names",
            "column k belongs to chain.dof_names[k]"),
    Mistake(17, "fk_not_recomputed", "FK not recomputed after the update",
            "the error is measured at the old pose (or guessed by the linear model e − J Δθ)",
            "after each update compute x = FK(θ) again and e = t − x"),
    Mistake(18, "no_tolerance", "every σ inverted, no tolerance",
            "1/σ of a σ ≈ 0 is huge: a step of thousands of radians",
            "set 1/σ to 0 for σ ≤ tol"),
    Mistake(19, "full_step", "the step size left out",
            "full steps (step 1): right direction, a different sequence of errors",
            "θ ← θ + step · J⁺ e"),
    Mistake(20, "wrong_entries", "the wrong entries of θ updated",
            "theta[:n] (the root's entries) moves instead of the chain's angles",
            "the chain's angles are theta[chain.dof]"),
    Mistake(21, "float32", "single precision (float32)",
            "about 7 significant digits: the numbers agree with the library's only to ~1e-7",
            "compute in float64 (NumPy's default, Python's float)"),
)


def mistake(key: int | str) -> Mistake:
    """The mistake of that number or key."""
    for m in MISTAKES:
        if key in (m.number, m.key):
            return m
    raise KeyError(f"no mistake {key!r} in the course's list (1–{len(MISTAKES)})")


def ref(key: int | str) -> str:
    """``mistake N (title)``, to mention a mistake inside a message."""
    m = mistake(key)
    return f"mistake {m.number} ({m.title})"


def named(key: int | str, text: str) -> str:
    """A checker message that names a mistake: ``mistake N (title): text``."""
    return f"{ref(key)}: {text}"


def mistakes_markdown(numbers: Iterable[int] | None = None) -> str:
    """The list as a Markdown table (``numbers`` picks some, in that order)."""
    chosen = [mistake(n) for n in numbers] if numbers is not None else list(MISTAKES)
    rows = ["| # | mistake | symptom | fix |", "|---|---|---|---|"]
    rows += [f"| {m.number} | {m.title} | {m.symptom} | {m.fix} |" for m in chosen]
    return "\n".join(rows).replace("*", r"\*")
