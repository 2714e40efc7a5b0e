"""Reference solutions of notebook 11, "Homework 3, reproduced" (for teachers; the notebook does not
import this module).

The homework in three functions, written with the library's forward kinematics only:

* :func:`chain_jacobian` — the chain's ``3 × n`` Jacobian, column ``k`` = ``a_k × (e − p_i)`` with
  the Euler axis ``a_k`` of DOF ``k`` of bone ``i`` (for ``M = Rz(γ) Ry(β) Rx(α)`` in
  ``G = W_p C``: ``a_z = G e_z``, ``a_y = G Rz(γ) e_y``, ``a_x = G Rz(γ) Ry(β) e_x``);
* :func:`pinv_tol` — ``J⁺ = V Σ⁺ Uᵀ`` with ``1/σ_i`` only for ``σ_i > tol`` (``tol`` absolute, in
  the units of ``σ``: those of ``J``, length per radian);
* :func:`ik_loop` — ``e = t − x(θ)``; ``θ ← θ + step · J⁺ e`` until ``|e| < tol`` or ``max_iter``
  updates (Buss 2004, §4).

Each passes its checker (:mod:`ikteach.course.exercises.homework_jacobian`, ``homework_pinv``,
``homework_loop``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ...kinematics.chain import Chain
from ...kinematics.fk import forward_kinematics
from ...model.rotation import Rx, Ry, Rz
from ...model.skeleton import Pose, Skeleton

Array = NDArray[np.float64]

ROTATION = {"rx": Rx, "ry": Ry, "rz": Rz}
UNIT = {"x": np.array([1.0, 0.0, 0.0]), "y": np.array([0.0, 1.0, 0.0]), "z": np.array([0.0, 0.0, 1.0])}


def euler_axis(sk: Skeleton, pose: Pose, G: Array, bone: str, dof: str) -> Array:
    """World axis of DOF ``dof`` of ``bone``: ``G`` times the rotations applied after it (those left
    of it in ``M``, ``bone.matrix_order()`` lists them outermost first) times its unit vector."""
    a = G
    for d in sk.bone(bone).matrix_order():
        if d == dof:
            break
        a = a @ ROTATION[d](pose[bone, d])
    return np.asarray(a @ UNIT[dof[1]], dtype=float)


def chain_jacobian(sk: Skeleton, theta: Array, chain: Chain) -> Array:
    """``J`` (``3 × chain.n_dof``): ``∂e/∂θ_k = a_k × (e − p_i)`` for rotations, ``W_p e_k`` for
    translations; zero for bones that are not ancestors of the end bone."""
    fk = forward_kinematics(sk, theta)
    pose = Pose(sk, theta)
    e = fk.end_of(chain.end)
    movers = set(sk.ancestors(chain.end))
    J = np.zeros((3, chain.n_dof))
    for k, (name, dof) in enumerate(chain.dof_names):
        if name not in movers:
            continue
        b = sk.bone(name)
        Wp = fk.rotation_of(b.parent) if b.parent else np.eye(3)
        if dof.startswith("t"):
            J[:, k] = Wp @ UNIT[dof[1]]
        else:
            a = euler_axis(sk, pose, Wp @ b.C, name, dof)
            J[:, k] = np.cross(a, e - fk.start_of(name))
    return J


def pinv_tol(J: Array, tol: float) -> Array:
    """``J⁺ = V Σ⁺ Uᵀ`` (thin SVD), ``1/σ_i`` for ``σ_i > tol`` and 0 otherwise."""
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    s_plus = np.array([1.0 / si if si > tol else 0.0 for si in s])
    return np.asarray(Vt.T @ np.diag(s_plus) @ U.T, dtype=float)


def ik_loop(sk: Skeleton, theta0: Array, target: Array, chain: Chain,
            jacobian: Callable[[Skeleton, Array, Chain], Array], pinv: Callable[[Array], Array],
            step: float, tol: float, max_iter: int) -> tuple[Array, Array]:
    """The homework's loop: ``(θ, errors)`` with ``errors[k] = |t − x(θ_k)|`` before update ``k``
    (``iterations + 1`` values); stops when ``|e| < tol`` or after ``max_iter`` updates."""
    theta = np.array(theta0, dtype=float)
    e = target - forward_kinematics(sk, theta).end_of(chain.end)
    errors = [float(np.linalg.norm(e))]
    while errors[-1] >= tol and len(errors) <= max_iter:
        J = jacobian(sk, theta, chain)
        theta[chain.dof] += step * (pinv(J) @ e)
        e = target - forward_kinematics(sk, theta).end_of(chain.end)
        errors.append(float(np.linalg.norm(e)))
    return theta, np.array(errors)
