"""The certificate checked along a flight of a 3-state (integral-action) design.

A synthetic flight of z = [omega_z, alpha, xi] (operating points at zero) under a discrete
closed loop M whose alpha integral is the law's xi_{k+1} = xi_k + T alpha_k, with P certifying
z_{k+1}^T P z_{k+1} <= rho z_k^T P z_k, rho = exp(-2d T): V decays at the GainSet's rate at every
step. The controller's ControllerStatus every 10 steps carries xi (``integrator_state``) and
V = z^T P z; between statuses the analysis continues xi by the same integration.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from scipy.linalg import expm, solve_discrete_lyapunov

from fairsep_analysis.analysis import analyze_flight
from fairsep_common.bag.definitions import MessageDefinitionSource
from fairsep_common.bag.metadata import TopicSpec
from fairsep_common.bag.reader import (
    COMMAND_TYPE,
    DISTURBANCE_TYPE,
    GAIN_SET_TYPE,
    STATE_TYPE,
    STATUS_TYPE,
    read_flight,
)
from fairsep_common.bag.writer import BagWriter
from fairsep_common.ros.topics import (
    AERO_DISTURBANCE_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    STATE_TOPIC,
)

DT_S = 0.001
STEPS = 1500
STATUS_EVERY = 10
#: Continuous (omega_z, alpha) rows of the closed loop about the operating point, with xi.
L_ROWS = np.array([[-3.0, -2.0, -4.0], [1.0, -1.0, -0.5]])
MISMATCH = (700, 712)  # steps flown with mode 1's gains on configuration 2


def _closed_loop() -> tuple[np.ndarray, np.ndarray, float]:
    """(M, P, decay rate 2d [1/s]) of the discrete 3-state loop (module docstring)."""
    continuous = np.vstack([L_ROWS, np.zeros((1, 3))])
    M = expm(continuous * DT_S)
    M[2] = [0.0, DT_S, 1.0]  # the law's integration of alpha
    radius = float(np.max(np.abs(np.linalg.eigvals(M))))
    assert radius < 1.0
    root = 0.5 * (1.0 + radius)
    P = solve_discrete_lyapunov((M / root).T, np.eye(3))
    return M, P, -math.log(root**2) / DT_S


def _default(typestore: Any, kind: str, **fields: Any) -> Any:
    """A message of ``kind`` with zero/empty fields, ``fields`` set."""
    values: dict[str, Any] = {}
    for name, (node_kind, detail) in typestore.fielddefs[kind][1]:
        if name in fields:
            continue
        if node_kind == Nodetype.BASE:
            base = detail[0]
            values[name] = "" if base == "string" else False if base == "bool" else 0
        elif node_kind == Nodetype.NAME:
            values[name] = _default(typestore, str(detail))
        else:
            inner = detail[0]
            base = inner[1][0] if inner[0] == Nodetype.BASE else ""
            dtype = {"bool": np.bool_, "uint32": np.uint32, "float64": np.float64}.get(base)
            values[name] = np.zeros(0, dtype=dtype) if dtype is not None else []
    return typestore.types[kind](**values, **fields)


def _header(typestore: Any, t_s: float) -> Any:
    ns = round(t_s * 1e9)
    stamp = typestore.types["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9)
    return typestore.types["std_msgs/msg/Header"](stamp=stamp, frame_id="body")


def fly(bag_dir: Path, xi_offset: float = 0.0) -> tuple[Path, np.ndarray, np.ndarray]:
    """Write the flight; return the bag, z per step and P (``xi_offset`` corrupts the xi the
    statuses report, not their V)."""
    definitions = MessageDefinitionSource()
    typestore = get_typestore(Stores.ROS2_KILTED)
    for kind in (STATE_TYPE, COMMAND_TYPE, STATUS_TYPE, GAIN_SET_TYPE, DISTURBANCE_TYPE):
        typestore.register(get_types_from_msg(definitions.msg_text(kind), kind))
    M, P, decay = _closed_loop()
    writer = BagWriter(bag_dir)
    channels = {
        kind: writer.add_topic(
            TopicSpec(
                name=topic,
                type=kind,
                message_definition=definitions.definition(kind),
                type_description_hash=definitions.type_hash(kind),
            )
        )
        for topic, kind in (
            (STATE_TOPIC, STATE_TYPE),
            (ELEVATOR_COMMAND_TOPIC, COMMAND_TYPE),
            (CONTROLLER_STATUS_TOPIC, STATUS_TYPE),
            (GAIN_SET_TOPIC, GAIN_SET_TYPE),
            (AERO_DISTURBANCE_TOPIC, DISTURBANCE_TYPE),
        )
    }

    def write(kind: str, t_s: float, message: Any) -> None:
        data = bytes(typestore.serialize_cdr(message, kind))
        writer.write(channels[kind], round(1e9 * t_s), data, round(1e9 * t_s))

    gains = np.array([[-1.0, -2.0, -3.0], [-1.5, -2.5, -3.5]])
    write(GAIN_SET_TYPE, 0.0, _default(
        typestore, GAIN_SET_TYPE, header=_header(typestore, 0.0), id="three-state-test",
        mode_names=["with_fairing", "without_fairing"],
        state_order=["omega_z", "alpha", "alpha_integral"], n_states=3, n_inputs=1,
        gains=gains.reshape(-1), p=P.reshape(-1), w=np.linalg.inv(P).reshape(-1),
        decay_rate=decay, x_trim=np.zeros(4), u_trim=np.zeros(2), u_limit=1.0,
        theorem="test", status="certified",
    ))  # fmt: skip
    # no separation loads, no uncertainty: the whole flight is the certified loop
    write(
        DISTURBANCE_TYPE, 0.0, _default(typestore, DISTURBANCE_TYPE, header=_header(typestore, 0.0))
    )
    z = np.zeros((STEPS, 3))
    z[0] = [0.05, 0.02, 0.0]
    for k in range(1, STEPS):
        z[k] = M @ z[k - 1]
    for k in range(STEPS):
        t_s = k * DT_S
        mismatched = MISMATCH[0] <= k < MISMATCH[1]
        configuration = 2 if k >= MISMATCH[0] else 1
        mode = 1 if k < MISMATCH[1] else 2
        header = _header(typestore, t_s)
        u = float(gains[mode - 1] @ z[k])
        write(STATE_TYPE, t_s, _default(
            typestore, STATE_TYPE, header=header, step=k, omega_z=z[k, 0], alpha=z[k, 1],
            speed=1655.9, altitude=21_000.0, mach=5.6, dynamic_pressure=103_800.0, delta_e=u,
            configuration=configuration,
        ))  # fmt: skip
        write(COMMAND_TYPE, t_s, _default(
            typestore, COMMAND_TYPE, header=header, step=k, delta_e=u, delta_e_unsaturated=u,
            mode=mode,
        ))  # fmt: skip
        if k % STATUS_EVERY == 0:
            write(STATUS_TYPE, t_s, _default(
                typestore, STATUS_TYPE, header=header, active_mode=mode,
                gain_set_id="three-state-test", lyapunov_value=float(z[k] @ P @ z[k]),
                mode_mismatch=mismatched, states_answered=k + 1,
                integrator_state=np.array([z[k, 2] + xi_offset]),
            ))  # fmt: skip
    writer.close()
    return bag_dir, z, P


def test_v_of_a_three_state_flight_is_the_controllers_and_decays(tmp_path: Path) -> None:
    bag, z, P = fly(tmp_path / "bag")
    analysis = analyze_flight(read_flight(bag))
    certificate = analysis.metrics["certificate"]
    assert certificate["evaluated"] and certificate["n_states"] == 3
    agreement = certificate["controller_lyapunov_agreement"]
    assert agreement["compared"] == STEPS // STATUS_EVERY
    assert agreement["disagreeing"] == 0 and agreement["operating_point_of"] == "configuration"
    # V with xi continued between the statuses is the flight's own V at every step
    np.testing.assert_allclose(
        analysis.series["lyapunov"], np.einsum("ki,ij,kj->k", z, P, z), rtol=1e-9, atol=1e-18
    )
    assert certificate["checked_steps"] > STEPS // 2
    assert certificate["bound_holds"], certificate["violations"][:3]
    assert certificate["iss"]["bound_holds"]
    assert analysis.metrics["record"]["findings"] == []
    (window,) = analysis.metrics["mismatch_windows"]
    assert window["steps"] == MISMATCH[1] - MISMATCH[0]
    assert window["v_before"] == pytest.approx(float(z[MISMATCH[0]] @ P @ z[MISMATCH[0]]))


def test_an_integrator_state_that_does_not_give_the_controllers_v_is_a_finding(
    tmp_path: Path,
) -> None:
    bag, _, _ = fly(tmp_path / "bag", xi_offset=0.01)
    metrics = analyze_flight(read_flight(bag)).metrics
    agreement = metrics["certificate"]["controller_lyapunov_agreement"]
    assert agreement["disagreeing"] == agreement["compared"] > 0
    (finding,) = metrics["record"]["findings"]
    assert finding["key"] == "v_disagreement" and finding["disputes_verdict"]
