"""TCP tweaks for network ports (``socket://``, ``rfc2217://``): acknowledging at once.

Its own module so that both ``ports`` (socket://) and ``rfc2217`` use it
without importing each other. socket is imported lazily, as everywhere in bus.
"""

from __future__ import annotations

from typing import Any


class QuickAckSocket:
    """A TCP socket that acknowledges what it receives at once (Linux ``TCP_QUICKACK``).

    ser2net sends without TCP_NODELAY: a second small segment (the tail of a
    PURGE acknowledgement it writes in two pieces, a reply that came off the
    adapter in two reads) waits until the first is acknowledged, and a client
    that has nothing to send acknowledges only when its delayed-ACK timer
    fires, 40 ms on Linux: measured through ser2net on 127.0.0.1, 2 % of
    purges took 41-48 ms instead of 1 ms. Quick-ack mode lapses on its own,
    so it is set again after every receive. Everything else is the socket's
    own. Made only where the OS has TCP_QUICKACK (``quick_ack``).
    """

    def __init__(self, sock: Any) -> None:
        import socket

        self._sock = sock
        self._option = (socket.IPPROTO_TCP, socket.TCP_QUICKACK, 1)
        self._quick_ack()

    def _quick_ack(self) -> None:
        try:
            self._sock.setsockopt(*self._option)
        except OSError:  # closed meanwhile: the next receive reports it
            pass

    def recv(self, size: int, *flags: int) -> bytes:
        data = self._sock.recv(size, *flags)
        self._quick_ack()
        return data

    def __getattr__(self, name: str) -> Any:
        return getattr(self._sock, name)


def quick_ack(sock: Any) -> Any:
    """``sock`` wrapped in a QuickAckSocket where the OS has TCP_QUICKACK (Linux), else ``sock``."""
    import socket

    if not hasattr(socket, "TCP_QUICKACK") or isinstance(sock, QuickAckSocket):
        return sock
    return QuickAckSocket(sock)
