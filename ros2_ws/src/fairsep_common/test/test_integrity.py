"""fairsep_common.integrity: per-publisher identity and sequence checks, phase order and
phase-vs-configuration agreement, without ROS."""

from __future__ import annotations

from collections.abc import Callable

from fairsep_common.integrity import (
    DEFAULT_DISCOVERY_GRACE_S,
    DISCOVERY_POLL_S,
    MAX_GRACED_PUBLISHERS,
    UNNAMED,
    PhaseGuard,
    SequenceTracker,
    SourceGuard,
    Verdict,
)
from fairsep_common.phases import (
    CONFIGURATION_WITH_FAIRING as WITH,
)
from fairsep_common.phases import (
    CONFIGURATION_WITHOUT_FAIRING as WITHOUT,
)

SIM = b"\x01" * 15 + b"\x03"
SIM_RESTARTED = b"\x01" * 15 + b"\x04"
ATTACKER = b"\x02" * 15 + b"\x03"


def _guard(graph: dict[bytes, str] | Callable[[bytes], str | None]) -> SourceGuard:
    owner_of = graph.get if isinstance(graph, dict) else graph
    return SourceGuard("/fairsep/state", "simulator", owner_of)


def test_pairs_with_the_peer_and_refuses_a_foreign_publisher_counting_and_reporting_once() -> None:
    guard = _guard({SIM: "/simulator", ATTACKER: "/attacker"})
    first = guard.check(SIM, 1, 0.0)
    assert first.accepted and first.paired and first.first
    assert guard.pinned == SIM and guard.pairings == 1
    forged = [guard.check(ATTACKER, k, 0.0) for k in range(1, 4)]
    assert [c.verdict for c in forged] == [Verdict.FOREIGN] * 3
    assert [c.first for c in forged] == [True, False, False]
    assert "/attacker" in forged[0].reason
    assert guard.foreign == 3
    assert guard.check(SIM, 2, 0.0).accepted  # the peer is unaffected


def test_refuses_a_missing_identity_and_an_unlisted_publisher_after_the_grace() -> None:
    guard = _guard({})
    assert guard.check(None, 1, 0.0).verdict is Verdict.FOREIGN
    assert guard.check(SIM, 1, 0.0).verdict is Verdict.PENDING
    assert guard.check(SIM, 2, DEFAULT_DISCOVERY_GRACE_S).verdict is Verdict.FOREIGN
    assert guard.foreign == 2 and guard.pending == 1 and guard.pinned is None


def test_a_peer_the_graph_names_late_is_pending_then_paired_without_waiting() -> None:
    """DDS delivers before the node-name mapping reaches the graph: the endpoint is listed
    without its node's name (UNNAMED) or not at all; its messages wait for no one."""
    answers = iter([None, UNNAMED, UNNAMED])

    def late_graph(gid: bytes) -> str | None:
        return next(answers, "/simulator")

    guard = _guard(late_graph)
    checks = [guard.check(SIM, k + 1, k * 0.01) for k in range(4)]
    assert [c.verdict for c in checks] == [Verdict.PENDING] * 3 + [Verdict.ACCEPTED]
    assert [c.first for c in checks[:3]] == [True, False, False]  # "holding" logged once
    assert "not named" in checks[0].reason
    assert checks[3].paired and guard.pinned == SIM and guard.foreign == 0


def test_a_pending_publisher_is_looked_up_at_most_every_poll_period() -> None:
    lookups: list[bytes] = []

    def unnamed(gid: bytes) -> str | None:
        lookups.append(gid)
        return None

    guard = _guard(unnamed)
    for k in range(100):  # a burst of 100 messages within 1 ms
        assert guard.check(SIM, k + 1, k * 1e-5).verdict is Verdict.PENDING
    assert len(lookups) <= 2
    guard.check(SIM, 101, DISCOVERY_POLL_S + 0.001)
    assert len(lookups) <= 3


def test_an_unnamed_publisher_is_foreign_after_one_grace_and_at_once_when_paired() -> None:
    guard = _guard({SIM: "/simulator", ATTACKER: UNNAMED})
    assert guard.check(ATTACKER, 1, 0.0).verdict is Verdict.PENDING
    late = guard.check(ATTACKER, 2, DEFAULT_DISCOVERY_GRACE_S + 0.01)
    assert late.verdict is Verdict.FOREIGN and "does not name" in late.reason
    # Paired with a live peer: an unnamed newcomer is refused at once (no grace).
    assert guard.check(SIM, 1, 3.0).accepted
    other = b"\x05" * 16
    assert guard.check(other, 1, 3.1).verdict is Verdict.FOREIGN
    assert guard.foreign == 2 and guard.pending == 1


def test_the_discovery_grace_is_bounded_to_a_few_publishers() -> None:
    guard = _guard({})
    verdicts = [
        guard.check(bytes([k]) * 16, 1, 0.0).verdict for k in range(MAX_GRACED_PUBLISHERS + 3)
    ]
    assert verdicts == [Verdict.PENDING] * MAX_GRACED_PUBLISHERS + [Verdict.FOREIGN] * 3


def test_a_second_genuine_looking_source_is_refused_once_the_graph_names_it() -> None:
    """Pending is not pairing: a newcomer named like the peer, while the peer talks, is foreign."""
    graph = {SIM: "/simulator", SIM_RESTARTED: UNNAMED}
    guard = _guard(graph)
    assert guard.check(SIM, 1, 0.0).accepted
    graph[SIM_RESTARTED] = "/simulator"
    second = guard.check(SIM_RESTARTED, 1, 0.1)
    assert second.verdict is Verdict.FOREIGN and "second publisher" in second.reason
    assert guard.pinned == SIM


def test_sequence_numbers_must_increase_and_gaps_are_counted() -> None:
    guard = _guard({SIM: "/simulator"})
    assert guard.check(SIM, 5, 0.0).accepted
    assert guard.check(SIM, 6, 0.0).accepted
    replay = guard.check(SIM, 6, 0.0)
    assert replay.verdict is Verdict.OUT_OF_ORDER and replay.first
    assert guard.check(SIM, 3, 0.0).verdict is Verdict.OUT_OF_ORDER
    assert guard.out_of_order == 2
    skipped = guard.check(SIM, 10, 0.0)
    assert skipped.accepted and skipped.gap == 3 and guard.gaps == 3


def test_a_second_live_publisher_of_the_peer_node_is_foreign() -> None:
    """An attacker that names its node like the peer does not take over a live, talking peer."""
    guard = _guard({SIM: "/simulator", SIM_RESTARTED: "/simulator"})
    assert guard.check(SIM, 1, 0.0).accepted
    second = guard.check(SIM_RESTARTED, 1, 0.5)
    assert second.verdict is Verdict.FOREIGN and "second publisher" in second.reason
    assert guard.pinned == SIM


def test_a_restarted_peer_is_paired_again_once_the_old_one_left_or_fell_silent() -> None:
    graph = {SIM: "/simulator"}
    guard = _guard(graph)
    assert guard.check(SIM, 100, 0.0).accepted
    del graph[SIM]
    graph[SIM_RESTARTED] = "/simulator"
    again = guard.check(SIM_RESTARTED, 1, 0.1)  # old endpoint gone: adopted at once
    assert again.accepted and again.paired and "re-paired" in again.reason
    assert guard.check(SIM_RESTARTED, 2, 0.2).accepted
    # The old endpoint still listed (killed, lease not expired) but silent for long enough:
    third = b"\x05" * 16
    graph[third] = "/simulator"
    assert guard.check(third, 1, 0.5).verdict is Verdict.FOREIGN
    assert guard.check(third, 2, 0.2 + guard.handover_silence_s + 0.01).paired
    assert guard.pairings == 3


def test_with_no_peer_named_the_first_publisher_heard_is_trusted() -> None:
    guard = SourceGuard("/fairsep/elevator_cmd", "", {SIM: "/probe", ATTACKER: "/x"}.get)
    assert guard.check(SIM, 1, 0.0).paired
    second = guard.check(ATTACKER, 1, 0.1)
    assert second.verdict is Verdict.FOREIGN and "second publisher" in second.reason
    assert guard.check(SIM, 2, 0.2).accepted


def test_namespaced_peer_names_are_compared_fully_qualified() -> None:
    guard = SourceGuard("/fairsep/state", "/run1/simulator", {SIM: "/run2/simulator"}.get)
    assert guard.check(SIM, 1, 0.0).verdict is Verdict.FOREIGN


def test_separation_events_must_advance_in_order() -> None:
    phases = PhaseGuard()
    assert phases.event(0) == "" and phases.event(1) == "" and phases.phase == 1
    skip = phases.event(5)
    assert "LATERAL_PUSH_DONE after BOLT_FIRED skips" in skip and phases.phase == 1
    assert phases.event(9) != ""
    assert phases.refused == 2
    assert phases.event(1) == "" and phases.event(0) == ""  # history: accepted, no change
    assert phases.event(2) == "" and phases.phase == 2


def test_a_state_carries_its_phase_which_never_goes_back() -> None:
    phases = PhaseGuard()
    assert phases.state(0, WITH) == ""
    assert phases.state(3, WITHOUT) == "" and phases.phase == 3  # several phases in one step
    assert "after a state in CLEAR_OF_BODY" in phases.state(2, WITHOUT)
    assert phases.event(2) == ""  # the latched history arriving afterwards is history
    assert phases.event(4) == "" and phases.phase == 4
    assert phases.state(3, WITHOUT) == "" and phases.phase == 4  # announced before its state
    assert phases.state(4, WITHOUT) == ""
    assert phases.refused == 1


def test_configuration_must_agree_with_the_phase() -> None:
    phases = PhaseGuard()
    assert "without fairing while ARMED" in phases.state(0, WITHOUT)
    assert "not 1 or 2" in phases.state(0, 7)
    assert phases.state(0, 0) == ""  # the message default: not given, not judged
    assert phases.state(1, WITH) == ""  # the nonlinear scenario switches at CLEAR_OF_BODY
    assert phases.state(3, WITHOUT) == ""
    assert phases.state(4, WITH) == ""  # a scenario may switch as late as LATERAL_PUSH_DONE
    assert "with fairing at LATERAL_PUSH_DONE" in phases.state(5, WITH)
    assert phases.event(5) == ""
    assert "with fairing at LATERAL_PUSH_DONE" in phases.state(4, WITH)  # phase known: 5
    assert phases.refused == 4


def test_a_restarted_controller_learns_the_phase_from_the_first_state() -> None:
    """No latched history yet: the state's phase is enough to fly the right gains."""
    phases = PhaseGuard()
    assert phases.state(5, WITHOUT) == "" and phases.phase == 5
    assert all(phases.event(p) == "" for p in range(6)) and phases.phase == 5


def test_sequence_tracker_counts_what_a_subscriber_never_received() -> None:
    """A restarted publisher whose first 101 samples went out before the subscriber matched."""
    tracker = SequenceTracker()
    assert [tracker.observe(SIM, k) for k in (1, 2, 3)] == [0, 0, 0]
    assert tracker.observe(SIM_RESTARTED, 102) == 101
    assert tracker.observe(SIM_RESTARTED, 105) == 2
    assert (
        tracker.observe(SIM_RESTARTED, 104) == 0
    )  # older than the newest: no new gap (not subtracted)
    assert tracker.observe(None, 7) == 0
    assert tracker.unseen == 103 and tracker.publishers == 2


def test_a_dead_peers_messages_taken_late_do_not_keep_it_live() -> None:
    """Liveness is judged on when the pinned publisher sent, not when its queue was drained."""
    guard = _guard({SIM: "/simulator", SIM_RESTARTED: "/simulator"})
    assert guard.check(SIM, 1, 10.0, sent_s=10.0).accepted
    assert guard.check(SIM, 2, 12.0, sent_s=10.1).accepted  # sent before the crash, taken late
    restarted = guard.check(SIM_RESTARTED, 1, 12.1, sent_s=12.1)
    assert restarted.accepted and restarted.paired
