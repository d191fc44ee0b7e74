"""Argument conversion shared by the Python layer: types, shapes and dtypes only.

Values (ranges, finiteness of configuration fields, tolerances) are checked once, in C++, by the
``validate`` of each configuration struct; this module never re-implements such a check. What
the boundary accepts (one rule for every entry point, the bindings' slow path included):

- arrays: anything numpy turns into a real integer or floating-point array of the exact shape
  (lists, tuples, any memory layout, strided or negative-stride views, Fortran order, other byte
  orders, ``int`` and ``float32`` dtypes), converted to a C-contiguous float64 copy, so it gives
  the same results as that copy. Refused with ``TypeError``: strings, ``None``, objects, complex
  and boolean arrays (a boolean array is almost always a mask passed by mistake, and ``True`` is
  no angle). Refused with ``ValueError``: any other shape (no broadcasting: a scalar is not a
  vector, a ``(1, n)`` matrix is not an ``(n,)`` vector). The conversion itself is the
  extension's ``_core.as_array``, the same code the bindings run on their slow path.
- scalars: Python and numpy integers and floats, and 0-d arrays of them; ``bool`` is refused
  (``TypeError``) like boolean arrays.
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from nsforce import _core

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
    """Convert ``value`` to a C-contiguous float64 array of ``shape`` (``_core.as_array``).

    Raises ``TypeError`` for values that are not real numeric arrays (strings, objects, complex
    numbers, booleans) and ``ValueError`` for a wrong or ragged shape or, with ``finite``, a
    non-finite entry; each message names ``name``.
    """
    return _core.as_array(name, value, tuple(shape), finite)


def as_float(name: str, value: Any) -> float:
    """Convert ``value`` to a float: a real number (not ``bool``), or a 0-d array of one.

    A type conversion only; the value's range is the C++ ``validate``'s business.
    """
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r}")
    return float(value)


def as_int(name: str, value: Any) -> int:
    """Convert ``value`` to an int: a Python or numpy integer (not ``bool``)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    return int(value)


def validated(core_type: Any, name: str, fields: dict[str, Any]) -> Any:
    """A default-constructed ``core_type`` with ``fields`` set, checked by its C++ ``validate``.

    The one construction idiom of every configuration struct: the C++ ``validate(name)`` raises
    ``ValueError`` naming the field (``name.field[i]``) and the value.
    """
    core = core_type()
    for key, value in fields.items():
        setattr(core, key, value)
    core.validate(name)
    return core


def vector_length(name: str, value: ArrayLike) -> int:
    """Length of a 1-D numeric sequence, with a clear error when it is not one."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a 1-D numeric array, got {value!r}")
    raw = np.asarray(value)
    if raw.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, got shape {raw.shape}: {_describe(value)}")
    return int(raw.shape[0])
