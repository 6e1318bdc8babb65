"""`dxl clear ID`"""

from __future__ import annotations

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options


@click.command()
@click.argument("servo_id", metavar="ID")
@common_options
def clear(servo_id: str) -> None:
    """Reset the multi-turn revolution count (Present Position back within one turn).

    Works only at rest: a moving servo answers Result Fail, and the message
    says how to stop it first.
    """
    from dxlcli.cli import render
    from dxlcli.ops.maintenance import clear_multi_turn
    from dxlcli.ops.targets import parse_id

    settings = app()
    result = clear_multi_turn(settings.session(), parse_id(servo_id))
    if settings.json:
        render.emit_json(result)
    else:
        render.emit_text(f"ID {result['id']}: multi-turn count cleared")
