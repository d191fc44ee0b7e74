"""The status bit set reported by every real-time call (same values as C++ ``nsforce::Status``)."""

from __future__ import annotations

import enum


class Status(enum.IntFlag):
    """Bit set of what happened in a real-time call.

    ``OK`` (0) means nothing to report. The bits combine:
    ``Status.NEAR_SINGULAR | Status.SATURATED``.
    """

    OK = 0
    INVALID_INPUT = 1
    NEAR_SINGULAR = 2
    SATURATED = 4
    FACTORIZATION_FAILED = 8
