"""A live bus, listened to: bytes from a serial port as they arrive, each read timed.

The port is wrapped in ``ListenOnly``, which has no way to write: a sniffer
that put one byte on a half-duplex bus would collide with the traffic it is
there to watch. Any pyserial port object works (a second USB adapter on the
bus, ``socket://``, ``loop://`` in tests). Imports only the stdlib.
"""

from __future__ import annotations

import time
from typing import Any, Callable, Iterator, Optional, Tuple

POLL_S = 0.02  # how long one read waits for bytes; silence is reported this often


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
