"""`dxl ping ID...`"""

from __future__ import annotations

from typing import List, Tuple

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options
from dxlcli.cli.outcomes import report_each
from dxlcli.cli.types import IdList


@click.command()
@click.argument("ids", nargs=-1, required=True, type=IdList())
@common_options
def ping(ids: Tuple[List[int], ...]) -> None:
    """Ping each ID: model name, model number and firmware.

    Every ID is pinged even when one does not answer: those that answered are
    shown (a silent one as "no valid reply"), then the error, and the exit code is 3.
    With --json the list holds every ID, "answered" saying which replied, and
    "error" why not.

    \b
      dxl ping 1 2 3 --port sim://
      dxl ping 1-3 --json
    """
    from dxlcli.cli import render
    from dxlcli.ops.items import alert_report, ping_ids

    settings = app()
    flat = [i for group in ids for i in group]
    failures: list = []
    records = ping_ids(settings.session(), flat, failures)
    report_each(
        records,
        failures,
        lambda shown: render.table(None, ["ID", "Model", "Number", "Firmware"], [_row(r) for r in shown], {"ID": "right", "Number": "right", "Firmware": "right"}),
        after=lambda: render.alerts(settings, alert_report(settings.session())),
    )


def _row(record: dict) -> list:
    if not record["answered"]:
        return [record["id"], "no valid reply", "-", "-"]
    return [record["id"], record["model"] or "?", record["model_number"], record["firmware"]]
