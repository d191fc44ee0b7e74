"""The status bit set reported by every real-time call, built from C++ ``nsforce::Status``.

The names and values come from the extension's one list (``_core.STATUS_FLAGS``), so the two
layers cannot disagree.
"""

from __future__ import annotations

import enum

from nsforce import _core

Status = enum.IntFlag(  # type: ignore[misc]
    "Status",
    [(name.upper(), int(value)) for name, value in _core.STATUS_FLAGS],
    module=__name__,
    qualname="Status",
)
Status.__doc__ = """Bit set of what happened in a real-time call.

``OK`` (0) means nothing to report. The bits combine:
``Status.NEAR_SINGULAR | Status.SATURATED``.
"""

__all__ = ["Status"]
