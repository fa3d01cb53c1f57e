"""Lockstep flow control, ROS-free: the window, and the early requests to write at once."""

from __future__ import annotations

from fairsep_sim.flow_control import RecorderFlowControl

RATE_HZ = 1000.0


def flow(window_steps: int = 2000) -> RecorderFlowControl:
    control = RecorderFlowControl(window_steps, RATE_HZ, timeout_s=5.0)
    control.active = True
    return control


def test_the_loop_is_ahead_a_window_past_the_progress_and_half_a_step_after_the_end() -> None:
    control = flow()
    assert control.ahead(0.0, done=False)  # nothing announced yet: the step-0 wait
    control.note_progress(1.0)
    assert not control.ahead(1.0 + 1.999, done=False)
    assert control.ahead(1.0 + 2.0, done=False)
    control.note_progress(0.5)  # an older announcement never moves the progress back
    assert control.progress_s == 1.0
    assert not control.ahead(1.0, done=True)
    assert control.ahead(1.001, done=True)


def test_a_flush_is_asked_for_once_per_half_window_ahead_of_the_progress() -> None:
    """The steps at which a 2,000-step window asks the recorder to write at once, with the
    recorder's progress heard at step 2,500 only: half a window past the progress, then half a
    window past the last request, never twice for the same lead."""
    control = flow()
    control.note_progress(0.0)
    asked = []
    for step in range(0, 4001, 100):
        if step == 2500:
            control.note_progress(2.4)
        if control.flush_wanted(step / RATE_HZ):
            asked.append(step)
    assert asked == [1000, 2000, 3400]


def test_a_loop_that_stays_within_half_a_window_never_asks() -> None:
    control = flow()
    for step in range(0, 20001, 50):
        control.note_progress(max(step - 900, 0) / RATE_HZ)  # the recorder 900 steps behind
        assert not control.flush_wanted(step / RATE_HZ)
