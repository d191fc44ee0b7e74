"""Argument checks shared by the Python layer: every error names the parameter and the value.

What the boundary accepts (one rule for every entry point, the bindings' slow path included):

- arrays: anything numpy turns into a real integer or floating-point array of the exact shape
  (lists, tuples, any memory layout, strided or negative-stride views, Fortran order, other byte
  orders, ``int`` and ``float32`` dtypes), converted to a C-contiguous float64 copy, so it gives
  the same results as that copy. Refused with ``TypeError``: strings, ``None``, objects, complex
  and boolean arrays (a boolean array is almost always a mask passed by mistake, and ``True`` is
  no angle). Refused with ``ValueError``: any other shape (no broadcasting: a scalar is not a
  vector, a ``(1, n)`` matrix is not an ``(n,)`` vector).
- scalars: Python and numpy integers and floats, and 0-d arrays of them; ``bool`` is refused
  (``TypeError``) like boolean arrays.
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def _describe(value: Any) -> str:
    text = (
        np.array2string(np.asarray(value), precision=6, threshold=20)
        if _is_array(value)
        else repr(value)
    )
    text = " ".join(text.split())  # one line, also for matrices
    return text if len(text) < 200 else text[:197] + "..."


def _is_array(value: Any) -> bool:
    try:
        np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return False
    return True


def as_array(
    name: str,
    value: ArrayLike,
    shape: Sequence[int],
    *,
    finite: bool = True,
) -> FloatArray:
    """Convert ``value`` to a C-contiguous float64 array of ``shape``.

    Raises ``TypeError`` for values that are not real numeric arrays (strings, objects, complex
    numbers, booleans) and ``ValueError`` for a wrong or ragged shape or, with ``finite``, a
    non-finite entry; each message names ``name``.
    """
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a numeric array of shape {tuple(shape)}, got {value!r}")
    try:
        raw = np.asarray(value)
    except ValueError as error:  # ragged nested sequences
        raise ValueError(
            f"{name} must be a numeric array of shape {tuple(shape)}, got {_describe(value)} "
            f"({error})"
        ) from error
    if raw.dtype.kind not in "iuf":
        raise TypeError(
            f"{name} must be a real numeric array of shape {tuple(shape)}, got dtype {raw.dtype}"
        )
    if raw.shape != tuple(shape):
        raise ValueError(
            f"{name} must have shape {tuple(shape)}, got shape {raw.shape}: {_describe(value)}"
        )
    array = np.ascontiguousarray(raw, dtype=np.float64)
    if finite and not np.all(np.isfinite(array)):
        bad = np.flatnonzero(~np.isfinite(array))
        raise ValueError(
            f"{name} must be finite, got {_describe(value)} (non-finite at flat index "
            f"{bad.tolist()})"
        )
    return array


def as_float(name: str, value: Any, *, minimum: float | None = None, strict: bool = False) -> float:
    """Convert ``value`` to a finite float, optionally bounded below (``strict``: exclusive).

    Accepts Python and numpy integers and floats and 0-d arrays of them; refuses ``bool``.
    """
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r}")
    number = float(value)
    if not np.isfinite(number):
        raise ValueError(f"{name} must be finite, got {number!r}")
    if minimum is not None:
        if strict and not number > minimum:
            raise ValueError(f"{name} must be greater than {minimum}, got {number!r}")
        if not strict and not number >= minimum:
            raise ValueError(f"{name} must be at least {minimum}, got {number!r}")
    return number


def vector_length(name: str, value: ArrayLike) -> int:
    """Length of a 1-D numeric sequence, with a clear error when it is not one."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a 1-D numeric array, got {value!r}")
    raw = np.asarray(value)
    if raw.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, got shape {raw.shape}: {_describe(value)}")
    return int(raw.shape[0])
