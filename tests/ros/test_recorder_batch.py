"""The recorder's batch path over real DDS: the same bag as one subscription per topic, and a kill.

One lockstep run is recorded twice at once: by ``scenario``'s recorder, which takes the per-step
streams from the simulator's and the controller's record batches (the default), and by a second
recorder subscribed to every topic one message at a time (``stream_source:=messages``). Every
message of every topic must be the same bytes, in the same order, with the same log times (but
for the race a per-message recorder has on the controller status, below), and publish times
within a fraction of a millisecond (the batch entry's is the publisher's clock read just before
the publication whose DDS source time stamp the per-message recording keeps).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import signal
import statistics
import subprocess
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

from fairsep_common.bag.metadata import read_metadata
from fairsep_common.bag.reader import read_flight, recorder_foreign
from fairsep_common.bag.recovery import MISSING_KEY, PARTIAL_KEY, recover_bag
from fairsep_sim.simulator_node import BATCH_MAX_ENTRIES
from ros_harness import SCENARIO, descendants, kill_session, peer_process, start_interruptible

pytestmark = pytest.mark.ros

LINEAR = "paper-3.2-linear-uncertain"
STEP_NS = 1_000_000  # at the default 1 kHz
POLL_PERIOD_S = 0.01  # the recorder's default poll_period_s
#: The run's first steps, in which the per-message recorder's misdating is bounded by this many
#: steps instead (it registers each topic on its first message).
START_STEPS = 100
#: Topics whose log time is their header stamp (the sim time of their step).
STAMPED = ("/clock", "/fairsep/state", "/fairsep/elevator_cmd", "/fairsep/aero_disturbance")


def stamp_ns(cdr: bytes) -> int:
    """The leading stamp (Clock.clock, or Header.stamp) of little-endian CDR [ns]."""
    return int.from_bytes(cdr[4:8], "little", signed=True) * 1_000_000_000 + int.from_bytes(
        cdr[8:12], "little"
    )


def messages_of(bag: Path) -> dict[str, list[tuple[int, int, bytes]]]:
    """(log time, publish time, CDR) of every message per topic, in file order."""
    (mcap_path,) = sorted(bag.glob("*.mcap"))
    found: dict[str, list[tuple[int, int, bytes]]] = {}
    with mcap_path.open("rb") as stream:
        for _schema, channel, message in make_reader(stream).iter_messages(log_time_order=False):
            found.setdefault(channel.topic, []).append(
                (message.log_time, message.publish_time, bytes(message.data))
            )
    return found


def recorder_of(scenario_pid: int) -> int:
    """The pid of the recorder ``scenario`` started."""
    for pid in descendants(scenario_pid):
        try:
            argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if any(part.endswith(b"/recorder") for part in argv):
            return pid
    raise AssertionError("scenario started no recorder")


def scenario_argv(runs: Path, gains_file: Path, duration_s: float, *extra: str) -> list[str]:
    return [
        str(SCENARIO), "--scenario", LINEAR, "--duration-s", str(duration_s),
        "--separation-time-s", str(duration_s / 2), "--runs-dir", str(runs),
        "--gains", str(gains_file), "--progress-period-s", "0.2", *extra,
    ]  # fmt: skip


MESSAGES_RECORDER = [
    "-m", "fairsep_bringup.recorder_node", "--ros-args", "-r", "__node:=recorder_messages",
    "-p", "use_sim_time:=true", "-p", "stream_source:=messages",
    "-p", "stream_reliability:=reliable",
]  # fmt: skip


@pytest.mark.parametrize("layout", ["processes", "composed"])
def test_a_run_recorded_by_batches_is_the_run_recorded_message_by_message(
    tmp_path: Path, gains_file: Path, layout: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    with contextlib.ExitStack() as stack:
        per_message_bag, run = record_both_ways(stack, tmp_path, gains_file, layout, monkeypatch)
    compare(run, per_message_bag)


def record_both_ways(
    stack: contextlib.ExitStack,
    tmp_path: Path,
    gains_file: Path,
    layout: str,
    monkeypatch: pytest.MonkeyPatch,
) -> tuple[Path, Path]:
    """Fly one lockstep run recorded by scenario's recorder and a per-message one."""
    per_message_bag = tmp_path / "per_message"
    argv = [*MESSAGES_RECORDER, "-p", f"output_dir:={per_message_bag}"]
    with monkeypatch.context() as patch:
        patch.setenv("RCUTILS_CONSOLE_OUTPUT_FORMAT", "{message}")
        recorder = stack.enter_context(peer_process(argv, "messages recorder"))
    # Every subscription exists before the run's nodes start (the last one made).
    recorder.wait_for_line("subscribed /diagnostics", timeout_s=60)
    try:
        # The simulator counts the controller's state reader and the batch recorder's: a third
        # one is this recorder's, matched (on a loaded machine that took over 1 s once, and
        # the steps flown before it were missing from the reference); the start delay that
        # follows lets its other readers match: 2 s, not scenario's 0.5 s (its /clock reader
        # matched after the first tick once, so the reference lacked the /clock of step 0).
        argv = scenario_argv(
            tmp_path / "runs", gains_file, 1.5, "--layout", layout,
            "--simulator-param", "min_state_subscribers:=3",
            "--simulator-param", "start_delay_s:=2.0",
        )  # fmt: skip
        result = subprocess.run(
            argv,
            capture_output=True,
            text=True,
            timeout=300,
            check=False,
        )
        assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    finally:
        assert recorder.stop(timeout_s=30) == 0
    (run,) = (tmp_path / "runs").iterdir()
    return per_message_bag, run


def compare(run: Path, per_message_bag: Path) -> None:
    """Every message of every topic: the same bytes, log times, publish times (nearly)."""
    batched = messages_of(run / "bag")
    per_message = messages_of(per_message_bag)
    custom = read_metadata(run / "bag")["custom_data"]
    assert custom["fairsep.recorder.stream_source"] == "batch"
    assert recorder_foreign(custom) == {}
    assert custom["fairsep.recorder.unseen"] == ""
    assert set(batched) == set(per_message)
    steps = 1501
    # Steps the loop flies during two 10 ms poll rounds of the per-message recorder (which no
    # flow control holds back): how far a message taken late in a round can be misdated.
    rtf = json.loads((run / "summary.json").read_text())["real_time_factor"]
    misdated_steps = max(20, math.ceil(2 * POLL_PERIOD_S * rtf / (STEP_NS * 1e-9)))
    for topic in ("/fairsep/state", "/clock", "/fairsep/elevator_cmd"):
        assert len(batched[topic]) == steps, topic
    gaps: list[int] = []
    for topic, records in batched.items():
        others = per_message[topic]
        assert [r[2] for r in records] == [r[2] for r in others], f"{topic}: CDR bytes differ"
        # The per-message log time is the latest /clock *taken* before the message: readers race
        # (a status published after its command loses to the simulator's next /clock now and
        # then; a state, rarely, beats its own /clock), and a message taken in a poll round
        # after that round's /clock take gets the round's last one (a few steps early). The
        # batch entry carries its step's sim time, race-free: the same but for those.
        # In the first START_STEPS the per-message recorder also registers each topic on its
        # first message (a longer round), while the loop flies its first window at once.
        start_ns = records[0][0] + START_STEPS * STEP_NS
        off = [
            abs(theirs[0] - mine[0])
            for mine, theirs in zip(records, others, strict=True)
            if mine[0] != theirs[0] and mine[0] >= start_ns
        ]
        assert max(off, default=0) <= misdated_steps * STEP_NS, (topic, misdated_steps, off)
        early = [
            abs(theirs[0] - mine[0])
            for mine, theirs in zip(records, others, strict=True)
            if mine[0] < start_ns
        ]
        assert max(early, default=0) <= START_STEPS * STEP_NS, (topic, early)
        off += [o for o in early if o]
        if topic != "/fairsep/controller_status":  # a status races the next /clock each step:
            assert len(off) <= max(len(records) // 3, 2), (topic, off)  # under load, most do
        if topic in STAMPED:
            assert [r[0] for r in records] == [stamp_ns(r[2]) for r in records], topic
        gaps += [abs(mine[1] - theirs[1]) for mine, theirs in zip(records, others, strict=True)]
    # The batch entry's publish time is the clock read just before the publication whose DDS
    # source stamp the per-message recording stores: microseconds apart, a preemption aside.
    assert statistics.median(gaps) < 200_000, statistics.median(gaps)
    assert max(gaps) < 50_000_000, max(gaps)


def test_a_recorder_killed_mid_run_loses_at_most_the_batches_in_hand(
    tmp_path: Path, gains_file: Path
) -> None:
    """SIGKILL in a composed lockstep run: the recovered bag is an exact prefix of the run (every
    batch the recorder had announced is in the file: it flushes before it announces), its
    commands end within a batch or two of its states, and it says it is partial and where each
    topic's messages end."""
    # Killed past 10 s of sim time, in a 30 s run: the lockstep loop flies at most the flow
    # control window (2,000 steps) ahead of the progress the recorder announced, and it announces
    # only what is flushed to the file, so thousands of states are in the file whatever the
    # host's speed (past 1 s of a 6 s run, a loop at 14,000 steps/s was killed before the
    # recorder's first durable period, with only step 0 in the file).
    argv = scenario_argv(tmp_path, gains_file, 30.0, "--layout", "composed")
    process = start_interruptible(argv)
    try:
        assert process.stdout is not None
        for line in process.stdout:
            if "sim t =" in line and float(line.split("sim t =")[1].split()[0]) > 10.0:
                break
        recorder = recorder_of(process.pid)
        os.kill(recorder, signal.SIGKILL)
        killed_at = time.monotonic()
        process.communicate(timeout=240)
    finally:
        kill_session(process)
    assert time.monotonic() - killed_at < 240
    (run,) = tmp_path.iterdir()
    report = recover_bag(run / "bag")
    assert report.rewritten and not report.was_complete
    custom = read_metadata(run / "bag")["custom_data"]
    assert custom[PARTIAL_KEY] == "true"
    assert "after the first" in custom[MISSING_KEY]
    assert "the last message recovered was logged at" in custom[MISSING_KEY]
    log = read_flight(run / "bag")
    assert log.partial
    steps = log.state_step.tolist()
    assert steps == list(range(len(steps))) and len(steps) > 500  # a prefix, none missing
    commands = log.command_step.tolist()
    assert commands == list(range(len(commands)))
    # Within a batch or two of each other: a simulator batch holds BATCH_MAX_ENTRIES / 2 steps
    # at most (a state and a /clock each), a controller batch BATCH_PERIOD_S of steps.
    assert abs(len(commands) - len(steps)) < BATCH_MAX_ENTRIES
