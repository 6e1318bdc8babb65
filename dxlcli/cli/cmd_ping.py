"""`dxl ping ID...`"""

from __future__ import annotations

from typing import List, Tuple

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options
from dxlcli.cli.types import IdList


@click.command()
@click.argument("ids", nargs=-1, required=True, type=IdList())
@common_options
def ping(ids: Tuple[List[int], ...]) -> None:
    """Ping each ID: model name, model number and firmware.

    \b
      dxl ping 1 2 3 --port sim://
      dxl ping 1-3 --json
    """
    from dxlcli.cli import render
    from dxlcli.ops.items import alert_report, ping_ids

    settings = app()
    flat = [i for group in ids for i in group]
    records = ping_ids(settings.session(), flat)
    if settings.json:
        render.emit_json(records)
    else:
        render.table(None, ["ID", "Model", "Number", "Firmware"], [[r["id"], r["model"] or "?", r["model_number"], r["firmware"]] for r in records], {"ID": "right", "Number": "right", "Firmware": "right"})
    render.alerts(settings, alert_report(settings.session()))
