"""The variants of the paper's experiment (``nsforce compare``) and the figures that compare them.

Each :class:`Variant` is a name, a legend label and keywords of :func:`nsforce.paper_scenario`;
:data:`VARIANTS` lists them, :data:`COMPARISON_FIGURES` says which are overlaid in which figure
(with :data:`LABEL_OVERRIDES` and :data:`STYLE_OVERRIDES` for their legends and lines), and
:func:`run_variants` simulates them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from nsforce.scenarios.paper import paper_scenario
from nsforce.simulation import SimulationResult, simulate


@dataclass(frozen=True)
class Variant:
    """One variant of the paper's experiment: a name and the keywords of ``paper_scenario``."""

    name: str
    label: str
    options: dict[str, Any] = field(default_factory=dict)

    def key(self) -> tuple[tuple[str, Any], ...]:
        """The options as a hashable key (variants with equal options share one simulation)."""
        return tuple(sorted(self.options.items()))


VARIANTS: tuple[Variant, ...] = (
    Variant("paper", "dynamically consistent, obstacle (paper)"),
    Variant("no_obstacle", "dynamically consistent, no obstacle", {"obstacle": False}),
    Variant("moore_penrose", "Moore-Penrose, obstacle", {"inverse": "moore_penrose"}),
    Variant(
        "moore_penrose_no_obstacle",
        "Moore-Penrose, no obstacle",
        {"inverse": "moore_penrose", "obstacle": False},
    ),
    Variant("kn_1", "$k_n$ = 1 /s", {"kn": 1.0}),
    Variant("kn_5", "$k_n$ = 5 /s", {"kn": 5.0}),
    Variant("kn_20", "$k_n$ = 20 /s", {"kn": 20.0}),
    Variant("law_posture", "posture law", {"null_space_law": "posture"}),
    Variant("law_none", "no null-space law", {"null_space_law": "none"}),
)
"""Variants of ``nsforce compare``: the paper's experiment (defaults in
``docs/method.md#defaults``) with one choice changed each: the inverse of the projection, the
obstacle, the null-space damping ``kn`` and the null-space law."""

COMPARISON_FIGURES: dict[str, tuple[str, tuple[str, ...]]] = {
    "compare_inverse.png": (
        "Dynamically consistent vs Moore-Penrose projection",
        ("paper", "moore_penrose", "no_obstacle", "moore_penrose_no_obstacle"),
    ),
    "compare_kn.png": ("Null-space damping $k_n$ (with obstacle)", ("kn_1", "kn_5", "kn_20")),
    "compare_obstacle.png": ("With and without the obstacle", ("paper", "no_obstacle")),
    "compare_null_space_law.png": (
        "Null-space law (with obstacle)",
        ("paper", "law_posture", "law_none"),
    ),
}
"""Comparison figures: file name -> (title, variant names overlaid)."""

LABEL_OVERRIDES: dict[str, dict[str, str]] = {
    "compare_inverse.png": {
        "paper": "dynamically consistent",
        "moore_penrose": "Moore-Penrose",
        "no_obstacle": "dynamically consistent, no obstacle",
        "moore_penrose_no_obstacle": "Moore-Penrose, no obstacle",
    },
    "compare_obstacle.png": {"paper": "with obstacle", "no_obstacle": "without obstacle"},
    "compare_null_space_law.png": {"paper": "velocity law (eq. 17)"},
}
"""Legend labels that differ from the variant's own, per comparison figure."""

_DASHED = {"linestyle": "--"}
STYLE_OVERRIDES: dict[str, dict[str, dict[str, Any]]] = {
    "compare_inverse.png": {
        "paper": {"color": "tab:blue"},
        "moore_penrose": {"color": "tab:red"},
        "no_obstacle": {"color": "tab:blue", **_DASHED},
        "moore_penrose_no_obstacle": {"color": "tab:red", **_DASHED},
    },
}
"""Line keywords per variant, per comparison figure (default: matplotlib's colour cycle)."""


def figure_runs(
    file_name: str, results: dict[str, SimulationResult]
) -> tuple[str, dict[str, SimulationResult], dict[str, dict[str, Any]]]:
    """``(title, runs by legend label, line keywords by legend label)`` of a comparison figure."""
    title, names = COMPARISON_FIGURES[file_name]
    labels = {variant.name: variant.label for variant in VARIANTS}
    overrides = LABEL_OVERRIDES.get(file_name, {})
    styles = STYLE_OVERRIDES.get(file_name, {})
    selected = {overrides.get(name, labels[name]): results[name] for name in names}
    line_styles = {overrides.get(name, labels[name]): styles.get(name, {}) for name in names}
    return title, selected, line_styles


def run_variants(
    variants: Iterable[Variant] = VARIANTS,
    *,
    progress: Callable[[Sequence[Variant]], Iterable[Variant]] | None = None,
) -> dict[str, SimulationResult]:
    """Simulate each variant (variants with equal options share one run), by name."""
    variants = tuple(variants)
    iterate = progress(variants) if progress is not None else variants
    cache: dict[tuple[tuple[str, Any], ...], SimulationResult] = {}
    results: dict[str, SimulationResult] = {}
    for variant in iterate:
        key = variant.key()
        if key not in cache:
            cache[key] = simulate(paper_scenario(**variant.options))
        results[variant.name] = cache[key]
    return results


__all__ = [
    "COMPARISON_FIGURES",
    "LABEL_OVERRIDES",
    "STYLE_OVERRIDES",
    "VARIANTS",
    "Variant",
    "figure_runs",
    "run_variants",
]
