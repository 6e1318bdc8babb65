"""`dxl torque ID[,ID...] on|off`"""

from __future__ import annotations

from typing import List

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options
from dxlcli.cli.outcomes import report_each
from dxlcli.cli.types import IdList


@click.command()
@click.argument("ids", type=IdList())
@click.argument("state", type=click.Choice(["on", "off"]))
@common_options
def torque(ids: List[int], state: str) -> None:
    """Turn Torque Enable on or off, and read it back.

    EEPROM items (ID, Baud Rate, Operating Mode, limits ...) can be written
    only with torque off. Every ID is switched even when one fails (torque
    off must not stop at a silent servo): each is shown, then the error.
    With --json, a servo that failed has "torque": null and its "error".
    """
    from dxlcli.cli import render
    from dxlcli.ops.items import set_torque

    def lines(records: list) -> None:
        for record in records:
            state = "failed, torque unknown" if record["torque"] is None else f"torque {'on' if record['torque'] else 'off'}"
            render.emit_text(f"ID {record['id']}: {state}")

    failures: list = []
    records = set_torque(app().session(), ids, state == "on", failures)
    report_each(records, failures, lines)
