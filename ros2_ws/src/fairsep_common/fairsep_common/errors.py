"""Exception types shared by every fairsep package.

Every error a fairsep core raises on bad input or an impossible request derives from
:class:`FairsepError`, so a CLI or a node can catch one type and print the message (which names
the offending input) without a traceback. Each package adds its own subclasses
(``FairsepControlError``, ``FairsepSimError``, ...).
"""

from __future__ import annotations

__all__ = ["DesignError", "FairsepError", "GainFileError", "PlantError"]


class FairsepError(Exception):
    """Base class of every error raised by fairsep on bad input."""


class PlantError(FairsepError):
    """A plant file or preset that is malformed, non-finite or not stabilisable."""


class DesignError(FairsepError):
    """A design (or a part of it, such as a pole region) that is malformed."""


class GainFileError(FairsepError):
    """A gains YAML file that is malformed or whose content hash does not match."""
