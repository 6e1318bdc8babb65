"""`dxl diff A.yaml B.yaml` / `dxl diff A.yaml --bus`"""

from __future__ import annotations

from typing import Optional

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options


@click.command()
@click.argument("first", metavar="A.yaml", type=click.Path(dir_okay=False))
@click.argument("second", metavar="[B.yaml]", required=False, type=click.Path(dir_okay=False))
@click.option("--bus", "against_bus", is_flag=True, help="Compare A with the live bus (the servos A lists).")
@common_options
def diff(first: str, second: Optional[str], against_bus: bool) -> None:
    """Item-level differences between two dumps, or a dump and the live bus.

    Against the bus, items that change by themselves (Present ..., Moving,
    Realtime Tick) are left out. Exit status 0 when nothing differs, 1 when
    something does (as diff does).
    """
    from pathlib import Path

    from dxlcli.cli import render
    from dxlcli.errors import InputError
    from dxlcli.ops.restore import diff_documents, live_document, load_dump, without_live_noise

    settings = app()
    a = load_dump(Path(first))
    if against_bus == (second is not None):
        raise InputError("give B.yaml or --bus (one of them)")
    if against_bus:
        session = settings.session()
        b = live_document(session, [s["id"] for s in a["servos"]])
        differences = without_live_noise(diff_documents(a, b))
        labels = (first, "bus")
    else:
        differences = diff_documents(a, load_dump(Path(second)))
        labels = (first, second)
    if settings.json:
        render.emit_json(differences)
    else:
        render.diff_report(differences, labels)
    if differences:
        click.get_current_context().exit(1)
