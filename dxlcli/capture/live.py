"""A live bus, listened to: bytes from a serial port as they arrive, each read timed.

The port is wrapped in ``ListenOnly``, which has no way to write: a sniffer
that put one byte on a half-duplex bus would collide with the traffic it is
there to watch. Any pyserial port object works (a second USB adapter on the
bus, ``socket://``, ``loop://`` in tests).

``PortReader`` reads on a thread of its own, so that bytes leave the
operating system's buffer (a few KB: milliseconds of a fast bus) as fast as
they arrive, however long decoding and printing take; a reader that only
read between printing packets would lose bytes on a busy bus. Imports only
the stdlib.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from typing import Any, Callable, Deque, Iterator, Optional, Tuple

POLL_S = 0.02  # how long one read waits for bytes; silence is reported this often
MAX_BACKLOG = 64 << 20  # bytes read but not yet decoded, at most (64 s of a saturated 10.5 Mbps bus)
STOP_WAIT_S = 2.0  # how long stop() waits for the reading thread (one read lasts POLL_S)


class ListenOnly:
    """Read access to a port, and nothing else."""

    def __init__(self, port: Any) -> None:
        self._port = port

    def read(self, size: int = 1) -> bytes:
        return self._port.read(size)

    @property
    def in_waiting(self) -> int:
        return self._port.in_waiting

    @property
    def timeout(self) -> Optional[float]:
        return self._port.timeout

    @timeout.setter
    def timeout(self, value: Optional[float]) -> None:
        self._port.timeout = value

    def close(self) -> None:
        self._port.close()

    def write(self, data: bytes) -> int:
        raise RuntimeError("a sniffer never transmits")


def port_chunks(
    port: Any,
    clock: Callable[[], float] = time.monotonic,
    poll_s: float = POLL_S,
    stop: Optional[Callable[[], bool]] = None,
) -> Iterator[Tuple[bytes, float]]:
    """``(bytes, time)`` as bytes arrive, ``(b"", time)`` after each quiet poll; until ``stop()``.

    ``time`` is ``clock()`` when the read returned: the bytes arrived at or before it.
    """
    listener = port if isinstance(port, ListenOnly) else ListenOnly(port)
    listener.timeout = poll_s
    while stop is None or not stop():
        waiting = listener.in_waiting
        data = listener.read(waiting or 1)  # waits up to poll_s for the first byte
        yield bytes(data), clock()


class PortLost(Exception):
    """The port failed while being read (unplugged, or taken by another program)."""


class PortReader:
    """Reads ``port`` on its own thread; ``chunks()`` hands out what it read, in order.

    ``on_data(data, time)`` is called on the reading thread for every read (the
    sniffer saves there, so a capture file never misses bytes because decoding
    was slow). Past ``max_backlog`` bytes waiting to be handed out, new bytes are
    still passed to ``on_data`` but not queued: ``dropped`` counts them.
    """

    def __init__(
        self,
        port: Any,
        clock: Callable[[], float] = time.monotonic,
        poll_s: float = POLL_S,
        on_data: Optional[Callable[[bytes, float], None]] = None,
        max_backlog: int = MAX_BACKLOG,
    ) -> None:
        self.port = port if isinstance(port, ListenOnly) else ListenOnly(port)
        self.clock = clock
        self.poll_s = poll_s
        self.on_data = on_data
        self.max_backlog = max_backlog
        self.dropped = 0
        self._queue: Deque[Tuple[bytes, float]] = deque()
        self._queued = 0
        self._error: Optional[BaseException] = None
        self._done = False
        self._ready = threading.Condition()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._read_all, name="dxl-port-reader", daemon=True)

    def start(self) -> "PortReader":
        self._thread.start()
        return self

    def stop(self) -> None:
        """Stop reading (waits for the current read, at most ``STOP_WAIT_S``)."""
        self._stop.set()
        if self._thread.is_alive() and self._thread is not threading.current_thread():
            self._thread.join(STOP_WAIT_S)

    @property
    def backlog(self) -> int:
        """Bytes read and not yet handed out."""
        return self._queued

    def _read_all(self) -> None:
        ready = self._ready
        try:
            for data, now in port_chunks(self.port, self.clock, self.poll_s, stop=self._stop.is_set):
                if not data:
                    continue
                if self.on_data is not None:
                    self.on_data(data, now)
                with ready:
                    if self._queued + len(data) > self.max_backlog:
                        self.dropped += len(data)
                    else:
                        self._queue.append((data, now))
                        self._queued += len(data)
                    ready.notify()
        except Exception as error:  # handed to the consumer, which raises it as PortLost
            with ready:
                self._error = error
        finally:
            with ready:
                self._done = True
                ready.notify()

    def chunks(self, stop: Optional[Callable[[], bool]] = None, drain: bool = False) -> Iterator[Tuple[bytes, float]]:
        """``(bytes, time)`` as read, ``(b"", now)`` after each quiet ``poll_s``; until ``stop()``.

        With ``drain`` (after ``stop()``), only what is still queued, then the end.
        Raises PortLost, after the bytes read before the failure, if the port failed.
        """
        ready = self._ready
        while drain or stop is None or not stop():
            with ready:
                if not self._queue and not self._done and not drain:
                    ready.wait(self.poll_s)
                if self._queue:
                    data, at = self._queue.popleft()
                    self._queued -= len(data)
                elif self._error is not None:
                    error, self._error = self._error, None
                    raise PortLost(str(error) or type(error).__name__) from error
                elif self._done or drain:
                    return
                else:
                    data, at = b"", self.clock()
            yield data, at
