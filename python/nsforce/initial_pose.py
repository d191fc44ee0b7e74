"""The initial pose of a run (wraps ``initial_pose.hpp``).

On the start point, at the optimum of the secondary task, found in C++ without a controller.

:class:`InitialPoseSettings` says how the search runs; :func:`find_initial_pose` runs it and
raises :class:`InitialPoseError` (defined by the extension, a ``ValueError``) when it fails.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._core import InitialPoseError
from nsforce._validation import FloatArray, as_array, as_float, as_int, validated, vector_length
from nsforce.control import SecondaryTask
from nsforce.robot import PlanarRobot

_INITIAL = _core.InitialPoseSettings()  # the defaults, read once from the extension


@dataclass(frozen=True)
class InitialPoseSettings:
    """How the initial pose is found (``docs/method.md#defaults``).

    From ``seed`` alternate an IK correction onto the start point with steps ``q += gain phid(q)``
    until ``|phid| < tolerance`` (at most ``max_iterations``), then polish the IK. An explicit ``q``
    skips the search (it must then be finite; it is used as given). The values are checked by the
    C++ ``InitialPoseSettings::validate`` (``ValueError`` naming ``initial.<field>``).
    """

    seed: tuple[float, ...] | None = None
    gain: float = _INITIAL.gain
    tolerance: float = _INITIAL.tolerance
    max_iterations: int = _INITIAL.max_iterations
    q: tuple[float, ...] | None = None
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.seed is not None:
            seed = as_array("initial.seed", self.seed, (vector_length("initial.seed", self.seed),))
            object.__setattr__(self, "seed", tuple(seed.tolist()))
        if self.q is not None:
            q = as_array("initial.q", self.q, (vector_length("initial.q", self.q),))
            object.__setattr__(self, "q", tuple(q.tolist()))
        values = {
            "gain": as_float("initial.gain", self.gain),
            "tolerance": as_float("initial.tolerance", self.tolerance),
            "max_iterations": as_int("initial.max_iterations", self.max_iterations),
        }
        for name, value in values.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_core", validated(_core.InitialPoseSettings, "initial", values))


def find_initial_pose(
    robot: PlanarRobot,
    secondary: SecondaryTask,
    target: ArrayLike,
    seed: Sequence[float],
    settings: InitialPoseSettings,
) -> tuple[FloatArray, int]:
    """The initial pose of ``robot`` on ``target`` at the optimum of ``secondary``.

    Parameters
    ----------
    robot : PlanarRobot
        The model whose ``phid`` (eq. 27, dynamically consistent) is optimised.
    secondary : SecondaryTask
        Its weights, step and force.
    target : array_like (2,)
        TCP position to reach (m).
    seed : sequence of float (n,)
        Joint angles to start from (rad).
    settings : InitialPoseSettings
        Gain, tolerance and iteration limit (its ``seed`` and ``q`` are not used here).

    Returns
    -------
    q : ndarray (n,)
        The pose (rad).
    iterations : int
        The phid steps the search took.

    Raises
    ------
    InitialPoseError
        The search failed (the message says why: out of reach, no convergence, ...).
    """
    search = (
        robot._core,
        secondary._core,
        as_array("target", target, (2,)),
        as_array("seed", seed, (robot.dof,)),
        settings._core,
    )
    pose = _core.initial_pose(*search)  # the outcome, with the iteration count
    if not pose.converged:
        # The same (deterministic) search again, raising InitialPoseError with the extension's
        # message; only a failed search runs twice.
        _core.find_initial_pose(*search)
        raise AssertionError("find_initial_pose accepted a failed search")  # pragma: no cover
    return np.array(pose.q), int(pose.iterations)


__all__ = ["InitialPoseError", "InitialPoseSettings", "find_initial_pose"]
