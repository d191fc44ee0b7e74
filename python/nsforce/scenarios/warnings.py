"""The warnings a scenario gives when it is built (planar and spatial)."""

from __future__ import annotations


class StiffContactWarning(UserWarning):
    """A contact is stiffer than the RK4 step can integrate accurately."""


__all__ = ["StiffContactWarning"]
