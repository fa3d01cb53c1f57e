"""Exception types of the fairsep_control core.

Every error the core raises on bad input or an impossible request derives from
:class:`FairsepControlError`, so a CLI or a node can catch one type and print the message (which
names the offending input) without a traceback.
"""

from __future__ import annotations

__all__ = ["FairsepControlError", "GainFileError", "PlantError", "SynthesisError"]


class FairsepControlError(Exception):
    """Base class of every error raised by fairsep_control on bad input."""


class PlantError(FairsepControlError):
    """A plant file or preset that is malformed, non-finite or not stabilisable."""


class SynthesisError(FairsepControlError):
    """A synthesis request that cannot be posed (bad theorem/region/objective combination)."""


class GainFileError(FairsepControlError):
    """A gains YAML file that is malformed or whose content hash does not match."""
