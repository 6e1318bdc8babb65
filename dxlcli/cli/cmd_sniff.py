"""`dxl sniff`: listen to a live bus (never transmit) and decode its traffic as it arrives."""

from __future__ import annotations

from typing import Optional, Tuple

import click

from dxlcli.cli.cmd_frame import VIEWS, chosen_protocol, entry_writer, summary_text
from dxlcli.cli.context import app
from dxlcli.cli.options import baud_option, output_options, port_option, protocol_choice


@click.command()
@port_option
@baud_option
@click.option("--model", "-m", metavar="MODEL", help="Name addresses from this model's control table.")
@click.option("--bus", "bus_file", metavar="FILE", help="Models per ID from a 'dxl dump' file or a bus file.")
@click.option("--units", is_flag=True, help="Also give values in their units (deg, rpm, mA ...).")
@click.option("--id", "ids", type=click.IntRange(0, 254), multiple=True, metavar="ID", help="Only packets to or from this ID (repeatable).")
@click.option("--instruction", "instructions", multiple=True, metavar="NAME", help="Only this instruction and its replies (repeatable).")
@click.option("--item", metavar="NAME", help='Only packets touching this item ("Goal Position").')
@click.option("--errors-only", is_flag=True, help="Only trouble: skipped bytes, bad CRC, error status, missing or unasked replies, retries.")
@click.option("--summary", is_flag=True, help="On Ctrl-C (or the end of --duration), print the bus's health.")
@click.option("--view", type=click.Choice(VIEWS), metavar="compact|detail",
              help="Text output: compact (one line per exchange: request, reply, latency) or detail (a block per packet, "
                   "as frame decode). Default: compact on a terminal, detail when stdout is a file or a pipe.")
@click.option("--save", "save_path", metavar="FILE", help="Also write the raw bytes with times to FILE (CSV time,data; never overwrites).")
@click.option("--max-length", type=click.IntRange(3, 65535), default=1024, show_default=True, metavar="N",
              help="Longest length field taken as a packet; a longer claim is a bad header.")
@click.option("--duration", type=click.FloatRange(min=0, min_open=True), metavar="SECONDS", help="Stop after this long instead of at Ctrl-C.")
@protocol_choice("Protocol of the bus: 2, 1, or auto (default; env DXL_PROTOCOL): 2.0, and both protocols "
                 "from the first well-formed 1.0 packet heard in the first 64 KiB.")
@output_options
def sniff(
    model: Optional[str], bus_file: Optional[str], units: bool, ids: Tuple[int, ...], instructions: Tuple[str, ...],
    item: Optional[str], errors_only: bool, summary: bool, view: str, save_path: Optional[str], max_length: int,
    duration: Optional[float],
) -> None:
    """Listen to a bus and print its traffic, decoded, as it arrives.

    Use a second adapter on the bus (see docs/captures.md): dxl only ever
    reads from the port, so it cannot disturb the traffic. On a terminal
    each exchange is one line (--view compact: time since the start, ID,
    instruction, items and values, the reply's value or error or "no reply",
    latency); into a file or a pipe, and with --view detail, each packet is
    shown as 'dxl frame decode' shows it; --json prints one JSON object a
    line. Stop with Ctrl-C (or --duration); with
    --summary the bus's health is printed then. --save keeps the bytes with
    their times, for 'dxl frame decode --file FILE' later. The port is read on
    a thread of its own, so no byte is lost while printing lags behind a busy
    bus; if the port fails (adapter unplugged), what was heard is decoded and
    summarised, and the exit code is 4. Protocol 1.0 packets are decoded with
    --protocol 1, or by default (auto) once one is heard (then both
    protocols, labelled [1.0] and 2.0 as usual).

    \b
      dxl sniff --port /dev/ttyUSB1 --baud 1M
      dxl sniff -p /dev/ttyUSB1 -b 57600 --id 3 --errors-only --save bus.csv
      dxl sniff -p /dev/ttyUSB1 -b 1M --summary --duration 10
    """
    from dxlcli.cli import render
    from dxlcli.errors import PortError
    from dxlcli.ops import sniff as sniffing
    from dxlcli.ops.capture_io import select_entries
    settings = app()
    reading = chosen_protocol()
    namer, selected = select_entries(model, bus_file, ids, instructions, item, errors_only)
    url = settings.port_url()
    if view is None:  # people watching a terminal get a line per exchange; a file or a pipe, every packet in full
        import sys

        view = "compact" if sys.stdout.isatty() else "detail"
    writer = entry_writer("jsonl" if settings.json else "text", flush=True, view=view)

    def listening() -> None:
        render.note(f"listening on {url} at {settings.baud} bps (never transmitting); Ctrl-C to stop")

    report = sniffing.listen(url, settings.baud, writer.write, namer, selected, units, summary, save_path, max_length, duration,
                             on_listening=None if settings.quiet else listening, protocol=reading,
                             on_quiet=getattr(writer, "settle", None), texts=writer if isinstance(writer, render.EntryWriter) else None)
    writer.close()
    if summary:
        (render.emit_json_line if settings.json else summary_text)(report.summary)
    saved = f"; saved to {save_path}" if save_path else ""
    if report.dropped:
        render.note(f"warning: decoding fell behind the bus: {report.dropped} of the bytes heard were not decoded"
                    f"{' (they are in ' + save_path + ')' if save_path else ''}; use --summary or filters, or --save and decode later")
    if report.lost is not None:
        raise PortError(f"port {url} failed while listening: {report.lost}; is the adapter still plugged in? "
                        f"{report.bytes_in} bytes heard in {report.elapsed_s:.1f} s{saved}")
    if not settings.quiet:
        render.note(f"{report.bytes_in} bytes heard in {report.elapsed_s:.1f} s{saved}")
