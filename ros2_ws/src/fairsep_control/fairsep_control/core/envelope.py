"""The airframe envelope a robust design is made for: linearisations read from a vertex file.

Plain data, numpy only. The file (``format: fairsep-envelope/1``) is written by
``python -m fairsep_montecarlo.envelope`` from a campaign's dispersion box (the nonlinear model
and the dispersions live above this package) and shipped as package data,
``fairsep_control/data/envelopes/<name>.yaml``. Per configuration it holds the short-period
(A, B) at every corner of the box, each at its own trim, with the parameter values, and (A, B)
at seeded interior points; plus the actuator lag range and the control period (loop margins).

Integral action (docs/synthesis.md, "Envelope-robust design"): :meth:`Envelope.augmented`
appends the state ``alpha_integral`` = int (alpha - alpha0) dt, so A gains the row [0, 1, 0] and
B a zero: x_a = [omega_z, alpha, alpha_integral].
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import Any, Final

import numpy as np
import numpy.typing as npt

from fairsep_common.yaml_files import parse_yaml, read_text
from fairsep_control.core.errors import SynthesisError

__all__ = [
    "ENVELOPE_FORMAT",
    "INTEGRAL_STATE",
    "Envelope",
    "ModeEnvelope",
    "augment",
    "load_envelope",
]

FloatArray = npt.NDArray[np.float64]

ENVELOPE_FORMAT: Final = "fairsep-envelope/1"
#: Name of the integrator state appended by :func:`augment` (rad s).
INTEGRAL_STATE: Final = "alpha_integral"


@dataclass(frozen=True)
class ModeEnvelope:
    """One configuration's linearisations.

    Attributes:
        name: configuration (mode) name.
        parameters: the box parameters its points vary, in the order of ``vertex_values``.
        vertex_values: k x p parameter values of the k box corners (SI).
        vertex_a: k x n x n; vertex_b: k x n x m.
        interior_values: s x p; interior_a: s x n x n; interior_b: s x n x m.
        nominal_a: n x n; nominal_b: n x m (undispersed vehicle at the scenario's trim).
    """

    name: str
    parameters: tuple[str, ...]
    vertex_values: FloatArray
    vertex_a: FloatArray
    vertex_b: FloatArray
    interior_values: FloatArray
    interior_a: FloatArray
    interior_b: FloatArray
    nominal_a: FloatArray
    nominal_b: FloatArray


@dataclass(frozen=True)
class Envelope:
    """A vertex file (module docstring).

    Attributes:
        name: the envelope's name.
        source: what the box came from (e.g. ``campaign example``).
        state_order: state names of A (``omega_z``, ``alpha``).
        modes: the configurations, in the vehicle's (= plant's) mode order.
        box: parameter -> (low, high) [SI].
        actuator_time_constant_s: (min, max) elevator lag [s].
        control_period_s: sample-and-hold period [s] (the period of the law's integrator).
        origin: the file or package resource read.
        sha256: SHA-256 of the file's bytes (hex; "" when not read from a file).
    """

    name: str
    source: str
    state_order: tuple[str, ...]
    modes: tuple[ModeEnvelope, ...]
    box: dict[str, tuple[float, float]]
    actuator_time_constant_s: tuple[float, float]
    control_period_s: float
    origin: str
    sha256: str = ""

    @property
    def mode_names(self) -> tuple[str, ...]:
        """Configuration names in mode order."""
        return tuple(mode.name for mode in self.modes)

    @property
    def n_states(self) -> int:
        """States of the stored (A, B)."""
        return len(self.state_order)


def augment(A: FloatArray, B: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Append the integral of alpha: A_a = [[A, 0], [0 1 0]], B_a = [[B], [0]] (stacks too).

    Works on one (A, B) or on stacks k x n x n, k x n x m; alpha is state 2 ([omega_z, alpha]).
    """
    A = np.asarray(A, dtype=np.float64)
    B = np.asarray(B, dtype=np.float64)
    n = A.shape[-1]
    A_a = np.zeros((*A.shape[:-2], n + 1, n + 1))
    A_a[..., :n, :n] = A
    A_a[..., n, 1] = 1.0
    B_a = np.zeros((*B.shape[:-2], n + 1, B.shape[-1]))
    B_a[..., :n, :] = B
    return A_a, B_a


def _array(value: Any, shape: tuple[int, ...], where: str) -> FloatArray:
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise SynthesisError(f"{where}: not a list of numbers ({error})") from None
    if array.size != int(np.prod(shape)) or not np.all(np.isfinite(array)):
        raise SynthesisError(f"{where}: expected {int(np.prod(shape))} finite numbers {shape}")
    return array.reshape(shape)


def _get(mapping: Any, key: str, where: str) -> Any:
    if not isinstance(mapping, dict) or key not in mapping:
        raise SynthesisError(f"{where}: missing key {key!r}")
    return mapping[key]


def _mode(name: str, data: Any, n: int, m: int, where: str) -> ModeEnvelope:
    here = f"{where} configurations.{name}"
    parameters = tuple(str(p) for p in _get(data, "parameters", here))
    vertices = _get(data, "vertices", here)
    if not isinstance(vertices, list) or not vertices:
        raise SynthesisError(f"{here}: vertices must be a non-empty list")
    p = len(parameters)
    values = np.array(
        [
            [
                float(_get(_get(v, "values", here), key, f"{here} vertex values"))
                for key in parameters
            ]
            for v in vertices
        ],
        dtype=np.float64,
    ).reshape(len(vertices), p)
    vertex_a = np.stack([_array(_get(v, "A", here), (n, n), f"{here} vertex A") for v in vertices])
    vertex_b = np.stack([_array(_get(v, "B", here), (n, m), f"{here} vertex B") for v in vertices])
    interior = _get(data, "interior", here)
    rows_A = _get(interior, "A", f"{here} interior")
    count = len(rows_A)
    interior_a = _array(rows_A, (count, n, n), f"{here} interior A")
    interior_b = _array(
        _get(interior, "B", f"{here} interior"), (count, n, m), f"{here} interior B"
    )
    interior_values = _array(
        _get(interior, "values", f"{here} interior"), (count, p), f"{here} interior values"
    )
    nominal = _get(data, "nominal", here)
    return ModeEnvelope(
        name=name,
        parameters=parameters,
        vertex_values=values,
        vertex_a=vertex_a,
        vertex_b=vertex_b,
        interior_values=interior_values,
        interior_a=interior_a,
        interior_b=interior_b,
        nominal_a=_array(_get(nominal, "A", here), (n, n), f"{here} nominal A"),
        nominal_b=_array(_get(nominal, "B", here), (n, m), f"{here} nominal B"),
    )


def envelope_from_mapping(data: Any, origin: str) -> Envelope:
    """The envelope of a parsed vertex file.

    Raises:
        SynthesisError: wrong format or malformed entries (naming the key).
    """
    if not isinstance(data, dict) or data.get("format") != ENVELOPE_FORMAT:
        raise SynthesisError(f"{origin}: not an envelope file (format {ENVELOPE_FORMAT})")
    try:
        state_order = tuple(str(s) for s in _get(data, "state_order", origin))
        n = len(state_order)
        m = len(_get(data, "input_order", origin))
        names = [str(name) for name in _get(data, "mode_names", origin)]
        configurations = _get(data, "configurations", origin)
        modes = tuple(
            _mode(name, _get(configurations, name, f"{origin} configurations"), n, m, origin)
            for name in names
        )
        lag = [float(v) for v in _get(data, "actuator_time_constant_s", origin)]
        if len(lag) != 2 or not 0.0 < lag[0] <= lag[1]:
            raise SynthesisError(f"{origin}: actuator_time_constant_s must be [min, max] > 0")
        period = float(_get(data, "control_period_s", origin))
        if not period > 0.0:
            raise SynthesisError(f"{origin}: control_period_s must be > 0")
        box = {str(k): (float(v[0]), float(v[1])) for k, v in _get(data, "box", origin).items()}
        return Envelope(
            name=str(_get(data, "name", origin)),
            source=str(data.get("source", "")),
            state_order=state_order,
            modes=modes,
            box=box,
            actuator_time_constant_s=(lag[0], lag[1]),
            control_period_s=period,
            origin=origin,
        )
    except (TypeError, ValueError, AttributeError, IndexError) as error:
        raise SynthesisError(f"{origin}: malformed envelope ({error})") from None


def load_envelope(spec: str) -> Envelope:
    """A shipped envelope (``data/envelopes/<spec>.yaml``) or an envelope file.

    Raises:
        SynthesisError: unknown name, unreadable or malformed file.
    """
    path = Path(spec)
    if path.is_file():
        text, origin = read_text(path, "envelope YAML", SynthesisError), str(path)
    else:
        resource = resources.files("fairsep_control").joinpath("data", "envelopes", f"{spec}.yaml")
        if not resource.is_file():
            raise SynthesisError(
                f"envelope {spec!r} is neither a shipped envelope nor a readable file"
            )
        text, origin = resource.read_bytes().decode("utf-8"), f"envelope {spec}"
    envelope = envelope_from_mapping(parse_yaml(text, origin, SynthesisError), origin)
    # the file's bytes: read_text decodes them unchanged (no newline translation)
    return replace(envelope, sha256=hashlib.sha256(text.encode("utf-8")).hexdigest())
