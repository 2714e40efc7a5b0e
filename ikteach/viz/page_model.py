"""The page's side of the layers: a chain and a start pose as the JSON that ``ik.js`` solves on.

The reach view solves in the page (``ikteach/viz/static/ik.js``, an ES module without DOM or
dependency). It needs the skeleton's numbers, not Python objects: :func:`page_model` writes them as
a JSON-ready dict,

* ``bones``: ``names``, ``parent`` (``-1`` for the root; parents first), ``offset`` ``t_i``,
  ``vector`` ``v_i``, ``C`` and ``Cinv`` (the axis rotation ``C_i`` and ``C_i⁻¹``, rows);
* ``dof``: the layout of ``theta`` (``names`` ``[bone, dof]``, per bone ``rot_idx``/``rot_axes``
  in matrix order and ``trans_idx``/``trans_axes``, axis 0/1/2 = x/y/z) and the joint limits
  ``lower``/``upper`` (``null`` for none: JSON has no infinity);
* ``theta``: the start pose; ``chain``: its DOF, ends, effectors, pinned bones, reach and first
  pivot, as :class:`~ikteach.Chain` has them; ``segs``: each bone's start in ``joint_points``;
* ``units``: ``length`` (what the axes say), ``angle`` (``"rad"``) and the load ``scale``;
* ``methods``: every ``method=`` of :func:`ikteach.solve`, with the keyword parameters of its rule
  and their defaults, and ``defaults``: the solve keywords' defaults — the page's menus come from
  here, so ``ik.js`` holds no list of its own of what exists.

so that ``W_i = W_p C_i M_i C_i⁻¹``, ``start_i = start_p + W_p (t_i + τ_i)``, ``end_i = start_i +
W_i v_i`` (:mod:`ikteach.kinematics.fk`) are the same numbers in the page. Lengths in skeleton
units (file units × ``scale``), angles in radians.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..ik.linesearch import Armijo
from ..ik.registry import DEFAULT_METHOD, METHODS, REGISTRY
from ..ik.settings import Stepping
from ..ik.stopping import StopRule
from ..kinematics.chain import Chain
from ..model.skeleton import Pose, theta_of
from .reach_state import segment_starts

__all__ = ["PAGE_MODEL_FORMAT", "PAGE_MODEL_VERSION", "method_table", "page_model", "solve_defaults"]

PAGE_MODEL_FORMAT = "ikteach.page_model"
PAGE_MODEL_VERSION = 1
# the solve keywords the page offers (the others take Python objects: a callable, a Jacobian function)
_PAGE_KEYWORDS = ("method", "step", "tol", "max_iter", "lam", "clamp_error", "clamp_angle", "limits", "stall_tol",
                  "patience", "window", "progress_tol", "line_search", "armijo", "shrink", "min_step")


def _limit(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


def _ints(a: NDArray[np.intp]) -> list[int]:
    return [int(v) for v in a]


def _rule_params(name: str) -> dict[str, object]:
    """The number parameters of method ``name`` and their defaults, from the registry (``phi`` and
    ``secondary``, an array and a Python function, are not the page's)."""
    return {p.name: p.default for p in REGISTRY[name].params if p.kind == "number"}


def method_table() -> list[dict[str, object]]:
    """``[{"name": m, "params": {keyword: default}}]`` for every ``m`` in :data:`ikteach.METHODS`."""
    return [{"name": m, "params": _rule_params(m)} for m in METHODS]


def solve_defaults() -> dict[str, object]:
    """The defaults of the :func:`ikteach.solve` keywords the page offers (the fields of
    :class:`ikteach.Stop`, :class:`ikteach.Stepping` and :class:`ikteach.Armijo`, the default method)."""
    stop, steps, ls = StopRule(), Stepping(), Armijo()
    d: dict[str, object] = {"method": DEFAULT_METHOD, "lam": None, "limits": False, "line_search": False,
                            "armijo": ls.c, "shrink": ls.shrink, "min_step": ls.min_step}
    d |= {f: getattr(stop, f) for f in ("tol", "max_iter", "stall_tol", "patience", "window", "progress_tol")}
    d |= {f: getattr(steps, f) for f in ("step", "clamp_error", "clamp_angle")}
    return {k: d[k] for k in _PAGE_KEYWORDS}


def _chain(chain: Chain) -> dict[str, object]:
    return {"start": chain.start, "ends": list(chain.ends), "pinned": list(chain.pinned),
            "effectors": list(chain.effectors), "bones": list(chain.bones), "dof": _ints(chain.dof),
            "dof_names": [list(d) for d in chain.dof_names], "root_translation": bool(chain.root_translation),
            "reach": float(chain.reach), "first_pivot": chain.first_pivot}


def _units(chain: Chain) -> dict[str, object]:
    from .draw import length_unit

    return {"length": length_unit(chain.skeleton), "angle": "rad", "scale": float(chain.skeleton.scale)}


def page_model(chain: Chain, pose: Pose | ArrayLike | None = None) -> dict[str, object]:
    """The JSON-ready model of ``chain`` at the start pose ``pose`` (``None``: the rest pose) that
    ``ik.js`` solves on; see the module docstring for its fields. ``json.dumps(model,
    allow_nan=False)`` writes it. A pose of the wrong shape or with NaN raises
    :class:`~ikteach.errors.PoseError`."""
    sk = chain.skeleton
    theta = theta_of(sk, pose, what="start pose")
    return {
        "format": PAGE_MODEL_FORMAT, "version": PAGE_MODEL_VERSION,
        "name": sk.name, "fmt": sk.fmt, "units": _units(chain),
        "bones": {"names": list(sk.names), "parent": _ints(sk.parent), "offset": sk.offset.tolist(),
                  "vector": sk.vector.tolist(), "C": sk.C.tolist(), "Cinv": sk.Cinv.tolist()},
        "dof": {"names": [list(d) for d in sk.dof_names], "bone": _ints(sk.dof_bone),
                "is_rot": [bool(v) for v in sk.dof_is_rot],
                "rot_idx": [_ints(a) for a in sk.rot_idx], "rot_axes": [_ints(a) for a in sk.rot_axes],
                "trans_idx": [_ints(a) for a in sk.trans_idx], "trans_axes": [_ints(a) for a in sk.trans_axes],
                "lower": [_limit(v) for v in sk.lower], "upper": [_limit(v) for v in sk.upper]},
        "theta": [float(v) for v in theta],
        "segs": segment_starts(sk),
        "chain": _chain(chain),
        "methods": method_table(),
        "defaults": solve_defaults(),
    }
