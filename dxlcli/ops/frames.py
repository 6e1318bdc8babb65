"""`dxl frame` and `dxl sniff` as a library: one import for the three modules behind them.

- ops.frame_build: ``build_packet``, ``encode_result`` (words to packets)
- ops.frame_decode: ``decode_chunks``, ``decode_records``, ``decode_stream``,
  ``record_entry``: captures to JSON-ready entries, paired and named
- ops.capture_io: ``open_capture_file``, ``save_capture``, ``Sniffer``...
Imports protocol, capture, bus (to open a port) and errors; never click or rich.
"""

from __future__ import annotations

from dxlcli.capture import iter_records
from dxlcli.ops.capture_io import PortLost, Sniffer, argument_chunks, open_capture_file, open_listen_port, relaxed_gc, save_capture
from dxlcli.ops.frame_build import AddressResolver, Entry, ItemNamer, ResolvedItem, build_packet, encode_result, parse_int, parse_servo_id
from dxlcli.ops.frame_decode import (
    Chunks, TrafficDecoder, decode_chunks, decode_records, decode_stream, entry_is_clean, iter_entries, record_entry,
)

__all__ = [
    "AddressResolver", "Chunks", "Entry", "ItemNamer", "PortLost", "ResolvedItem", "Sniffer", "TrafficDecoder", "argument_chunks", "build_packet",
    "decode_chunks", "decode_records", "decode_stream", "encode_result", "entry_is_clean", "iter_entries", "iter_records",
    "open_capture_file", "open_listen_port", "parse_int", "parse_servo_id", "record_entry", "relaxed_gc", "save_capture",
]
