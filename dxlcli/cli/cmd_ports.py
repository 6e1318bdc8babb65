"""`dxl ports`"""

from __future__ import annotations

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import output_options


@click.command()
@output_options
def ports() -> None:
    """Serial ports: description, VID:PID, serial number, latency timer; likely adapters marked."""
    from dxlcli.cli import render
    from dxlcli.ops.connect import port_table

    settings = app()
    records = port_table()
    if settings.json:
        render.emit_json(records)
        return
    if not records:
        settings.note("no serial ports found; plug in the adapter, or try --port sim:// with any command")
        return
    rows = [
        [r["device"], r["description"], r["vid_pid"] or "", r["serial_number"] or "",
         "" if r["latency_timer_ms"] is None else f"{r['latency_timer_ms']} ms", r["likely_adapter"] or ""]
        for r in records
    ]
    render.table(None, ["Port", "Description", "VID:PID", "Serial", "Latency", "Adapter"], rows)
