"""Switched linear plants x_dot = (A_j + D_j F_j E_j) x + B_j u, j = 1..N (paper eqs. 13, 23).

A plant is a named list of modes. The paper's two plants (sections 3.1 and 3.2) are package data
(``fairsep_common/data/plants/paper-3.{1,2}.yaml``) read with :mod:`importlib.resources`; user
plants are YAML files of the same form::

    name: my-plant                      # optional, defaults to the file stem
    state_order: [omega_z, alpha]       # optional, defaults to x1..xn
    input_order: [delta_e]              # optional, defaults to u1..um
    modes:
      - name: with_fairing
        A: [[...], [...]]               # n x n
        B: [[...], [...]]               # n x m
        D: [[...], [...]]               # optional, n x p   (Delta A = D F E, F^T F <= I)
        E: [[...]]                      # optional, q x n   (F is p x q)

Every mode is validated: shapes, finiteness and stabilisability (PBH test on every eigenvalue of
A_j with non-negative real part); a plant that no state feedback can stabilise is refused with a
message that names the mode.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import yaml

from fairsep_common.errors import PlantError
from fairsep_common.yaml_files import read_yaml

__all__ = [
    "NOMINAL_SUFFIX",
    "PRESETS",
    "Mode",
    "SwitchedPlant",
    "is_stabilisable",
    "load_plant",
    "plant_from_mapping",
]

FloatArray = npt.NDArray[np.float64]

#: ``<spec>-nominal`` loads ``<spec>`` without its uncertainty (see SwitchedPlant.nominal).
NOMINAL_SUFFIX = "-nominal"

#: Plant presets shipped as package data: name -> file in fairsep_common/data/plants.
PRESETS: dict[str, str] = {"paper-3.1": "paper-3.1.yaml", "paper-3.2": "paper-3.2.yaml"}

# Mode and state names become ROS parameter names (gain_set.K.<mode>): keep them identifiers.
_NAME_PATTERN = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


@dataclass(frozen=True)
class Mode:
    """One subsystem j of the switched plant.

    Attributes:
        name: mode name (an identifier, used as a ROS parameter name).
        A: state matrix A_j, n x n.
        B: input matrix B_j, n x m.
        D: uncertainty input matrix D_j, n x p, or None for a nominal mode.
        E: uncertainty output matrix E_j, q x n, or None for a nominal mode.
    """

    name: str
    A: FloatArray
    B: FloatArray
    D: FloatArray | None = None
    E: FloatArray | None = None

    @property
    def is_uncertain(self) -> bool:
        """True when the mode carries a norm-bounded uncertainty D_j F_j E_j."""
        return self.D is not None and self.E is not None

    @property
    def uncertainty_shape(self) -> tuple[int, int]:
        """Shape (p, q) of F in Delta A_j = D_j F E_j; (0, 0) for a nominal mode."""
        if self.D is None or self.E is None:
            return (0, 0)
        return (int(self.D.shape[1]), int(self.E.shape[0]))

    def state_matrix(self, factor: FloatArray | None) -> FloatArray:
        """A_j + D_j F E_j for the uncertainty factor F (paper eq. 13); A_j for None or empty F.

        Args:
            factor: F, p x q with ||F||_2 <= 1, or None.

        Returns:
            A new n x n array (a copy of A_j when nominal).
        """
        if factor is None or factor.size == 0 or self.D is None or self.E is None:
            return self.A.copy()
        return self.A + self.D @ factor @ self.E


@dataclass(frozen=True)
class SwitchedPlant:
    """A validated switched linear plant (construct with :func:`load_plant`)."""

    name: str
    modes: tuple[Mode, ...]
    state_order: tuple[str, ...]
    input_order: tuple[str, ...]
    source: str = ""

    @property
    def n_states(self) -> int:
        """Number of states n."""
        return int(self.modes[0].A.shape[0])

    @property
    def n_inputs(self) -> int:
        """Number of inputs m."""
        return int(self.modes[0].B.shape[1])

    @property
    def mode_names(self) -> tuple[str, ...]:
        """Mode names in mode-index order (mode index j = position + 1)."""
        return tuple(mode.name for mode in self.modes)

    @property
    def is_uncertain(self) -> bool:
        """True when every mode carries an uncertainty D_j F_j E_j."""
        return all(mode.is_uncertain for mode in self.modes)

    @property
    def uncertainty_shape(self) -> tuple[int, int]:
        """Shape (p, q) of the F every mode shares; (0, 0) for a nominal plant.

        Raises:
            PlantError: when the modes' F shapes differ (valid for synthesis, where each mode has
                its own F_j, but one common F(t) cannot drive such a plant in simulation).
        """
        shapes = {mode.uncertainty_shape for mode in self.modes} - {(0, 0)}
        if len(shapes) > 1:
            raise PlantError(
                f"plant {self.name!r}: modes disagree on the uncertainty shape: {sorted(shapes)}"
            )
        return shapes.pop() if shapes else (0, 0)

    def mode(self, mode_index: int) -> Mode:
        """Mode by 1-based index j (1 = with fairing, 2 = without for the paper plants).

        Raises:
            PlantError: when the index is out of range.
        """
        if not 1 <= mode_index <= len(self.modes):
            raise PlantError(
                f"plant {self.name!r}: mode index {mode_index} out of range 1..{len(self.modes)}"
            )
        return self.modes[mode_index - 1]

    def nominal(self) -> SwitchedPlant:
        """The same plant without its uncertainty (D_j, E_j dropped), named ``<name>-nominal``."""
        modes = tuple(Mode(mode.name, mode.A, mode.B) for mode in self.modes)
        return SwitchedPlant(
            f"{self.name}-nominal", modes, self.state_order, self.input_order, self.source
        )


def is_stabilisable(A: FloatArray, B: FloatArray, tol: float = 1e-9) -> tuple[bool, complex | None]:
    """PBH test: (A, B) is stabilisable iff rank [A - lambda I, B] = n for every Re(lambda) >= 0.

    Args:
        A: n x n state matrix.
        B: n x m input matrix.
        tol: relative singular-value tolerance of the rank test.

    Returns:
        (True, None) when stabilisable, else (False, lambda) with an uncontrollable eigenvalue.
    """
    n = A.shape[0]
    scale = max(1.0, float(np.linalg.norm(np.hstack([A, B]), 2)))
    for eigenvalue in np.linalg.eigvals(A):
        if eigenvalue.real < 0.0:
            continue
        pbh = np.hstack([A - eigenvalue * np.eye(n), B.astype(complex)])
        singular_values = np.linalg.svd(pbh, compute_uv=False)
        if singular_values[n - 1] <= tol * scale:
            return False, complex(eigenvalue)
    return True, None


def _matrix(value: Any, where: str) -> FloatArray:
    """Convert a nested list to a finite 2-D float array, or raise PlantError naming `where`."""
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError, OverflowError) as error:
        raise PlantError(f"{where} is not a numeric matrix: {error}") from error
    if array.ndim != 2 or array.size == 0:
        raise PlantError(f"{where} must be a non-empty list of rows, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise PlantError(f"{where} has non-finite entries (nan or inf)")
    return array


def _names(value: Any, count: int, default_prefix: str, where: str) -> tuple[str, ...]:
    if value is None:
        return tuple(f"{default_prefix}{i + 1}" for i in range(count))
    if not isinstance(value, list) or len(value) != count:
        raise PlantError(f"{where} must be a list of {count} names")
    names = tuple(str(item) for item in value)
    for name in names:
        if not _NAME_PATTERN.match(name):
            raise PlantError(f"{where}: {name!r} is not an identifier ([A-Za-z][A-Za-z0-9_]*)")
    if len(set(names)) != count:
        raise PlantError(f"{where} has duplicate names")
    return names


def plant_from_mapping(data: Any, name: str, source: str = "") -> SwitchedPlant:
    """Build and validate a plant from a parsed YAML mapping (see the module docstring).

    Args:
        data: the parsed YAML document.
        name: plant name used when the document has no ``name``.
        source: where the data came from (for messages).

    Returns:
        The validated plant.

    Raises:
        PlantError: on any malformed, non-finite or non-stabilisable mode.
    """
    origin = source or name
    if not isinstance(data, dict) or "modes" not in data:
        raise PlantError(f"{origin}: expected a mapping with a 'modes' list")
    raw_modes = data["modes"]
    if not isinstance(raw_modes, list) or not raw_modes:
        raise PlantError(f"{origin}: 'modes' must be a non-empty list")
    modes: list[Mode] = []
    n_states: int | None = None
    n_inputs: int | None = None
    for index, raw in enumerate(raw_modes):
        if not isinstance(raw, dict):
            raise PlantError(f"{origin}: mode {index + 1} must be a mapping")
        mode_name = str(raw.get("name", f"mode{index + 1}"))
        where = f"{origin}: mode {mode_name!r}"
        if not _NAME_PATTERN.match(mode_name):
            raise PlantError(f"{where}: the name must be an identifier ([A-Za-z][A-Za-z0-9_]*)")
        for key in ("A", "B"):
            if key not in raw:
                raise PlantError(f"{where} has no {key}")
        A = _matrix(raw["A"], f"{where} A")
        B = _matrix(raw["B"], f"{where} B")
        if A.shape[0] != A.shape[1]:
            raise PlantError(f"{where}: A must be square, got {A.shape[0]}x{A.shape[1]}")
        n_states = A.shape[0] if n_states is None else n_states
        n_inputs = B.shape[1] if n_inputs is None else n_inputs
        if A.shape[0] != n_states:
            raise PlantError(
                f"{where}: A is {A.shape[0]}x{A.shape[0]}, other modes have {n_states}"
            )
        if B.shape != (n_states, n_inputs):
            got = f"{B.shape[0]}x{B.shape[1]}"
            raise PlantError(f"{where}: B must be {n_states}x{n_inputs}, got {got}")
        has_d, has_e = raw.get("D") is not None, raw.get("E") is not None
        if has_d != has_e:
            raise PlantError(f"{where}: give both D and E (Delta A = D F E) or neither")
        D = E = None
        if has_d:
            D = _matrix(raw["D"], f"{where} D")
            E = _matrix(raw["E"], f"{where} E")
            if D.shape[0] != n_states:
                raise PlantError(f"{where}: D must have {n_states} rows, got {D.shape[0]}")
            if E.shape[1] != n_states:
                raise PlantError(f"{where}: E must have {n_states} columns, got {E.shape[1]}")
        stabilisable, eigenvalue = is_stabilisable(A, B)
        if not stabilisable:
            raise PlantError(
                f"{where} cannot be stabilised by state feedback: its eigenvalue "
                f"{eigenvalue:.6g} (Re >= 0) is uncontrollable from B"
            )
        modes.append(Mode(mode_name, A, B, D, E))
    uncertain = [mode.is_uncertain for mode in modes]
    if any(uncertain) and not all(uncertain):
        nominal = ", ".join(repr(m.name) for m in modes if not m.is_uncertain)
        raise PlantError(f"{origin}: D and E are given for some modes but not for {nominal}")
    if len({mode.name for mode in modes}) != len(modes):
        raise PlantError(f"{origin}: mode names must be unique")
    assert n_states is not None and n_inputs is not None
    state_order = _names(data.get("state_order"), n_states, "x", f"{origin}: state_order")
    input_order = _names(data.get("input_order"), n_inputs, "u", f"{origin}: input_order")
    return SwitchedPlant(
        name=str(data.get("name", name)),
        modes=tuple(modes),
        state_order=state_order,
        input_order=input_order,
        source=str(data.get("source", source)),
    )


def load_plant(spec: str) -> SwitchedPlant:
    """Load a preset (``paper-3.1``, ``paper-3.2``) or a plant YAML file.

    Args:
        spec: preset name or path to a YAML file; a ``-nominal`` suffix drops D_j, E_j.

    Returns:
        The validated plant.

    Raises:
        PlantError: unknown preset, unreadable file, malformed or non-stabilisable plant.
    """
    if spec.endswith(NOMINAL_SUFFIX) and spec not in PRESETS and not Path(spec).is_file():
        return load_plant(spec[: -len(NOMINAL_SUFFIX)]).nominal()
    if spec in PRESETS:
        resource = resources.files("fairsep_common").joinpath("data", "plants", PRESETS[spec])
        text = resource.read_text(encoding="utf-8")
        return plant_from_mapping(yaml.safe_load(text), spec, f"preset {spec}")
    path = Path(spec)
    if not path.is_file():
        presets = ", ".join(sorted(PRESETS))
        raise PlantError(f"plant {spec!r} is neither a preset ({presets}) nor a readable file")
    data = read_yaml(path, PlantError, "plant YAML")
    return plant_from_mapping(data, path.stem, str(path))
