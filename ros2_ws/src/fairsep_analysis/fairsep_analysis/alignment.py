"""The recorded streams aligned on the state steps: one state, command and disturbance per step.

States are taken once per step (the first record of a step, of the genuine record:
:mod:`.record_checks`), sorted by step; the command of a state is the one stamped with its
step, and it was flown unless the next state says the simulator flew a held command instead
(VehicleState.flown_command_held); the disturbance in force at a step is the newest one
recorded at or before it (the simulator publishes it on change, plus a keep-alive).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_common.bag.reader import FlightLog

__all__ = [
    "AlignedCommands",
    "AlignedDisturbances",
    "AlignedStates",
    "BoolArray",
    "FloatArray",
    "align_commands",
    "align_disturbances",
    "align_held",
    "align_states",
    "missing_before",
    "saturated_commands",
]


FloatArray = NDArray[np.float64]


BoolArray = NDArray[np.bool_]


@dataclass(frozen=True)
class AlignedStates:
    """The recorded states, each step once (the first record of a step), sorted by step."""

    t: FloatArray
    step: NDArray[np.int64]
    omega: FloatArray
    alpha: FloatArray
    delta_e: FloatArray
    configuration: NDArray[np.int64]
    n_steps: int
    dt: float
    duplicate_states: int
    mach: FloatArray = field(default_factory=lambda: np.zeros(0))
    dynamic_pressure_pa: FloatArray = field(default_factory=lambda: np.zeros(0))


@dataclass(frozen=True)
class AlignedCommands:
    """The ElevatorCommand answering each state (fill values where none was recorded)."""

    has_command: BoolArray
    mode: NDArray[np.int64]
    command: FloatArray
    unsaturated: FloatArray
    hold: BoolArray
    stamp_mismatch: int
    #: The simulator did not fly this command over the step: the next state says it flew a held
    #: one (VehicleState.flown_command_held; all False in bags without it).
    held: BoolArray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    #: Whether the bag's states say which command was flown (VehicleState.flown_command_*).
    flown_recorded: bool = False


@dataclass(frozen=True)
class AlignedDisturbances:
    """The separation loads and the uncertainty norm ||F||_2 at each state (nan if unrecorded)."""

    delta_c_l: FloatArray
    delta_c_d: FloatArray
    delta_c_y: FloatArray
    delta_c_mz: FloatArray
    moment_z: FloatArray
    bolt: FloatArray
    f_norm: FloatArray
    #: The loads' direct state rates g_w = (d omega_z', d alpha') per state (nan: unknown).
    rate_omega: FloatArray = field(default_factory=lambda: np.zeros(0))
    rate_alpha: FloatArray = field(default_factory=lambda: np.zeros(0))
    rates_recorded: bool = False

    def loads_zero(self) -> BoolArray:
        """Where every separation load (coefficient increments, moment, bolt torque) is zero."""
        zero: BoolArray = (
            (self.delta_c_l == 0)
            & (self.delta_c_d == 0)
            & (self.delta_c_y == 0)
            & (self.delta_c_mz == 0)
            & (self.moment_z == 0)
            & (self.bolt == 0)
        )
        return zero


def _align(
    state_step: NDArray[np.int64], steps: NDArray[np.int64]
) -> tuple[NDArray[np.int64], BoolArray]:
    """For each state step: index into ``steps`` of the same step, and whether it exists."""
    if not steps.size:
        return np.zeros(state_step.size, dtype=np.int64), np.zeros(state_step.size, dtype=bool)
    order = np.argsort(steps, kind="stable")
    sorted_steps = steps[order]
    position = np.clip(np.searchsorted(sorted_steps, state_step), 0, steps.size - 1)
    found = sorted_steps[position] == state_step
    return order[position], found


def align_held(
    state_step: NDArray[np.int64], steps: NDArray[np.int64]
) -> tuple[NDArray[np.int64], BoolArray]:
    """For each state step: index of the newest message at or before it, and whether one exists.

    For streams published on change (the AeroDisturbance: when a value changes, plus a low-rate
    keep-alive): the message in force at a step is the last one published up to that step.
    """
    if not steps.size:
        return np.zeros(state_step.size, dtype=np.int64), np.zeros(state_step.size, dtype=bool)
    order = np.argsort(steps, kind="stable")
    sorted_steps = steps[order]
    position = np.searchsorted(sorted_steps, state_step, side="right") - 1
    found = position >= 0
    return order[np.clip(position, 0, None)], found


def _pick(values: NDArray[Any], index: NDArray[np.int64], found: BoolArray, fill: Any) -> Any:
    """values[index] where found, else fill (also when values is empty)."""
    if not values.size or not found.any():
        return np.full(index.size, fill)
    return np.where(found, values[index], fill)


def align_states(log: FlightLog) -> AlignedStates:
    """Step 1: one state per step (first record), sorted; the median control period."""
    steps_unique, first_index = np.unique(log.state_step, return_index=True)
    state_index = first_index  # sorted by step
    t = log.state_t_s[state_index]
    step = log.state_step[state_index]
    n_steps = int(step.size)
    return AlignedStates(
        t=t,
        step=step,
        omega=log.omega_z_rad_s[state_index],
        alpha=log.alpha_rad[state_index],
        delta_e=log.delta_e_rad[state_index],
        configuration=log.configuration[state_index],
        n_steps=n_steps,
        dt=float(np.median(np.diff(t))) if n_steps > 1 else math.nan,
        duplicate_states=int(log.state_step.size - steps_unique.size),
        mach=log.state_mach[state_index] if log.state_mach.size else np.full(n_steps, np.nan),
        dynamic_pressure_pa=(
            log.state_dynamic_pressure_pa[state_index]
            if log.state_dynamic_pressure_pa.size
            else np.full(n_steps, np.nan)
        ),
    )


def align_commands(log: FlightLog, states: AlignedStates) -> AlignedCommands:
    """Step 2: the command of each state's step; stamps that differ from the state's."""
    command_at, has_command = _align(states.step, log.command_step)
    command_t = _pick(log.command_t_s, command_at, has_command, np.nan)
    flown_recorded = log.state_flown_command_held.size == log.state_step.size > 0
    held = np.zeros(states.n_steps, dtype=bool)
    if flown_recorded:  # the state of step k + 1 says whether step k's command was flown
        next_at, has_next = _align(states.step + 1, log.state_step)
        held = has_next & log.state_flown_command_held[next_at]
    return AlignedCommands(
        held=held,
        flown_recorded=flown_recorded,
        has_command=has_command,
        mode=_pick(log.command_mode, command_at, has_command, 0).astype(np.int64),
        command=_pick(log.command_delta_e_rad, command_at, has_command, np.nan),
        unsaturated=_pick(log.command_unsaturated_rad, command_at, has_command, np.nan),
        hold=_pick(log.command_hold, command_at, has_command, False).astype(bool),
        stamp_mismatch=int(np.count_nonzero(has_command & (np.abs(command_t - states.t) > 1e-9))),
    )


def _uncertainty_norms(log: FlightLog) -> FloatArray:
    """||F||_2 of each recorded Disturbance (max |F_ik| when the recorded shape is unusable)."""
    factor = log.uncertainty_factor
    if factor.size and log.uncertainty_rows.size:
        rows = int(np.max(log.uncertainty_rows))
        cols = int(np.max(log.uncertainty_cols))
        if rows * cols == factor.shape[1] and rows * cols:
            norms: FloatArray = np.linalg.norm(factor.reshape(-1, rows, cols), ord=2, axis=(1, 2))
            return norms
        return np.max(np.abs(factor), axis=1) if factor.shape[1] else np.zeros(0)
    return np.zeros(log.disturbance_step.size)


def align_disturbances(log: FlightLog, states: AlignedStates) -> AlignedDisturbances:
    """Step 3: the Disturbance in force at each state's step (nan before the first recorded).

    The simulator publishes the disturbance when it changes (and as a keep-alive), so the one in
    force at a step is the newest recorded at or before it.
    """
    disturbance_at, has_disturbance = align_held(states.step, log.disturbance_step)

    def dist(values: FloatArray) -> FloatArray:
        picked: FloatArray = _pick(values, disturbance_at, has_disturbance, np.nan)
        return picked

    delta_c_l = dist(log.delta_c_l)
    delta_c_d = dist(log.delta_c_d)
    delta_c_y = dist(log.delta_c_y)
    delta_c_mz = dist(log.delta_c_mz)
    moment_z = dist(log.moment_z_nm)
    bolt = dist(log.bolt_torque_nm)
    f_norm_all = _uncertainty_norms(log)
    f_norm = (
        _pick(f_norm_all, disturbance_at, has_disturbance, np.nan)
        if f_norm_all.size
        else np.where(has_disturbance, 0.0, np.nan)
    )
    recorded = log.disturbance_state_rates_recorded
    if recorded:
        rate_omega = dist(log.disturbance_state_rate_omega_z)
        rate_alpha = dist(log.disturbance_state_rate_alpha)
    else:  # an older bag: the loads' rates are unknown (zero where no load acts)
        zero = (delta_c_l == 0) & (delta_c_mz == 0) & (bolt == 0)
        rate_omega = np.where(zero, 0.0, np.nan)
        rate_alpha = rate_omega.copy()
    return AlignedDisturbances(
        delta_c_l,
        delta_c_d,
        delta_c_y,
        delta_c_mz,
        moment_z,
        bolt,
        f_norm,
        rate_omega=rate_omega,
        rate_alpha=rate_alpha,
        rates_recorded=recorded,
    )


def saturated_commands(commands: AlignedCommands, u_limit: float) -> BoolArray:
    """Step 4: commands beyond the elevator limit, or clipped (and not a hold)."""
    has_command = commands.has_command
    saturated: BoolArray = has_command & (np.abs(commands.unsaturated) > u_limit)
    saturated |= has_command & (commands.command != commands.unsaturated) & ~commands.hold
    return saturated


def missing_before(step: NDArray[np.int64]) -> NDArray[np.int64]:
    """States missing from the bag before each recorded state."""
    gap_after: NDArray[np.int64] = np.diff(step, prepend=step[0]) - 1
    gap_after[0] = int(step[0])
    return gap_after
