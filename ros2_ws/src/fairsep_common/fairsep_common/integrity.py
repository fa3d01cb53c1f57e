"""Source integrity of the loop topics (ROS-free): who may speak, in what order, about which phase.

The lockstep loop trusts three kinds of message: states and separation events (from the simulator,
read by the controller) and commands and statuses (from the controller, read by the simulator).
Anyone in the ROS domain can publish on those topics. :class:`SourceGuard` accepts a topic's
messages from one publisher only, the *peer*: the endpoint that the ROS graph says belongs to the
peer node (``simulator`` / ``controller`` by default), learned from the first message received
from it ("pairing"; with no peer node named, the first publisher heard is trusted); its
publication sequence numbers must increase. A message from any other
publisher is *foreign*; one whose sequence number does not exceed the last accepted one is *out of
order* (a replay or a reordered sample). Both are refused and counted. A restarted peer (a new
endpoint of the peer node, once the old one has left the graph or gone silent) is paired again.

:class:`PhaseGuard` checks what the accepted messages say about the separation: events must
advance the phase in order (phase k + 1 after k; repeats of phases already known, e.g. a latched
history arriving after the state that carried its phase, are history and change nothing), a
state's phase never goes back and is never behind an announced one, and a state's configuration
agrees with its phase (no configuration without fairing while ARMED, never back to the fairing).

What this does not guard against (docs/ros.md): a publisher that forges the peer's node name
*and* is the only such endpoint (pairing trusts the graph), and anything on the wire (spoofed
RTPS writer GUIDs, tampered payloads). Those need DDS Security (authentication, access control,
signed/encrypted payloads), which the pinned Fast DDS wheel is built without.

Per message the guards cost a bytes comparison and a few integer comparisons; the ROS graph is
consulted only for a publisher not seen before (and, while its node is not named yet, at most
every DISCOVERY_POLL_S for it).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum

from fairsep_common.phases import (
    CONFIGURATION_WITH_FAIRING,
    CONFIGURATION_WITHOUT_FAIRING,
    PHASE_NAMES,
    SeparationPhase,
)

__all__ = [
    "DEFAULT_DISCOVERY_GRACE_S",
    "DEFAULT_HANDOVER_SILENCE_S",
    "UNNAMED",
    "PhaseGuard",
    "SequenceTracker",
    "SourceCheck",
    "SourceGuard",
    "Verdict",
    "format_gid",
]

#: Publisher owners remembered per guard (bounds memory under a flood of new endpoints).
MAX_CACHED_OWNERS = 1024

#: A pinned publisher silent for this long may be replaced by a new endpoint of the peer node
#: (a restart whose old endpoint has not left the graph yet, e.g. after SIGKILL) [s].
DEFAULT_HANDOVER_SILENCE_S = 1.0

#: A publisher whose node the ROS graph has not named yet (not listed, or listed under rclpy's
#: placeholder name) may be a peer whose endpoint information has not arrived: DDS matches
#: endpoints and delivers data before the node-name mapping (the ``ros_discovery_info`` topic)
#: reaches the graph cache, a race seen whenever peers start as separate processes. While the
#: guard may pair, such a publisher's messages are *pending* (judgement held, the graph asked
#: again on its later messages) for up to this long after its first one; then it is judged [s].
#: A controller restarted into a loaded loop (real-time factor 0.2) was named 2.5 s after its
#: first message; pending costs nothing but the held messages, so the margin is generous.
DEFAULT_DISCOVERY_GRACE_S = 5.0
#: Least time between two graph lookups of one pending publisher [s].
DISCOVERY_POLL_S = 0.005
#: Distinct publishers granted the discovery grace per guard (a flood of unnamed endpoints is
#: judged foreign beyond these).
MAX_GRACED_PUBLISHERS = 4
#: What an owner lookup returns for an endpoint the graph lists but whose node it has not named.
UNNAMED = ""

ARMED = int(SeparationPhase.ARMED)
LATERAL_PUSH_DONE = int(SeparationPhase.LATERAL_PUSH_DONE)


class Verdict(Enum):
    """What a guard decided about one message."""

    ACCEPTED = "accepted"
    FOREIGN = "foreign"
    OUT_OF_ORDER = "out of order"
    #: Not judged yet: the publisher's node is not named by the graph yet (discovery grace).
    PENDING = "pending"


def format_gid(gid: bytes | None) -> str:
    """A publisher GID as hex for log lines (``?`` when the middleware gave none)."""
    return gid.hex() if gid is not None else "?"


@dataclass(frozen=True)
class SourceCheck:
    """A guard's answer: the verdict, why, and whether to log it (first time for this source).

    Attributes:
        verdict: accepted, foreign, out of order, or pending (ask again with a later message:
            keep the message and pass it again, or drop it).
        reason: empty when accepted (and not a new pairing); else one line naming the source.
        first: first message with this verdict from this publisher (log it once, not per step).
        paired: the message (re)paired the guard with a new endpoint of the peer.
        gap: messages of the accepted publisher skipped before this one (sequence gap).
    """

    verdict: Verdict
    reason: str = ""
    first: bool = False
    paired: bool = False
    gap: int = 0

    @property
    def accepted(self) -> bool:
        """True when the message may be used."""
        return self.verdict is Verdict.ACCEPTED


_ACCEPTED = SourceCheck(Verdict.ACCEPTED)
#: A message of a publisher refused before as another node's (logged then, not again).
_FOREIGN_AGAIN = SourceCheck(Verdict.FOREIGN)


#: Looks a publisher GID up in the ROS graph: the owning node's fully qualified name
#: (``/simulator``), UNNAMED if the graph lists the endpoint without its node's name yet, or None
#: if the graph does not (or no longer) list that endpoint.
OwnerLookup = Callable[[bytes], str | None]


def _qualified(node_name: str) -> str:
    return node_name if node_name.startswith("/") else f"/{node_name}"


@dataclass
class SourceGuard:
    """Accept one topic's messages from the peer's publisher only, in sequence.

    Args:
        topic: the topic guarded (for messages).
        peer_node: the node whose publisher is trusted, e.g. ``simulator`` or ``/ns/simulator``;
            '' = the first publisher heard (trust on first use), whatever its node.
        owner_of: graph lookup GID -> owning node's fully qualified name (None: not listed).
        handover_silence_s: a pinned publisher silent this long may be replaced by a new
            endpoint of the peer node [s].
        discovery_grace_s: how long the messages of a publisher whose node the graph has not
            named yet are pending (not judged; the graph asked again on later ones), while the
            guard may (re)pair [s]; 0 = judge at once. Never a wait: ``check`` returns at once.

    Attributes:
        foreign: messages refused from a publisher other than the peer's.
        out_of_order: messages refused because their sequence number did not increase.
        pending: messages answered PENDING (the discovery grace).
        gaps: messages of the peer skipped (sequence gaps: sent, never received).
        pairings: how often a (new) peer publisher was adopted (1 after the first message).
    """

    topic: str
    peer_node: str
    owner_of: OwnerLookup
    handover_silence_s: float = DEFAULT_HANDOVER_SILENCE_S
    discovery_grace_s: float = DEFAULT_DISCOVERY_GRACE_S
    foreign: int = 0
    out_of_order: int = 0
    pending: int = 0
    gaps: int = 0
    pairings: int = 0
    _pinned: bytes | None = None
    _last_sequence: int = 0
    _last_accepted_s: float = 0.0
    _reported: set[tuple[bytes | None, Verdict]] = field(default_factory=set)
    _owners: dict[bytes, str] = field(default_factory=dict)
    _grace_until: dict[bytes, float] = field(default_factory=dict)
    _next_lookup: dict[bytes, tuple[float, str | None]] = field(default_factory=dict)
    #: Publishers the graph names as another node's: refused for good, at the cost of one set
    #: lookup per message (an endpoint never changes its node), whatever their flood rate.
    known_foreign: set[bytes] = field(default_factory=set)

    def __post_init__(self) -> None:
        self.peer_node = _qualified(self.peer_node) if self.peer_node else ""

    @property
    def pinned(self) -> bytes | None:
        """GID of the publisher accepted at present (None before pairing)."""
        return self._pinned

    def check(
        self, gid: bytes | None, sequence: int | None, now_s: float, sent_s: float | None = None
    ) -> SourceCheck:
        """Judge one message by its publisher GID and publication sequence number.

        Args:
            gid: the publisher's GID from the message info (None: the middleware gave none;
                refused, since the source cannot be told).
            sequence: its publication sequence number (None: not provided; not checked).
            now_s: a monotonic time [s] (judges a pinned publisher's silence).
            sent_s: when the message was sent, on the same clock as ``now_s`` (None: now). A
                publisher is live while it *sent* within ``handover_silence_s``: messages of a
                dead peer taken late from the reader's queue do not keep it live.

        Returns:
            The verdict; counters are updated.
        """
        if gid in self.known_foreign:
            return self.refuse_known()
        if gid is not None and gid == self._pinned:
            if sequence is not None:
                if sequence <= self._last_sequence:
                    self.out_of_order += 1
                    return self._refuse(
                        gid,
                        Verdict.OUT_OF_ORDER,
                        f"sequence number {sequence} after {self._last_sequence}",
                    )
                gap = sequence - self._last_sequence - 1
                self._last_sequence = sequence
                self._last_accepted_s = now_s if sent_s is None else sent_s
                if gap > 0:
                    self.gaps += gap
                    return SourceCheck(Verdict.ACCEPTED, gap=gap)
                return _ACCEPTED
            self._last_accepted_s = now_s if sent_s is None else sent_s
            return _ACCEPTED
        return self._unknown_publisher(gid, sequence, now_s, sent_s)

    def _unknown_publisher(
        self, gid: bytes | None, sequence: int | None, now_s: float, sent_s: float | None
    ) -> SourceCheck:
        """A publisher other than the pinned one: pair with it, or refuse it as foreign."""
        if gid is None:
            self.foreign += 1
            return self._refuse(gid, Verdict.FOREIGN, "no publisher identity in the message info")
        owner = self._owner(gid, now_s)
        if self.peer_node and not owner and self._in_grace(gid, now_s):
            self.pending += 1
            return self._refuse(
                gid,
                Verdict.PENDING,
                f"{format_gid(gid)}: its node is not named by the ROS graph yet; its messages"
                f" are not judged for up to {self.discovery_grace_s:g} s",
            )
        if self.peer_node and owner != self.peer_node:
            if owner and len(self.known_foreign) < MAX_CACHED_OWNERS:
                self.known_foreign.add(gid)
            self.foreign += 1
            who = (
                f"node {owner}"
                if owner
                else "a publisher whose node the ROS graph does not name"
                if owner == UNNAMED
                else "a publisher not (yet) in the ROS graph"
            )
            return self._refuse(
                gid, Verdict.FOREIGN, f"from {who}, not {self.peer_node} ({format_gid(gid)})"
            )
        if self._pinned is not None:
            silent_s = now_s - self._last_accepted_s
            old_listed = self._ask_graph(self._pinned, now_s) is not None  # it may have left
            if old_listed and silent_s < self.handover_silence_s:
                self.foreign += 1
                return self._refuse(
                    gid,
                    Verdict.FOREIGN,
                    f"a second publisher ({format_gid(gid)}, node {owner or '?'}) while"
                    f" {format_gid(self._pinned)} of the peer is live",
                )
        previous = self._pinned
        self._pinned = gid
        self._last_sequence = sequence if sequence is not None else 0
        self._last_accepted_s = now_s if sent_s is None else sent_s
        self.pairings += 1
        what = "paired with" if previous is None else "re-paired (peer restarted) with"
        return SourceCheck(
            Verdict.ACCEPTED,
            reason=f"{self.topic}: {what} {owner or 'a publisher'} ({format_gid(gid)})",
            first=True,
            paired=True,
        )

    def refuse_known(self) -> SourceCheck:
        """Refuse a message of a publisher in :attr:`known_foreign` (counted, not logged)."""
        self.foreign += 1
        return _FOREIGN_AGAIN

    def _may_pair(self, now_s: float) -> bool:
        """True when a new endpoint of the peer would be adopted (none pinned, or it left or
        fell silent): only then is an unnamed publisher worth the discovery grace."""
        if self._pinned is None:
            return True
        if now_s - self._last_accepted_s >= self.handover_silence_s:
            return True
        return self._ask_graph(self._pinned, now_s) is None

    def _in_grace(self, gid: bytes, now_s: float) -> bool:
        """True while ``gid``'s messages are pending: its grace began (at its first message, if
        the guard could pair then and fewer than MAX_GRACED_PUBLISHERS had one) and has not
        run out."""
        deadline = self._grace_until.get(gid)
        if deadline is None:
            if (
                self.discovery_grace_s <= 0.0
                or len(self._grace_until) >= MAX_GRACED_PUBLISHERS
                or not self._may_pair(now_s)
            ):
                return False
            deadline = self._grace_until[gid] = now_s + self.discovery_grace_s
        return now_s < deadline

    def _owner(self, gid: bytes, now_s: float) -> str | None:
        """The graph's owner of ``gid``, cached once named (an endpoint never changes owner).

        A publisher not named yet (pending, or refused as unnamed or unlisted) is looked up
        at most every DISCOVERY_POLL_S: its messages cost no graph query in between.
        """
        owner = self._owners.get(gid)
        if owner is not None:
            return owner
        owner = self._ask_graph(gid, now_s)
        if owner and len(self._owners) < MAX_CACHED_OWNERS:
            self._owners[gid] = owner
        return owner

    def _ask_graph(self, gid: bytes, now_s: float) -> str | None:
        """``owner_of(gid)``, asked at most every DISCOVERY_POLL_S per publisher (the answer
        is reused in between): a flood of messages costs a graph query per publisher and
        period, never one per message."""
        asked = self._next_lookup.get(gid)
        if asked is not None and now_s < asked[0]:
            return asked[1]
        owner = self.owner_of(gid)
        if len(self._next_lookup) >= MAX_CACHED_OWNERS:
            self._next_lookup.clear()
        self._next_lookup[gid] = (now_s + DISCOVERY_POLL_S, owner)
        return owner

    def _refuse(self, gid: bytes | None, verdict: Verdict, why: str) -> SourceCheck:
        key = (gid, verdict)
        first = key not in self._reported
        if first:
            self._reported.add(key)
        done = "holding" if verdict is Verdict.PENDING else f"refused {verdict.value}"
        reason = f"{self.topic}: {done}: {why}"
        return SourceCheck(verdict, reason=reason, first=first)


@dataclass
class PhaseGuard:
    """Separation phases in order, and a state's configuration agreeing with its phase.

    Attributes:
        phase: the highest phase known (announced by an event or carried by a state).
        state_phase: the phase carried by the last accepted state (ARMED before any).
        refused: events or states refused by these checks.
    """

    phase: int = ARMED
    state_phase: int = ARMED
    refused: int = 0
    _last_configuration: int = -1
    _reported: set[str] = field(default_factory=set)

    def event(self, phase: int) -> str:
        """Judge a SeparationEvent's phase; '' if accepted (then ``phase`` may have advanced).

        A phase already known is history (accepted, no change); the next phase advances; any
        other (beyond the next, or not a phase at all) is refused.
        """
        if not ARMED <= phase <= LATERAL_PUSH_DONE:
            return self._refuse(f"separation phase {phase} is not a phase (0..5)")
        if phase <= self.phase:
            return ""
        if phase != self.phase + 1:
            return self._refuse(
                f"separation phase {_name(phase)} after {_name(self.phase)} skips"
                f" {', '.join(_name(p) for p in range(self.phase + 1, phase))}"
            )
        self.phase = phase
        return ""

    def state(self, phase: int, configuration: int) -> str:
        """Judge a state's carried phase and configuration; '' if accepted (phase adopted).

        The configuration changes at the scenario's switch phase, somewhere from BOLT_FIRED to
        LATERAL_PUSH_DONE, so configuration 2 (without fairing) contradicts ARMED and
        configuration 1 contradicts LATERAL_PUSH_DONE. Refused: a phase outside 0..5 or lower
        than the last accepted state's, a configuration other than 1 or 2 (0, the message
        default, means "not given" and is not judged), and those two contradictions, judged on
        the phase known (the higher of the state's and the events'). A state behind a phase
        already announced by an event is accepted: events announce a phase before its state.
        """
        unchanged = phase == self.state_phase and configuration == self._last_configuration
        if unchanged and (self.phase == phase or configuration != CONFIGURATION_WITH_FAIRING):
            return ""  # the per-step case: nothing changed since the last accepted state
        if not ARMED <= phase <= LATERAL_PUSH_DONE:
            return self._refuse(f"state phase {phase} is not a phase (0..5)")
        if configuration not in (0, CONFIGURATION_WITH_FAIRING, CONFIGURATION_WITHOUT_FAIRING):
            return self._refuse(f"state configuration {configuration} is not 1 or 2")
        if phase < self.state_phase:
            return self._refuse(
                f"state phase {_name(phase)} after a state in {_name(self.state_phase)}"
            )
        known = max(phase, self.phase)
        if configuration == CONFIGURATION_WITHOUT_FAIRING and known == ARMED:
            return self._refuse("configuration without fairing while ARMED")
        if configuration == CONFIGURATION_WITH_FAIRING and known == LATERAL_PUSH_DONE:
            return self._refuse("configuration with fairing at LATERAL_PUSH_DONE")
        self.state_phase = phase
        self.phase = known
        self._last_configuration = configuration
        return ""

    def first_report(self, reason: str) -> bool:
        """True the first time ``reason`` is seen (log each kind of refusal once)."""
        kind = reason.split(" after ", maxsplit=1)[0]
        if kind in self._reported:
            return False
        self._reported.add(kind)
        return True

    def _refuse(self, reason: str) -> str:
        self.refused += 1
        return reason


def _name(phase: int) -> str:
    return PHASE_NAMES.get(phase, str(phase))


@dataclass
class SequenceTracker:
    """What a subscriber never received, from each publisher's sequence numbers.

    A reliable subscription can still miss samples: those a publisher wrote before the two
    matched (a restarted controller answering states before the recorder's subscription matched
    its new writer), and those a KEEP_LAST writer dropped from its history. Each sample carries
    its writer's publication sequence number (1, 2, ...), so the first sample of a publisher with
    number n says n - 1 were never received, and a jump from n to m says m - n - 1.

    Attributes:
        unseen: samples published but never received, over all publishers.
        publishers: distinct publishers heard.
    """

    unseen: int = 0
    publishers: int = 0
    _last: dict[bytes, int] = field(default_factory=dict)

    def observe(self, gid: bytes | None, sequence: int | None) -> int:
        """Account one received sample; return how many of its publisher's it found missing."""
        if gid is None or sequence is None:
            return 0
        last = self._last.get(gid)
        if last is None:
            self.publishers += 1
            missing = sequence - 1
        else:
            missing = sequence - last - 1
        if sequence > (last or 0):
            self._last[gid] = sequence
        if missing > 0:
            self.unseen += missing
            return missing
        return 0
