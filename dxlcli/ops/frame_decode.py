"""`dxl frame decode` as an operation: a capture (hex words, a file, stdin) opened, decoded into a writer, closed.

The decoding itself is capture.decode (entries), capture.filters and
capture.run (what is shown, what is counted); here the source is opened and
closed. ``protocol`` is that of `--protocol` (capture.protocols): 2, 1, or
"auto" (2.0 unless the capture holds a 1.0 packet, then both).
Imports capture, errors and ops; never click or rich.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Optional, Sequence, Union

from dxlcli.capture.decode import Chunks, Entry
from dxlcli.capture.filters import EntryFilter
from dxlcli.capture.naming import StreamNamer
from dxlcli.capture.pairing import CAPTURE_MAX_LENGTH, iter_records
from dxlcli.capture.run import DecodeRun
from dxlcli.errors import InputError
from dxlcli.ops.capture_io import argument_chunks, open_capture_file, relaxed_gc


@dataclass
class CaptureSource:
    """A capture ready to stream: its chunks, what it is (for --summary), the readers' notes, and the file to close."""

    chunks: Chunks
    description: str
    notes: Sequence[str] = ()
    handle: Any = None  # a file opened here (never stdin): closed by close()

    def close(self) -> None:
        if self.handle is not None:
            self.handle.close()


def open_source(hex_args: Sequence[str], path: Optional[str], input_format: str, sample_rate: Optional[float] = None,
                stdin: Any = None) -> CaptureSource:
    """The capture of `frame decode`: hex words when given, else the file at ``path``, else ``stdin`` (a text stream).

    Raises:
        InputError: a format that words cannot be in, nothing piped on a terminal,
            an unreadable file or one not in the forced format.
    """
    if hex_args:
        if input_format not in ("auto", "hex"):
            what = "--format bin reads a file or stdin, not arguments" if input_format == "bin" else (
                f"--format {input_format} reads a file or stdin; arguments are hex")
            raise InputError(what)
        return CaptureSource(argument_chunks(hex_args), "hex")
    if path is None and stdin.isatty():
        raise InputError("no frames given: pass hex as arguments, use --file PATH, or pipe them on stdin")
    capture, handle = open_capture_file(path, input_format, sample_rate, None if path else stdin.buffer)
    return CaptureSource(capture.chunks(), capture.description, capture.notes, handle if path else None)


def decode_source(
    source: CaptureSource,
    write: Callable[[Entry], None],
    namer: Optional[StreamNamer] = None,
    selected: Optional[EntryFilter] = None,
    units: bool = False,
    summary: bool = False,
    max_length: int = CAPTURE_MAX_LENGTH,
    protocol: Union[int, str] = 2,
    baud: Optional[int] = None,
    texts: Any = None,
) -> DecodeRun:
    """Decode ``source`` (closed after), each selected entry to ``write`` (none with ``summary``: counted only).

    ``protocol``: 2 (the 2.0 parser), 1 (the 1.0 parser) or "auto" (see capture.protocols).
    ``baud``: the capture's rate, when known: a request whose last byte the capture times on its own, with no
    duration, ends 10 bits after that byte's start (capture.pairing; the reply latency is counted from there).

    ``texts``: a writer with ``entry_text(entry)``, ``write_texts(texts)`` and ``mode`` (cli.render.EntryWriter).
    When nothing is filtered, the common exchanges are written from templates with no record made
    (capture.templated, capture.shapes), every other one as ``entry_text`` writes it: the same text, faster.

    The run returned holds the summary, whether every shown packet was clean,
    and whether --item could be looked up at all.

    Raises:
        InputError: the capture held no bytes, or is not in its format.
    """
    run = DecodeRun(namer, selected, units, summary, source.description, show=not summary)
    try:
        with relaxed_gc():
            byte_s = 10 / baud if baud else None
            if run.counting_only:
                run.count_chunks(source.chunks, max_length, protocol, byte_s)
            elif texts is not None and run.shows_all:
                run.write_chunks(source.chunks, texts, max_length, protocol, byte_s)
            else:
                for entry in run.entries(iter_records(source.chunks, max_length, protocol, byte_s)):
                    write(entry)
    finally:
        source.close()
    if not run.seen:
        raise InputError("no bytes to decode")
    return run
