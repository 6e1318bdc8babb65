"""Opening captures (files, stdin, words on the command line), saving them, and ``Sniffer``: a port only read."""

from __future__ import annotations

import contextlib
import gc
import time
from collections import deque
from typing import Any, Callable, Deque, Dict, Iterator, List, Optional, Sequence, Tuple

from dxlcli.capture import (
    MAX_BACKLOG,
    Capture,
    CaptureWriter,
    ListenOnly,
    PortLost,
    PortReader,
    Record,
    RecordStream,
    hex_argument_chunks,
    open_capture,
)
from dxlcli.errors import InputError
from dxlcli.capture.pairing import CAPTURE_MAX_LENGTH

Entry = Dict[str, Any]
from dxlcli.ops.frame_decode import Chunks

# ---------------------------------------------------------------- captures and live buses
def open_capture_file(path: Optional[str], fmt: str, sample_rate: Optional[float] = None, stdin: Any = None) -> Tuple[Capture, Any]:
    """Open a capture file (or stdin) for streaming: ``(capture, handle)``; close the handle after.

    Raises:
        InputError: the file cannot be read, or is not in the forced format.
    """
    if path is not None:
        try:
            handle = open(path, "rb")
        except OSError as error:
            raise InputError(f"cannot read {path}: {error.strerror}") from None
        what = path
    else:
        handle, what = stdin, "stdin"
    try:
        return open_capture(handle, fmt, what, sample_rate), handle
    except BaseException:
        if path is not None:
            handle.close()
        raise


def argument_chunks(words: Sequence[str]) -> Chunks:
    """Chunks from hex given as command-line words."""
    return list(hex_argument_chunks(list(words)))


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
                 max_length: int = CAPTURE_MAX_LENGTH, max_backlog: int = MAX_BACKLOG) -> None:
        self.port = port if isinstance(port, ListenOnly) else ListenOnly(port)
        self.save = save
        self.idle_s = idle_s
        self.clock = clock
        self.stream = RecordStream(max_length)
        self.started = clock()
        self.bytes_in = 0  # bytes read from the port (decoded, or counted in ``dropped``)
        self._ready: Deque[Record] = deque()  # decoded, not yet handed out (survives a Ctrl-C)
        self._last_flush = self.started
        self.reader = PortReader(self.port, clock, on_data=self._heard, max_backlog=max_backlog)
        self._reading = False
        self.lost: Optional[PortLost] = None  # set by finish() when the port had failed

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


@contextlib.contextmanager
def relaxed_gc() -> Iterator[None]:
    """Collect garbage less often while decoding a large capture.

    Decoding makes millions of short-lived, cycle-free objects; the default
    thresholds run a collection every 700 of them (about 15% of the time).
    """
    old = gc.get_threshold()
    gc.set_threshold(50000, 20, 100)
    try:
        yield
    finally:
        gc.set_threshold(*old)
