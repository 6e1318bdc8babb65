"""Reading a live port on its own thread: nothing lost while the consumer is slow, failures handed over."""

from __future__ import annotations

import threading
import time

import pytest

from dxlcli.capture import PortLost, PortReader
from dxlcli.protocol import builders as b, encode


class LossyPort:
    """A serial port with a small receive buffer, like an OS driver's: bytes that
    arrive while it is full are lost. A producer thread feeds it at a steady rate."""

    def __init__(self, data: bytes, chunk: int, every_s: float, buffer_size: int) -> None:
        self.timeout = 0.02
        self.lost = 0
        self._buffer = bytearray()
        self._size = buffer_size
        self._cond = threading.Condition()
        self._producer = threading.Thread(target=self._produce, args=(data, chunk, every_s), daemon=True)
        self.finished = threading.Event()

    def start(self) -> None:
        self._producer.start()

    def _produce(self, data: bytes, chunk: int, every_s: float) -> None:
        for start in range(0, len(data), chunk):
            piece = data[start : start + chunk]
            with self._cond:
                room = self._size - len(self._buffer)
                self._buffer += piece[:room]
                self.lost += max(0, len(piece) - room)
                self._cond.notify()
            time.sleep(every_s)
        self.finished.set()

    @property
    def in_waiting(self) -> int:
        return len(self._buffer)

    def read(self, size: int = 1) -> bytes:
        with self._cond:
            if not self._buffer:
                self._cond.wait(self.timeout)
            out = bytes(self._buffer[:size])
            del self._buffer[:size]
            return out

    def close(self) -> None:
        pass


def test_a_slow_consumer_loses_no_byte():
    # 40 KB at 100 KB/s into a 10 KB buffer (100 ms of slack); the consumer stalls
    # 300 ms on the first chunk (as printing to a slow terminal does): reading only
    # between chunks would lose about 20 KB (test_without_the_thread_bytes_are_lost)
    data = bytes(range(256)) * 160
    port = LossyPort(data, chunk=500, every_s=0.005, buffer_size=10_000)
    reader = PortReader(port, poll_s=0.01).start()
    port.start()
    got = bytearray()
    for chunk, _ in reader.chunks(stop=port.finished.is_set):
        if chunk and not got:
            time.sleep(0.3)
        got += chunk
    reader.stop()
    for chunk, _ in reader.chunks(drain=True):
        got += chunk
    assert port.lost == 0
    assert bytes(got) == data


def test_without_the_thread_bytes_are_lost():
    """The same port and consumer read inline: the case the reading thread is for."""
    from dxlcli.capture import port_chunks

    data = bytes(range(256)) * 160
    port = LossyPort(data, chunk=500, every_s=0.005, buffer_size=10_000)
    port.start()
    got = bytearray()
    for chunk, _ in port_chunks(port, poll_s=0.01, stop=port.finished.is_set):
        if chunk and not got:
            time.sleep(0.3)
        got += chunk
    assert port.lost > 0


class FailingPort:
    timeout = 0.02

    def __init__(self, chunks):
        self._chunks = list(chunks)

    @property
    def in_waiting(self) -> int:
        return 0

    def read(self, size: int = 1) -> bytes:
        if not self._chunks:
            raise OSError("device reports readiness to read but returned no data")
        return self._chunks.pop(0)

    def close(self) -> None:
        pass


def test_a_port_failure_comes_after_the_bytes_read_before_it():
    ping = encode(b.ping(1))
    reader = PortReader(FailingPort([ping, ping]), poll_s=0.01).start()
    got = []
    with pytest.raises(PortLost, match="returned no data"):
        for chunk, _ in reader.chunks():
            got.append(chunk)
    assert b"".join(got) == ping + ping
    reader.stop()
    assert list(reader.chunks(drain=True)) == []  # raised once


def test_past_the_backlog_bytes_are_counted_not_queued_and_still_passed_on():
    seen = []
    reader = PortReader(FailingPort([b"a" * 60, b"b" * 60, b"c" * 30]), poll_s=0.01, on_data=lambda data, at: seen.append(data), max_backlog=100)
    reader.start()
    reader._thread.join(2)  # the port fails after three reads: the thread ends
    assert reader.dropped == 60 and reader.backlog == 90
    assert seen == [b"a" * 60, b"b" * 60, b"c" * 30]
    queued = []
    with pytest.raises(PortLost):
        for chunk, _ in reader.chunks(drain=True):
            queued.append(chunk)
    assert queued == [b"a" * 60, b"c" * 30]


def test_quiet_polls_are_reported_and_stop_ends_the_chunks():
    reader = PortReader(FailingPort([]), poll_s=0.01)  # never started: nothing comes
    deadline = time.monotonic() + 0.1
    chunks = list(reader.chunks(stop=lambda: time.monotonic() > deadline))
    assert chunks and all(chunk == b"" for chunk, _ in chunks)
