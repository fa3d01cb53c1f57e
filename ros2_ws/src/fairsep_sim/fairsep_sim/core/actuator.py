"""Elevator actuator: first-order lag with position and rate limits (our assumption).

The paper gives no actuator model. We use

    delta_dot = sat_rate((sat_pos(delta_c) - delta) / tau)

with time constant tau, position limit |delta| <= delta_max and rate limit |delta_dot| <=
rate_max. The defaults (20 ms, 20 deg, 300 deg/s) live in ``data/actuators/default.yaml``.
The commanded position is clipped first, so the lag never drives the output past the limit; the
plant's RK4 step additionally clamps the output after each substep
(:mod:`fairsep_sim.core.compiled_plant` compiles these same rules).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["ElevatorActuator"]


@dataclass(frozen=True)
class ElevatorActuator:
    """First-order elevator actuator with position and rate limits.

    Attributes:
        time_constant_s: lag time constant tau (s), > 0.
        position_limit_rad: |delta_e| limit (rad), > 0.
        rate_limit_rad_s: |delta_e_dot| limit (rad/s), > 0.
    """

    time_constant_s: float
    position_limit_rad: float
    rate_limit_rad_s: float

    def clip_position(self, delta_rad: float) -> float:
        """Clip a deflection (or command) to the position limit."""
        limit = self.position_limit_rad
        return -limit if delta_rad < -limit else min(delta_rad, limit)

    def rate(self, delta_rad: float, command_rad: float) -> float:
        """delta_e_dot (rad/s) for output delta_rad under command command_rad."""
        rate = (self.clip_position(command_rad) - delta_rad) / self.time_constant_s
        limit = self.rate_limit_rad_s
        return -limit if rate < -limit else min(rate, limit)
