"""Captured byte streams -> bytes (and times): one module per format, ``detect`` picks one.

    binary.py     raw bytes from a second adapter
    hextext.py    hex text in any usual shape
    hexdump.py    xxd, hexdump -C, hexdump/od -x, od -t x1
    logic_csv.py  logic-analyser exports (Saleae Logic 1/2, PulseView, sigrok-cli) and dxl sniff --save
    live.py       a serial port being listened to (never written)
    protocols.py  --protocol 1|2|auto: the parser (2.0, 1.0, or 2.0 until a 1.0 packet, then both)
    pairing.py    parser events -> records: replies tied to requests, latency, retries
    detect.py     open_capture(): which of the above

and what a capture says, from its records:

    decode.py     records -> JSON-ready entries (fields, summary line, pairing)
    naming.py     StreamNamer: item names per ID from the control tables
    filters.py    EntryFilter: --id, --instruction, --item, --errors-only
    summary.py    CaptureSummary: the --summary counters
    counting.py   CountingStream: --summary's common exchanges counted with no record made
    count_loop.py PyCounter: the same counting inside the parser's loop, no event made (C's twin)
    shapes.py     ShapeRenderer: repeated packet shapes written from templates (text and JSON)
    templated.py  TemplatedStream: every packet written, the common exchanges from templates with no record made
    run.py        DecodeRun: records in, selected entries out, counted

Imports protocol and errors, and (naming.py only) the registry; never bus,
click or rich. This package's own import loads neither the registry nor the
analysis modules: import them by name.
"""

from dxlcli.capture.detect import INPUT_FORMATS, Capture, hex_argument_chunks, open_capture
from dxlcli.capture.hextext import parse_hex, parse_hex_token
from dxlcli.capture.live import MAX_BACKLOG, ListenOnly, PortLost, PortReader, port_chunks
from dxlcli.capture.logic_csv import CaptureWriter
from dxlcli.capture.pairing import Record, RecordStream, TimeIndex, iter_records

__all__ = [
    "INPUT_FORMATS",
    "MAX_BACKLOG",
    "Capture",
    "CaptureWriter",
    "ListenOnly",
    "PortLost",
    "PortReader",
    "Record",
    "RecordStream",
    "TimeIndex",
    "hex_argument_chunks",
    "iter_records",
    "open_capture",
    "parse_hex",
    "parse_hex_token",
    "port_chunks",
]
