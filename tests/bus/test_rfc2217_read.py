"""Rfc2217Port.read: what the reader thread has queued is taken whole, whatever the timeout."""

from __future__ import annotations

import threading
from queue import Queue

import pytest

from dxlcli.bus.rfc2217 import Rfc2217Port

PING_REPLY = bytes.fromhex("FFFFFD0001070055 00FC033059 43".replace(" ", ""))


def _port_with(queued):
    """An Rfc2217Port that looks open, its reader thread's queue holding ``queued`` (one item a byte, as
    pyserial's thread puts them; None is its "connection lost"). No server: nothing is sent."""
    port = Rfc2217Port(None)
    port.is_open = True
    port._thread = threading.current_thread()  # alive, as a reader thread would be
    port._read_buffer = Queue()
    for item in queued:
        port._read_buffer.put(item)
    port._timeout = 0
    return port


@pytest.mark.parametrize("timeout", [0, 0.05])
def test_a_queued_reply_is_read_whole(timeout):
    port = _port_with([bytes([b]) for b in PING_REPLY])
    port._timeout = timeout  # 0: what the Bus leaves at its deadline; pyserial's read gave one byte
    assert port.read(len(PING_REPLY)) == PING_REPLY
    assert port.read(1) == b""


def test_no_more_than_asked_is_taken():
    port = _port_with([bytes([b]) for b in PING_REPLY])
    assert port.read(10) == PING_REPLY[:10]
    assert port.in_waiting == len(PING_REPLY) - 10


def test_a_lost_connection_is_left_for_the_next_read():
    port = _port_with([b"\xff", b"\xff", None])
    assert port.read(14) == b"\xff\xff"
    assert port._read_buffer.get_nowait() is None  # still there: the next read reports the loss
