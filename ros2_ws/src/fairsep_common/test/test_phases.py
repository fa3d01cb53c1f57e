"""fairsep_common.phases is the one Python definition of the separation phases, modes and
configurations; it must agree with the constants of the fairsep_msgs interfaces."""

from fairsep_common import phases
from fairsep_msgs.msg import ElevatorCommand, SeparationEvent, VehicleState


def test_separation_phases_match_the_message_constants() -> None:
    """Every SeparationEvent constant has the same value in SeparationPhase, and vice versa."""
    for phase in phases.SeparationPhase:
        assert getattr(SeparationEvent, phase.name) == phase.value, phase.name
    message_phases = {
        name for name in dir(SeparationEvent) if name.isupper() and name != "SLOT_TYPES"
    }
    assert message_phases == {phase.name for phase in phases.SeparationPhase}


def test_modes_and_configurations_match_the_message_constants() -> None:
    """Controller modes (ElevatorCommand.MODE_*) and configurations (VehicleState.CONFIG_*)."""
    assert ElevatorCommand.MODE_WITH_FAIRING == phases.MODE_WITH_FAIRING
    assert ElevatorCommand.MODE_WITHOUT_FAIRING == phases.MODE_WITHOUT_FAIRING
    assert VehicleState.CONFIG_WITH_FAIRING == phases.CONFIGURATION_WITH_FAIRING
    assert VehicleState.CONFIG_WITHOUT_FAIRING == phases.CONFIGURATION_WITHOUT_FAIRING
    assert phases.PHASE_NAMES[phases.DEFAULT_TRIGGER_PHASE] == "BOLT_FIRED"
