"""`dxl doctor`"""

from __future__ import annotations

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options


@click.command()
@common_options
def doctor() -> None:
    """Why is there no status packet? Check port, adapter and bus, and say what to do.

    Opens the port (permissions), reads the adapter latency timer, scans every
    X-series rate, spots servos at unexpected rates, duplicate IDs (colliding
    replies, or an ID that answers alone but not in a broadcast), Protocol 1.0
    devices and servos with the Alert bit, then prints each finding with its
    next step. Exit status 1 when it found a problem.
    """
    from dxlcli.cli import render
    from dxlcli.ops.doctor import diagnose

    settings = app()
    url = settings.port_url()
    report = diagnose(lambda rate: settings.connect(url, rate), url)
    if settings.json:
        render.emit_json(report)
    else:
        render.doctor_report(report)
    if any(f["level"] == "problem" for f in report["findings"]):
        click.get_current_context().exit(1)
