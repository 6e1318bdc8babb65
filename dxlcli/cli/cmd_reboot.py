"""`dxl reboot ID...|all`"""

from __future__ import annotations

from typing import Tuple

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options
from dxlcli.cli.outcomes import report_each


@click.command()
@click.argument("targets", nargs=-1, required=True, metavar="ID...|all")
@common_options
def reboot(targets: Tuple[str, ...]) -> None:
    """Reboot servos and report how long each took to answer again.

    RAM items return to their initial values (torque off); EEPROM is kept.
    A reboot also clears a hardware alert once its cause is gone. Every ID
    is rebooted even when one does not answer: each is shown, then the error.
    'all' is every servo a broadcast ping finds; it refuses, rebooting none,
    when that ping gets colliding replies (two servos sharing an ID).
    """
    from dxlcli.cli import render
    from dxlcli.ops.identity import taken_ids
    from dxlcli.ops.maintenance import reboot as do_reboot
    from dxlcli.ops.targets import parse_ids

    settings = app()
    session = settings.session()
    if targets == ("all",):
        ids = sorted(taken_ids(session))
    else:
        ids = [i for t in targets for i in parse_ids(t)]
    def lines(results: list) -> None:
        for r in results:
            if r["answered_after_s"] is None:
                render.emit_text(f"ID {r['id']}: failed")
            else:
                render.emit_text(f"ID {r['id']} rebooted, answering again after {r['answered_after_s'] * 1000:.0f} ms")

    failures: list = []
    results = do_reboot(session, ids, failures)
    report_each(results, failures, lines)
