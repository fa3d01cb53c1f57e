"""The errors of dispersed runs: a case or a dispersion that is invalid, one run that fails."""

from __future__ import annotations

from fairsep_common.errors import FairsepError

__all__ = ["DispersionError", "RunError"]


class DispersionError(FairsepError):
    """A batch case or a dispersion is invalid (unknown parameter, wrong model, bad shape)."""


class RunError(FairsepError):
    """One dispersed run failed (its values are outside the model, the state left the model)."""
