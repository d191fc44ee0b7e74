"""Plain-text, markdown and HTML tables, short reprs, and values made ready for strict JSON."""

from __future__ import annotations

import html
import math
from collections.abc import Sequence
from typing import Any

import numpy as np


def format_value(value: Any) -> str:
    """A table cell: ``yes``/``no`` for a bool, 4 significant digits for a float."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        return f"{value:.4g}"
    return str(value)


def metrics_table(metrics: dict[str, Any]) -> str:
    """A two-column plain-text table of one run's metrics."""
    width = max(len(name) for name in metrics)
    lines = [f"{'metric':<{width}}  value", f"{'-' * width}  -----"]
    lines += [f"{name:<{width}}  {format_value(value)}" for name, value in metrics.items()]
    return "\n".join(lines)


def markdown_table(rows: Sequence[dict[str, Any]], columns: Sequence[str]) -> str:
    """A markdown table of ``rows`` (numbers to 4 significant digits), padded to align."""
    cells = [[format_value(row[column]) for column in columns] for row in rows]
    widths = [
        max(len(column), *(len(line[i]) for line in cells)) for i, column in enumerate(columns)
    ]

    def render(values: Sequence[str]) -> str:
        return "| " + " | ".join(f"{v:<{w}}" for v, w in zip(values, widths, strict=True)) + " |"

    separator = "|" + "|".join("-" * (w + 2) for w in widths) + "|"
    return "\n".join([render(columns), separator, *(render(line) for line in cells)])


def aligned_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """Columns padded to align; text columns left, numbers (from the 4th) right."""
    widths = [max(len(h), *(len(row[i]) for row in rows)) for i, h in enumerate(header)]

    def line(cells: Sequence[str]) -> str:
        return "  ".join(
            f"{c:<{w}}" if i < 3 else f"{c:>{w}}"
            for i, (c, w) in enumerate(zip(cells, widths, strict=True))
        ).rstrip()

    return "\n".join([line(header), line(["-" * w for w in widths]), *(line(r) for r in rows)])


def format_ns(ns: float | None) -> str:
    """A per-call time in ns, us or ms (``-`` for a missing or non-finite value)."""
    if ns is None or not math.isfinite(ns):
        return "-"
    if abs(ns) < 1e3:
        return f"{ns:.0f} ns"
    if abs(ns) < 1e6:
        return f"{ns / 1e3:.2f} us"
    return f"{ns / 1e6:.2f} ms"


def json_ready(value: Any) -> Any:
    """``value`` as strict JSON values: a non-finite float becomes ``None`` (also nested)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: json_ready(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(item) for item in value]
    if isinstance(value, np.generic):
        return json_ready(value.item())
    return value


def summary_repr(name: str, items: Sequence[tuple[str, str]]) -> str:
    """A one-line repr ``name(key=value, ...)`` of already formatted values."""
    return f"{name}(" + ", ".join(f"{key}={value}" for key, value in items) + ")"


def html_table(title: str, items: Sequence[tuple[str, str]]) -> str:
    """A small two-column HTML table (a notebook's ``_repr_html_``), every cell escaped."""
    rows = "".join(
        f"<tr><th style='text-align:left'>{html.escape(key)}</th>"
        f"<td style='text-align:left'>{html.escape(value)}</td></tr>"
        for key, value in items
    )
    return f"<table><caption>{html.escape(title)}</caption>{rows}</table>"
