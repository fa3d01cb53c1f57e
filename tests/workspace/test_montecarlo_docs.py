"""docs/montecarlo-physics.md holds the current PARAMETERS and METRICS tables of the code."""

from __future__ import annotations

from pathlib import Path

from fairsep_montecarlo.dispersion_parameters import parameters_markdown
from fairsep_montecarlo.run_metrics import metrics_markdown

DOC = Path(__file__).resolve().parents[2] / "docs" / "montecarlo-physics.md"


def _generated(text: str, source: str) -> str:
    begin = f"<!-- BEGIN generated: {source} -->\n"
    start = text.index(begin) + len(begin)
    return text[start : text.index("<!-- END generated -->", start)]


def test_the_parameter_and_metric_tables_are_current() -> None:
    text = DOC.read_text(encoding="utf-8")
    assert (
        _generated(text, "fairsep_montecarlo.dispersion_parameters.parameters_markdown()")
        == parameters_markdown()
    )
    metrics = _generated(text, "fairsep_montecarlo.run_metrics.metrics_markdown()")
    assert metrics == metrics_markdown()
