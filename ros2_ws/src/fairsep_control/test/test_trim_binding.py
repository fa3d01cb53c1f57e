"""The gain set id covers the operating points the design is flown about."""

from __future__ import annotations

from fairsep_common.design import design_id, flown_about
from fairsep_common.trim_schedule import OperatingPoints, load_trim_schedule
from fairsep_control.core.synthesis import paper_disk_design_request, synthesize_request


def test_the_design_id_covers_the_operating_points_it_is_flown_about() -> None:
    design = synthesize_request(paper_disk_design_request())
    names = design.mode_names
    fixed = OperatingPoints.fixed([0.0, 0.06, 0.0, 0.03], [-0.05, -0.004], 2, mode_names=names)
    flown = flown_about(design, fixed, "test")
    assert flown.id == design_id(flown) != design.id
    assert flown.gains is design.gains and flown.P is design.P  # the law itself is unchanged
    moved = OperatingPoints.fixed([0.0, 0.06, 0.0, 0.0301], [-0.05, -0.004], 2, mode_names=names)
    assert flown_about(design, moved, "test").id != flown.id
    scheduled = flown_about(design, load_trim_schedule("default"), "test")
    assert scheduled.id not in {flown.id, design.id}
    assert flown_about(design, load_trim_schedule("default"), "again").id == scheduled.id
