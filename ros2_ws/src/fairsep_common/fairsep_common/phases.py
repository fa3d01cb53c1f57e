"""The fairing-separation phases and vehicle configurations: the one Python definition.

The values are those of ``fairsep_msgs/SeparationEvent.msg`` (a test checks them against the
message's constants); everything ROS-free (the simulator's sequence, the supervisor, the analysis)
imports them from here.

Paper section 2.1: t0 bolts fire, t1 forward push, t2 fairing mostly out (about 0.12 s), t3 axial
gap equals the body length (about 0.22 s), t4 lateral push done.
"""

from __future__ import annotations

from enum import IntEnum

__all__ = [
    "CONFIGURATION_WITHOUT_FAIRING",
    "CONFIGURATION_WITH_FAIRING",
    "DEFAULT_TRIGGER_PHASE",
    "MODE_WITHOUT_FAIRING",
    "MODE_WITH_FAIRING",
    "PHASE_NAMES",
    "SeparationPhase",
]


class SeparationPhase(IntEnum):
    """Phases as in fairsep_msgs/SeparationEvent.msg."""

    ARMED = 0
    BOLT_FIRED = 1
    FORWARD_PUSH = 2
    CLEAR_OF_BODY = 3
    SAFE_DISTANCE = 4
    LATERAL_PUSH_DONE = 5


#: Phase value -> its name (``BOLT_FIRED`` ...), for reports.
PHASE_NAMES: dict[int, str] = {int(phase): phase.name for phase in SeparationPhase}

#: Airframe configurations (fairsep_msgs/VehicleState.configuration): 1 with, 2 without fairing.
CONFIGURATION_WITH_FAIRING = 1
CONFIGURATION_WITHOUT_FAIRING = 2

#: Controller modes (1-based, the plant's mode order): subsystem 1 with, 2 without fairing.
MODE_WITH_FAIRING = 1
MODE_WITHOUT_FAIRING = 2

#: The controller's default trigger: switch gains at t0, when the bolts fire.
DEFAULT_TRIGGER_PHASE = int(SeparationPhase.BOLT_FIRED)
