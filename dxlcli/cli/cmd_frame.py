"""`dxl frame encode|decode`: packets as hex, both ways. No bus needed."""

from __future__ import annotations

import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import json_option, protocol_choice, quiet_option, refuse_unhonoured_globals
from dxlcli.cli.types import BaudRate, complete_instruction
from dxlcli.errors import InputError


@click.group()
@click.pass_context
def frame(ctx: click.Context) -> None:
    """Build packets as hex, or decode hex/binary captures into named, checked packets."""
    refuse_unhonoured_globals(ctx)


ENCODE_HELP = """Print the packet for INSTRUCTION as hex bytes.

\b
Forms (numbers are decimal or 0x hex; DATA is hex bytes: 00020000,
"00 02 00 00" or 0x00,0x02,0x00,0x00):
  ping ID                         read ID ADDRESS LENGTH
  write ID ADDRESS DATA           reg-write ID ADDRESS DATA
  action ID                       reboot ID
  clear ID [multi-turn|error]     backup ID store|restore
  factory-reset ID all|keep-id|keep-id-baud|0xFF|0x01|0x02
  sync-read ADDRESS LENGTH ID...  fast-sync-read ADDRESS LENGTH ID...
  sync-write ADDRESS LENGTH ID:DATA...
  bulk-read ID:ADDRESS:LENGTH...  fast-bulk-read ID:ADDRESS:LENGTH...
  bulk-write ID:ADDRESS:DATA...   status ID ERROR [PARAMS]
ID may be 0..252 or 254/broadcast.

\b
With --model, ADDRESS may be an item name and a write's value a number:
  dxl frame encode write 1 "Goal Position" 512 --model XM430-W350

\b
--protocol 1 builds Protocol 1.0 packets (AX, RX, EX, MX on 1.0 firmware):
the forms above but clear, backup, sync-read, the fast reads and bulk-write,
which 1.0 lacks; its factory-reset takes no option; ID may be 0..253 or 254.
  dxl frame encode --protocol 1 write 1 30 0002
"""



def chosen_protocol() -> "int | str":
    """1, 2 or "auto": what --protocol or DXL_PROTOCOL chose (a bad DXL_PROTOCOL is exit 2)."""
    protocol = app().protocol
    return "auto" if protocol is None else protocol


# ---------------------------------------------------------------- Protocol 1.0 in the text and summary output
def _protocol1_lines(entry: Dict[str, Any]) -> List[str]:
    """The text block of a 1.0 entry: the 2.0 block's lines, labelled [1.0], the checksum in place of the CRC."""
    from dxlcli.cli import render

    shown = dict(entry)
    if shown["kind"] == "status":
        shown["instruction_code"] = 0  # a 1.0 status has no instruction byte: its ID line is rewritten below
    if shown.get("fields"):
        shown["fields"] = {k: v for k, v in shown["fields"].items() if k != "error_bits"}  # the ID line names them
    lines = render.frame_entry_lines(shown)
    where = f"@{entry['offset']}" + (f" t={entry['time']:.6f}" if entry.get("time") is not None else "")
    lines[0] = f"{where} {entry['kind']} [1.0] :: {entry['summary']}"
    if entry["kind"] == "status":
        lines[1] = f"    ID {entry['id']}, status"
        if entry.get("status_error") is not None:
            lines[1] += f", error 0x{entry['status_error']:02X} ({entry['status_error_text']})"
    for at, line in enumerate(lines):
        if line.startswith("    CRC ok (") or line.startswith("    CRC bad: "):
            lines[at] = (f"    checksum ok ({entry['raw'][-2:]})" if entry["crc_ok"] else
                         f"    checksum bad: expected {entry['crc_expected']}, received {entry['crc_received']}; values not shown")
            break
    return lines


VIEWS = ["compact", "detail"]
HELD_MAX = 4096  # entries held behind an exchange waiting for its replies (pairing never holds more: HOLD_LIMIT)


class CompactWriter:
    """Text, one line per exchange (render.compact_line): an instruction is held until its replies have been
    written, then printed with them; whatever came between (skipped bytes, a reply that answers nothing)
    follows. A request is let go when an entry past its last reply comes, another instruction, ``settle()``
    (the line went quiet: a reply a filter dropped will not come) or ``close()``; memory stays bounded."""

    mode = "text"

    def __init__(self, flush: bool = False) -> None:
        self.flush = flush
        self.count = 0
        self.out = sys.stdout
        self._request: Optional[Dict[str, Any]] = None
        self._waiting: set = set()
        self._replies: List[Dict[str, Any]] = []
        self._between: List[Dict[str, Any]] = []

    def write(self, entry: Dict[str, Any]) -> None:
        request = self._request
        if request is not None:
            if entry["kind"] == "status" and entry.get("reply_to") == request["index"]:
                self._replies.append(entry)
                self._waiting.discard(entry["index"])
                if not self._waiting:
                    self.settle()
                return
            if entry["kind"] == "instruction" or entry["index"] > max(self._waiting) or len(self._between) >= HELD_MAX:
                self.settle()
            else:
                self._between.append(entry)
                return
        if entry["kind"] == "instruction" and entry.get("replies"):
            self._request, self._waiting, self._replies = entry, set(entry["replies"]), []
            return
        self._line(entry)

    def _line(self, entry: Dict[str, Any], replies: Sequence[Dict[str, Any]] = ()) -> None:
        from dxlcli.cli import render

        self.out.write(render.compact_line(entry, replies) + "\n")
        self.count += 1
        if self.flush:
            self.out.flush()

    def settle(self) -> None:
        """Print the held exchange (and what came while it was held) now."""
        request = self._request
        if request is None:
            return
        between, self._between = self._between, []
        self._request, self._waiting = None, set()
        self._line(request, self._replies)
        self._replies = []
        for entry in between:
            self.write(entry)

    def close(self) -> None:
        self.settle()
        self.out.flush()


def entry_writer(mode: str, flush: bool = False, view: str = "detail") -> Any:
    """render.EntryWriter, with 1.0 entries' text blocks labelled (2.0 blocks as they always were);
    a CompactWriter for text in the compact view."""
    from dxlcli.cli import render

    if mode == "text" and view == "compact":
        return CompactWriter(flush=flush)

    class Writer(render.EntryWriter):
        def entry_text(self, entry: Dict[str, Any]) -> str:
            if self.mode != "text" or entry.get("protocol") != 1:
                return super().entry_text(entry)
            return "\n".join(_protocol1_lines(entry)) + "\n"

    return Writer(mode, flush=flush)


def summary_text(doc: Dict[str, Any]) -> None:
    """The --summary report, and when the capture held 1.0 packets a line with each protocol that appears."""
    from dxlcli.cli import render

    render.capture_summary(doc)
    protocols = doc.get("protocols")
    if protocols:
        parts = []
        for name, counts, failed, what in (("1.0", protocols["1"], "checksum_failures", "checksum"), ("2.0", protocols["2"], "crc_failures", "CRC")):
            if counts["packets"] or counts[failed]:
                parts.append(f"{name} {counts['packets']} packet(s) ({counts['instructions']} instructions, {counts['statuses']} status), "
                             f"{counts[failed]} {what} bad")
        render.emit_text("by protocol: " + "; ".join(parts) + " (checksum failures are counted with the CRC failures above)")


@frame.command("encode", help=ENCODE_HELP, context_settings={"ignore_unknown_options": True})
@click.argument("instruction", metavar="INSTRUCTION", shell_complete=complete_instruction)
@click.argument("args", nargs=-1)
@click.option("--model", "-m", metavar="MODEL", help="Model whose control table names the items (e.g. XM430-W350).")
@protocol_choice("Protocol of the packet: 1, 2, or auto (default; env DXL_PROTOCOL): that of --model, else 2.")
@json_option
@quiet_option
def encode_command(instruction: str, args: Tuple[str, ...], model: Optional[str]) -> None:
    from dxlcli.cli import render
    from dxlcli.ops.frame_build import build_packet, encode_protocol, encode_result

    speaks = encode_protocol(chosen_protocol(), model)
    resolve = None
    if model:
        from dxlcli.ops.naming import item_resolver

        resolve = item_resolver(model)
    result = encode_result(build_packet(instruction.lower(), args, resolve, speaks))
    if app().json:  # an object: the hex line plus the fields
        render.emit_json(result)
    else:
        render.emit_text(result["hex"])


FORMATS = ["auto", "bin", "hex", "xxd", "hexdump", "csv", "jsonl"]


def _formats(values: Tuple[str, ...]) -> Tuple[str, bool]:
    """(input format, jsonl output) from the --format values."""
    inputs = [v for v in values if v != "jsonl"]
    if len(set(inputs)) > 1:
        raise InputError(f"--format given two input formats ({', '.join(inputs)}); give one, plus jsonl for the output if wanted")
    return (inputs[0] if inputs else "auto"), "jsonl" in values


@frame.command("decode")
@click.argument("hex_args", nargs=-1, metavar="[HEX]...")
@click.option("--file", "-f", "file", metavar="PATH", help="Read the capture from a file instead.")
@click.option("--format", "fmt", type=click.Choice(FORMATS), multiple=True, metavar="FORMAT",
              help="Input format: auto (default), bin, hex, xxd or hexdump (dumps), csv (logic analyser). "
                   "'jsonl' is the output instead: one JSON object a line, streamed; combine: --format csv --format jsonl.")
@click.option("--sample-rate", type=click.FloatRange(min=0, min_open=True), metavar="HZ",
              help="Turn a CSV's or sigrok's sample numbers into seconds.")
@click.option("--model", "-m", metavar="MODEL", help="Name addresses from this model's control table.")
@click.option("--bus", "bus_file", metavar="FILE", help="Models per ID from a 'dxl dump' file or a bus file.")
@click.option("--units", is_flag=True, help="Also give values in their units (deg, rpm, mA ...).")
@click.option("--id", "ids", type=click.IntRange(0, 254), multiple=True, metavar="ID",
              help="Only packets to or from this ID (repeatable).")
@click.option("--instruction", "instructions", multiple=True, metavar="NAME",
              help="Only this instruction and its replies: read, write, sync-write, status, 0x83 ... (repeatable).")
@click.option("--item", metavar="NAME", help='Only packets touching this item ("Goal Position"); needs a known model.')
@click.option("--errors-only", is_flag=True, help="Only trouble: skipped bytes, bad CRC, error status, missing or unasked replies, retries.")
@click.option("--summary", is_flag=True, help="Print the bus's health instead of the packets (with --json: as JSON).")
@click.option("--view", type=click.Choice(VIEWS), default="detail", show_default=True,
              help="Text output: detail (a block per packet) or compact (one line per exchange: request, reply, latency).")
@click.option("--baud", "capture_baud", type=BaudRate(), metavar="RATE",
              help="The capture's baud rate: where the CSV has a time per byte but no duration, a request's last "
                   "byte ends 10 bits after its start (reply latency is counted from there).")
@click.option("--max-length", type=click.IntRange(3, 65535), default=1024, show_default=True, metavar="N",
              help="Longest length field taken as a packet; a longer claim is a bad header (resyncs at once).")
@protocol_choice("Protocol of the capture: 2, 1, or auto (default; env DXL_PROTOCOL): 2.0, and both protocols "
                 "when the first 64 KiB hold a well-formed 1.0 packet.")
@json_option
@quiet_option
@click.pass_context
def decode_command(
    ctx: click.Context, hex_args: Tuple[str, ...], file: Optional[str], fmt: Tuple[str, ...], sample_rate: Optional[float],
    model: Optional[str], bus_file: Optional[str], units: bool, ids: Tuple[int, ...], instructions: Tuple[str, ...],
    item: Optional[str], errors_only: bool, summary: bool, view: str, capture_baud: Optional[int], max_length: int,
) -> None:
    """Decode packets from HEX arguments, --file, or stdin.

    The capture may be raw bytes, hex text (spaced, unspaced, 0x prefixed,
    comma separated), xxd or hexdump output, or a logic analyser's CSV
    export (Saleae Logic 1/2, PulseView, sigrok-cli; times are kept); the
    format is detected, --format forces one. It is read as a stream, so a
    capture of any size decodes in constant memory.

    Each packet shows its offset (and time), direction, ID, instruction,
    decoded parameters, the status error, CRC (ok, or bad with the expected
    value) and stuffing; bytes that are not a packet are listed as skipped,
    with the reason. A packet that failed its CRC shows no values. Item names
    come from --model, --bus, or a ping reply seen earlier in the stream.
    Status packets are tied to the instruction they answer (with the latency
    when the capture has times: from the end of the request's last byte to
    the start of the reply, so it compares with Return Delay Time; give
    --baud when the capture times each byte but has no duration column);
    instructions left unanswered, replies that answer nothing, and retries
    are flagged. --view compact prints one line per exchange instead of a
    block per packet (the default here is detail; dxl sniff's is compact on a terminal).

    Protocol 1.0 (AX, RX, EX, MX on 1.0 firmware) is read too: --protocol 1
    for a 1.0 bus, and by default (auto) a capture whose first 64 KiB hold a
    well-formed 1.0 packet is read for both protocols (a bench in
    transition). A 1.0 packet is labelled [1.0]; its checksum stands for the
    CRC.

    Exit status: 0 when every byte shown formed a valid packet, 1 when a
    packet failed its CRC, was malformed or bytes were skipped, 2 when the
    input is not in its format (not hex at all, say).

    \b
    Examples:
      dxl frame decode FF FF FD 00 01 03 00 01 19 4E
      dxl frame decode --file bus.csv --summary
      dxl frame decode --file bus.csv --view compact --baud 1M
      dxl frame decode --file bus.bin --id 3 --errors-only --model XM430-W350
      dxl frame decode --file big.bin --format jsonl | jq .summary
      dxl frame decode --protocol 1 FF FF 01 04 02 2B 01 CC FF FF 01 03 00 20 DB
    """
    from dxlcli.cli import render
    from dxlcli.ops.capture_io import select_entries
    from dxlcli.ops.frame_decode import decode_source, open_source

    reading = chosen_protocol()
    input_format, jsonl = _formats(fmt)
    as_json = app().json  # a list: one object per packet or skipped run
    if hex_args and file:
        raise InputError("give frames as arguments or with --file, not both")
    namer, selected = select_entries(model, bus_file, ids, instructions, item, errors_only)
    source = open_source(hex_args, file, input_format, sample_rate, sys.stdin)
    for text in source.notes:
        render.note(text)
    writer = entry_writer("jsonl" if jsonl else "json" if as_json else "text", view=view)
    run = decode_source(source, writer.write, namer, selected, units, summary, max_length, reading, capture_baud,
                        texts=writer if isinstance(writer, render.EntryWriter) else None)
    if summary:
        (render.emit_json_line if jsonl else render.emit_json if as_json else summary_text)(run.summary())
    else:
        writer.close()
    if run.item_unknown():
        render.note(f"note: --item {item!r} matched nothing: no model is known for any ID; give --model or --bus, or capture a ping reply")
    if not run.clean:
        ctx.exit(1)
