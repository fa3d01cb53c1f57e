"""The analysis report: ``metrics.json`` (SI) and ``report.md`` (degrees for people), ROS-free."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["render_markdown", "write_metrics"]

PHASES = ("pre", "separation", "post")


def _json_ready(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _json_ready(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_ready(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_metrics(path: Path, metrics: dict[str, Any] | list[dict[str, Any]]) -> Path:
    """Write metrics as strict JSON (non-finite numbers become null)."""
    path.write_text(json.dumps(_json_ready(metrics), indent=2, allow_nan=False) + "\n")
    return path


def _deg(value: float | None, digits: int = 3) -> str:
    return "–" if value is None else f"{math.degrees(value):.{digits}f}"


def _num(value: Any, digits: int = 4) -> str:
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return lines


def _phase_rows(metrics: dict[str, Any]) -> list[list[str]]:
    phases = metrics["phases"]

    def row(label: str, key: str, fmt: Any, source: str | None = None) -> list[str]:
        cells = [label]
        for name in PHASES:
            entry = phases[name] if source is None else phases[name][source]
            cells.append(fmt(entry.get(key)))
        return cells

    return [
        row("steps", "steps", _num),
        row("start [s]", "start_s", _num),
        row("end [s]", "end_s", _num),
        row("peak abs omega_z [deg/s]", "peak_abs_omega_z_rad_s", _deg),
        row("peak abs alpha [deg]", "peak_abs_alpha_rad", _deg),
        row("peak abs alpha - alpha_trim [deg]", "peak_abs_alpha_deviation_rad", _deg),
        row("peak abs delta_e (actuator) [deg]", "peak_abs_delta_e_rad", _deg),
        row("peak abs delta_e (command) [deg]", "peak_abs_delta_e_command_rad", _deg),
        row("time in saturation [s]", "time_in_saturation_s", _num),
        row("hold commands", "hold_steps", _num),
        row("late steps", "late_steps", _num),
        row("missed steps", "missed_steps", _num),
        row("states without command", "states_without_command", _num),
        row("controller restarts", "controller_restarts", _num),
        row("refused messages (foreign, out of order, phase)", "refused_messages", _num),
        row("states missing from the bag", "states_missing_from_bag", _num),
        row("peak abs delta C_L", "peak_abs_delta_c_l", _num, "disturbance"),
        row("peak abs delta C_D", "peak_abs_delta_c_d", _num, "disturbance"),
        row("peak abs delta C_Y", "peak_abs_delta_c_y", _num, "disturbance"),
        row("peak abs delta C_mz", "peak_abs_delta_c_mz", _num, "disturbance"),
        row("peak abs bolt torque [N m]", "peak_abs_bolt_torque_nm", _num, "disturbance"),
        row("peak norm F", "peak_uncertainty_norm", _num, "disturbance"),
    ]


def _timing_lines(timing: dict[str, Any] | None) -> list[str]:
    """The loop's timing: state->command latency (bag), the simulator's round trip and pacing."""
    if not timing:
        return []
    latency = timing["state_to_command_latency_ms"]
    lines = [
        "",
        "### Loop timing",
        "",
        f"State->command latency over {latency['steps']} steps (publish stamp of a step's"
        f" command minus its state's, from the bag): p50 {_num(latency['p50_ms'])} ms, p99"
        f" {_num(latency['p99_ms'])} ms, max {_num(latency['max_ms'])} ms.",
    ]
    loop = timing.get("simulator")
    if isinstance(loop, dict):
        trip = loop.get("round_trip_ms") or {}
        lines += [
            "",
            f"Simulator ({loop.get('mode')}): round trip state published -> command received"
            f" p50 {_num(trip.get('p50'))} ms, p99 {_num(trip.get('p99'))} ms, max"
            f" {_num(trip.get('max'))} ms; steps flown with their own command"
            f" {_num(100 * float(loop.get('fresh_share', math.nan)))} %, late"
            f" {loop.get('late_steps')}, missed {loop.get('missed_steps')}.",
        ]
    return lines


def _agreement(certificate: dict[str, Any]) -> dict[str, Any]:
    agreement = certificate.get("controller_lyapunov_agreement")
    return agreement if isinstance(agreement, dict) else {}


def _record_lines(record: dict[str, Any] | None) -> list[str]:
    """What the bag holds besides the loop's own messages (fairsep_analysis.record_checks)."""
    if not record or not record.get("findings"):
        return []
    lines = [
        "> **RECORD DISPUTED** — the verdict depends on messages that are not the loop's own;"
        " the figures below are from the genuine record."
        if record.get("disputed")
        else "> **Record** — messages that are not the loop's own, kept out of the analysis.",
        ">",
    ]
    lines += [f"> - {finding['text']}" for finding in record["findings"]]
    return [*lines, ""]


def _run_section(metrics: dict[str, Any], label: str, figures: Sequence[str]) -> list[str]:
    lines = [f"## {label}", "", f"Bag: `{metrics['bag']}`", ""]
    if metrics["partial"]:
        lines += [
            f"> **PARTIAL BAG** — {metrics['partial_reason']}. Everything readable up to that"
            " point is analysed below.",
            "",
        ]
    lines += _record_lines(metrics.get("record"))
    lines += [
        f"{metrics['states']} states, steps {metrics['first_step']}..{metrics['last_step']},"
        f" t = {metrics['start_s']:.4f} .. {metrics['end_s']:.4f} s, control period"
        f" {_num(metrics['control_period_s'])} s.",
        "",
        "### Per phase",
        "",
        "pre = before t0 (BOLT_FIRED), separation = t0 .. t4 (LATERAL_PUSH_DONE), post = after t4.",
        "",
    ]
    lines += _table(["", *PHASES], _phase_rows(metrics))
    sep = metrics["separation"]
    post = metrics["phases"]["post"]
    lines += [
        "",
        "### Separation and switch",
        "",
        *_table(
            ["event", "t [s]"],
            [[name, f"{t:.4f}"] for name, t in sep["event_times_s"].items()],
        ),
        "",
        f"- gains switched at {_num(sep['switch_time_s'])} s (step {_num(sep['switch_step'])}):"
        f" {_num(sep['switch_delay_after_bolt_fired_s'])} s"
        f" ({_num(sep['switch_delay_after_bolt_fired_steps'])} steps) after BOLT_FIRED",
        f"- plant configuration changed at {_num(sep['configuration_change_time_s'])} s"
        f" (switch minus configuration change: {_num(sep['switch_minus_configuration_change_s'])}"
        " s)",
        f"- after the switch: peak abs omega_z {_deg(sep['peak_abs_omega_z_after_switch_rad_s'])}"
        f" deg/s; 2 % settling time of omega_z {_num(post['settling_time_omega_z_s'])} s, of"
        f" alpha (about {_deg(post['settling_reference_alpha_rad'])} deg)"
        f" {_num(post['settling_time_alpha_s'])} s (– = not settled by the end of the record)",
    ]
    lock = metrics["lockstep"]
    lines += [
        "",
        "### Lockstep",
        "",
        f"Controller counters (reconstructed over {_num(lock.get('controller_restarts'))}"
        f" controller restart(s)): late {_num(lock['late_steps'])}, missed"
        f" {_num(lock['missed_steps'])}, rejected {_num(lock['rejected_states'])}, refused"
        f" messages {_num(lock.get('refused_messages'))}. Commands the recorder never received:"
        f" {_num(lock.get('commands_not_recorded'))}. From the bag:"
        f" {lock['states_without_command']} states without a command,"
        f" {lock['states_missing_from_bag']} states missing,"
        f" {lock['commands_without_recorded_state']} commands whose state is not in the bag,"
        f" {lock['command_stamp_mismatches']}"
        f" command stamps differing from their state, {lock['hold_steps']} hold commands."
        + (
            f" Steps flown on a held command (the simulator's record):"
            f" {lock['steps_flown_on_held_command']}."
            if lock.get("steps_flown_on_held_command") is not None
            else ""
        ),
    ]
    lines += _timing_lines(metrics.get("timing"))
    lines += ["", "### Certificate along the flight", ""]
    cert = metrics["certificate"]
    if not cert["evaluated"]:
        lines.append(f"Not evaluated: {cert['reason']}.")
    else:
        verdict = (
            "**holds**"
            if cert["bound_holds"]
            else f"**violated** in {cert['violation_count']} interval(s),"
            f" {cert['violating_steps']} steps"
        )
        lines += [
            f"Gain set `{cert['gain_set_id']}` (theorem {cert['theorem']}, C(d ="
            f" {cert['region_d_1_s']:g}, r = {cert['region_r_1_s']:g})), decay rate 2d ="
            f" {cert['decay_rate_1_s']:g} 1/s. V = z^T P z, z = [x - x0, xi] about the operating"
            f" point of the {_agreement(cert).get('operating_point_of', 'mode')}"
            f" ({_num(cert.get('n_states'))} states); it agrees with the controller's own"
            " ControllerStatus.lyapunov_value to"
            f" {_num(cert['max_rel_diff_vs_controller_lyapunov'], 2)} (relative;"
            f" {_num(_agreement(cert).get('disagreeing'))} of"
            f" {_num(_agreement(cert).get('compared'))} statuses disagree).",
            "",
            "Bound V(t) <= V(t_s) exp(-2d (t - t_s)) on disturbance-free stretches (loads zero,"
            " no saturation, no hold, no mode/configuration change;"
            f" F: {cert['uncertainty_policy']})"
            f" with slack: relative {cert['rel_tol']:g} plus V floor {cert['v_floor']:g}."
            f" Checked {cert['checked_steps']} steps: {verdict}.",
            "",
        ]
        lines += _table(
            ["stretch", "t_s [s]", "end [s]", "steps", "mode", "config", "V(t_s)", "V(end)",
             "violating steps", "max V/bound"],
            [
                [str(i), f"{s['start_s']:.4f}", f"{s['end_s']:.4f}", str(s["steps"]),
                 str(s["mode"]), str(s["configuration"]), _num(s["v_start"]),
                 _num(s["v_end"]), str(s["violating_steps"]),
                 _num(s["max_ratio_v_to_bound"], 6)]
                for i, s in enumerate(cert["stretches"])
            ],
        )  # fmt: skip
        if cert["violations"]:
            lines += ["", "Violations (contiguous intervals; V/bound is – where the bound is below"
                      " the V floor):", ""]  # fmt: skip
            shown = cert["violations"][:50]
            lines += _table(
                ["stretch", "from [s]", "to [s]", "steps", "worst at [s]", "max V - bound",
                 "max V/bound"],
                [
                    [str(v["stretch"]), f"{v['start_s']:.4f}", f"{v['end_s']:.4f}",
                     str(v["steps"]), f"{v['worst_time_s']:.4f}", _num(v["max_excess"]),
                     _num(v["max_ratio_v_to_bound"], 6)]
                    for v in shown
                ],
            )  # fmt: skip
            if cert["violation_count"] > len(shown):
                lines.append(
                    f"\n… and {cert['violation_count'] - len(shown)} more (all in metrics.json)."
                )
        lines += _iss_section(cert.get("iss"))
    lines += _mismatch_section(metrics.get("mismatch_windows", []))
    if figures:
        lines += ["", "### Figures", ""]
        lines += [f"![{Path(name).stem}]({name})" for name in figures]
    return [*lines, ""]


def _iss_rows(stretches: Sequence[dict[str, Any]]) -> list[list[str]]:
    return [
        [str(s["stretch"]), f"{s['start_s']:.4f}", f"{s['end_s']:.4f}", str(s["steps"]),
         str(s["loaded_steps"]), _num(s["v_start"]), _num(s["v_end"]), _num(s["iss_bound_end"]),
         str(s["violating_steps"]), _num(s["max_ratio_v_to_iss_bound"], 6),
         _num(s["peak_load_input_p_norm"]), _num(s["peak_drift_input_p_norm"])]
        for s in stretches
    ]  # fmt: skip


_ISS_HEADER = ["stretch", "t_s [s]", "end [s]", "steps", "loaded steps", "V(t_s)", "V(end)",
               "ISS bound (end)", "violating steps", "max V/ISS bound", "peak |g_w|_P",
               "peak |g_x0|_P"]  # fmt: skip


def _iss_section(iss: dict[str, Any] | None) -> list[str]:
    """The input-to-state form of the decay bound (docs/mismatch.md, "Input-to-state bound")."""
    if not iss:
        return []
    verdict = (
        "**holds**"
        if iss["bound_holds"]
        else f"**violated** in {iss['violation_count']} interval(s), {iss['violating_steps']}"
        f" steps (max V/ISS bound {_num(iss['max_ratio_v_to_iss_bound'], 6)}, max excess"
        f" {_num(iss['max_excess'])})"
    )
    lines = [
        "",
        "#### ISS bound (the recorded inputs: separation loads and operating-point drift)",
        "",
        "V(t) <= min over eps of exp((r + eps)(t - t_s)) V(t_s) + (1/eps) int exp((r + eps)(t -"
        f" s)) g^T P g ds, r = {iss['rate_1_s']:g} 1/s, g = g_w (loads: {iss['loads_input']}) +"
        f" g_x0 (-dx0/dt), eps on a grid of {len(iss['eps_grid_1_s'])} values"
        f" {iss['eps_grid_1_s'][0]:g}-{iss['eps_grid_1_s'][-1]:g} 1/s. Stretches as above but"
        " loads allowed (they are the input). Checked"
        f" {iss['checked_steps']} steps ({iss['loaded_steps']} under loads): {verdict}.",
        "",
    ]
    lines += _table(_ISS_HEADER, _iss_rows(iss["stretches"]))
    drift = iss.get("on_decay_stretches")
    if drift:
        lines += [
            "",
            "On the decay check's own stretches (same t_s; no load acts there, so g = g_x0):"
            f" {'**holds**' if drift['bound_holds'] else '**violated**'}"
            f" ({drift['violating_steps']} violating steps).",
            "",
        ]
        lines += _table(_ISS_HEADER, _iss_rows(drift["stretches"]))
        if drift["on_decay_violations"]:
            lines += ["", "Where the disturbance-free decay bound is violated:", ""]
            lines += _table(
                ["from [s]", "to [s]", "steps", "ISS-violating steps", "max V/ISS bound",
                 "max V - ISS bound"],
                [
                    [f"{v['start_s']:.4f}", f"{v['end_s']:.4f}", str(v["steps"]),
                     str(v["iss_violating_steps"]), _num(v["max_ratio_v_to_iss_bound"], 6),
                     _num(v["max_excess_over_iss_bound"])]
                    for v in drift["on_decay_violations"]
                ],
            )  # fmt: skip
    return lines


def _growth(window: dict[str, Any]) -> float | None:
    before, after = window.get("iss_v_before"), window.get("iss_v_after")
    return after / before if before and after is not None else None


def _mismatch_section(windows: Sequence[dict[str, Any]]) -> list[str]:
    """The mismatch windows: controller mode j != plant configuration i (docs/mismatch.md)."""
    lines = ["", "### Mismatch windows", ""]
    if not windows:
        return [*lines, "None: the controller's mode matched the plant configuration throughout."]
    lines += [
        "Controller mode (gains K_j) differs from the plant configuration i. Bound exp(beta_ij"
        " tau) from the gain set's mismatch certificate; within bound = V(t) <= V(t_s)"
        " exp(beta_ij (t - t_s)) on the window's disturbance-free steps. ISS bound: the same"
        " growth rate with the recorded inputs (loads, drift) added, V about the x0 flown at"
        " each step (V(t_s) below); a disturbed window's within bound is its ISS verdict"
        " (basis iss), the disturbance-free bound stays shown.",
        "",
    ]
    lines += _table(
        ["start [s]", "length [s]", "plant i", "gains j", "beta_ij [1/s]", "V growth",
         "bound", "disturbed", "checked steps", "ISS: V(t_s)", "ISS: V growth", "ISS bound",
         "within ISS bound", "within bound", "basis", "tau_max [s]", "longer than tau_max"],
        [
            [f"{w['start_s']:.4f}", _num(w["duration_s"]), str(w["plant_mode"]),
             str(w["gain_mode"]), _num(w["growth_rate_1_s"]), _num(w["v_growth"]),
             _num(w["bound"]), _num(w["disturbed"]), str(w["checked_steps"]),
             _num(w.get("iss_v_before")), _num(_growth(w)), _num(w.get("iss_bound")),
             _num(w.get("within_iss_bound")), _num(w["within_bound"]),
             str(w.get("within_bound_basis") or "–"), _num(w["tau_max_s"]),
             _num(w["longer_than_tau_max"])]
            for w in windows
        ],
    )  # fmt: skip
    return lines


def _comparison(first: dict[str, Any], second: dict[str, Any]) -> list[str]:
    rows = []
    for name in PHASES:
        for key, label in (
            ("peak_abs_omega_z_rad_s", "peak abs omega_z [deg/s]"),
            ("peak_abs_alpha_rad", "peak abs alpha [deg]"),
            ("peak_abs_delta_e_rad", "peak abs delta_e [deg]"),
        ):
            a = first["phases"][name][key]
            b = second["phases"][name][key]
            rows.append([f"{name}: {label}", _deg(a), _deg(b)])
        rows.append(
            [
                f"{name}: time in saturation [s]",
                _num(first["phases"][name]["time_in_saturation_s"]),
                _num(second["phases"][name]["time_in_saturation_s"]),
            ]
        )
    for key, label in (
        ("settling_time_omega_z_s", "post: omega_z settling [s]"),
        ("settling_time_alpha_s", "post: alpha settling [s]"),
    ):
        rows.append(
            [label, _num(first["phases"]["post"][key]), _num(second["phases"]["post"][key])]
        )
    cert_a, cert_b = first["certificate"], second["certificate"]
    rows.append(
        [
            "decay bound",
            "holds" if cert_a.get("bound_holds") else f"{cert_a.get('violation_count')} violations",
            "holds" if cert_b.get("bound_holds") else f"{cert_b.get('violation_count')} violations",
        ]
    )
    rows.append(["gain set", str(cert_a.get("gain_set_id")), str(cert_b.get("gain_set_id"))])
    return ["## Side by side", "", *_table(["", "run", "other"], rows), ""]


def render_markdown(
    metrics: Sequence[dict[str, Any]], labels: Sequence[str], figures: Sequence[str]
) -> str:
    """The report text for one run, or two side by side (``--compare``)."""
    title = "# Flight analysis" + (
        f": {labels[0]}" if len(labels) == 1 else f": {' vs '.join(labels)}"
    )
    lines = [title, ""]
    if any(m["partial"] for m in metrics):
        lines += ["**This report is based on a partial bag** (see below).", ""]
    if len(metrics) == 2:
        lines += _comparison(metrics[0], metrics[1])
    for index, (entry, label) in enumerate(zip(metrics, labels, strict=True)):
        lines += _run_section(entry, label, figures if index == 0 else ())
    return "\n".join(lines)
