"""`dxl action [ID]`"""

from __future__ import annotations

from typing import Optional

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options


@click.command()
@click.argument("servo_id", metavar="[ID]", required=False)
@common_options
def action(servo_id: Optional[str]) -> None:
    """Carry out what Reg Write holds: on one ID, or on all at once (broadcast, no reply)."""
    from dxlcli.cli import render
    from dxlcli.ops.targets import parse_id

    settings = app()
    target = 254 if servo_id in (None, "all") else parse_id(servo_id)
    settings.session().bus.action(target)
    if settings.json:
        render.emit_json({"action": "sent", "id": target})
    else:
        render.emit_text("Action sent to all servos" if target == 254 else f"Action carried out by ID {target}")
