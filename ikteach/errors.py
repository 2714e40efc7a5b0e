"""Error types raised by ikteach.

Every problem with a user's file is an :class:`IKFileError` whose message names the file, the
line and what is wrong, e.g. ``walk.amc:12: bone 'lfemr' is not in the skeleton``.
"""

from __future__ import annotations

from pathlib import Path


class IKTeachError(Exception):
    """Base class of all ikteach errors."""


class InputError(IKTeachError, ValueError):
    """A value passed to ikteach is not usable (a ``ValueError`` too, so ``except ValueError``
    keeps working); the message says which argument and what is wrong with it."""


class PoseError(InputError):
    """A pose (``theta``) of the wrong shape for the skeleton, or with NaN/inf in it."""


class TargetError(InputError):
    """An IK target of the wrong shape, or not finite."""


class ChainError(InputError):
    """A chain that cannot be built (bones not connected, no DOF, an effector twice, ...)."""


class ParameterError(InputError):
    """A solver or drawing setting outside its range (``step <= 0``, ``max_iter < 1``, an unknown
    method, ...)."""


class UnknownMethodError(ParameterError, KeyError):
    """A method name that is not registered (``REGISTRY[name]``, ``SOLVERS[name]``, ``method=``).

    A ``KeyError`` too, so that ``name in ikteach.REGISTRY`` and ``REGISTRY.get(name)`` answer
    ``False`` and ``None`` as a mapping's do; the message says which names there are."""

    def __init__(self, message: str) -> None:
        self.message = message
        super().__init__(message)

    def __str__(self) -> str:  # (a KeyError would print the message in quotes)
        return self.message


class _FileLocated(Exception):
    """An error or warning about a place in a file: ``path:line: problem``."""

    def __init__(self, path: str | Path | None, line: int | None, problem: str) -> None:
        self.path = str(path) if path is not None else "<string>"
        self.line = line
        self.problem = problem
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"{where}: {problem}")


class IKFileError(_FileLocated, IKTeachError, ValueError):
    """A motion-capture file (ASF, AMC, BVH) could not be read.

    Attributes: ``path`` (the file, or ``"<string>"``), ``line`` (1-based, or ``None`` when the
    problem is the whole file) and ``problem`` (what is wrong, in words).
    """


class IKFileWarning(_FileLocated, UserWarning):
    """A file was read, but something in it had to be assumed or repaired (a unit word where the
    format has a number, a bone missing from a frame, ...). Same attributes and message shape as
    :class:`IKFileError`: ``path:line: problem``."""


class FrameIndexError(IKTeachError, IndexError):
    """A frame index outside a clip (``motion.pose(i)``); the message gives the valid range."""


class BoneNameError(IKTeachError, KeyError):
    """A bone name that the skeleton does not have; the message lists the valid names."""

    def __init__(self, name: str, valid: list[str]) -> None:
        self.name = name
        self.valid = list(valid)
        super().__init__(name)

    def __str__(self) -> str:
        return f"no bone named {self.name!r}; valid bones: {', '.join(self.valid)}"
