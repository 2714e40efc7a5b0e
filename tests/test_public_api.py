"""The flat public API: every name in ``ikteach.__all__`` resolves, and no public signature or
record field is typed ``Any`` (numpy's own ``NDArray``/``ArrayLike`` aliases are not counted:
their ``Any`` is numpy's shape parameter, not ours)."""

from __future__ import annotations

import inspect
import typing

import ikteach


def _has_any(t: object) -> bool:
    if t is typing.Any:
        return True
    origin = typing.get_origin(t) or t
    if getattr(origin, "__module__", "").startswith("numpy"):
        return False
    return any(_has_any(a) for a in typing.get_args(t))


def _public_callables() -> list[tuple[str, object]]:
    out: list[tuple[str, object]] = []
    for name in ikteach.__all__:
        obj = getattr(ikteach, name)
        if inspect.isclass(obj):
            out.append((f"{name} (fields)", obj))
            for attr, f in vars(obj).items():
                if (not attr.startswith("_") or attr == "__init__") and inspect.isfunction(f):
                    out.append((f"{name}.{attr}", f))
        elif inspect.isfunction(obj):
            out.append((name, obj))
    return out


def test_every_public_name_resolves() -> None:
    missing = [n for n in ikteach.__all__ if getattr(ikteach, n, None) is None]
    assert not missing
    assert sorted(ikteach.__all__) == list(ikteach.__all__), "keep __all__ sorted"


def test_no_any_in_public_signatures() -> None:
    bad = []
    for label, obj in _public_callables():
        hints = typing.get_type_hints(obj)
        bad += [f"{label}: {k}" for k, t in hints.items() if not k.startswith("_") and _has_any(t)]
    assert not bad, "public signatures typed Any:\n" + "\n".join(bad)
