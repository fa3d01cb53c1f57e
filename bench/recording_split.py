"""Which part of recording costs the lockstep loop: the recorder's work, or the batches themselves.

``scenario`` lockstep runs (processes layout by default), interleaved, each variant once per
repeat:

* ``no recorder``: ``--no-record`` (the baseline);
* ``recorder``: the default recorder (record batches, zstd chunks);
* ``recorder, no compression``: the same with ``compression:=none``;
* ``batch sink, no recorder``: ``--no-record``, and a process of this script that subscribes to
  the record batch topic (``/fairsep/record/batch``, the recorder's QoS) and drops every batch
  it takes (a wait set, every 10 ms, as the recorder's writer thread polls): the nodes build and
  publish their batches as for a recorder, and nothing is decoded, written or flushed;
* ``idle participant, no recorder``: ``--no-record``, and a process with one node subscribed to
  a topic nobody publishes (a third DDS participant that receives nothing).

Per variant: the best steps/s (as bench/loop.py), the median, and the median over the repeats of
(1 - steps/s / the baseline's steps/s of the same repeat): the cost against the baseline.
Single runs on a shared 2-vCPU host spread by tens of percent (docs/recording.md); only
differences well beyond the spread of the baseline (printed) say anything.

No timed assertions. Run: ``source tools/env.sh && .venv/bin/python bench/recording_split.py``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import rclpy
from hostcheck import cpu_share, work_ms
from loop import loop_rate
from rclpy.executors import ExternalShutdownException
from std_msgs.msg import String

from fairsep_common.ros.topics import RECORD_BATCH_TOPIC, record_batch_qos
from fairsep_msgs.msg import RecordBatch

HERE = Path(__file__).resolve().parent
#: Wall time a helper process gets to be discovered before the run starts [s].
DISCOVERY_S = 1.5


def helper(kind: str) -> None:
    """The ``sink`` or ``idle`` process: print READY, then serve until SIGTERM."""
    rclpy.init()
    node = rclpy.create_node(f"bench_{kind}")
    taken = 0
    if kind == "sink":
        subscription = node.create_subscription(
            RecordBatch, RECORD_BATCH_TOPIC, lambda _m: None, record_batch_qos(), raw=True
        )
    else:
        subscription = node.create_subscription(String, "/bench/nobody", lambda _m: None, 10)
    print("READY", flush=True)
    try:
        while rclpy.ok():
            time.sleep(0.01)
            with subscription.handle:
                while subscription.handle.take_message(subscription.msg_type, True) is not None:
                    taken += 1
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        print(f"{kind} took {taken}", file=sys.stderr, flush=True)


def with_helper(kind: str, run: Callable[[], float]) -> Callable[[], float]:
    """``run`` with a ``kind`` helper process alive around it."""

    def measured() -> float:
        process = subprocess.Popen(
            [sys.executable, __file__, "--helper", kind], stdout=subprocess.PIPE, text=True
        )
        try:
            assert process.stdout is not None
            if process.stdout.readline().strip() != "READY":
                raise RuntimeError(f"the {kind} helper did not start")
            time.sleep(DISCOVERY_S)
            return run()
        finally:
            process.terminate()
            process.wait(timeout=10)

    return measured


def main() -> None:
    """Measure and print each variant against the baseline."""
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--duration-s", type=float, default=8.0, help="sim time per run")
    cli.add_argument("--scenario", default="separation-nonlinear")
    cli.add_argument("--layout", default="processes", choices=("processes", "composed"))
    cli.add_argument("--repeats", type=int, default=8, help="runs of each variant")
    cli.add_argument(
        "--domain-id", type=int, default=10 + os.getpid() % 90, help="ROS domain of the runs"
    )
    cli.add_argument("--helper", choices=("sink", "idle"), help=argparse.SUPPRESS)
    args = cli.parse_args()
    if args.helper:
        helper(args.helper)
        return
    os.environ["ROS_DOMAIN_ID"] = str(args.domain_id)
    share_before, work_before = cpu_share(), work_ms()
    with tempfile.TemporaryDirectory(prefix="fairsep-bench-") as tmp:
        runs = Path(tmp)

        def run(record: bool, *extra: str) -> Callable[[], float]:
            return lambda: loop_rate(
                args.duration_s, record, args.scenario, runs, args.layout, extra=extra
            )

        variants: dict[str, Callable[[], float]] = {
            "no recorder": run(False),
            "recorder": run(True),
            "recorder, no compression": run(True, "--recorder-param", "compression:=none"),
            "batch sink, no recorder": with_helper("sink", run(False)),
            "idle participant, no recorder": with_helper("idle", run(False)),
        }
        rates: dict[str, list[float]] = {name: [] for name in variants}
        for repeat in range(args.repeats):
            for name, measure in variants.items():
                rates[name].append(measure())
            print(f"repeat {repeat + 1}/{args.repeats} done", file=sys.stderr, flush=True)
    print(
        f"machine: {time.strftime('%Y-%m-%d %H:%M')} UTC, {os.cpu_count()} CPUs; layout"
        f" {args.layout}, {args.duration_s:g} s sim per run, {args.repeats} repeats; vCPU share"
        f" {share_before:.2f} before, {cpu_share():.2f} after; fixed workload"
        f" {work_before:.1f} ms before, {work_ms():.1f} ms after"
    )
    baseline = rates["no recorder"]
    spread = (max(baseline) - min(baseline)) / statistics.median(baseline)
    print(f"baseline spread (max - min) / median: {100 * spread:.0f} %")
    print(f"{'variant':32s} {'best':>8s} {'median':>8s} {'cost (paired median)':>22s}")
    for name, values in rates.items():
        cost = statistics.median(1.0 - v / b for v, b in zip(values, baseline, strict=True))
        print(
            f"{name:32s} {max(values):8.1f} {statistics.median(values):8.1f} {100 * cost:21.1f} %"
        )


if __name__ == "__main__":
    main()
