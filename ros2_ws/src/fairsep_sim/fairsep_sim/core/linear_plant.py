"""Linear switched plant of the paper, with norm-bounded uncertainty and a disturbance input.

Implements, for mode j (1 = with fairing, 2 = without),

    x_dot = (A_j + D_j F(t) E_j) x + B_j u + w(t)        (paper eqs. 10-13 and section 2.4)

with x = [omega_z (rad/s), alpha (rad)], u = delta_e (rad), F(t) a p x q matrix with
||F||_2 <= 1 and w(t) an additive disturbance already expressed as a state-derivative increment
(see ``fairsep_sim.core.simulation`` for how the separation loads map into w).

The matrices are read from the presets of the fairsep_common package (one source of truth,
``fairsep_common/data/plants/<name>.yaml``) with importlib.resources; no fairsep_common code is
imported.
"""

from __future__ import annotations

import importlib.resources
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import yaml

from fairsep_sim.core.errors import FairsepSimError

__all__ = [
    "PLANT_PRESET_PACKAGE",
    "LinearMode",
    "LinearSwitchedPlant",
    "PlantError",
    "batch_derivative",
    "load_linear_plant",
]

FloatArray = npt.NDArray[np.float64]

PLANT_PRESET_PACKAGE = "fairsep_common"
"""Package whose ``data/plants/*.yaml`` holds the plant presets (``paper-3.1``, ``paper-3.2``)."""

EXPECTED_STATE_ORDER = ("omega_z", "alpha")


class PlantError(FairsepSimError):
    """A linear plant file or preset is missing, malformed or inconsistent."""


@dataclass(frozen=True)
class LinearMode:
    """One subsystem j of the switched plant (paper eqs. 12-13).

    Attributes:
        name: mode name, e.g. ``with_fairing``.
        A: n x n state matrix.
        B: n x m input matrix.
        D: n x p uncertainty input matrix, or None (no uncertainty).
        E: q x n uncertainty output matrix, or None.
    """

    name: str
    A: FloatArray
    B: FloatArray
    D: FloatArray | None = None
    E: FloatArray | None = None

    def uncertainty_shape(self) -> tuple[int, int]:
        """Shape (p, q) of F in Delta A = D F E; (0, 0) without uncertainty."""
        if self.D is None or self.E is None:
            return (0, 0)
        return (int(self.D.shape[1]), int(self.E.shape[0]))

    def state_matrix(self, factor: FloatArray | None) -> FloatArray:
        """A_j + D_j F E_j for the uncertainty factor F (None or empty = nominal)."""
        if factor is None or factor.size == 0 or self.D is None or self.E is None:
            return self.A.copy()
        return self.A + self.D @ factor @ self.E


@dataclass(frozen=True)
class LinearSwitchedPlant:
    """The switched plant: an ordered tuple of modes sharing state and input spaces."""

    name: str
    source: str
    state_order: tuple[str, ...]
    modes: tuple[LinearMode, ...]
    uncertainty_shape: tuple[int, int] = field(default=(0, 0))

    @property
    def n_states(self) -> int:
        """Number of states n."""
        return len(self.state_order)

    @property
    def n_inputs(self) -> int:
        """Number of inputs m."""
        return int(self.modes[0].B.shape[1])

    def mode(self, mode_index: int) -> LinearMode:
        """Mode by 1-based index j (1 = with fairing, 2 = without).

        Raises:
            PlantError: when the index is out of range.
        """
        if not 1 <= mode_index <= len(self.modes):
            raise PlantError(
                f"plant {self.name!r}: mode index {mode_index} out of range 1..{len(self.modes)}"
            )
        return self.modes[mode_index - 1]

    def derivative(
        self,
        mode_index: int,
        x: FloatArray,
        u: FloatArray,
        factor: FloatArray | None = None,
        disturbance: FloatArray | None = None,
    ) -> FloatArray:
        """x_dot = (A_j + D_j F E_j) x + B_j u + w for one state vector.

        Args:
            mode_index: 1-based mode j.
            x: state (n,) [omega_z rad/s, alpha rad].
            u: input (m,) [delta_e rad].
            factor: F (p, q) or None.
            disturbance: additive state-derivative increment w (n,) or None.

        Returns:
            The state derivative (n,).
        """
        mode = self.mode(mode_index)
        x_dot: FloatArray = mode.state_matrix(factor) @ x + mode.B @ u
        if disturbance is not None:
            x_dot = x_dot + disturbance
        return x_dot


def batch_derivative(
    plant: LinearSwitchedPlant,
    mode_index: int,
    x: FloatArray,
    u: FloatArray,
    *,
    factor: FloatArray | None = None,
    disturbance: FloatArray | None = None,
) -> FloatArray:
    """Vectorised x_dot for N runs at once (Monte Carlo).

    Args:
        plant: the switched plant.
        mode_index: 1-based mode j, common to all runs.
        x: states (N, n).
        u: inputs (N, m).
        factor: per-run F (N, p, q), or None.
        disturbance: additive increment w, (n,) common or (N, n) per run, or None.

    Returns:
        The derivatives (N, n).
    """
    mode = plant.mode(mode_index)
    x_dot: FloatArray = x @ mode.A.T + u @ mode.B.T
    if factor is not None and factor.size and mode.D is not None and mode.E is not None:
        e_x = x @ mode.E.T  # (N, q)
        f_e_x = np.einsum("kpq,kq->kp", factor, e_x)  # (N, p)
        x_dot = x_dot + f_e_x @ mode.D.T
    if disturbance is not None:
        x_dot = x_dot + disturbance
    return x_dot


def _matrix(raw: Any, key: str, where: str) -> FloatArray:
    try:
        matrix = np.asarray(raw, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise PlantError(f"{where}: {key} is not a numeric matrix: {exc}") from exc
    if matrix.ndim != 2:
        raise PlantError(f"{where}: {key} must be a 2-D matrix, got shape {matrix.shape}")
    if not np.all(np.isfinite(matrix)):
        raise PlantError(f"{where}: {key} has non-finite entries")
    return matrix


def _read_plant_text(spec: str) -> tuple[str, str]:
    """Return (yaml text, description of where it came from) for a preset name or path."""
    path = Path(spec)
    if spec.endswith((".yaml", ".yml")) or path.exists():
        try:
            return path.read_text(encoding="utf-8"), str(path)
        except OSError as exc:
            raise PlantError(f"cannot read plant file {spec!r}: {exc}") from exc
    try:
        resource = importlib.resources.files(PLANT_PRESET_PACKAGE) / "data" / "plants"
        entry = resource / f"{spec}.yaml"
        if not entry.is_file():
            names = sorted(
                p.name.removesuffix(".yaml") for p in resource.iterdir() if p.name.endswith(".yaml")
            )
            raise PlantError(f"unknown plant preset {spec!r}; presets: {', '.join(names)}")
        return entry.read_text(encoding="utf-8"), f"{PLANT_PRESET_PACKAGE}:data/plants/{spec}.yaml"
    except ModuleNotFoundError as exc:
        raise PlantError(
            f"plant preset {spec!r} needs package {PLANT_PRESET_PACKAGE!r} on the path: {exc}"
        ) from exc


def load_linear_plant(spec: str) -> LinearSwitchedPlant:
    """Load a preset (``paper-3.1``, ``paper-3.2``) or a plant YAML path.

    Raises:
        PlantError: when the file is missing or the matrices are inconsistent.
    """
    text, where = _read_plant_text(spec)
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise PlantError(f"{where}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict) or "modes" not in data:
        raise PlantError(f"{where}: expected a mapping with a 'modes' list")
    state_order = tuple(str(s) for s in data.get("state_order", EXPECTED_STATE_ORDER))
    if state_order != EXPECTED_STATE_ORDER:
        raise PlantError(
            f"{where}: state_order must be {list(EXPECTED_STATE_ORDER)}, got {list(state_order)}"
        )
    modes: list[LinearMode] = []
    n = len(state_order)
    for index, raw in enumerate(data["modes"], start=1):
        name = str(raw.get("name", f"mode_{index}"))
        label = f"modes[{index - 1}] ({name})"
        A = _matrix(raw.get("A"), f"{label}.A", where)
        B = _matrix(raw.get("B"), f"{label}.B", where)
        if A.shape != (n, n) or B.shape[0] != n:
            raise PlantError(f"{where}: {label}: A must be {n}x{n} and B {n}xm")
        D = _matrix(raw["D"], f"{label}.D", where) if raw.get("D") is not None else None
        E = _matrix(raw["E"], f"{label}.E", where) if raw.get("E") is not None else None
        if (D is None) != (E is None):
            raise PlantError(f"{where}: {label}: D and E must be given together")
        if D is not None and E is not None and (D.shape[0] != n or E.shape[1] != n):
            raise PlantError(f"{where}: {label}: D must be {n}xp and E qx{n}")
        modes.append(LinearMode(name=name, A=A, B=B, D=D, E=E))
    if not modes:
        raise PlantError(f"{where}: no modes")
    if len({m.B.shape[1] for m in modes}) != 1:
        raise PlantError(f"{where}: all modes must have the same number of inputs")
    shapes = {m.uncertainty_shape() for m in modes} - {(0, 0)}
    if len(shapes) > 1:
        raise PlantError(f"{where}: modes disagree on the uncertainty shape: {sorted(shapes)}")
    return LinearSwitchedPlant(
        name=str(data.get("name", spec)),
        source=str(data.get("source", where)),
        state_order=state_order,
        modes=tuple(modes),
        uncertainty_shape=shapes.pop() if shapes else (0, 0),
    )
