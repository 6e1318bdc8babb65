"""`dxl torque ID[,ID...] on|off`"""

from __future__ import annotations

from typing import List

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options
from dxlcli.cli.types import IdList


@click.command()
@click.argument("ids", type=IdList())
@click.argument("state", type=click.Choice(["on", "off"]))
@common_options
def torque(ids: List[int], state: str) -> None:
    """Turn Torque Enable on or off, and read it back.

    EEPROM items (ID, Baud Rate, Operating Mode, limits ...) can be written
    only with torque off.
    """
    from dxlcli.cli import render
    from dxlcli.ops.items import set_torque

    settings = app()
    records = set_torque(settings.session(), ids, state == "on")
    if settings.json:
        render.emit_json(records)
    else:
        for record in records:
            render.emit_text(f"ID {record['id']}: torque {'on' if record['torque'] else 'off'}")
