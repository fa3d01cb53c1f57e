"""The tolerances of a flight's analysis (:func:`fairsep_analysis.analysis.analyze_flight`)."""

from __future__ import annotations

from dataclasses import dataclass

from fairsep_common.settling import SETTLING_BAND

__all__ = ["AnalysisOptions"]


@dataclass(frozen=True)
class AnalysisOptions:
    """Tolerances of the analysis.

    Attributes:
        settling_band: settling band as a fraction of the peak deviation (0.02 = 2 %).
        decay_rel_tol: relative slack of the decay bound (floating point) [-].
        decay_v_floor: absolute slack of the decay bound; V below it is numerically
            meaningless [-].
        uncertainty_as_disturbance: treat every F(t) != 0 as a disturbance.
        max_listed_violations: violation intervals listed in full (the count is always exact).
    """

    settling_band: float = SETTLING_BAND
    decay_rel_tol: float = 1e-9
    decay_v_floor: float = 1e-20
    uncertainty_as_disturbance: bool = False
    max_listed_violations: int = 1000
