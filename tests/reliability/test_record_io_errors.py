"""A write error while recording (a full disk, here a file-size limit): said when it happens,
one line and exit code 4 at the end, the partial bag readable and marked partial."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from rclpy.serialization import serialize_message

from fairsep_common.bag.metadata import MISSING_KEY, PARTIAL_KEY, read_metadata
from fairsep_common.bag.reader import read_flight
from fairsep_common.exit_codes import EXIT_INCOMPLETE
from fairsep_common.ros.record_batch import RecordBatchPublisher
from fairsep_common.ros.topics import STATE_TOPIC
from fairsep_msgs.msg import VehicleState
from ros_harness import RosTestEnv

pytestmark = pytest.mark.ros

#: The recorder's file may grow to this much; a write beyond fails with EFBIG (SIGXFSZ ignored).
FILE_LIMIT_BYTES = 256 * 1024
_LIMITED_EXEC = (
    "import os, resource, signal, sys; signal.signal(signal.SIGXFSZ, signal.SIG_IGN);"
    f" resource.setrlimit(resource.RLIMIT_FSIZE, ({FILE_LIMIT_BYTES}, {FILE_LIMIT_BYTES}));"
    " os.execv(sys.argv[1], sys.argv[1:])"
)


def test_a_full_disk_ends_the_recording_with_one_line_and_a_readable_partial_bag(
    ros: RosTestEnv, tmp_path: Path
) -> None:
    bag = tmp_path / "bag"
    argv = [
        sys.executable, "-c", _LIMITED_EXEC, sys.executable, "-m",
        "fairsep_bringup.recorder_node", "--ros-args", "-p", f"output_dir:={bag}",
        "-p", "compression:=none", "-p", "chunk_size_bytes:=16384",
    ]  # fmt: skip
    recorder = subprocess.Popen(
        argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=dict(os.environ)
    )
    try:
        batches = RecordBatchPublisher(ros.node("simulator"), (STATE_TOPIC,))
        ros.wait_for_publisher_match(batches.publisher, timeout_s=60.0)
        batches.flush()
        step = 0
        deadline = time.monotonic() + 120.0
        while recorder.poll() is None and time.monotonic() < deadline:
            for _ in range(50):  # ~1 KB per state: the limit is reached after a few hundred
                state = VehicleState(step=step)
                state.header.frame_id = os.urandom(400).hex()  # incompressible anyway
                state.header.stamp.sec, state.header.stamp.nanosec = divmod(step, 1000)
                state.header.stamp.nanosec *= 1_000_000
                batches.add(0, step * 1_000_000, time.time_ns(), serialize_message(state))
                step += 1
            batches.flush()
            ros.spin_for(0.02)
        stdout, stderr = recorder.communicate(timeout=60)
    finally:
        if recorder.poll() is None:
            recorder.kill()
            recorder.wait()
    assert recorder.returncode == EXIT_INCOMPLETE, stdout[-2000:] + stderr[-2000:]
    assert "Traceback" not in stderr, stderr[-3000:]
    (line,) = [text for text in stderr.splitlines() if text.startswith("recorder:")]
    assert "the bag is partial" in line and f"exit code {EXIT_INCOMPLETE}" in line
    # Said when it happened: the error line comes before the final counts.
    failed_at = stderr.find("stopping the recording")
    assert 0 <= failed_at < stderr.find("total: received=")
    custom = read_metadata(bag)["custom_data"]
    assert custom[PARTIAL_KEY] == "true" and "writing failed" in custom[MISSING_KEY]
    log = read_flight(bag)
    assert log.partial and "writing failed" in log.partial_reason
    steps = log.state_step.tolist()
    assert steps == list(range(len(steps))) and len(steps) > 50
