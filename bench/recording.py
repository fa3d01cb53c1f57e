"""Where the recorder's cost comes from: the lockstep pattern with one more reader, per candidate.

Part 0: the recorder's own write path, CPU per message of ``BagWriter.write`` per compression
and of ``BagWriter.write_many`` (the batch path's).

Part 1 (publisher side, no fairsep nodes): a lockstep pair of rclpy nodes in one process (as in a
composed layout; Fast DDS delivers between them synchronously inside ``publish``), per step
"sim" publishes state + clock, "ctrl" takes the state and publishes command + status, "sim" takes
the command: four samples per step, std_msgs/Float64, the stack's QoS (publishers reliable
keep-last 1000, the pair's subscriptions reliable keep-last 10). One more reader of those
topics is added per candidate:

* ``none``: no reader (the pair alone);
* ``remote-*``: a reader in another process (the recorder's pattern: raw subscriptions no
  executor spins, a loop taking every pending sample every 10 ms), reliable or best-effort,
  KEEP_ALL or KEEP_LAST depth 10, all four topics or without the clock;
* ``udp-*``: the same with Fast DDS restricted to UDPv4 loopback (``FASTDDS_BUILTIN_TRANSPORTS``)
  in both processes, instead of the default shared memory;
* ``inproc-*``: the reader on a third node of the pair's own process, taken by a thread every
  10 ms (in-process delivery; the GIL shared with the loop); ``inproc-besteffort-write`` also
  writes every sample it takes to a zstd bag in that thread, as a recorder would.

``--work-us W`` spins W us of wall time after each take (the controller's law, the simulator's
physics): with 0 the samples come back to back and a remote reader's listener thread never
sleeps; the real loop spaces them by tens of microseconds, and then every isolated sample wakes
it (docs/recording.md).

Every reader counts what it received and what its publishers' sequence numbers say it never
received (``unseen``; ``at start``: of those, the ones before its first sample from a publisher,
i.e. sent before the reader's side had matched); a candidate that loses samples says so.
Printed: steps/s of the pair, the ratio to ``none`` measured in the same run (best of
``--repeats``, interleaved), and the publisher time per sample per reader [us] =
(1/rate - 1/rate_none) / samples per step.

Part 2 (``--loop``, the real nodes): ``scenario`` lockstep runs (``--layout``, processes by
default) without the recorder, with the recorder taking the per-step streams from the nodes'
record batches (the default, ``stream_source:=batch``: one delivery per batch), and with it
subscribed per topic, one delivery per sample (``stream_source:=messages``), best-effort or
reliable; steps/s from the simulator's log, the loop process's CPU time per step (the simulator's
process; composed: both nodes'; least over the repeats: what recording costs the publishers,
less sensitive than steps/s to a host that takes the vCPU away), the recorder's totals
(received/lost/missed/unseen) and its process's CPU time from its log, all in the same run.

No timed assertions. Run: ``source tools/env.sh && .venv/bin/python bench/recording.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import rclpy
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Float64

from fairsep_common.bag.metadata import TopicSpec
from fairsep_common.bag.writer import BagWriter, MessageBlock

HERE = Path(__file__).resolve().parent
SCENARIO = (
    HERE.parent / "ros2_ws" / "install" / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
)
TOPICS = ("/rb/state", "/rb/clock", "/rb/cmd", "/rb/status")
NO_CLOCK = ("/rb/state", "/rb/cmd", "/rb/status")

#: name -> (where, transport, reliability, depth (0 = KEEP_ALL), topics)
CANDIDATES: dict[str, tuple[str, str, str, int, tuple[str, ...]]] = {
    "none": ("none", "shm", "", 0, ()),
    # the former recorder: reliable streams plus two never-taken /clock readers (the
    # recorder's helper nodes' time sources under the process-wide use_sim_time:=true)
    "main-recorder": ("remote", "shm", "reliable+2clock", 0, TOPICS),
    "remote-reliable-keepall": ("remote", "shm", "reliable", 0, TOPICS),
    "remote-reliable-depth10": ("remote", "shm", "reliable", 10, TOPICS),
    "remote-besteffort-keepall": ("remote", "shm", "best_effort", 0, TOPICS),
    "remote-reliable-noclock": ("remote", "shm", "reliable", 0, NO_CLOCK),
    "remote-besteffort-noclock": ("remote", "shm", "best_effort", 0, NO_CLOCK),
    "udp-reliable-keepall": ("remote", "udp", "reliable", 0, TOPICS),
    "udp-besteffort-keepall": ("remote", "udp", "best_effort", 0, TOPICS),
    "inproc-reliable-keepall": ("inproc", "shm", "reliable", 0, TOPICS),
    "inproc-besteffort-keepall": ("inproc", "shm", "best_effort", 0, TOPICS),
    # the same reader writing every sample it takes to a zstd bag in its thread (the GIL's cost)
    "inproc-besteffort-write": ("inproc", "shm", "best_effort+write", 0, TOPICS),
}


def _qos(reliability: str, depth: int) -> Any:
    return QoSProfile(
        history=HistoryPolicy.KEEP_ALL if depth == 0 else HistoryPolicy.KEEP_LAST,
        depth=max(depth, 1),
        reliability=ReliabilityPolicy.BEST_EFFORT
        if reliability == "best_effort"
        else ReliabilityPolicy.RELIABLE,
    )


class Reader:
    """The recorder's receive pattern: raw subscriptions taken in bulk every ``period_s``."""

    def __init__(self, node: Any, reliability: str, depth: int, topics: tuple[str, ...]) -> None:
        self.subs = [
            node.create_subscription(
                Float64, t, lambda _m: None, _qos(reliability, depth), raw=True
            )
            for t in topics
        ]
        self.received = 0
        self.unseen = 0
        #: of ``unseen``: before the first sample received from a publisher (start-up matching)
        self.unseen_at_start = 0
        self._last: dict[tuple[int, bytes], int] = {}
        #: called with (topic index, data, receive time [ns]) for every sample taken
        self.sink: Any = None

    def take_all(self) -> None:
        """Take every pending sample; account sequence-number gaps."""
        for index, sub in enumerate(self.subs):
            with sub.handle:
                while (result := sub.handle.take_message(Float64, True)) is not None:
                    info = result[1]
                    self.received += 1
                    if self.sink is not None:
                        self.sink(index, result[0], info["received_timestamp"])
                    gid = bytes(info["publisher_gid"]["data"])
                    seq = int(info["publication_sequence_number"])
                    last = self._last.get((index, gid))
                    self.unseen += seq - (last if last is not None else 0) - 1
                    if last is None:
                        self.unseen_at_start += seq - 1
                    self._last[(index, gid)] = seq


def run_reader(reliability: str, depth: int, topics: tuple[str, ...]) -> None:
    """Child process: read until stdin closes, then print the counts as JSON."""
    rclpy.init()
    node = Node("rb_reader")
    phantoms: list[Any] = []  # kept referenced until the process ends
    if reliability.endswith("+2clock"):
        reliability = reliability.removesuffix("+2clock")
        phantoms = [  # best-effort depth 1, as rclpy's TimeSource subscribes; never taken
            Node(f"rb_phantom_{k}").create_subscription(
                Float64, TOPICS[1], lambda _m: None, _qos("best_effort", 1)
            )
            for k in range(2)
        ]
    reader = Reader(node, reliability, depth, topics)
    print("READY", flush=True)
    done = threading.Event()

    def wait_for_eof() -> None:
        sys.stdin.read()
        done.set()

    threading.Thread(target=wait_for_eof, daemon=True).start()
    while not done.is_set():
        reader.take_all()
        time.sleep(0.01)
    time.sleep(0.2)
    reader.take_all()
    print(
        json.dumps(
            {
                "received": reader.received,
                "unseen": reader.unseen,
                "at_start": reader.unseen_at_start,
                "extra": len(phantoms),
            }
        ),
        flush=True,
    )
    rclpy.try_shutdown()


def _busy(seconds: float) -> None:
    """Spin for ``seconds`` of wall time (the loop's own work between two publishes)."""
    until = time.perf_counter() + seconds
    while time.perf_counter() < until:
        pass


def run_pair(steps: int, readers: int, inproc: str, work_s: float = 0.0) -> None:
    """Child process: the lockstep pair; prints steps/s (and an in-process reader's counts).

    ``work_s``: wall time spun after each take (the controller's law, the simulator's physics),
    so that the samples come as far apart as in the real loop instead of back to back.
    """
    pub_qos = QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=1000, reliability=ReliabilityPolicy.RELIABLE
    )
    sub_qos = QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE
    )
    rclpy.init()
    sim, ctrl = Node("rb_sim"), Node("rb_ctrl")
    state_pub = sim.create_publisher(Float64, TOPICS[0], pub_qos)
    clock_pub = sim.create_publisher(Float64, TOPICS[1], pub_qos)
    cmd_pub = ctrl.create_publisher(Float64, TOPICS[2], pub_qos)
    status_pub = ctrl.create_publisher(Float64, TOPICS[3], pub_qos)
    state_sub = ctrl.create_subscription(Float64, TOPICS[0], lambda _m: None, sub_qos)
    cmd_sub = sim.create_subscription(Float64, TOPICS[2], lambda _m: None, sub_qos)
    reader = None
    stop = threading.Event()
    bag: BagWriter | None = None
    bag_dir = tempfile.TemporaryDirectory(prefix="fairsep-recording-")
    if inproc:
        reliability, depth, count = inproc.split(",")
        reliability, _, write = reliability.partition("+")
        reader = Reader(Node("rb_inproc"), reliability, int(depth), TOPICS[: int(count)])
        if write:
            bag = BagWriter(Path(bag_dir.name) / "bag", compression="zstd")
            channels = [
                bag.add_topic(
                    TopicSpec(
                        name=topic,
                        type="std_msgs/msg/Float64",
                        message_definition="float64 data",
                        type_description_hash="",
                        offered_qos_profiles=(),
                    )
                )
                for topic in TOPICS[: int(count)]
            ]
            reader.sink = lambda index, data, stamp: bag.write(channels[index], stamp, data, stamp)

        def poll() -> None:
            assert reader is not None
            while not stop.is_set():
                reader.take_all()
                time.sleep(0.01)

        poller = threading.Thread(target=poll, daemon=True)
    assert sim.context is not None
    context_handle = sim.context.handle
    assert context_handle is not None
    wait_set = _rclpy.WaitSet(1, 0, 0, 0, 0, 0, context_handle)
    waits = [0]

    def take(sub: Any) -> Any:
        with sub.handle:
            result = sub.handle.take_message(sub.msg_type, False)
        if result is not None:
            return result
        waits[0] += 1
        wait_set.clear_entities()
        with sub.handle:
            wait_set.add_subscription(sub.handle)
            wait_set.wait(1_000_000_000)
            return sub.handle.take_message(sub.msg_type, False)

    deadline = time.monotonic() + 30
    wanted = 1 + readers
    while time.monotonic() < deadline and (
        state_pub.get_subscription_count() < wanted or cmd_pub.get_subscription_count() < wanted
    ):
        time.sleep(0.01)
    time.sleep(0.3)
    if reader is not None:
        poller.start()
    message = Float64()
    start = time.perf_counter()
    for k in range(steps):
        message.data = float(k)
        clock_pub.publish(message)
        state_pub.publish(message)
        if take(state_sub) is None:
            raise RuntimeError("state lost")
        if work_s:
            _busy(work_s)
        cmd_pub.publish(message)
        status_pub.publish(message)
        if take(cmd_sub) is None:
            raise RuntimeError("command lost")
        if work_s:
            _busy(work_s)
    elapsed = time.perf_counter() - start
    result: dict[str, Any] = {"rate": steps / elapsed, "waits": waits[0]}
    if reader is not None:
        time.sleep(0.2)
        stop.set()
        poller.join()
        reader.take_all()
        if bag is not None:
            bag.close()
        result |= {
            "received": reader.received,
            "unseen": reader.unseen,
            "at_start": reader.unseen_at_start,
        }
    print(json.dumps(result), flush=True)
    rclpy.try_shutdown()


def candidate(name: str, steps: int, work_us: float = 0.0) -> dict[str, Any]:
    """One measurement of one candidate (fresh processes; ``work_us``: see :func:`run_pair`)."""
    where, transport, reliability, depth, topics = CANDIDATES[name]
    env = dict(os.environ)
    if transport == "udp":
        env["FASTDDS_BUILTIN_TRANSPORTS"] = "UDPv4"
    me = [sys.executable, str(Path(__file__).resolve())]
    child = None
    readers = 0
    inproc = ""
    if where == "remote":
        child = subprocess.Popen(
            [*me, "--reader", reliability, str(depth), ",".join(topics)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            env=env,
        )
        assert child.stdout is not None
        child.stdout.readline()
        readers = 1
    elif where == "inproc":
        readers = 1
        inproc = f"{reliability},{depth},{len(topics)}"
    try:
        out = subprocess.run(
            [*me, "--pair", str(steps), str(readers), inproc, "--work-us", str(work_us)],
            capture_output=True,
            text=True,
            check=True,
            timeout=300,
            env=env,
        ).stdout
        result: dict[str, Any] = json.loads(out.strip().splitlines()[-1])
    finally:
        if child is not None:
            assert child.stdin is not None and child.stdout is not None
            child.stdin.close()
            tail = child.stdout.read().strip().splitlines()
            child.wait(timeout=30)
            if tail:
                result |= json.loads(tail[-1])
    result["expected"] = steps * len(topics)
    return result


def micro(
    steps: int, repeats: int, names: list[str], work_us: float = 0.0
) -> dict[str, dict[str, Any]]:
    """Part 1: best of ``repeats`` per candidate, interleaved."""
    best: dict[str, dict[str, Any]] = {}
    for _ in range(repeats):
        for name in names:
            result = candidate(name, steps, work_us)
            prior = best.get(name, {})
            worst = {  # loss: the worst run's
                key: max(prior.get(key, 0), result.get(key, 0)) for key in ("unseen", "at_start")
            }
            best[name] = (result if result["rate"] > prior.get("rate", 0) else prior) | worst
    return best


def write_path(messages: int) -> dict[str, float]:
    """Part 0: CPU [us] per message of the recorder's write path (1 MiB chunks, 140-byte
    messages: about a VehicleState): ``BagWriter.write`` one by one, per compression, and
    ``BagWriter.write_many`` in blocks of 100 (a record batch's entries; zstd)."""
    result = {}
    data = os.urandom(40) + bytes(100)
    for compression in ("zstd", "lz4", "none", "zstd, write_many"):
        with tempfile.TemporaryDirectory(prefix="fairsep-recording-") as tmp:
            writer = BagWriter(Path(tmp) / "bag", compression=compression.split(",")[0])
            channel = writer.add_topic(
                TopicSpec(
                    name="/x",
                    type="std_msgs/msg/String",
                    message_definition="string data",
                    type_description_hash="",
                    offered_qos_profiles=(),
                )
            )
            many = compression.endswith("write_many")
            blocks = [
                MessageBlock([channel] * 100, range(k, k + 100), range(k, k + 100), [data] * 100)
                for k in range(0, messages if many else 0, 100)
            ]
            start = time.process_time()
            if many:
                for block in blocks:
                    writer.write_many(block)
            else:
                for k in range(messages):
                    writer.write(channel, k * 1000, data, k)
            writer.close()
            result[compression] = 1e6 * (time.process_time() - start) / messages
    return result


def loop_run(
    duration_s: float, params: list[str] | None, runs: Path, layout: str = "processes"
) -> dict[str, Any]:
    """One ``scenario`` lockstep run: steps/s and the recorder's totals."""
    command = [
        str(SCENARIO),
        "--layout",
        layout,
        "--duration-s",
        str(duration_s),
        "--separation-time-s",
        str(duration_s / 2),
        "--runs-dir",
        str(runs),
        "--progress-period-s",
        "100",
    ]
    if params is None:
        command.append("--no-record")
    else:
        for param in params:
            command += ["--recorder-param", param]
    result = subprocess.run(command, capture_output=True, text=True, timeout=900, check=False)
    if result.returncode != 0:
        raise RuntimeError(f"scenario failed ({result.returncode}):\n{result.stderr[-2000:]}")
    run_dir = max(runs.glob("*/logs"), key=lambda p: p.stat().st_mtime)
    text = (run_dir / ("flight.log" if layout == "composed" else "simulator.log")).read_text()
    match = re.search(r"done: (\d+) steps, sim [0-9.]+ s in ([0-9.]+) s wall", text)
    if not match:
        raise RuntimeError(f"simulator log has no 'done' line: {run_dir}")
    out: dict[str, Any] = {"rate": int(match[1]) / float(match[2])}
    cpu_match = re.search(r"process CPU ([0-9.]+) s", text)
    if cpu_match:  # the simulator's (composed: both nodes') process, per step [us]
        out["loop_cpu_us"] = 1e6 * float(cpu_match[1]) / int(match[1])
    if params is not None:
        log = (run_dir / "recorder.log").read_text()
        total = re.search(
            r"total: received=(\d+) written=(\d+) lost=(\d+) missed=(\d+) "
            r"unseen=(\d+)",
            log,
        )
        if total:
            out |= dict(
                zip(
                    ("received", "written", "lost", "missed", "unseen"),
                    map(int, total.groups()),
                    strict=True,
                )
            )
        cpu = re.search(r"cpu ([0-9.]+) s", log)
        if cpu:
            out["recorder_cpu_s"] = float(cpu[1])
    return out


#: name -> recorder parameters (None: no recorder)
LOOP_VARIANTS: dict[str, list[str] | None] = {
    "no recorder": None,
    "batches (default)": ["stream_source:=batch"],
    # /clock stays recorded: the simulator starts only once the recorder subscribes to it
    "per message, reliable keep-all": ["stream_source:=messages", "stream_reliability:=reliable"],
    "per message, best-effort keep-all": [
        "stream_source:=messages",
        "stream_reliability:=best_effort",
    ],
}


def loop(
    duration_s: float, repeats: int, names: list[str], layout: str = "processes"
) -> dict[str, dict[str, Any]]:
    """Part 2: best of ``repeats`` per variant, interleaved; loss: the worst run's."""
    best: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory(prefix="fairsep-recording-") as tmp:
        for _ in range(repeats):
            for name in names:
                result = loop_run(duration_s, LOOP_VARIANTS[name], Path(tmp), layout)
                prior = best.get(name, {})
                worst = {
                    k: max(prior.get(k, 0), result.get(k, 0)) for k in ("lost", "unseen", "missed")
                }
                least_cpu = min(prior.get("loop_cpu_us", 1e9), result.get("loop_cpu_us", 1e9))
                best[name] = (
                    (result if result["rate"] > prior.get("rate", 0) else prior)
                    | worst
                    | {"loop_cpu_us": least_cpu}
                )
    return best


def main() -> None:
    """Measure and print the candidates' ratios."""
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--steps", type=int, default=5000, help="lockstep steps per part-1 run")
    cli.add_argument("--repeats", type=int, default=3)
    cli.add_argument("--candidates", default=",".join(CANDIDATES))
    cli.add_argument("--loop", action="store_true", help="also part 2 (scenario runs)")
    cli.add_argument("--no-micro", action="store_true", help="skip part 1")
    cli.add_argument("--loop-variants", default=";".join(LOOP_VARIANTS), help="; separated")
    cli.add_argument("--duration-s", type=float, default=10.0, help="sim time per loop run")
    cli.add_argument("--layout", choices=("processes", "composed"), default="processes")
    cli.add_argument("--domain-id", type=int, default=10 + os.getpid() % 90)
    cli.add_argument("--reader", nargs=3, help=argparse.SUPPRESS)
    cli.add_argument("--pair", nargs=3, help=argparse.SUPPRESS)
    cli.add_argument(
        "--work-us",
        type=float,
        default=0.0,
        help="part 1: wall time the pair spins after each take [us] (0: samples back to back)",
    )
    args = cli.parse_args()
    if args.reader:
        run_reader(args.reader[0], int(args.reader[1]), tuple(args.reader[2].split(",")))
        return
    if args.pair:
        run_pair(int(args.pair[0]), int(args.pair[1]), args.pair[2], 1e-6 * args.work_us)
        return
    os.environ["ROS_DOMAIN_ID"] = str(args.domain_id)
    load = os.getloadavg()[0]
    print(f"machine: {time.strftime('%Y-%m-%d %H:%M')} UTC, {os.cpu_count()} CPUs, load {load:.2f}")
    if not args.no_micro:
        costs = write_path(30_000)
        print(
            "part 0: BagWriter CPU per message (write per compression; write_many, blocks of 100): "
            + ", ".join(f"{name} {us:.1f} us" for name, us in costs.items())
        )
        names = ["none", *(n for n in args.candidates.split(",") if n != "none")]
        best = micro(args.steps, args.repeats, names, args.work_us)
        base = best["none"]["rate"]
        print(
            f"part 1: lockstep pair in one process + one reader, {args.steps} steps, best of "
            f"{args.repeats}, {args.work_us:g} us of work after each take"
        )
        print(
            f"{'candidate':28s} {'steps/s':>8s} {'ratio':>6s} {'us/sample':>9s} "
            f"{'received':>9s} {'expected':>9s} {'unseen':>7s} {'at start':>8s}"
        )
        for name in names:
            r = best[name]
            samples = len(CANDIDATES[name][4]) or 1
            per = 1e6 * (1 / r["rate"] - 1 / base) / samples if name != "none" else 0.0
            got = r.get("received", "-")
            print(
                f"{name:28s} {r['rate']:8.0f} {r['rate'] / base:6.3f} {per:9.1f} "
                f"{got!s:>9s} {r['expected'] if name != 'none' else '-'!s:>9s} "
                f"{r.get('unseen', '-')!s:>7s} {r.get('at_start', '-')!s:>8s}"
            )
        print(json.dumps(best))
    if args.loop:
        names = ["no recorder", *(n for n in args.loop_variants.split(";") if n != "no recorder")]
        best = loop(args.duration_s, args.repeats, names, args.layout)
        base = best["no recorder"]["rate"]
        print(
            f"part 2: scenario lockstep ({args.layout} layout), {args.duration_s:g} s sim, best"
            f" of {args.repeats}"
        )
        for name in names:
            r = best[name]
            cpu, cpu_base = r.get("loop_cpu_us", 0.0), best["no recorder"].get("loop_cpu_us", 0.0)
            print(
                f"{name:34s} {r['rate']:8.1f} steps/s  cost {100 * (1 - r['rate'] / base):5.1f} %"
                f"  loop CPU {cpu:6.1f} us/step (+{cpu - cpu_base:5.1f})"
                + (
                    f"  received {r.get('received')} lost {r.get('lost')} missed "
                    f"{r.get('missed')} unseen {r.get('unseen')} recorder cpu "
                    f"{r.get('recorder_cpu_s', float('nan')):.1f} s"
                    if name != "no recorder"
                    else ""
                )
            )
        print(json.dumps(best))
    print(f"load after {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
