"""`dxl sniff` as an operation: listen to a live bus (never transmit) and decode its traffic as it arrives.

``Sniffer`` reads the port on a thread of its own and pairs what it hears;
``listen`` runs one sniff: it opens the port (and the --save file), hands
each selected entry to ``write`` as it comes, and returns what the command
reports when it stops (Ctrl-C, --duration, or a port failure). Imports
capture, bus (to open a port) and errors; never click or rich.
"""

from __future__ import annotations

import datetime
import time
from collections import deque
from dataclasses import dataclass
from typing import Any, Callable, Deque, Dict, Iterator, List, Optional, Tuple

from dxlcli.capture import MAX_BACKLOG, CaptureWriter, ListenOnly, PortLost, PortReader, Record, RecordStream
from dxlcli.capture.decode import Entry
from dxlcli.capture.filters import EntryFilter
from dxlcli.capture.naming import StreamNamer
from dxlcli.capture.pairing import CAPTURE_MAX_LENGTH
from dxlcli.capture.run import DecodeRun


def save_capture(path: str, comment: str) -> CaptureWriter:
    """A new ``time,data`` capture file for ``Sniffer(save=...)``.

    Raises:
        InputError: the file exists (never overwritten) or cannot be created.
    """
    return CaptureWriter(path, comment)


def open_listen_port(url: str, baud: int) -> Any:
    """A port on ``url`` at ``baud``, wrapped so it can only be read.

    What the port buffered before now is dropped: listening starts at the open.

    Raises:
        PortError: the port cannot be opened.
    """
    from dxlcli.bus import open_port

    port = open_port(url, baud)
    try:
        port.reset_input_buffer()
    except Exception:  # a port that cannot flush (some URL handlers) is read as it is
        pass
    return ListenOnly(port)


class Sniffer:
    """Records from a live bus as they arrive; ``finish()`` after a stop or Ctrl-C gives the rest.

    The port is only ever read, on a thread of its own (``PortReader``), so no
    byte is lost while decoding or printing lags behind a busy bus; ``save`` (a
    CaptureWriter) gets every chunk there, with its time in seconds since the
    start. After ``idle_s`` of silence the open exchange is closed, so an
    unanswered instruction is reported without waiting for the next one.

    Raises (from ``records``): PortLost when the port fails mid-listen; the
    records decoded until then have been handed out, ``finish()`` gives the rest
    (and sets ``lost`` if the failure came only while it drained).
    """

    def __init__(self, port: Any, save: Any = None, idle_s: float = 0.25, clock: Callable[[], float] = time.monotonic,
                 max_length: int = CAPTURE_MAX_LENGTH, max_backlog: int = MAX_BACKLOG, protocol: Any = 2,
                 on_quiet: Optional[Callable[[], None]] = None) -> None:
        self.port = port if isinstance(port, ListenOnly) else ListenOnly(port)
        self.save = save
        self.idle_s = idle_s
        self.clock = clock
        self.stream = RecordStream(max_length, protocol=protocol)  # protocol: 2, 1 or "auto" (capture.protocols)
        self.started = clock()
        self.bytes_in = 0  # bytes read from the port (decoded, or counted in ``dropped``)
        self._ready: Deque[Record] = deque()  # decoded, not yet handed out (survives a Ctrl-C)
        self._last_flush = self.started
        self.reader = PortReader(self.port, clock, on_data=self._heard, max_backlog=max_backlog)
        self._reading = False
        self.lost: Optional[PortLost] = None  # set by finish() when the port had failed
        self.on_quiet = on_quiet  # called after each quiet poll once every record is handed out (a compact view prints then)

    @property
    def dropped(self) -> int:
        """Bytes heard (and saved) but not decoded: the decoding fell ``max_backlog`` behind."""
        return self.reader.dropped

    def elapsed(self) -> float:
        return self.clock() - self.started

    def _heard(self, data: bytes, now: float) -> None:
        # on the reading thread: count and save every byte, however far behind decoding is
        self.bytes_in += len(data)
        if self.save is not None:
            self.save.write(round(now - self.started, 6), data)
            if now - self._last_flush > 0.5:
                self.save.flush()
                self._last_flush = now

    def records(self, stop: Optional[Callable[[], bool]] = None) -> Iterator[Record]:
        """Records as they complete, until ``stop()`` is true (or the caller stops iterating)."""
        if not self._reading:
            self._reading = True
            self.reader.start()
        yield from self._decode(self.reader.chunks(stop=stop))

    def _decode(self, chunks: Iterator[Tuple[bytes, float]]) -> Iterator[Record]:
        ready = self._ready
        last_data = self.clock()
        for data, now in chunks:
            if data:
                ready.extend(self.stream.feed(data, [(0, round(now - self.started, 6))]))
                last_data = now
            elif now - last_data >= self.idle_s:
                ready.extend(self.stream.expire())
                last_data = now
            while ready:
                yield ready.popleft()
            if not data and self.on_quiet is not None:
                self.on_quiet()

    def finish(self) -> List[Record]:
        """Stop listening; what was read but not yet handed out, decoded. Never raises
        PortLost: a port failure not yet raised by ``records`` is left in ``lost``."""
        self.reader.stop()
        rest = list(self._ready)
        self._ready.clear()
        try:
            for record in self._decode(self.reader.chunks(drain=True)):
                rest.append(record)
        except PortLost as error:
            self.lost = error
        rest += self.stream.close()
        if self.save is not None:
            self.save.flush()
        return rest


@dataclass
class SniffReport:
    """What a finished sniff has to say: the --summary document (or None), and how the listening went."""

    summary: Optional[Dict[str, Any]]
    bytes_in: int  # bytes heard (and saved)
    elapsed_s: float
    dropped: int  # bytes heard but not decoded: decoding fell behind
    lost: Optional[PortLost]  # the port failed while listening


def listen(
    url: str,
    baud: int,
    write: Callable[[Entry], None],
    namer: Optional[StreamNamer] = None,
    selected: Optional[EntryFilter] = None,
    units: bool = False,
    summary: bool = False,
    save_path: Optional[str] = None,
    max_length: int = CAPTURE_MAX_LENGTH,
    duration: Optional[float] = None,
    on_listening: Optional[Callable[[], None]] = None,
    protocol: Any = 2,
    on_quiet: Optional[Callable[[], None]] = None,
    texts: Any = None,
) -> SniffReport:
    """Listen to ``url`` at ``baud`` until Ctrl-C, ``duration`` seconds, or a port failure; each selected entry to ``write``.

    ``on_listening()`` is called once the port (and the --save file) is open,
    just before listening starts. A port failure is not raised: what was
    heard is decoded and handed on, and the report's ``lost`` says why it ended.
    ``protocol``: 2, 1 or "auto" (2.0 until a 1.0 packet is heard in the first
    64 KiB, then both; see capture.protocols). ``on_quiet()`` is called when a
    poll of the port found nothing and every entry so far has been written.
    ``texts``: a writer with ``entry_text``, ``write_texts`` and ``mode`` (cli.render.EntryWriter); when
    nothing is filtered or counted, each record goes to it as it comes, the repeated shapes written from
    templates (capture.shapes): the text ``write`` would get, at less cost per packet.

    Latency: a live read is timed when it returns, after its bytes arrived,
    so no byte time is added: a reply's latency is the time between the read
    that held the request's end and the one that held the reply's start.

    Raises:
        PortError: the port cannot be opened.
        InputError: the --save file exists or cannot be created.
    """
    port = open_listen_port(url, baud)
    save = sniffer = None
    try:
        if save_path:
            started = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat()
            save = save_capture(save_path, f"dxl sniff {url} at {baud} bps, started {started}; time: seconds since the start")
        sniffer = Sniffer(port, save, max_length=max_length, protocol=protocol, on_quiet=on_quiet)
        run = DecodeRun(namer, selected, units, summary, f"live, {url} at {baud} bps")
        deadline = None if duration is None else time.monotonic() + duration
        lost: Optional[PortLost] = None
        try:
            if on_listening is not None:  # inside: a Ctrl-C as "listening" appears is a stop like any other
                on_listening()
            records = sniffer.records((lambda: time.monotonic() >= deadline) if deadline else None)
            if texts is not None and run.shows_all:
                run.write_batches(([record] for record in records), texts)
            else:
                for entry in run.entries(records):
                    write(entry)
        except KeyboardInterrupt:
            pass
        except PortLost as error:
            lost = error
        if texts is not None and run.shows_all:
            run.write_batches([list(sniffer.finish())], texts)
        else:
            for entry in run.entries(sniffer.finish()):
                write(entry)
        return SniffReport(run.summary(), sniffer.bytes_in, sniffer.elapsed(), sniffer.dropped, lost or sniffer.lost)
    finally:
        if sniffer is not None:
            sniffer.reader.stop()  # before the port closes under it
        if save is not None:
            save.close()
        port.close()
