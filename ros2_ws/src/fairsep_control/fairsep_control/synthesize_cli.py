"""``synthesize``: LMI gain synthesis for the switched plant, with independent certificates.

Examples::

    synthesize --plant paper-3.1 --theorem 2 --disk 0.5 2
    synthesize --plant paper-3.2 --theorem 4-corrected --disk 0.5 2 --objective min-gain \\
        --u-max 0.349 --x0 0.0174533 0 --out gains.yaml --json
    synthesize --design default --out gains.yaml
    synthesize --plant paper-3.2 --theorem 4-corrected --disk 0.5 2 --sweep-radius 1 3 5
    synthesize --design default --mismatch-window 0.12 --json
    synthesize --design envelope-robust --json

``--design envelope-robust`` (and any design YAML with ``formulation: envelope-robust``) runs
the envelope-robust synthesis (docs/synthesis.md): a common W over the vertex linearisations of
an envelope file, a decay + damping-sector LMI region, integral action on alpha, the mismatch
window and the elevator limit; its ``--json`` adds ``region`` (decay, sector), ``envelope``
(the certificate's figures) and ``margins`` (gain and phase margin at the elevator per vertex
and actuator lag, with the 1 ms sample-and-hold). Only --mismatch-window, --out, --node-name
and --json apply to it.

Every certified design reports its mismatch certificate (docs/mismatch.md): the growth rate
beta_ij [1/s] of V for each plant mode i flown with the gains of mode j != i, and tau_max [s],
the longest such window over which V grows by at most e; --mismatch-window TAU adds the
mismatched-pair LMIs so that TAU is certified (beta_ij <= 1/TAU).

Units: SI and radians (--u-max in rad, --x0 in rad/s and rad, disk in 1/s).
Exit status: 0 certified design; 1 uncertified (a check failed; nothing written); 2 infeasible,
or refused input (reason on stderr, one line).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

import numpy as np

from fairsep_common.cli_args import positive, real
from fairsep_common.design import Design, Disk, Mismatch, mismatch_tau_max_s
from fairsep_common.errors import FairsepError
from fairsep_common.gains_file import NODE_NAME, write_gains_yaml
from fairsep_common.plant import load_plant
from fairsep_control.core.errors import FairsepControlError
from fairsep_control.core.requests import EnvelopeDesignRequest, load_named_request
from fairsep_control.core.synthesis import (
    OBJECTIVES,
    SOLVERS,
    THEOREMS,
    DesignRequest,
    Synthesizer,
    load_design_request,
)

__all__ = ["design_to_json", "main", "mismatch_to_json"]

PROGRAM = "synthesize"
EXIT_CERTIFIED = 0
EXIT_UNCERTIFIED = 1
EXIT_REFUSED = 2


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line on stderr and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_REFUSED, f"{self.prog}: error: {message}\n")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog=PROGRAM,
        description="LMI gain synthesis (Zhong, Fan, Wu 2022, Theorems 1-4) with independent "
        "certificates. SI units, radians.",
    )
    parser.add_argument(
        "--design",
        help="named design (e.g. 'default') or design YAML; the other options override its fields",
    )
    parser.add_argument("--plant", help="paper-3.1, paper-3.2 or a plant YAML file")
    parser.add_argument("--theorem", choices=THEOREMS)
    parser.add_argument(
        "--disk",
        nargs=2,
        type=real(),
        metavar=("D", "R"),
        help="pole disk C(d, r): centre -d-r, radius r [1/s]",
    )
    parser.add_argument("--objective", choices=OBJECTIVES)
    parser.add_argument(
        "--u-max",
        type=positive(),
        metavar="RAD",
        help="elevator limit guaranteed on the invariant ellipsoid [rad]",
    )
    parser.add_argument(
        "--x0",
        nargs="+",
        type=real(),
        action="append",
        metavar="X",
        help="initial state the ellipsoid must contain (n values, SI); repeat",
    )
    parser.add_argument(
        "--max-gain-norm",
        type=positive(),
        metavar="G",
        help="bound on ||K_j|| (needed by max-decay without --u-max)",
    )
    parser.add_argument(
        "--mismatch-window",
        type=positive(),
        metavar="SECONDS",
        help="certify this mismatch window (plant mode i flown with gains j != i): V grows by "
        "at most e over it (docs/mismatch.md)",
    )
    parser.add_argument("--solver", choices=SOLVERS, type=str.upper)
    parser.add_argument(
        "--nominal",
        action="store_true",
        help="drop the plant's uncertainty D_j, E_j (certify the nominal plant)",
    )
    parser.add_argument(
        "--out",
        metavar="FILE",
        help="write the certified gains as a ROS 2 parameter file for the controller node",
    )
    parser.add_argument(
        "--node-name",
        default=NODE_NAME,
        metavar="NAME",
        help="node the --out file is filed under (default '/**': any node name, e.g. a"
        " controller renamed with -r __node:=...)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--sweep-radius",
        nargs=3,
        metavar=("R1", "R2", "N"),
        help="sweep the radius over linspace(R1, R2, N) at the --disk d",
    )
    return parser


def _request(args: argparse.Namespace) -> DesignRequest:
    base = load_design_request(args.design) if args.design else None
    plant = args.plant or (base.plant if base else None)
    theorem = args.theorem or (base.theorem if base else None)
    if plant is None or theorem is None:
        raise FairsepControlError("give --plant and --theorem (or --design NAME)")
    disk = Disk(*args.disk) if args.disk else (base.disk if base else None)
    x0_set = tuple(tuple(x0) for x0 in args.x0) if args.x0 else (base.x0_set if base else ())
    u_max = args.u_max if args.u_max is not None else (base.u_max if base else None)
    gain = (
        args.max_gain_norm
        if args.max_gain_norm is not None
        else (base.max_gain_norm if base else None)
    )
    return DesignRequest(
        plant=plant,
        theorem=theorem,
        disk=disk,
        objective=args.objective or (base.objective if base else "feasibility"),
        u_max=u_max,
        x0_set=x0_set,
        solver=args.solver or (base.solver if base else "CLARABEL"),
        max_gain_norm=gain,
        name=base.name if base else "",
    )


def _matrix(value: np.ndarray[Any, Any] | None) -> list[list[float]] | None:
    return None if value is None else [[float(v) for v in row] for row in np.atleast_2d(value)]


def mismatch_to_json(mismatch: Mismatch) -> dict[str, Any]:
    """The ``mismatch`` object of ``--json`` (1-based modes; tau_max_s null when unbounded)."""
    tau = mismatch.tau_max_s
    return {
        "pairs": [
            {
                "plant_mode": pair.plant_mode,
                "gain_mode": pair.gain_mode,
                "growth_rate": pair.growth_rate,
                "tau_max_s": mismatch_tau_max_s([pair.growth_rate], mismatch.window_factor)
                if pair.growth_rate > 0.0
                else None,
            }
            for pair in mismatch.pairs
        ],
        "tau_max_s": tau if math.isfinite(tau) else None,
        "window_factor": mismatch.window_factor,
        "required_window_s": mismatch.required_window_s,
    }


def design_to_json(design: Design) -> dict[str, Any]:
    """The ``--json`` object of a design (see the module docstring)."""
    result: dict[str, Any] = {
        "status": design.status,
        "message": design.message,
        "id": design.id,
        "theorem": design.theorem,
        "formulation": design.formulation,
        "plant": design.plant,
        "state_order": list(design.state_order),
        "mode_names": list(design.mode_names),
        "gains": {name: _matrix(K) for name, K in design.gains.items()},
        "gain_norms": {name: float(np.linalg.norm(K, 2)) for name, K in design.gains.items()},
        "P": _matrix(design.P),
        "W": _matrix(design.W),
        "region": None if design.region is None else {"d": design.region.d, "r": design.region.r},
        "decay_rate": design.decay_rate,
        "u_max": design.u_max,
        "solver": {
            "name": design.solver.name,
            "status": design.solver.status,
            "solve_time_s": design.solver.solve_time_s,
        },
        "checks": [{"name": c.name, "passed": c.passed, "margin": c.margin} for c in design.checks],
    }
    if design.mismatch is not None:
        result["mismatch"] = mismatch_to_json(design.mismatch)
    if design.region is not None and design.status != "certified":
        result["smallest_feasible_radius"] = design.smallest_feasible_radius
    return result


def _summary(design: Design, request: DesignRequest) -> str:
    region = (
        "" if design.region is None else (f", disk C(d={design.region.d:g}, r={design.region.r:g})")
    )
    lines = [
        f"{PROGRAM}: {design.status.upper()}: theorem {design.theorem} on {design.plant}"
        f"{region}, objective {request.objective}"
    ]
    for name, K in design.gains.items():
        values = ", ".join(f"{v:.6g}" for v in K.ravel())
        lines.append(f"  K[{name}] = [{values}]  (|K| = {np.linalg.norm(K, 2):.4g})")
    if design.gains:
        lines.append(f"  decay rate of V = x^T P x: {design.decay_rate:.4g} 1/s")
    if design.u_max is not None and design.gains:
        lines.append(
            f"  |u| <= {design.u_max:g} rad on the invariant ellipsoid containing "
            f"{len(request.x0_set)} initial state(s)"
        )
    if design.mismatch is not None and design.gains:
        pairs = ", ".join(
            f"beta[{p.plant_mode}|{p.gain_mode}] = {p.growth_rate:.4g}"
            for p in design.mismatch.pairs
        )
        lines.append(
            f"  mismatch (plant|gains): {pairs} 1/s; tau_max = {design.mismatch.tau_max_s:.4g} s"
        )
    passed = sum(check.passed for check in design.checks)
    solver = design.solver
    lines.append(
        f"  solver {solver.name}: {solver.status} in {1e3 * solver.solve_time_s:.2f} ms; "
        f"{passed}/{len(design.checks)} independent checks passed"
    )
    if design.status != "certified":
        lines.append(f"  {design.message}")
    return "\n".join(lines)


def _sweep(
    synthesizer: Synthesizer, request: DesignRequest, spec: Sequence[str], as_json: bool
) -> int:
    try:
        low, high, count = float(spec[0]), float(spec[1]), int(spec[2])
    except ValueError as error:
        raise FairsepControlError(f"--sweep-radius needs R1 R2 N (numbers), got {spec}") from error
    if request.disk is None:
        raise FairsepControlError("--sweep-radius needs --disk D R (the sweep keeps d = D)")
    if count < 1 or low <= 0 or high <= 0:
        raise FairsepControlError("--sweep-radius needs R1, R2 > 0 and N >= 1")
    designs = synthesizer.sweep_radius(request.disk.d, np.linspace(low, high, count))
    if as_json:
        print(json.dumps([design_to_json(design) for design in designs]))
    else:
        print(
            f"{PROGRAM}: sweep theorem {request.theorem} on {synthesizer.plant_label}, "
            f"d = {request.disk.d:g}"
        )
        print(f"  {'r':>8}  {'status':<12} {'solver ms':>9}  max|K|")
        for design in designs:
            assert design.region is not None
            norms = [float(np.linalg.norm(K, 2)) for K in design.gains.values()]
            gain = f"{max(norms):.4g}" if norms else "-"
            print(
                f"  {design.region.r:8.4g}  {design.status:<12} "
                f"{1e3 * design.solver.solve_time_s:9.2f}  {gain}"
            )
    return EXIT_CERTIFIED if any(d.status == "certified" for d in designs) else EXIT_REFUSED


_PAPER_ONLY_OPTIONS = (
    "plant",
    "theorem",
    "disk",
    "objective",
    "u_max",
    "x0",
    "max_gain_norm",
    "solver",
    "sweep_radius",
)


def envelope_design_to_json(result: Any) -> dict[str, Any]:
    """The ``--json`` object of an envelope-robust design (module docstring)."""
    request: EnvelopeDesignRequest = result.request
    output = design_to_json(result.design)
    output["region"] = {
        "kind": "decay+sector",
        "decay": request.decay,
        "sector_half_angle_deg": request.sector_half_angle_deg,
    }
    certificate = result.certificate
    output["envelope"] = {
        "name": result.envelope.name,
        "source": result.envelope.source,
        "origin": result.envelope.origin,
        "integral_action": request.integral_action,
        "figures": {} if certificate is None else certificate.figures,
    }
    output["margins"] = [] if certificate is None else list(certificate.margins)
    return output


def _envelope_main(args: argparse.Namespace, request: EnvelopeDesignRequest) -> int:
    """``--design`` of the envelope-robust formulation: synthesise, certify, report, write."""
    given = [name for name in _PAPER_ONLY_OPTIONS if getattr(args, name) not in (None, False)]
    if args.nominal:
        given.append("nominal")
    if given:
        options = ", ".join("--" + name.replace("_", "-") for name in given)
        raise FairsepControlError(f"{options}: not options of an envelope-robust design")
    if args.mismatch_window is not None:
        request = dataclasses.replace(request, mismatch_window_s=args.mismatch_window)
    # Lazy: cvxpy only on this path.
    from fairsep_control.core.envelope_synthesis import synthesize_envelope  # noqa: PLC0415

    result = synthesize_envelope(request)
    design = result.design
    if design.status == "certified" and args.out:
        write_gains_yaml(design, args.out, args.node_name)
    if args.json:
        print(json.dumps(envelope_design_to_json(result)))
    else:
        figures = {} if result.certificate is None else result.certificate.figures
        lines = [
            f"{PROGRAM}: {design.status.upper()}: envelope-robust on {design.plant}, state"
            f" [{', '.join(design.state_order)}], region Re < -{request.decay:g}, sector"
            f" {request.sector_half_angle_deg:g} deg"
        ]
        for name, K in design.gains.items():
            lines.append(f"  K[{name}] = [{', '.join(f'{v:.6g}' for v in K.ravel())}]")
        for key, value in figures.items():
            if key.startswith(("tau_max_s", "worst_")):
                lines.append(f"  {key} = {value}")
        passed = sum(check.passed for check in design.checks)
        lines.append(f"  {passed}/{len(design.checks)} independent checks passed; {design.message}")
        print("\n".join(lines))
    if design.status == "certified":
        return EXIT_CERTIFIED
    if design.status == "infeasible":
        print(f"{PROGRAM}: {design.message}", file=sys.stderr)
        return EXIT_REFUSED
    print(f"{PROGRAM}: uncertified, nothing written: {design.message}", file=sys.stderr)
    return EXIT_UNCERTIFIED


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``synthesize`` (console script and ``python -m``)."""
    args = _parser().parse_args(argv)
    try:
        if args.design:
            named = load_named_request(args.design)
            if isinstance(named, EnvelopeDesignRequest):
                return _envelope_main(args, named)
        request = _request(args)
        plant = load_plant(request.plant)
        label = request.plant
        if args.nominal:
            plant, label = plant.nominal(), f"{request.plant}-nominal"
        synthesizer = Synthesizer(
            plant,
            request.theorem,
            request.objective,
            u_max=request.u_max,
            x0_set=request.x0_set or None,
            solver=request.solver,
            max_gain_norm=request.max_gain_norm,
            mismatch_window_s=args.mismatch_window,
        )
        synthesizer.plant_label = label
        if args.sweep_radius:
            if args.out:
                raise FairsepControlError("--out cannot be combined with --sweep-radius")
            return _sweep(synthesizer, request, args.sweep_radius, args.json)
        design = synthesizer.design(request.disk)
        if design.status == "certified" and args.out:
            write_gains_yaml(design, args.out, args.node_name)
    except FairsepError as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        return EXIT_REFUSED
    if args.json:
        print(json.dumps(design_to_json(design)))
    else:
        print(_summary(design, request))
        if design.status == "certified" and args.out:
            print(f"  wrote {args.out}")
    if design.status == "certified":
        return EXIT_CERTIFIED
    if design.status == "infeasible":
        print(f"{PROGRAM}: {design.message} ({design.solver.status})", file=sys.stderr)
        return EXIT_REFUSED
    worst = min(design.failed_checks, key=lambda c: c.margin, default=None)
    detail = f"check {worst.name} failed by {-worst.margin:.3g}" if worst else design.message
    print(f"{PROGRAM}: uncertified, nothing written: {detail}", file=sys.stderr)
    return EXIT_UNCERTIFIED


if __name__ == "__main__":
    sys.exit(main())
