"""Where the controller's gains come from, and the independent re-check before flight.

ROS-free and solver-free (cvxpy is imported only when a design has to be synthesised). The
controller node hands over its ``gain_set.*`` parameters (from a gains file passed with
``--params-file``), a ``gains_file`` path and a design name; :func:`resolve_design` returns the
first source that is given, re-verified with :func:`fairsep_control.core.certificates.certify`
against the plant it names, or for an envelope-robust design (``plant: envelope:<name>``) with
:func:`fairsep_control.core.envelope_certificate.certify_envelope` against the stored envelope
file, numpy alone (the loop margins, recorded as passed checks in the gains file, are not
recomputed before flight). Nothing uncertified leaves this module.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib.metadata
import importlib.util
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design, Mismatch
from fairsep_common.errors import FairsepError
from fairsep_common.gains_file import (
    PARAMETER_PREFIX,
    design_from_parameters,
    load_gains_yaml,
    write_gains_yaml,
)
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_control.core.certificates import certify, mismatch_certificate
from fairsep_control.core.envelope import INTEGRAL_STATE, load_envelope
from fairsep_control.core.envelope_certificate import Region, certify_envelope
from fairsep_control.core.errors import FairsepControlError
from fairsep_control.core.requests import EnvelopeDesignRequest, load_named_request

__all__ = [
    "CACHE_ENV",
    "DesignSourceError",
    "design_cache_dir",
    "flown_gains",
    "recheck",
    "resolve_design",
    "synthesise_named_design",
]

FloatArray = npt.NDArray[np.float64]


class DesignSourceError(FairsepControlError):
    """No usable, certified design could be obtained; the message names the source and check."""


def flown_gains(design: Design, plant: SwitchedPlant) -> dict[str, FloatArray]:
    """The gains the law flies on each plant mode, keyed by the plant's mode name.

    The law flies ``K[mode_names[j - 1]]`` on mode index j (fairsep_common.feedback), and the
    simulator's configuration j is the plant's mode j; so the certificate must be computed for
    exactly that index mapping, not for the gains matched by name (swapped ``mode_names`` would keep
    the names right and fly the gains the wrong way round).

    Raises:
        DesignSourceError: the mode order, the state order or the sizes differ from the plant.
    """
    where = f"gain set {design.id}"
    if tuple(design.mode_names) != plant.mode_names:
        raise DesignSourceError(
            f"{where}: field mode_names {list(design.mode_names)} is not plant {plant.name}'s"
            f" mode order {list(plant.mode_names)} (mode j flies K[mode_names[j]]); refusing it"
        )
    if tuple(design.state_order) != plant.state_order:
        raise DesignSourceError(
            f"{where}: field state_order {list(design.state_order)} is not plant"
            f" {plant.name}'s {list(plant.state_order)}; refusing it"
        )
    flown = {mode.name: design.gain(j) for j, mode in enumerate(plant.modes, start=1)}
    expected = (plant.n_inputs, plant.n_states)
    for name, K in flown.items():
        if K.shape != expected:
            raise DesignSourceError(
                f"{where}: field K.{name} is {K.shape[0]} x {K.shape[1]}, plant {plant.name}"
                f" needs {expected[0]} x {expected[1]}; refusing it"
            )
    return flown


def recheck(design: Design) -> Design:
    """Re-run the independent certificate on the design's own plant; raise if any check fails.

    What is certified is the mapping the law flies (:func:`flown_gains`): mode index j of the
    plant with ``K[mode_names[j - 1]]``. A stored mismatch certificate must agree with the one
    recomputed from the flown gains.

    Raises:
        DesignSourceError: the plant cannot be loaded, the mode/state order differs from the
            plant's, a check fails (named, with margin) or the stored mismatch rates differ.
    """
    if design.status != "certified" or design.P is None or design.W is None:
        raise DesignSourceError(f"gain set {design.id}: status {design.status!r}, not certified")
    if design.envelope is not None:
        return _recheck_envelope(design)
    if design.integrator is not None or design.lmi_region is not None:
        raise DesignSourceError(
            f"gain set {design.id}: field integrator or lmi_region without field envelope: only"
            " an envelope-robust design flies them; refusing it"
        )
    plant = load_plant(design.plant)
    gains = flown_gains(design, plant)
    region = None if design.region is None else (design.region.d, design.region.r)
    # decay_rate = 2 d is what the synthesis certified; u_max (if any) is re-checked on the
    # ellipsoid {x^T P x <= 1}; the x0 set is not stored, so its containment is not re-checked.
    # A certified mismatch window (docs/mismatch.md) is re-checked too.
    window = None if design.mismatch is None else design.mismatch.required_window_s
    checks = certify(
        plant,
        gains,
        design.P,
        design.W,
        region,
        0.5 * design.decay_rate,
        design.u_max,
        mismatch_window_s=window,
    )
    failed = [check for check in checks if not check.passed]
    if failed:
        worst = min(failed, key=lambda check: check.margin)
        raise DesignSourceError(
            f"gain set {design.id}: independent check {worst.name} fails"
            f" (margin {worst.margin:.3g}); {len(failed)} check(s) failed; refusing to fly it"
        )
    if design.mismatch is not None:
        _recheck_mismatch(design, design.mismatch, mismatch_certificate(plant, gains, design.P))
    return design


def _recheck_envelope(design: Design) -> Design:
    """:func:`recheck` of an envelope-robust design: certify_envelope on its envelope file.

    Raises:
        DesignSourceError: the envelope cannot be read or is not the file the design was
            certified over (sha256), the modes, states or region do not fit, a check fails, or
            the stored mismatch rates are not the ones recomputed.
    """
    assert design.envelope is not None and design.P is not None and design.W is not None
    where = f"gain set {design.id}"
    reference = design.envelope
    envelope = load_envelope(reference.name)
    if envelope.sha256 != reference.sha256:
        raise DesignSourceError(
            f"{where}: field envelope.sha256 {reference.sha256} is not the sha256 of envelope"
            f" {reference.name} ({envelope.sha256}): the vertex file changed since synthesis;"
            " re-synthesise the design; refusing it"
        )
    if tuple(design.mode_names) != envelope.mode_names:
        raise DesignSourceError(
            f"{where}: field mode_names {list(design.mode_names)} is not envelope"
            f" {envelope.name}'s mode order {list(envelope.mode_names)}; refusing it"
        )
    integral = (INTEGRAL_STATE,) if design.integrator is not None else ()
    if tuple(design.state_order) != envelope.state_order + integral:
        raise DesignSourceError(
            f"{where}: field state_order {list(design.state_order)} is not envelope"
            f" {envelope.name}'s {list(envelope.state_order + integral)}; refusing it"
        )
    if design.lmi_region is None:
        raise DesignSourceError(f"{where}: field lmi_region missing; refusing it")
    if design.integrator is not None and design.integrator.period_s != envelope.control_period_s:
        raise DesignSourceError(
            f"{where}: field integrator.period_s {design.integrator.period_s} s is not envelope"
            f" {envelope.name}'s control period {envelope.control_period_s} s; refusing it"
        )
    region = Region(design.lmi_region.decay, design.lmi_region.sector_half_angle_deg)
    window = None if design.mismatch is None else design.mismatch.required_window_s
    certificate = certify_envelope(
        envelope,
        {name: design.gains[name] for name in design.mode_names},
        design.P,
        design.W,
        region,
        window,
        design.u_max,
        None,  # the x0 set is not stored: its containment is not re-checked
        with_margins=False,
    )
    failed = [check for check in certificate.checks if not check.passed]
    if failed:
        worst = min(failed, key=lambda check: check.margin)
        raise DesignSourceError(
            f"{where}: independent check {worst.name} fails (margin {worst.margin:.3g}) on"
            f" envelope {envelope.name}; {len(failed)} check(s) failed; refusing to fly it"
        )
    if design.mismatch is not None:
        _recheck_mismatch(design, design.mismatch, certificate.mismatch)
    return design


def _recheck_mismatch(design: Design, stored: Mismatch, recomputed: Mismatch) -> None:
    """Raise unless the stored growth rates are the ones recomputed (the analysis trusts them)."""
    pairs = {(pair.plant_mode, pair.gain_mode): pair.growth_rate for pair in stored.pairs}
    for pair in recomputed.pairs:
        rate = pairs.pop((pair.plant_mode, pair.gain_mode), None)
        if rate is None or not math.isclose(rate, pair.growth_rate, rel_tol=1e-6, abs_tol=1e-9):
            raise DesignSourceError(
                f"gain set {design.id}: field mismatch.growth_rates of pair"
                f" {pair.plant_mode}|{pair.gain_mode} is {rate}, recomputed"
                f" {pair.growth_rate:.6g} 1/s; refusing it"
            )
    if pairs:
        raise DesignSourceError(
            f"gain set {design.id}: field mismatch names pairs {sorted(pairs)} the plant lacks"
        )


#: Environment variable naming the design cache directory ("" turns the cache off).
CACHE_ENV = "FAIRSEP_DESIGN_CACHE"

# The modules whose source decides what a synthesis returns (found without importing cvxpy).
_SYNTHESIS_MODULES = (
    "fairsep_control.core.envelope_synthesis",
    "fairsep_control.core.envelope_certificate",
    "fairsep_control.core.envelope",
    "fairsep_control.core.synthesizer",
    "fairsep_control.core.problem",
    "fairsep_control.core.lmis",
    "fairsep_control.core.certificates",
    "fairsep_common.design",
    "fairsep_common.gains_file",
)


def design_cache_dir() -> Path | None:
    """Where certified syntheses are kept: ``$FAIRSEP_DESIGN_CACHE``, else
    ``$XDG_CACHE_HOME/fairsep/designs`` (``~/.cache/fairsep/designs``); None when turned off."""
    configured = os.environ.get(CACHE_ENV)
    if configured is not None:
        return Path(configured) if configured else None
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "fairsep" / "designs"


def _cache_key(request: object) -> str:
    """sha256 of the request, the envelope file it names, the synthesis sources and solvers."""
    digest = hashlib.sha256(repr(request).encode())
    if isinstance(request, EnvelopeDesignRequest):
        digest.update(load_envelope(request.envelope).sha256.encode())
    for module in _SYNTHESIS_MODULES:
        spec = importlib.util.find_spec(module)
        origin = None if spec is None else spec.origin
        digest.update(Path(origin).read_bytes() if origin else module.encode())
    for package in ("cvxpy", "clarabel", "numpy", "scipy"):
        try:
            digest.update(f"{package}={importlib.metadata.version(package)}".encode())
        except importlib.metadata.PackageNotFoundError:
            digest.update(f"{package}=absent".encode())
    return digest.hexdigest()


def _cached(path: Path | None) -> Design | None:
    """The certified design a cache file holds, or None (absent or unreadable: synthesise)."""
    if path is None or not path.is_file():
        return None
    try:
        return load_gains_yaml(path)
    except FairsepError:
        return None


def synthesise_named_design(design_name: str) -> Design:
    """Synthesise a named design (or design YAML) of either formulation at start-up; the only
    path that loads cvxpy.

    A certified result is kept in :func:`design_cache_dir` under the sha256 of the request,
    its envelope file, the synthesis sources and the solver versions, so the next start reads
    it instead of solving again (the caller re-checks it with numpy before flight, as any gains
    file; a cache that cannot be written or read is skipped).

    Raises:
        DesignSourceError: the design is not certified.
        FairsepError: the request is malformed or cannot be posed.
    """
    request = load_named_request(design_name)
    directory = design_cache_dir()
    path = None if directory is None else directory / f"{_cache_key(request)}.yaml"
    cached = _cached(path)
    if cached is not None:
        return cached
    # Lazy: only a controller started without gains needs the solver.
    if isinstance(request, EnvelopeDesignRequest):
        from fairsep_control.core.envelope_synthesis import synthesize_envelope  # noqa: PLC0415

        design = synthesize_envelope(request).design
    else:
        from fairsep_control.core.synthesizer import synthesize_request  # noqa: PLC0415

        design = synthesize_request(request)
    if design.status != "certified":
        raise DesignSourceError(f"design {design_name!r} is {design.status}: {design.message}")
    if path is not None:
        with contextlib.suppress(OSError, FairsepError):
            path.parent.mkdir(parents=True, exist_ok=True)
            write_gains_yaml(design, path)
    return design


def resolve_design(
    parameters: Mapping[str, Any],
    gains_file: str,
    design_name: str,
    *,
    params_files: Sequence[str] = (),
    design_named: bool = True,
) -> tuple[Design, str]:
    """The design to fly and a description of where it came from.

    Args:
        parameters: the node's parameters (only ``gain_set.*`` entries are used).
        gains_file: path of a gains YAML, or "".
        design_name: named design (or design YAML) to synthesise when neither is given.
        params_files: the ``--params-file`` paths the node was started with (for messages, and:
            a params file without a gain set is refused unless a gains file or a design is named,
            since flying a synthesised default instead would be silent).
        design_named: False when ``design_name`` is only the default (not given by the user).

    Raises:
        DesignSourceError: the source is missing, malformed, uncertified or fails the re-check;
            the one-line message names the source (file) and the field.
    """
    files = ", ".join(params_files)
    where = ""  # what the error messages name, when it is not the source itself
    if any(name.startswith(PARAMETER_PREFIX) for name in parameters):
        source = "gain_set parameters"
        where = f"params file {files}" if files else ""
    elif gains_file:
        source = f"gains file {gains_file}"
    elif params_files and not design_named:
        raise DesignSourceError(
            f"params file {files}: field gain_set missing (no gain_set.* parameters for this"
            " node); pass a gains file written by 'synthesize ... --out', or name a design with"
            " -p design:=NAME; refusing to fly a synthesised default instead"
        )
    else:
        source = f"synthesised design {design_name!r}"
    try:
        if any(name.startswith(PARAMETER_PREFIX) for name in parameters):
            design = design_from_parameters(parameters, where=where or source)
        elif gains_file:
            design = load_gains_yaml(gains_file)
        else:
            design = synthesise_named_design(design_name)
        return recheck(design), source
    except FairsepError as error:
        message, named = str(error), where or source
        if not message.startswith(named) and not (gains_file and gains_file in message):
            message = f"{named}: {message}"
        raise DesignSourceError(message) from None
