"""Operating points the law is flown about: fixed per mode, or scheduled in Mach and q.

The supervisor flies u = sat(u0_j + K_j (x - x0_j)) (fairsep_common.supervisor). The operating
point (x0_j, u0_j) of mode j is either

* **fixed** (the paper's operating point, and the linear scenarios' zeros): one x0_j, u0_j per
  mode, whatever the flight condition; or
* **scheduled**: tables of x0_j = [omega_z0, alpha0] and u0_j = delta_e0 on a grid of Mach
  numbers x dynamic pressures, interpolated at the state's ``mach`` and ``dynamic_pressure``
  (fairsep_msgs/VehicleState carries both). The tables are the nonlinear model's own trim points
  (fairsep_sim.core.trim: level unpowered flight, omega_z = 0) computed by
  ``tools/trim_schedule.py`` into ``data/trim_schedules/<name>.yaml``; a test keeps the shipped
  file current with the trim routine.

Interpolation (:func:`interpolate`) is bilinear in (Mach, q) and clamped at the grid's edges: a
flight condition outside the grid flies the nearest edge value (no extrapolation). At a grid
node it returns the node's value to the last bit; a NaN coordinate flies the lowest edge (a
non-finite state is refused by the supervisor's watchdog before the law is used). The formula,
:func:`bracket` and :func:`bilinear`, is written once in scalar floating-point operations; the
batch kernel (fairsep_sim.core.batch_kernel) compiles these two functions with numba, so both
paths interpolate alike::

    v = (1 - s) ((1 - t) v[i, k] + t v[i+1, k]) + s ((1 - t) v[i, k+1] + t v[i+1, k+1])

with t = (M - M_i) / (M_i+1 - M_i), s = (q - q_k) / (q_k+1 - q_k).

Binding (docs/trim-schedule.md). A schedule file carries an ``id``: the content hash of every
value it holds (grids, mode names and order, tables); a file whose id does not match is refused,
naming the file and the field. Whatever operating points a controller flies are attached to its
design (``Design.operating_points``), so the gain set id it publishes covers them.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import yaml

from fairsep_common.errors import FairsepError
from fairsep_common.yaml_files import parse_yaml, read_text

__all__ = [
    "SCHEDULE_PRESETS",
    "OperatingPoints",
    "TrimScheduleError",
    "bilinear",
    "bracket",
    "interpolate",
    "load_trim_schedule",
    "schedule_file_text",
]

FloatArray = npt.NDArray[np.float64]

#: Shipped schedules (``fairsep_common/data/trim_schedules/<name>.yaml``).
SCHEDULE_PRESETS: tuple[str, ...] = ("default",)

#: The top-level key of a schedule file.
FILE_KEY = "trim_schedule"


class TrimScheduleError(FairsepError):
    """Malformed, tampered or mismatched operating points (names the file/parameter and field)."""


def bracket(grid: FloatArray, value: float) -> tuple[int, int, float]:
    """(i, i + 1, t) of ``value`` on a strictly increasing ``grid``, clamped at the edges.

    A grid of 0 or 1 node, a value at or below the first node (or NaN) gives (0, 0, 0); at or
    above the last node (n - 1, n - 1, 0).
    """
    n = grid.shape[0]
    if n <= 1 or not value > grid[0]:
        return 0, 0, 0.0
    if not value < grid[n - 1]:
        return n - 1, n - 1, 0.0
    i = 0
    while i < n - 2 and not value < grid[i + 1]:
        i += 1
    return i, i + 1, (value - grid[i]) / (grid[i + 1] - grid[i])


def interpolate(
    table: FloatArray, mach_grid: FloatArray, q_grid: FloatArray, mach: float, q_pa: float
) -> float:
    """Bilinear, edge-clamped value of ``table`` (n_mach x n_q) at (Mach, q) (module docstring)."""
    return bilinear(table, bracket(mach_grid, mach), bracket(q_grid, q_pa))


def bilinear(
    table: FloatArray, mach_at: tuple[int, int, float], q_at: tuple[int, int, float]
) -> float:
    """``table`` (n_mach x n_q) at the brackets (i0, i1, t) in Mach and (k0, k1, s) in q.

    Plain scalar Python over an indexable table, so numba can compile it (the batch kernel does).
    """
    i0, i1, t = mach_at
    k0, k1, s = q_at
    low = (1.0 - t) * table[i0, k0] + t * table[i1, k0]
    high = (1.0 - t) * table[i0, k1] + t * table[i1, k1]
    return float((1.0 - s) * low + s * high)


_Brackets = tuple[npt.NDArray[np.int64], npt.NDArray[np.int64], FloatArray]


def _brackets(grid: FloatArray, values: FloatArray) -> _Brackets:
    """:func:`bracket` of every value (i, i + 1, t as arrays), with the same edge rules."""
    n = grid.shape[0]
    zero = np.zeros(values.size, dtype=np.int64)
    if n <= 1:
        return zero, zero, np.zeros(values.size)
    below = ~(values > grid[0])  # NaN included
    above = ~below & ~(values < grid[n - 1])
    i = np.clip(np.searchsorted(grid, values, side="right") - 1, 0, n - 2)
    with np.errstate(invalid="ignore"):
        t = (values - grid[i]) / (grid[i + 1] - grid[i])
    inside = ~below & ~above
    i0 = np.where(inside, i, np.where(above, n - 1, 0))
    i1 = np.where(inside, i + 1, np.where(above, n - 1, 0))
    return i0, i1, np.where(inside, t, 0.0)


def _bilinear_each(
    tables: FloatArray, mode_index: npt.NDArray[np.int64], mach_at: _Brackets, q_at: _Brackets
) -> FloatArray:
    """:func:`bilinear` of ``tables[mode]`` (modes x n_mach x n_q) per element, same order."""
    i0, i1, t = mach_at
    k0, k1, s = q_at
    low = (1.0 - t) * tables[mode_index, i0, k0] + t * tables[mode_index, i1, k0]
    high = (1.0 - t) * tables[mode_index, i0, k1] + t * tables[mode_index, i1, k1]
    result: FloatArray = (1.0 - s) * low + s * high
    return result


def _hash(content: Mapping[str, Any]) -> str:
    text = json.dumps(content, sort_keys=True, allow_nan=False, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def _floats(values: Any) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=np.float64).ravel(order="C")]


@dataclass(frozen=True, eq=False)
class OperatingPoints:
    """The operating points of every mode (module docstring), SI units and radians.

    Attributes:
        mode_names: mode j -> name (1-based order); () when the points came by index (fixed
            trims given as parameters) and take the design's names.
        mach_grid: Mach nodes, strictly increasing; empty for fixed operating points.
        dynamic_pressure_grid_pa: q nodes [Pa], strictly increasing; empty when fixed.
        x0: (n_modes, n_mach, n_q, n_states) operating states [rad/s, rad] (n_mach = n_q = 1
            when fixed).
        u0_rad: (n_modes, n_mach, n_q) trim elevator [rad].
        vehicle: the vehicle data the schedule was computed for ('' when fixed).
        definition: how the tables were computed (one line, for humans and the id).
    """

    mode_names: tuple[str, ...]
    mach_grid: FloatArray
    dynamic_pressure_grid_pa: FloatArray
    x0: FloatArray
    u0_rad: FloatArray
    vehicle: str = ""
    definition: str = ""

    def __post_init__(self) -> None:
        x0 = np.asarray(self.x0, dtype=np.float64)
        u0 = np.asarray(self.u0_rad, dtype=np.float64)
        mach = np.asarray(self.mach_grid, dtype=np.float64).reshape(-1)
        q = np.asarray(self.dynamic_pressure_grid_pa, dtype=np.float64).reshape(-1)
        if x0.ndim != 4 or u0.shape != x0.shape[:3]:
            raise TrimScheduleError(
                f"operating points: x0 must be (modes, n_mach, n_q, n_states) and u0 (modes,"
                f" n_mach, n_q), got {x0.shape} and {u0.shape}"
            )
        if (mach.size == 0) != (q.size == 0):
            raise TrimScheduleError("operating points: give both grids (Mach and q) or neither")
        if x0.shape[1:3] != (max(mach.size, 1), max(q.size, 1)):
            raise TrimScheduleError(
                f"operating points: tables are {x0.shape[1]} x {x0.shape[2]} but the grids have"
                f" {mach.size} Mach and {q.size} q nodes"
            )
        for name, grid in (("mach", mach), ("dynamic_pressure_pa", q)):
            if not (np.all(np.isfinite(grid)) and np.all(np.diff(grid) > 0.0)):
                raise TrimScheduleError(
                    f"operating points: grid {name} must be finite and strictly increasing"
                )
        if not (np.all(np.isfinite(x0)) and np.all(np.isfinite(u0))):
            raise TrimScheduleError("operating points: x0 and u0 must be finite")
        if self.mode_names and len(self.mode_names) != x0.shape[0]:
            raise TrimScheduleError(
                f"operating points: {len(self.mode_names)} mode names for {x0.shape[0]} modes"
            )
        for name, array in (("x0", x0), ("u0_rad", u0), ("mach_grid", mach)):
            array.setflags(write=False)
            object.__setattr__(self, name, array)
        q.setflags(write=False)
        object.__setattr__(self, "dynamic_pressure_grid_pa", q)

    # --- construction -------------------------------------------------------------------------
    @classmethod
    def fixed(
        cls,
        x_trim: npt.ArrayLike,
        u_trim_rad: npt.ArrayLike,
        n_modes: int,
        n_states: int = 2,
        mode_names: Sequence[str] = (),
    ) -> OperatingPoints:
        """Fixed operating points: ``x_trim`` n values per mode (or n for all), ``u_trim_rad``
        one per mode (or one for all), broadcast to ``n_modes`` modes.

        Raises:
            TrimScheduleError: wrong sizes or non-finite values.
        """
        x = np.asarray(x_trim, dtype=np.float64).reshape(-1)
        u = np.asarray(u_trim_rad, dtype=np.float64).reshape(-1)
        if x.size not in {n_states, n_states * n_modes} or u.size not in {1, n_modes}:
            raise TrimScheduleError(
                f"fixed operating points: x_trim must hold {n_states} or {n_states * n_modes}"
                f" values and u_trim_rad 1 or {n_modes}, got {x.size} and {u.size}"
            )
        rows = np.broadcast_to(x.reshape(-1, n_states), (n_modes, n_states))
        return cls(
            mode_names=tuple(mode_names),
            mach_grid=np.zeros(0),
            dynamic_pressure_grid_pa=np.zeros(0),
            x0=np.array(rows, dtype=np.float64).reshape(n_modes, 1, 1, n_states),
            u0_rad=np.array(np.broadcast_to(u, (n_modes,)), dtype=np.float64).reshape(
                n_modes, 1, 1
            ),
        )

    @classmethod
    def from_message_fields(
        cls,
        x_trim: Sequence[float],
        u_trim: Sequence[float],
        trim_mach: Sequence[float],
        trim_dynamic_pressure_pa: Sequence[float],
        *,
        n_modes: int,
        n_states: int = 2,
        where: str = "parameters",
    ) -> OperatingPoints:
        """Operating points from flat lists (controller parameters, fairsep_msgs/GainSet).

        Empty grids: fixed (``x_trim`` n per mode or n for all). Else ``x_trim`` holds n values
        per (mode, Mach node, q node) and ``u_trim`` one, mode-major then Mach then q.

        Raises:
            TrimScheduleError: naming ``where`` and the parameter with the wrong size.
        """
        mach = np.asarray(trim_mach, dtype=np.float64).reshape(-1)
        q = np.asarray(trim_dynamic_pressure_pa, dtype=np.float64).reshape(-1)
        try:
            if mach.size == 0 and q.size == 0:
                return cls.fixed(x_trim, u_trim, n_modes, n_states)
            cells = n_modes * max(mach.size, 1) * max(q.size, 1)
            for name, values, size in (("x_trim", x_trim, n_states), ("u_trim_rad", u_trim, 1)):
                if len(values) != cells * size:
                    raise TrimScheduleError(
                        f"parameter {name!r} must hold {cells * size} values ({size} per mode,"
                        f" Mach node and q node), got {len(values)}"
                    )
            shape = (n_modes, max(mach.size, 1), max(q.size, 1))
            return cls(
                mode_names=(),
                mach_grid=mach,
                dynamic_pressure_grid_pa=q,
                x0=np.asarray(x_trim, dtype=np.float64).reshape(*shape, n_states),
                u0_rad=np.asarray(u_trim, dtype=np.float64).reshape(shape),
            )
        except (TrimScheduleError, ValueError) as error:
            raise TrimScheduleError(f"{where}: {error}") from None

    # --- the law's use --------------------------------------------------------------------------
    @property
    def n_modes(self) -> int:
        """Number of modes."""
        return int(self.x0.shape[0])

    @property
    def scheduled(self) -> bool:
        """True when the points follow (Mach, q); False for fixed points."""
        return bool(self.mach_grid.size)

    def at(self, mode: int, mach: float, q_pa: float) -> tuple[FloatArray, float]:
        """(x0_j, u0_j) of the 1-based mode j at (Mach, q) (fixed points ignore both)."""
        j = min(mode, self.n_modes) - 1
        if not self.scheduled:
            return np.asarray(self.x0[j, 0, 0]), float(self.u0_rad[j, 0, 0])
        # interpolate() of every table, its two brackets found once (the same arithmetic).
        mach_at = bracket(self.mach_grid, mach)
        q_at = bracket(self.dynamic_pressure_grid_pa, q_pa)
        tables = self.x0[j]
        x0 = np.array(
            [bilinear(tables[:, :, n], mach_at, q_at) for n in range(self.x0.shape[3])],
            dtype=np.float64,
        )
        return x0, bilinear(self.u0_rad[j], mach_at, q_at)

    def at_each(
        self, modes: npt.ArrayLike, mach: npt.ArrayLike, q_pa: npt.ArrayLike
    ) -> tuple[FloatArray, FloatArray]:
        """:meth:`at` for many states at once: x0 (n, n_states) and u0 (n,).

        The array form of :func:`bracket` and :func:`bilinear`, the same arithmetic in the same
        order (so the same floats, element by element), for a flight's worth of states.
        """
        mode_index = np.minimum(np.asarray(modes, dtype=np.int64).reshape(-1), self.n_modes) - 1
        if not self.scheduled:
            return np.array(self.x0[mode_index, 0, 0]), np.array(self.u0_rad[mode_index, 0, 0])
        mach_at = _brackets(self.mach_grid, np.asarray(mach, dtype=np.float64).reshape(-1))
        q_at = _brackets(
            self.dynamic_pressure_grid_pa, np.asarray(q_pa, dtype=np.float64).reshape(-1)
        )
        x0 = np.stack(
            [
                _bilinear_each(self.x0[:, :, :, n], mode_index, mach_at, q_at)
                for n in range(self.x0.shape[3])
            ],
            axis=1,
        )
        return x0, _bilinear_each(self.u0_rad, mode_index, mach_at, q_at)

    def fixed_rows(self) -> tuple[FloatArray, FloatArray]:
        """(x_trim rows, u_trim) of fixed points (for a scheduled one: its first node's)."""
        return np.array(self.x0[:, 0, 0, :]), np.array(self.u0_rad[:, 0, 0])

    def with_mode_names(self, mode_names: Sequence[str], where: str) -> OperatingPoints:
        """These points for a design whose modes are ``mode_names`` (1-based order).

        Points given by index take the names; named points must have exactly these names in
        this order (a schedule file's modes swapped, renamed or missing is refused).

        Raises:
            TrimScheduleError: naming ``where``, field ``mode_names``.
        """
        names = tuple(mode_names)
        if self.mode_names and self.mode_names != names:
            raise TrimScheduleError(
                f"{where}: field mode_names {list(self.mode_names)} does not match the design's"
                f" modes {list(names)} (mode j flies the operating points of mode_names[j-1])"
            )
        if self.n_modes != len(names):
            raise TrimScheduleError(
                f"{where}: operating points for {self.n_modes} modes, the design has {len(names)}"
            )
        return OperatingPoints(
            mode_names=names,
            mach_grid=self.mach_grid,
            dynamic_pressure_grid_pa=self.dynamic_pressure_grid_pa,
            x0=self.x0,
            u0_rad=self.u0_rad,
            vehicle=self.vehicle,
            definition=self.definition,
        )

    # --- serialisation and id -----------------------------------------------------------------
    def law_mapping(self) -> dict[str, Any]:
        """What the law reads, as a plain mapping (covered by the design id when attached)."""
        return {
            "mode_names": list(self.mode_names),
            "mach": _floats(self.mach_grid),
            "dynamic_pressure_pa": _floats(self.dynamic_pressure_grid_pa),
            "x0": _floats(self.x0),
            "u0_rad": _floats(self.u0_rad),
        }

    def file_mapping(self) -> dict[str, Any]:
        """The schedule file's mapping (without its id): grids, then per mode 2-D tables."""
        modes = []
        for j in range(self.n_modes):  # every mode's values, named or not
            modes.append(
                {
                    "name": self.mode_names[j] if self.mode_names else "",
                    "omega_z_rad_s": [_floats(row) for row in self.x0[j, :, :, 0]],
                    "alpha_rad": [_floats(row) for row in self.x0[j, :, :, 1]],
                    "delta_e_rad": [_floats(row) for row in self.u0_rad[j]],
                }
            )
        return {
            "vehicle": self.vehicle,
            "definition": self.definition,
            "state_order": ["omega_z", "alpha"],
            "mach": _floats(self.mach_grid),
            "dynamic_pressure_pa": _floats(self.dynamic_pressure_grid_pa),
            "modes": modes,
        }

    @property
    def id(self) -> str:
        """Content hash (16 hex digits) of every value a schedule file holds."""
        return _hash(self.file_mapping())

    def message_fields(self) -> dict[str, list[float]]:
        """fairsep_msgs/GainSet's x_trim, u_trim, trim_mach, trim_dynamic_pressure fields."""
        return {
            "x_trim": _floats(self.x0),
            "u_trim": _floats(self.u0_rad),
            "trim_mach": _floats(self.mach_grid),
            "trim_dynamic_pressure": _floats(self.dynamic_pressure_grid_pa),
        }


def schedule_file_text(points: OperatingPoints, header: str = "") -> str:
    """The YAML text of a schedule file (``header`` as comment lines first)."""
    mapping = {"id": points.id, **points.file_mapping()}
    comments = "".join(f"# {line}\n".replace("# \n", "#\n") for line in header.splitlines())
    return comments + yaml.safe_dump({FILE_KEY: mapping}, sort_keys=False, width=100)


def _table(value: Any, rows: int, cols: int, where: str) -> FloatArray:
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TrimScheduleError(f"{where} must be a {rows} x {cols} table of numbers") from None
    if array.shape != (rows, cols):
        raise TrimScheduleError(f"{where} must be a {rows} x {cols} table, got shape {array.shape}")
    return array


def _parse(data: Any, where: str) -> tuple[OperatingPoints, str]:
    if not isinstance(data, Mapping) or not isinstance(data.get(FILE_KEY), Mapping):
        raise TrimScheduleError(f"{where}: expected a mapping with key {FILE_KEY!r}")
    body = data[FILE_KEY]
    known = {"id", "vehicle", "definition", "state_order", "mach", "dynamic_pressure_pa", "modes"}
    for key in body:
        if key not in known:
            raise TrimScheduleError(f"{where}: field {key}: unknown (known: {sorted(known)})")
    for key in known:
        if key not in body:
            raise TrimScheduleError(f"{where}: field {key}: missing")
    if body["state_order"] != ["omega_z", "alpha"]:
        raise TrimScheduleError(f"{where}: field state_order must be [omega_z, alpha]")
    try:
        mach = np.asarray(body["mach"], dtype=np.float64).reshape(-1)
        q = np.asarray(body["dynamic_pressure_pa"], dtype=np.float64).reshape(-1)
    except (TypeError, ValueError) as error:
        raise TrimScheduleError(f"{where}: field mach/dynamic_pressure_pa: {error}") from None
    if mach.size < 1 or q.size < 1:
        raise TrimScheduleError(f"{where}: fields mach and dynamic_pressure_pa need >= 1 node")
    modes = body["modes"]
    if not isinstance(modes, list) or not modes:
        raise TrimScheduleError(f"{where}: field modes must be a non-empty list")
    names, x0, u0 = [], [], []
    for index, mode in enumerate(modes):
        field = f"{where}: field modes[{index}]"
        if not isinstance(mode, Mapping) or set(mode) != {
            "name",
            "omega_z_rad_s",
            "alpha_rad",
            "delta_e_rad",
        }:
            raise TrimScheduleError(
                f"{field} must have exactly name, omega_z_rad_s, alpha_rad, delta_e_rad"
            )
        names.append(str(mode["name"]))
        try:
            omega = _table(mode["omega_z_rad_s"], mach.size, q.size, f"{field}.omega_z_rad_s")
            alpha = _table(mode["alpha_rad"], mach.size, q.size, f"{field}.alpha_rad")
            x0.append(np.stack((omega, alpha), axis=-1))
            u0.append(_table(mode["delta_e_rad"], mach.size, q.size, f"{field}.delta_e_rad"))
        except (TypeError, ValueError) as error:
            raise TrimScheduleError(f"{field}: {error}") from None
    if len(set(names)) != len(names):
        raise TrimScheduleError(f"{where}: field modes: names must be unique, got {names}")
    try:
        points = OperatingPoints(
            mode_names=tuple(names),
            mach_grid=mach,
            dynamic_pressure_grid_pa=q,
            x0=np.stack(x0),
            u0_rad=np.stack(u0),
            vehicle=str(body["vehicle"]),
            definition=str(body["definition"]),
        )
    except TrimScheduleError as error:
        raise TrimScheduleError(f"{where}: {error}") from None
    return points, str(body["id"])


def load_trim_schedule(spec: str) -> OperatingPoints:
    """Load and verify a schedule: a preset name (:data:`SCHEDULE_PRESETS`) or a YAML path.

    Raises:
        TrimScheduleError: unreadable, malformed, or its ``id`` does not match its contents
            (a value, the grid, the mode names or their order was edited), naming the file and
            the field.
    """
    where = f"trim schedule {spec!r}" if spec in SCHEDULE_PRESETS else str(Path(spec))
    try:
        if spec in SCHEDULE_PRESETS:
            resource = resources.files("fairsep_common").joinpath(
                "data", "trim_schedules", f"{spec}.yaml"
            )
            text = resource.read_text(encoding="utf-8")
        else:
            text = read_text(Path(spec), "trim schedule", TrimScheduleError)
        data = parse_yaml(text, where, TrimScheduleError)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
        reason = " ".join(str(error).split())  # one line (YAML errors span several)
        raise TrimScheduleError(f"{where}: cannot read the trim schedule ({reason})") from None
    points, stated = _parse(data, where)
    if stated != points.id:
        raise TrimScheduleError(
            f"{where}: field id {stated} does not match the contents (hash {points.id}): a value,"
            " the grid or the modes were edited; regenerate it with tools/trim_schedule.py"
        )
    return points
