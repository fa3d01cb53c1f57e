"""Fairing-separation sequence and its disturbance histories (paper section 2.1).

Timeline (offsets from the bolt time t0, our defaults from the paper's CFD narrative):
    t0 bolt fires, fairing disconnects; t1 forward-push motor ignites; t2 ~0.12 s fairing mostly
    pulled out (CLEAR_OF_BODY); t3 ~0.22 s axial gap = body length (SAFE_DISTANCE); t4 lateral
    push done.

Disturbance (all our assumption of shape, calibrated in magnitude; see docs/physics.md):
    * coefficient increments Delta C_L, C_D, C_Y, C_mz as piecewise-linear histories over the
      CFD's twelve 20 ms stages (knots at 0, 20, ..., 240 ms after t0), each a normalised shape
      times a peak magnitude: C_L, C_D, C_Y spike between 40 and 70 ms; C_mz starts positive and
      then drops sharply negative until the fairing is clear;
    * a short explosive-bolt pitching-torque pulse (half sine) starting at t0.
The vehicle configuration (mass, inertia, CG, aero set) changes when the sequence reaches the
scenario's switch phase (CLEAR_OF_BODY for the nonlinear model, BOLT_FIRED for the paper's linear
runs, which switch at t = 20 s).
"""

from __future__ import annotations

import bisect
import functools
import math
from dataclasses import dataclass

from fairsep_common.phases import (
    CONFIGURATION_WITH_FAIRING,
    CONFIGURATION_WITHOUT_FAIRING,
    SeparationPhase,
)

__all__ = [
    "AeroIncrementValues",
    "DisturbanceProfile",
    "IncrementHistory",
    "SeparationSequence",
    "SeparationTimeline",
]

TIME_TOLERANCE_S = 1e-9
"""Events scheduled within this of a substep boundary happen at that boundary."""


@dataclass(frozen=True)
class SeparationTimeline:
    """Phase start offsets from t0 (s) and the fairing's relative kinematics.

    Attributes:
        forward_push_s: t1 - t0, forward-push ignition.
        clear_of_body_s: t2 - t0, fairing mostly pulled out (paper: ~0.12 s).
        safe_distance_s: t3 - t0, axial gap = body length (paper: ~0.22 s).
        lateral_push_done_s: t4 - t0, lateral push complete.
        forward_acceleration_m_s2: constant relative acceleration along body x from t1.
        lateral_acceleration_m_s2: constant relative acceleration along body y from t3.
    """

    forward_push_s: float
    clear_of_body_s: float
    safe_distance_s: float
    lateral_push_done_s: float
    forward_acceleration_m_s2: float
    lateral_acceleration_m_s2: float

    def offsets_s(self) -> tuple[float, ...]:
        """Offsets from t0 of phases BOLT_FIRED..LATERAL_PUSH_DONE (strictly increasing)."""
        return (
            0.0,
            self.forward_push_s,
            self.clear_of_body_s,
            self.safe_distance_s,
            self.lateral_push_done_s,
        )

    def relative_position_m(self, time_since_bolt_s: float) -> tuple[float, float]:
        """Fairing position relative to its stowed place (body x forward, body y up), m."""
        tau_x = time_since_bolt_s - self.forward_push_s
        x = 0.5 * self.forward_acceleration_m_s2 * tau_x * tau_x if tau_x > 0.0 else 0.0
        tau_y = min(time_since_bolt_s, self.lateral_push_done_s) - self.safe_distance_s
        y = 0.5 * self.lateral_acceleration_m_s2 * tau_y * tau_y if tau_y > 0.0 else 0.0
        if time_since_bolt_s > self.lateral_push_done_s:
            # Coast at the speed reached at t4.
            speed = self.lateral_acceleration_m_s2 * (
                self.lateral_push_done_s - self.safe_distance_s
            )
            y += speed * (time_since_bolt_s - self.lateral_push_done_s)
        return x, y


@dataclass(frozen=True)
class IncrementHistory:
    """Piecewise-linear history: peak magnitude times a normalised shape at knot offsets.

    Zero before the first knot and after the last. ``shape`` is normalised so that its largest
    absolute value is 1; ``peak`` carries the sign convention of the coefficient.
    """

    knot_offsets_s: tuple[float, ...]
    shape: tuple[float, ...]
    peak: float

    def value(self, time_since_bolt_s: float) -> float:
        """Increment at time_since_bolt_s."""
        knots = self.knot_offsets_s
        if time_since_bolt_s < knots[0] or time_since_bolt_s > knots[-1]:
            return 0.0
        i = min(bisect.bisect_right(knots, time_since_bolt_s) - 1, len(knots) - 2)
        t_a, t_b = knots[i], knots[i + 1]
        s_a, s_b = self.shape[i], self.shape[i + 1]
        return self.peak * (s_a + (s_b - s_a) * (time_since_bolt_s - t_a) / (t_b - t_a))


@dataclass(frozen=True)
class AeroIncrementValues:
    """Coefficient increments and moments at one instant (dimensionless, N m)."""

    delta_c_l: float
    delta_c_d: float
    delta_c_y: float
    delta_c_mz: float
    bolt_torque_nm: float


@dataclass(frozen=True)
class DisturbanceProfile:
    """The separation disturbance: four increment histories and the bolt torque pulse."""

    c_l: IncrementHistory
    c_d: IncrementHistory
    c_y: IncrementHistory
    c_mz: IncrementHistory
    bolt_torque_peak_nm: float
    bolt_pulse_duration_s: float

    def bolt_torque_nm(self, time_since_bolt_s: float) -> float:
        """Half-sine bolt torque pulse on [0, bolt_pulse_duration_s] after t0 (N m)."""
        if not 0.0 < time_since_bolt_s < self.bolt_pulse_duration_s:
            return 0.0
        return self.bolt_torque_peak_nm * math.sin(
            math.pi * time_since_bolt_s / self.bolt_pulse_duration_s
        )

    def values(self, time_since_bolt_s: float) -> AeroIncrementValues:
        """All increments at time_since_bolt_s (zero before t0)."""
        return AeroIncrementValues(
            delta_c_l=self.c_l.value(time_since_bolt_s),
            delta_c_d=self.c_d.value(time_since_bolt_s),
            delta_c_y=self.c_y.value(time_since_bolt_s),
            delta_c_mz=self.c_mz.value(time_since_bolt_s),
            bolt_torque_nm=self.bolt_torque_nm(time_since_bolt_s),
        )

    def scaled(self, factor: float) -> DisturbanceProfile:
        """The same shapes with every magnitude multiplied by factor (used by calibration)."""

        def scale(history: IncrementHistory) -> IncrementHistory:
            return IncrementHistory(history.knot_offsets_s, history.shape, history.peak * factor)

        return DisturbanceProfile(
            c_l=scale(self.c_l),
            c_d=scale(self.c_d),
            c_y=scale(self.c_y),
            c_mz=scale(self.c_mz),
            bolt_torque_peak_nm=self.bolt_torque_peak_nm * factor,
            bolt_pulse_duration_s=self.bolt_pulse_duration_s,
        )

    @property
    def end_offset_s(self) -> float:
        """Offset from t0 after which every increment is zero."""
        return max(
            self.bolt_pulse_duration_s,
            *(h.knot_offsets_s[-1] for h in (self.c_l, self.c_d, self.c_y, self.c_mz)),
        )


@dataclass(frozen=True)
class SeparationSequence:
    """The sequence placed on the absolute time axis: t0, phases, configuration switch.

    Attributes:
        bolt_time_s: t0 (s), the simulator's ``separation_time_s``.
        timeline: phase offsets and fairing kinematics.
        disturbance: disturbance histories, or None for no separation loads.
        switch_phase: phase at which the configuration changes 1 -> 2.
    """

    bolt_time_s: float
    timeline: SeparationTimeline
    disturbance: DisturbanceProfile | None
    switch_phase: SeparationPhase

    def phase_start_times_s(self) -> tuple[float, ...]:
        """Absolute start times of phases BOLT_FIRED..LATERAL_PUSH_DONE."""
        return self._phase_start_times_s

    @functools.cached_property
    def _phase_start_times_s(self) -> tuple[float, ...]:
        return tuple(self.bolt_time_s + offset for offset in self.timeline.offsets_s())

    @functools.cached_property
    def switch_time_s(self) -> float:
        """Absolute time of the configuration change."""
        if self.switch_phase == SeparationPhase.ARMED:
            return -math.inf
        return self.phase_start_times_s()[int(self.switch_phase) - 1]

    def phase_at(self, t_s: float) -> SeparationPhase:
        """Phase in force at t_s (a phase starts at its scheduled time, inclusive)."""
        starts = self.phase_start_times_s()
        count = bisect.bisect_right(starts, t_s + TIME_TOLERANCE_S)
        return SeparationPhase(count)

    def configuration_at(self, t_s: float) -> int:
        """1 (with fairing) before the switch time, 2 (without) from it on."""
        if t_s + TIME_TOLERANCE_S >= self.switch_time_s:
            return CONFIGURATION_WITHOUT_FAIRING
        return CONFIGURATION_WITH_FAIRING

    def increments(self, t_s: float) -> AeroIncrementValues:
        """Disturbance at absolute time t_s."""
        if self.disturbance is None:
            return AeroIncrementValues(0.0, 0.0, 0.0, 0.0, 0.0)
        return self.disturbance.values(t_s - self.bolt_time_s)

    def phase_changes_between(
        self, t_from_s: float, t_to_s: float
    ) -> tuple[tuple[SeparationPhase, float], ...]:
        """Phases whose start time lies in (t_from_s, t_to_s], with their start times."""
        changes: list[tuple[SeparationPhase, float]] = []
        for index, start in enumerate(self.phase_start_times_s(), start=1):
            if t_from_s + TIME_TOLERANCE_S < start <= t_to_s + TIME_TOLERANCE_S:
                changes.append((SeparationPhase(index), start))
        return tuple(changes)
