"""Campaign files: the YAML schema of a Monte Carlo campaign, and its strict validation.

A campaign names how many runs to fly, the master seed, what every run shares (scenario, gains,
model, step, substeps) and what varies: one dispersion per parameter of
``fairsep_montecarlo.dispersion_parameters.PARAMETERS`` (uniform, normal or truncated normal, in the
parameter's SI unit), and the requirements each run passes or fails (a maximum per metric of
``METRICS``). A second mode, ``switching_stress``, flies random switching sequences between the
linear configurations (docs/montecarlo.md). Every key is checked: an unknown key, a missing key,
a wrong type or a value out of range raises :class:`CampaignError` naming the file and the dotted
key, and the ``montecarlo`` CLI prints that one line and exits 2.
"""

from __future__ import annotations

import importlib.resources
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fairsep_common.bounded import quote
from fairsep_common.errors import FairsepError
from fairsep_common.yaml_files import parse_yaml, read_text

__all__ = [
    "DISTRIBUTIONS",
    "MODES",
    "Campaign",
    "CampaignError",
    "CaseSpec",
    "Dispersion",
    "Requirement",
    "SwitchingStressSpec",
    "campaign_names",
    "load_campaign",
    "parse_campaign",
]

PACKAGE = "fairsep_montecarlo"
DISTRIBUTIONS = ("uniform", "normal", "truncated_normal")
MODES = ("dispersion", "switching_stress")
MODELS = ("nonlinear", "linear")
#: Most runs of a campaign: a day of one batch process (720 runs/min); a larger study is
#: several campaigns with their own master seeds.
MAX_RUNS = 1_000_000
#: Default runs per Dask task (a batch: seeds in, metrics out).
DEFAULT_BATCH_SIZE = 50
_MISSING: Any = object()
#: Parameters the campaign sets itself rather than dispersing.
NOT_DISPERSIONS = {
    "sensor.noise_seed": "is set from each run's seed by the campaign, not dispersed",
}


class CampaignError(FairsepError):
    """A campaign file is invalid; the message names the file and the offending key."""


@dataclass(frozen=True)
class Dispersion:
    """One dispersed parameter: its distribution in the parameter's SI unit.

    ``uniform`` on [low, high]; ``normal`` (mean, std); ``truncated_normal`` (mean, std) cut to
    [low, high]. ``integer`` parameters are rounded to the nearest integer after sampling.
    """

    parameter: str
    distribution: str
    low: float = math.nan
    high: float = math.nan
    mean: float = math.nan
    std: float = math.nan
    integer: bool = False

    def describe(self) -> str:
        """A short human-readable form, e.g. ``uniform [19.5, 20.5]``."""
        if self.distribution == "uniform":
            return f"uniform [{self.low:g}, {self.high:g}]"
        if self.distribution == "normal":
            return f"normal (mean {self.mean:g}, std {self.std:g})"
        return (
            f"truncated normal (mean {self.mean:g}, std {self.std:g}) on"
            f" [{self.low:g}, {self.high:g}]"
        )


@dataclass(frozen=True)
class Requirement:
    """A run passes when its metric is finite and at most ``max`` (the metric's SI unit)."""

    metric: str
    max: float


@dataclass(frozen=True)
class CaseSpec:
    """What every run shares (becomes ``fairsep_montecarlo.batch_case.BatchCase``).

    Attributes:
        scenario: scenario name or YAML path.
        design: shipped design name (fairsep_control ``data/designs``), if no gains file.
        gains: a gains YAML written by ``synthesize``.
        model: "nonlinear" | "linear": the scenario's model.
        duration_s: run length (None: the scenario's).
        control_rate_hz: control and step rate.
        substeps: RK4 steps per control period.
        u_limit_rad: the supervisor's saturation (None: the controller node's default).
    """

    scenario: str
    design: str | None
    gains: str | None
    model: str
    duration_s: float | None
    control_rate_hz: float
    substeps: int
    u_limit_rad: float | None


@dataclass(frozen=True)
class SwitchingStressSpec:
    """Switching-stress mode: random dwell sequences between the linear configurations.

    Attributes:
        plant: linear switched plant (preset or YAML; default: the flight design's plant).
        dwell_s: (min, max) of the uniform dwell time in each configuration, s.
        duration_s: length of each sequence, s.
        step_s: time step of the exact (matrix exponential) discretisation, s.
        initial_state: x0 = [omega_z rad/s, alpha rad].
        comparator_poles: closed-loop poles per configuration of the pole-placement comparator
            (each configuration alone stable), n poles per mode name (YAML: a real number, or
            [re, im] for the conjugate pair re +- im j).
        bounded_growth: a run is bounded when max ||x(t)|| / ||x0|| stays below this.
        uncertainty: draw a constant F in [-1, 1] per run (the plant's D F E), else F = 0.
    """

    plant: str | None
    dwell_s: tuple[float, float]
    duration_s: float
    step_s: float
    initial_state: tuple[float, ...]
    comparator_poles: dict[str, tuple[complex, ...]]
    bounded_growth: float
    uncertainty: bool


@dataclass(frozen=True)
class Campaign:
    """A validated campaign file."""

    name: str
    description: str
    mode: str
    runs: int
    master_seed: int
    batch_size: int
    case: CaseSpec
    dispersions: tuple[Dispersion, ...] = ()
    requirements: tuple[Requirement, ...] = ()
    switching: SwitchingStressSpec | None = None
    source: str = ""
    raw: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    def with_runs(self, runs: int) -> Campaign:
        """The same campaign with another number of runs (``--runs``)."""
        if not 1 <= runs <= MAX_RUNS:
            raise CampaignError(f"{self.source}: --runs {runs}: must be 1..{MAX_RUNS}")
        raw = dict(self.raw)
        raw["runs"] = runs
        return Campaign(
            self.name,
            self.description,
            self.mode,
            runs,
            self.master_seed,
            self.batch_size,
            self.case,
            self.dispersions,
            self.requirements,
            self.switching,
            self.source,
            raw,
        )


class _Section:
    """A mapping being validated: typed getters that name the dotted key on error."""

    def __init__(self, data: Any, where: str, source: str, source_dir: Path | None = None) -> None:
        self.where = where
        self.source = source
        self.source_dir = source_dir
        if not isinstance(data, Mapping):
            raise self.error("", f"must be a mapping, got {type(data).__name__}")
        self.data: Mapping[str, Any] = data
        self.used: set[str] = set()

    def key(self, name: str) -> str:
        return f"{self.where}.{name}" if self.where else name

    def error(self, name: str, message: str) -> CampaignError:
        key = self.key(name) if name else (self.where or "<top level>")
        return CampaignError(f"{self.source}: {key}: {message}")

    def raw(self, name: str, default: Any = _MISSING) -> Any:
        self.used.add(name)
        if name not in self.data:
            if default is _MISSING:
                raise self.error(name, "missing")
            return default
        return self.data[name]

    def string(
        self, name: str, choices: Iterable[str] | None = None, default: Any = _MISSING
    ) -> Any:
        value = self.raw(name, default)
        if value is default and default is not _MISSING:
            return value
        if not isinstance(value, str) or not value:
            raise self.error(name, f"must be a non-empty string, got {quote(value)}")
        options = tuple(choices) if choices is not None else None
        if options is not None and value not in options:
            raise self.error(name, f"{quote(value)} is not one of {', '.join(options)}")
        return value

    def number(
        self,
        name: str,
        default: Any = _MISSING,
        minimum: float | None = None,
        positive: bool = False,
    ) -> Any:
        value = self.raw(name, default)
        if value is default and default is not _MISSING:
            return value
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(name, f"must be a number, got {quote(value)}")
        number = float(value)
        if not math.isfinite(number):
            raise self.error(name, f"must be finite, got {quote(value)}")
        if positive and number <= 0.0:
            raise self.error(name, f"must be > 0, got {quote(value)}")
        if minimum is not None and number < minimum:
            raise self.error(name, f"must be >= {minimum:g}, got {quote(value)}")
        return number

    def integer(
        self,
        name: str,
        default: Any = _MISSING,
        minimum: int | None = None,
        maximum: int | None = None,
    ) -> Any:
        value = self.raw(name, default)
        if value is default and default is not _MISSING:
            return value
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(name, f"must be an integer, got {quote(value)}")
        if minimum is not None and value < minimum:
            raise self.error(name, f"must be >= {minimum}, got {quote(value)}")
        if maximum is not None and value > maximum:
            raise self.error(name, f"must be <= {maximum}, got {quote(value)}")
        return int(value)

    def boolean(self, name: str, default: Any = _MISSING) -> Any:
        value = self.raw(name, default)
        if not isinstance(value, bool):
            raise self.error(name, f"must be true or false, got {quote(value)}")
        return value

    def section(self, name: str, default: Any = _MISSING) -> _Section | None:
        value = self.raw(name, default)
        if value is None:
            return None
        return _Section(value, self.key(name), self.source, self.source_dir)

    def finish(self) -> None:
        """Refuse keys nobody read (typos), naming the nearest known key."""
        import difflib  # noqa: PLC0415

        for name in self.data:
            if name not in self.used:
                near = difflib.get_close_matches(str(name), sorted(self.used), n=1)
                hint = f" (did you mean {near[0]!r}?)" if near else ""
                raise self.error(str(name), f"unknown key{hint}")


def _known_parameters() -> Mapping[str, Any]:
    from fairsep_montecarlo.dispersion_parameters import PARAMETERS  # noqa: PLC0415

    return PARAMETERS


def _known_metrics() -> Mapping[str, Any]:
    from fairsep_montecarlo.run_metrics import METRICS  # noqa: PLC0415

    return METRICS


def _is_integer_parameter(spec: Any) -> bool:
    """Whether a ParameterSpec of mcphys's table describes an integer parameter."""
    for attribute in ("integer", "is_integer"):
        if bool(getattr(spec, attribute, False)):
            return True
    kind = getattr(spec, "kind", getattr(spec, "dtype", ""))
    return str(kind) in ("int", "integer")


def _dispersion(name: str, section: _Section, spec: Any) -> Dispersion:
    distribution = section.string("distribution", DISTRIBUTIONS)
    integer = _is_integer_parameter(spec)
    if distribution == "uniform":
        low, high = section.number("low"), section.number("high")
        if not low < high:
            raise section.error("high", f"must be greater than low ({low:g}), got {high:g}")
        dispersion = Dispersion(name, distribution, low=low, high=high, integer=integer)
    elif distribution == "normal":
        mean, std = section.number("mean"), section.number("std", positive=True)
        dispersion = Dispersion(name, distribution, mean=mean, std=std, integer=integer)
    else:
        mean, std = section.number("mean"), section.number("std", positive=True)
        low, high = section.number("low"), section.number("high")
        if not low < high:
            raise section.error("high", f"must be greater than low ({low:g}), got {high:g}")
        if not low <= mean <= high:
            raise section.error("mean", f"must lie in [low, high] = [{low:g}, {high:g}]")
        dispersion = Dispersion(
            name, distribution, low=low, high=high, mean=mean, std=std, integer=integer
        )
    section.finish()
    lower = getattr(spec, "minimum", None)
    upper = getattr(spec, "maximum", None)
    if dispersion.distribution == "normal" and (lower is not None or upper is not None):
        raise section.error(
            "distribution",
            f"normal is unbounded but {name} must lie in"
            f" [{'-inf' if lower is None else f'{lower:g}'},"
            f" {'inf' if upper is None else f'{upper:g}'}]: use truncated_normal",
        )
    if lower is not None and dispersion.low < lower:
        raise section.error("low", f"{dispersion.low:g} is below the parameter's minimum {lower:g}")
    if upper is not None and dispersion.high > upper:
        raise section.error(
            "high", f"{dispersion.high:g} is above the parameter's maximum {upper:g}"
        )
    return dispersion


def _case(section: _Section) -> CaseSpec:
    design = section.string("design", default=None)
    gains = section.string("gains", default=None)
    if design is not None and gains is not None:
        raise section.error("gains", "give either design or gains, not both")
    if gains is not None:
        path = Path(gains).expanduser()
        if not path.is_absolute() and section.source_dir is not None:
            path = section.source_dir / path
        if not path.is_file():
            raise section.error("gains", f"{gains}: no such file")
        gains = str(path.resolve())
    scenario = section.string("scenario", default="separation-nonlinear")
    model = section.string("model", MODELS, default=None)
    from fairsep_common.errors import FairsepError as _Error  # noqa: PLC0415
    from fairsep_sim.core.scenario import load_scenario  # noqa: PLC0415

    try:
        scenario_model = load_scenario(scenario).model
    except _Error as error:
        raise section.error("scenario", str(error)) from None
    if model is not None and model != scenario_model:
        raise section.error("model", f"{model!r} but scenario {scenario!r} is {scenario_model}")
    duration = section.number("duration_s", default=None, positive=True)
    rate = section.number("control_rate_hz", default=1000.0, positive=True)
    substeps = section.integer("substeps", default=4, minimum=1)
    u_limit = section.number("u_limit_rad", default=None, positive=True)
    section.finish()
    return CaseSpec(
        scenario=scenario,
        design=design if design is not None or gains is not None else "default",
        gains=gains,
        model=scenario_model,
        duration_s=duration,
        control_rate_hz=rate,
        substeps=substeps,
        u_limit_rad=u_limit,
    )


def _poles(section: _Section, mode: str, values: Any, n_states: int) -> tuple[complex, ...]:
    """Poles of one mode: real numbers, or [re, im] for the pair re +- im j (all re < 0)."""
    if not isinstance(values, list):
        raise section.error(mode, f"must be a list of poles, got {values!r}")
    poles: list[complex] = []
    for entry in values:
        if isinstance(entry, int | float) and not isinstance(entry, bool):
            poles.append(complex(float(entry), 0.0))
        elif (
            isinstance(entry, list)
            and len(entry) == 2
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in entry)
            and float(entry[1]) != 0.0
        ):
            poles += [
                complex(float(entry[0]), float(entry[1])),
                complex(float(entry[0]), -float(entry[1])),
            ]
        else:
            raise section.error(
                mode,
                f"each pole is a real number or [re, im] (a conjugate pair), got {quote(entry)}",
            )
    if len(poles) != n_states:
        raise section.error(mode, f"needs {n_states} poles (one per state), got {len(poles)}")
    if any(pole.real >= 0.0 for pole in poles):
        raise section.error(
            mode, "every pole must have a negative real part (each configuration alone stable)"
        )
    return tuple(poles)


def _switching(section: _Section) -> SwitchingStressSpec:
    dwell = section.raw("dwell_s")
    if (
        not isinstance(dwell, list)
        or len(dwell) != 2
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in dwell)
    ):
        raise section.error("dwell_s", f"must be [min, max] in seconds, got {dwell!r}")
    low, high = float(dwell[0]), float(dwell[1])
    if not 0.0 < low <= high:
        raise section.error("dwell_s", f"must satisfy 0 < min <= max, got {dwell!r}")
    duration = section.number("duration_s", positive=True)
    step = section.number("step_s", default=0.001, positive=True)
    if low < step:
        raise section.error("dwell_s", f"minimum dwell {low:g} s is below step_s {step:g} s")
    x0 = section.raw("initial_state", [0.017453292519943295, 0.0])
    if not isinstance(x0, list) or not x0 or not all(isinstance(v, int | float) for v in x0):
        raise section.error("initial_state", f"must be a list of numbers, got {x0!r}")
    poles_section = section.section("comparator_poles")
    assert poles_section is not None
    poles: dict[str, tuple[complex, ...]] = {}
    for mode, values in poles_section.data.items():
        poles_section.used.add(mode)
        poles[str(mode)] = _poles(poles_section, str(mode), values, len(x0))
    growth = section.number("bounded_growth", default=100.0, positive=True)
    plant = section.string("plant", default=None)
    uncertainty = section.boolean("uncertainty", default=False)
    section.finish()
    return SwitchingStressSpec(
        plant=plant,
        dwell_s=(low, high),
        duration_s=duration,
        step_s=step,
        initial_state=tuple(float(v) for v in x0),
        comparator_poles=poles,
        bounded_growth=growth,
        uncertainty=uncertainty,
    )


def parse_campaign(
    data: Any,
    source: str = "<campaign>",
    parameters: Mapping[str, Any] | None = None,
    metrics: Mapping[str, Any] | None = None,
    source_dir: Path | None = None,
) -> Campaign:
    """Validate a campaign mapping (a parsed YAML file).

    Args:
        data: the parsed YAML.
        source: what to name in error messages (the file).
        parameters: the dispersable parameters (default
            ``fairsep_montecarlo.dispersion_parameters.PARAMETERS``).
        metrics: the per-run metrics (default ``fairsep_montecarlo.run_metrics.METRICS``).
        source_dir: folder relative gains paths are read from (the campaign file's).

    Raises:
        CampaignError: naming the file and the dotted key.
    """
    top = _Section(data, "", source, source_dir)
    name = top.string("name")
    description = top.string("description", default="")
    mode = top.string("mode", MODES, default="dispersion")
    runs = top.integer("runs", minimum=1, maximum=MAX_RUNS)
    master_seed = top.integer("master_seed", minimum=0)
    batch_size = top.integer("batch_size", default=DEFAULT_BATCH_SIZE, minimum=1)
    case_section = top.section("case", default={})
    assert case_section is not None
    case = _case(case_section)
    dispersions: list[Dispersion] = []
    requirements: list[Requirement] = []
    switching: SwitchingStressSpec | None = None
    if mode == "dispersion":
        known = _known_parameters() if parameters is None else parameters
        dispersion_section = top.section("dispersions", default={})
        if dispersion_section is not None:
            for parameter in list(dispersion_section.data):
                dispersion_section.used.add(parameter)
                if parameter not in known:
                    import difflib  # noqa: PLC0415

                    near = difflib.get_close_matches(str(parameter), list(known), n=1)
                    hint = f" (did you mean {near[0]!r}?)" if near else ""
                    raise dispersion_section.error(str(parameter), f"unknown parameter{hint}")
                spec = known[parameter]
                models = tuple(getattr(spec, "models", MODELS))
                if case.model not in models:
                    raise dispersion_section.error(
                        str(parameter),
                        f"applies to the {'/'.join(models)} model; scenario"
                        f" {case.scenario!r} is {case.model}",
                    )
                if parameter in NOT_DISPERSIONS:
                    raise dispersion_section.error(str(parameter), NOT_DISPERSIONS[parameter])
                dispersions.append(
                    _dispersion(
                        str(parameter),
                        _Section(
                            dispersion_section.data[parameter],
                            dispersion_section.key(str(parameter)),
                            source,
                        ),
                        spec,
                    )
                )
        known_metrics = _known_metrics() if metrics is None else metrics
        requirement_section = top.section("requirements", default={})
        if requirement_section is not None:
            for metric, spec in requirement_section.data.items():
                requirement_section.used.add(metric)
                if metric not in known_metrics:
                    import difflib  # noqa: PLC0415

                    near = difflib.get_close_matches(str(metric), list(known_metrics), n=1)
                    hint = f" (did you mean {near[0]!r}?)" if near else ""
                    raise requirement_section.error(str(metric), f"unknown metric{hint}")
                section = _Section(spec, requirement_section.key(str(metric)), source)
                requirements.append(Requirement(str(metric), section.number("max")))
                section.finish()
    else:
        stress = top.section("switching_stress")
        assert stress is not None
        switching = _switching(stress)
    top.finish()
    return Campaign(
        name=name,
        description=description,
        mode=mode,
        runs=runs,
        master_seed=master_seed,
        batch_size=batch_size,
        case=case,
        dispersions=tuple(dispersions),
        requirements=tuple(requirements),
        switching=switching,
        source=source,
        raw=dict(data),
    )


def campaign_names() -> tuple[str, ...]:
    """The shipped campaigns (``fairsep_montecarlo/data/campaigns/<name>.yaml``)."""
    folder = importlib.resources.files(PACKAGE) / "data" / "campaigns"
    return tuple(
        sorted(
            entry.name.removesuffix(".yaml")
            for entry in folder.iterdir()
            if entry.name.endswith(".yaml")
        )
    )


def load_campaign(spec: str) -> Campaign:
    """Load a shipped campaign by name or a campaign YAML file by path.

    Raises:
        CampaignError: the file is missing, not YAML, or invalid (naming the key).
    """
    path = Path(spec).expanduser()
    if path.suffix in (".yaml", ".yml") or path.exists():
        if not path.exists():
            raise CampaignError(f"{spec}: no such campaign file")
        text, source = read_text(path, "campaign file", CampaignError), str(path)
    else:
        resource = importlib.resources.files(PACKAGE) / "data" / "campaigns" / f"{spec}.yaml"
        if not resource.is_file():
            raise CampaignError(
                f"{spec}: no such campaign (shipped: {', '.join(campaign_names())};"
                " or give a YAML path)"
            )
        text, source = resource.read_text(encoding="utf-8"), f"campaign {spec}"
    data = parse_yaml(text, source, CampaignError)
    return parse_campaign(data, source, source_dir=path.parent if path.is_file() else None)
