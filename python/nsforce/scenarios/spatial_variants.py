"""The variants of the Panda experiment (``nsforce compare panda``) and their figures.

Each :class:`~nsforce.scenarios.variants.Variant` holds keywords of
:func:`~nsforce.scenarios.spatial.panda_scenario`; :data:`PANDA_VARIANTS` lists them and
:data:`PANDA_COMPARISON_FIGURES` says which are overlaid in which figure.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Any

from nsforce.mujoco_plant import simulate_on_its_plant
from nsforce.scenarios.panda import panda_scenario
from nsforce.scenarios.variants import Variant
from nsforce.spatial_simulation import SpatialSimulationResult

PANDA_VARIANTS: tuple[Variant, ...] = (
    Variant("pole", "pose task, pole (default)"),
    Variant("no_pole", "pose task, no pole", {"obstacle": False}),
    Variant("moore_penrose", "Moore-Penrose, pole", {"inverse": "moore_penrose"}),
    Variant("kn_1", "$k_n$ = 1 /s", {"kn": 1.0}),
    Variant("kn_20", "$k_n$ = 20 /s", {"kn": 20.0}),
    Variant("law_posture", "posture law", {"null_space_law": "posture"}),
    Variant("law_none", "no null-space law", {"null_space_law": "none"}),
    Variant("position_task", "position task, pole", {"task": "position"}),
    Variant(
        "position_task_no_pole", "position task, no pole", {"task": "position", "obstacle": False}
    ),
)
MUJOCO_VARIANTS: tuple[Variant, ...] = (
    Variant("mujoco", "pose task, pole, MuJoCo plant", {"plant": "mujoco"}),
    Variant(
        "mujoco_position_task",
        "position task, pole, MuJoCo plant",
        {"plant": "mujoco", "task": "position"},
    ),
)
"""The same experiment on MuJoCo (``nsforce compare panda`` adds them when MuJoCo is installed)."""
"""Variants of ``nsforce compare panda``: the Panda experiment (``docs/scenarios.md#panda``) with
one choice changed each: the pole, the projection's inverse, ``kn``, the null-space law and the
task (pose, m = 6, one degree of redundancy; position, m = 3, four)."""

PANDA_COMPARISON_FIGURES: dict[str, tuple[str, tuple[str, ...]]] = {
    "compare_pole.png": ("With and without the pole", ("pole", "no_pole")),
    "compare_inverse.png": (
        "Dynamically consistent vs Moore-Penrose projection",
        ("pole", "moore_penrose"),
    ),
    "compare_kn.png": ("Null-space damping $k_n$", ("kn_1", "pole", "kn_20")),
    "compare_null_space_law.png": ("Null-space law", ("pole", "law_posture", "law_none")),
    "compare_plant.png": (
        "Our plant vs MuJoCo (pose and position tasks, pole)",
        ("pole", "mujoco", "position_task", "mujoco_position_task"),
    ),
    "compare_task.png": (
        "Pose task (1 redundant DOF) vs position task (4)",
        ("pole", "position_task", "no_pole", "position_task_no_pole"),
    ),
}
"""File name -> (title, the variants it overlays)."""


def run_panda_variants(
    variants: Sequence[Variant] = PANDA_VARIANTS,
    progress: Callable[[Sequence[Variant]], Iterable[Variant]] | None = None,
    **common: Any,
) -> dict[str, SpatialSimulationResult]:
    """Simulate ``variants`` (``common`` keywords go to every ``panda_scenario``), by name."""
    items = progress(variants) if progress is not None else variants
    return {
        variant.name: simulate_on_its_plant(panda_scenario(**{**common, **variant.options}))
        for variant in items
    }


__all__ = ["MUJOCO_VARIANTS", "PANDA_COMPARISON_FIGURES", "PANDA_VARIANTS", "run_panda_variants"]
