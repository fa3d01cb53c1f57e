"""A campaign's output directory: what it holds, how it is set up, how a finished one is read.

Output directory (``campaigns/<UTC>-<name>/`` by default)::

    campaign.yaml   the campaign as flown (``runs`` as overridden by --runs)
    gains.yaml      the design every run flies (a ``synthesize`` gains file: refly feeds it to
                    the controller node)
    runs.parquet    one row per run (results.py)
    summary.json    pass rate + Clopper-Pearson bound, P50/P95/P99/max per metric
    report.md       + PNGs (report.py)
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from fairsep_common.design import Design
from fairsep_common.gains_file import write_gains_yaml
from fairsep_common.yaml_files import read_yaml
from fairsep_montecarlo.campaign import Campaign, CampaignError, parse_campaign
from fairsep_montecarlo.results import CampaignTable, read_table

__all__ = [
    "CAMPAIGN_FILE",
    "GAINS_FILE",
    "REPORT_FILE",
    "SUMMARY_FILE",
    "TABLE_FILE",
    "CampaignOutput",
    "default_out_dir",
    "load_output",
    "prepare_output_dir",
    "resolve_design",
]

CAMPAIGN_FILE = "campaign.yaml"
GAINS_FILE = "gains.yaml"
TABLE_FILE = "runs.parquet"
SUMMARY_FILE = "summary.json"
REPORT_FILE = "report.md"


@dataclass(frozen=True)
class CampaignOutput:
    """What a finished campaign wrote."""

    out_dir: Path
    table: CampaignTable
    summary: dict[str, Any]


def default_out_dir(campaign: Campaign, root: Path = Path("campaigns")) -> Path:
    """``campaigns/<UTC stamp>-<name>``."""
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    return root / f"{stamp}-{campaign.name}"


def resolve_design(campaign: Campaign) -> Design:
    """The certified design the campaign flies, re-checked as the controller node does.

    Raises:
        CampaignError: the gains file or the named design cannot be used (names the key).
    """
    from fairsep_common.errors import FairsepError  # noqa: PLC0415
    from fairsep_control.core.design_source import resolve_design as node_design  # noqa: PLC0415

    case = campaign.case
    try:
        design, _ = node_design({}, case.gains or "", case.design or "default")
    except FairsepError as error:
        key = "case.gains" if case.gains else "case.design"
        raise CampaignError(f"{campaign.source}: {key}: {error}") from None
    return design


def prepare_output_dir(campaign: Campaign, out_dir: Path, design: Design) -> Path:
    """Create ``out_dir`` with the campaign as flown and the design's gains file; that file.

    Raises:
        CampaignError: ``out_dir`` cannot be created or holds a campaign already.
    """
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise CampaignError(f"--out {out_dir}: cannot create it: {error}") from None
    if (out_dir / TABLE_FILE).exists():
        raise CampaignError(f"--out {out_dir}: holds a campaign already ({TABLE_FILE})")
    raw = dict(campaign.raw)
    case = dict(raw.get("case") or {})
    if campaign.case.gains is not None:
        case["gains"] = campaign.case.gains  # absolute: the copy is read from out_dir
    scenario = Path(campaign.case.scenario).expanduser()
    if scenario.suffix in (".yaml", ".yml") and scenario.is_file():
        case["scenario"] = str(scenario.resolve())
    if case:
        raw["case"] = case
    (out_dir / CAMPAIGN_FILE).write_text(yaml.safe_dump(raw, sort_keys=False), encoding="utf-8")
    gains = out_dir / GAINS_FILE
    write_gains_yaml(design, gains)
    return gains


def load_output(out_dir: Path) -> tuple[Campaign, CampaignTable]:
    """The campaign and table a finished campaign directory holds.

    Raises:
        CampaignError: the directory is not a finished campaign, or its campaign file is not
            bounded YAML (:func:`fairsep_common.yaml_files.read_yaml`).
    """
    campaign_file, table_file = out_dir / CAMPAIGN_FILE, out_dir / TABLE_FILE
    if not campaign_file.is_file() or not table_file.is_file():
        raise CampaignError(
            f"{out_dir}: not a campaign directory (no {CAMPAIGN_FILE} / {TABLE_FILE})"
        )
    data = read_yaml(campaign_file, CampaignError, "campaign file")
    campaign = parse_campaign(data, str(campaign_file), source_dir=out_dir)
    return campaign, read_table(table_file)
