"""Option stacks shared by the commands: port, output, safety.

Each option stores into the AppContext rather than into the command's
arguments, so the same option works before the command (``dxl --port X scan``)
and after it (``dxl scan --port X``); the later one wins.
"""

from __future__ import annotations

from typing import Any, Callable

import click

from dxlcli.cli.context import app
from dxlcli.cli.types import BaudRate


def _store(attribute: str) -> Callable[[click.Context, click.Parameter, Any], Any]:
    def callback(ctx: click.Context, param: click.Parameter, value: Any) -> Any:
        if value is not None and value is not False:
            setattr(app(ctx), attribute, value)
        return value

    return callback


def _stack(*decorators: Callable) -> Callable:
    def apply(function: Callable) -> Callable:
        for decorator in reversed(decorators):
            function = decorator(function)
        return function

    return apply


def complete_port(ctx: click.Context, param: click.Parameter, incomplete: str) -> list:
    from click.shell_completion import CompletionItem

    try:
        from serial.tools import list_ports

        devices = [p.device for p in list_ports.comports()]
    except Exception:  # completion must never print a traceback into the shell
        devices = []
    return [CompletionItem(d) for d in devices + ["sim://"] if d.startswith(incomplete)]


port_option = click.option(
    "-p", "--port", envvar="DXL_PORT", expose_value=False, is_eager=False, callback=_store("port"),
    shell_complete=complete_port, metavar="PORT",
    help="Serial port or URL: /dev/ttyUSB0, COM3, socket://h:p, rfc2217://h:p, sim://[FILE] (env DXL_PORT).",
)
baud_option = click.option(
    "-b", "--baud", envvar="DXL_BAUD", type=BaudRate(), expose_value=False, callback=_store("baud"), metavar="RATE",
    help="Baud rate: 57600, 1M, 4.5M ... (env DXL_BAUD; default 57600).",
)
link_options = _stack(
    click.option("--timeout", "timeout_ms", type=click.FloatRange(min=0.1), expose_value=False, callback=_store("timeout_ms"),
                 metavar="MS", help="Wait this long for each reply instead of the computed time."),
    click.option("--retries", type=click.IntRange(0, 20), expose_value=False, callback=_store("retries"),
                 help="Retries on timeout or corrupt reply (never on an error status; default 2)."),
)
port_options = _stack(port_option, baud_option, link_options)

output_options = _stack(
    click.option("--json", "json", is_flag=True, default=None, expose_value=False, callback=_store("json"),
                 help="Machine-readable JSON on stdout."),
    click.option("-q", "--quiet", is_flag=True, default=None, expose_value=False, callback=_store("quiet"),
                 help="No notes or progress on stderr."),
    click.option("-v", "--verbose", is_flag=True, default=None, expose_value=False, callback=_store("verbose"),
                 help="Print every frame sent and received (hex and decoded) on stderr."),
)

yes_option = click.option("-y", "--yes", is_flag=True, default=None, expose_value=False, callback=_store("yes"),
                          help="Do not ask for confirmation (for scripts).")

safety_options = _stack(
    click.option("-y", "--yes", is_flag=True, default=None, expose_value=False, callback=_store("yes"),
                 help="Do not ask for confirmation (for scripts)."),
    click.option("--dry-run", is_flag=True, default=None, expose_value=False, callback=_store("dry_run"),
                 help="Show what would be done; change nothing."),
)


def common_options(function: Callable) -> Callable:
    """Port, link and output options: what every bus command takes."""
    return output_options(port_options(function))


def confirm(question: str) -> None:
    """Ask on stderr and read one line of stdin, unless --yes; anything but yes changes nothing.

    Read by hand rather than with click.confirm, whose end-of-input handling
    differs between click versions: here a closed stdin always refuses.

    Raises:
        DxlError (exit 1): declined. InputError (exit 2): no one to ask (stdin closed).
    """
    import sys

    from dxlcli.errors import DxlError, InputError

    if app().yes:
        return
    click.echo(f"{question} [y/N]: ", nl=False, err=True)
    line = sys.stdin.readline()
    if not line:
        click.echo(err=True)  # end the unanswered prompt's line
        raise InputError("no confirmation (stdin closed): nothing was changed; add --yes to run without asking")
    if line.strip().lower() not in ("y", "yes"):
        raise DxlError("not confirmed: nothing was changed")
