"""`dxl frame encode|decode`: packets as hex, both ways. No bus needed."""

from __future__ import annotations

import sys
from typing import Optional, Tuple

import click

from dxlcli.errors import InputError


@click.group()
def frame() -> None:
    """Build packets as hex, or decode hex/binary captures into named, checked packets."""


ENCODE_HELP = """Print the packet for INSTRUCTION as hex bytes.

\b
Forms (numbers are decimal or 0x hex; DATA is hex bytes: 00020000,
"00 02 00 00" or 0x00,0x02,0x00,0x00):
  ping ID                         read ID ADDRESS LENGTH
  write ID ADDRESS DATA           reg-write ID ADDRESS DATA
  action ID                       reboot ID
  clear ID                        factory-reset ID all|keep-id|keep-id-baud|0xFF|0x01|0x02
  sync-read ADDRESS LENGTH ID...  fast-sync-read ADDRESS LENGTH ID...
  sync-write ADDRESS LENGTH ID:DATA...
  bulk-read ID:ADDRESS:LENGTH...  fast-bulk-read ID:ADDRESS:LENGTH...
  bulk-write ID:ADDRESS:DATA...   status ID ERROR [PARAMS]
ID may be 0..252 or 254/broadcast.

\b
With --model, ADDRESS may be an item name and a write's value a number:
  dxl frame encode write 1 "Goal Position" 512 --model XM430-W350
"""


@frame.command("encode", help=ENCODE_HELP, context_settings={"ignore_unknown_options": True})
@click.argument("instruction", metavar="INSTRUCTION")
@click.argument("args", nargs=-1)
@click.option("--model", "-m", metavar="MODEL", help="Model whose control table names the items (e.g. XM430-W350).")
@click.option("--json", "as_json", is_flag=True, help="Print a JSON object instead of the hex line.")
def encode_command(instruction: str, args: Tuple[str, ...], model: Optional[str], as_json: bool) -> None:
    from dxlcli.cli import render
    from dxlcli.ops.frames import build_packet, encode_result

    resolve = None
    if model:
        from dxlcli.ops.naming import item_resolver

        resolve = item_resolver(model)
    result = encode_result(build_packet(instruction.lower(), args, resolve))
    if as_json:
        render.emit_json(result)
    else:
        render.emit_text(result["hex"])


def _read_input(hex_args: Tuple[str, ...], file: Optional[str], fmt: str) -> bytes:
    from dxlcli.capture import parse_hex

    if hex_args and file:
        raise InputError("give frames as arguments or with --file, not both")
    if hex_args:
        if fmt == "bin":
            raise InputError("--format bin reads a file or stdin, not arguments")
        return b"".join(parse_hex(arg, f"argument {i} ({arg!r})") for i, arg in enumerate(hex_args, 1))
    if file:
        try:
            with open(file, "rb") as handle:
                data = handle.read()
        except OSError as error:
            raise InputError(f"cannot read {file}: {error.strerror}") from None
        what = file
    else:
        if sys.stdin.isatty():
            raise InputError("no frames given: pass hex as arguments, use --file PATH, or pipe them on stdin")
        data = sys.stdin.buffer.read()
        what = "stdin"
    if fmt == "bin":
        return data
    try:
        text = data.decode("ascii")
    except UnicodeDecodeError:
        if fmt == "hex":
            raise InputError(f"{what}: not hex text (binary bytes); use --format bin") from None
        return data
    if fmt == "auto" and any(ord(c) < 9 or 13 < ord(c) < 32 for c in text):
        return data  # control characters: a binary capture
    return parse_hex(text, what)


@frame.command("decode")
@click.argument("hex_args", nargs=-1, metavar="[HEX]...")
@click.option("--file", "-f", "file", metavar="PATH", help="Read the capture from a file instead.")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["auto", "hex", "bin"]),
    default="auto",
    show_default=True,
    help="Input format; auto takes text as hex and anything else as raw bytes.",
)
@click.option("--model", "-m", metavar="MODEL", help="Name addresses from this model's control table.")
@click.option("--json", "as_json", is_flag=True, help="Print a JSON list: one object per packet or skipped run.")
@click.pass_context
def decode_command(
    ctx: click.Context, hex_args: Tuple[str, ...], file: Optional[str], fmt: str, model: Optional[str], as_json: bool
) -> None:
    """Decode packets from HEX arguments, --file, or stdin.

    Each packet shows its direction, ID, instruction, decoded parameters, the
    status error, CRC (ok, or bad with the expected value) and stuffing; bytes
    that are not a packet are listed as skipped, with the reason. A packet that
    failed its CRC shows no values. Item names come from --model, or from a
    ping reply seen earlier in the stream.

    Exit status: 0 when every byte formed a valid packet, 1 when a packet
    failed its CRC, was malformed or bytes were skipped, 2 when the input is
    not hex at all.

    \b
    Example:
      dxl frame decode FF FF FD 00 01 03 00 01 19 4E
    """
    from dxlcli.cli import render
    from dxlcli.ops.frames import decode_stream, entry_is_clean
    from dxlcli.ops.naming import stream_namer

    data = _read_input(hex_args, file, fmt)
    if not data:
        raise InputError("no bytes to decode")
    entries = decode_stream(data, stream_namer(model))
    if as_json:
        render.emit_json(entries)
    else:
        render.frame_entries(entries)
    if not all(entry_is_clean(e) for e in entries):
        ctx.exit(1)
