"""Exception types of the fairsep_sim flight-physics core.

Every error the core raises on bad input derives from :class:`FairsepSimError`, so a CLI or a
node can catch one type and print the message (which names the offending input) without a
traceback.
"""

from __future__ import annotations

from fairsep_common.errors import FairsepError

__all__ = ["AtmosphereError", "FairsepSimError", "ModelError", "TrimError", "VehicleError"]


class FairsepSimError(FairsepError):
    """Base class of every error raised by fairsep_sim on bad input or an infeasible request."""


class AtmosphereError(FairsepSimError):
    """An altitude outside an atmosphere model's range, or bad atmosphere parameters."""


class VehicleError(FairsepSimError):
    """Bad or missing vehicle data (mass, inertia, geometry, aerodynamic coefficients)."""


class ModelError(FairsepSimError):
    """A state, configuration or flight condition the longitudinal model cannot evaluate."""


class TrimError(ModelError):
    """No trim point exists (or none was found) inside the model's envelope."""
