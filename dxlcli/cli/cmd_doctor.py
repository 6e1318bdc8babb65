"""`dxl doctor`"""

from __future__ import annotations

from typing import List

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options
from dxlcli.cli.types import IdList


@click.command()
@click.option("--rates", default="all", show_default=True, metavar="RATES", help="Rates to check: a list like 57600,1M or 'all'.")
@click.option("--ids", type=IdList(), default="0-252", show_default=True, help="IDs to look for.")
@common_options
def doctor(rates: str, ids: List[int]) -> None:
    """Why is there no status packet? Check port, adapter and bus, and say what to do.

    Opens the port (permissions), reads the adapter latency timer, scans every
    X-series rate, spots servos at unexpected rates, duplicate IDs (colliding
    replies, or an ID that answers alone but not in a broadcast), Protocol 1.0
    devices and servos with the Alert bit, then prints each finding with its
    next step. Exit status 1 when it found a problem.
    """
    from dxlcli.cli import render
    from dxlcli.ops.doctor import diagnose
    from dxlcli.ops.targets import parse_bauds

    settings = app()
    url = settings.port_url()
    report = diagnose(lambda rate: settings.connect(url, rate), url, parse_bauds(rates), ids)
    if settings.json:
        render.emit_json(report)
    else:
        render.doctor_report(report)
    if any(f["level"] == "problem" for f in report["findings"]):
        click.get_current_context().exit(1)
