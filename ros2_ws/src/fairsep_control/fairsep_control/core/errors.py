"""Exception types of the fairsep_control core.

Every error the core raises on bad input or an impossible request derives from
:class:`FairsepControlError` (itself a :class:`fairsep_common.errors.FairsepError`), so a CLI or a
node can catch one type and print the message (which names the offending input) without a
traceback.
"""

from __future__ import annotations

from fairsep_common.errors import FairsepError

__all__ = ["FairsepControlError", "SynthesisError"]


class FairsepControlError(FairsepError):
    """Base class of every error raised by fairsep_control on bad input."""


class SynthesisError(FairsepControlError):
    """A synthesis request that cannot be posed (bad theorem/region/objective combination)."""
