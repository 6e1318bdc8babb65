"""dxlcli's RFC 2217 port (dxlcli/bus/rfc2217.py) against a small fake RFC 2217 server.

``FakePeer`` is a socket server thread on 127.0.0.1: it agrees to every telnet
option pyserial asks for, records every COM-PORT-OPTION subnegotiation and
answers it as an access server would, except the DTR/RTS settings, which it
never answers (ser2net 4.3 on a pty does the same), and, when told, purges or
a rate. Data is un-escaped and a DYNAMIXEL ping of ID 1 gets a canned status
packet. Each test checks one thing the module changes in pyserial's client:
settings sent only when they change, a timeout that stays local, modem lines
not waited for, a queued reply read whole, the server's acknowledgement time
kept, a refusal reported with the server's reason, a lost link failing.
Every wait has a timeout; nothing here asserts how fast anything is.
"""

from __future__ import annotations

import socket
import struct
import threading
import time
from typing import Callable, List, Optional, Tuple

import pytest
from serial import SerialException
from serial import rfc2217 as telnet

from dxlcli.bus import Bus, adapter_latency_s, open_port
from dxlcli.bus.rfc2217 import Rfc2217Port
from dxlcli.bus.tcp import QuickAckSocket
from dxlcli.errors import PortError
from dxlcli.protocol import builders
from dxlcli.protocol.packets import encode

WAIT_S = 2.0  # the most any wait here takes before the test fails
PING_1 = encode(builders.ping(1))
PING_1_REPLY = encode(builders.ping_reply(1, 1020, 48))  # an XM430-W350, firmware 48

IAC, SB, SE = 0xFF, 0xFA, 0xF0
WILL, WONT, DO, DONT = 0xFB, 0xFC, 0xFD, 0xFE
COM_PORT_OPTION = 0x2C
SET_BAUDRATE, SET_DATASIZE, SET_PARITY, SET_STOPSIZE, SET_CONTROL, PURGE_DATA = 1, 2, 3, 4, 5, 12
SERVER_OFFSET = 100  # a server answers option N as N + 100 (RFC 2217)
MODEM_LINES = {8, 9, 11, 12}  # SET-CONTROL DTR on/off, RTS on/off: never answered here

Subnegotiation = Tuple[int, bytes]  # (COM-PORT-OPTION command, value)


def escaped(data: bytes) -> bytes:
    return data.replace(b"\xff", b"\xff\xff")


class FakePeer:
    """One connection's RFC 2217 server, on 127.0.0.1 (``port``); see the module docstring.

    ``refusal``: sent as data once the client has asked for its options, then the peer
    stops sending (ser2net's "Port already in use"). ``answer_purge=False``: purges are
    never acknowledged. ``baud_answer``: the rate every SET-BAUDRATE is answered with.
    """

    def __init__(self, *, refusal: bytes = b"", answer_purge: bool = True, baud_answer: Optional[int] = None) -> None:
        self.refusal = refusal
        self.answer_purge = answer_purge
        self.baud_answer = baud_answer
        self.subnegotiations: List[Subnegotiation] = []
        self.data = bytearray()
        self._changed = threading.Condition()
        self._listener = socket.create_server(("127.0.0.1", 0))
        self._listener.settimeout(WAIT_S)
        self.port = self._listener.getsockname()[1]
        self._connection: Optional[socket.socket] = None
        self._thread = threading.Thread(target=self._serve, name="fake RFC 2217 peer", daemon=True)
        self._thread.start()

    @property
    def url(self) -> str:
        return f"rfc2217://127.0.0.1:{self.port}"

    # ------------------------------------------------------------ the test's side
    def wait_for(self, condition: Callable[[], bool], what: str) -> None:
        with self._changed:
            if not self._changed.wait_for(condition, WAIT_S):
                raise AssertionError(f"the peer never saw {what}: {self.subnegotiations}")

    def take_subnegotiations(self) -> List[Subnegotiation]:
        """What the client has negotiated since the last call."""
        with self._changed:
            taken, self.subnegotiations = self.subnegotiations, []
        return taken

    def hang_up(self) -> None:
        connection = self._connection
        if connection is not None:
            connection.shutdown(socket.SHUT_RDWR)

    def close(self) -> None:
        self._listener.close()
        if self._connection is not None:
            try:
                self._connection.shutdown(socket.SHUT_RDWR)
            except OSError:  # already gone
                pass
        self._thread.join(WAIT_S)

    # ------------------------------------------------------------ the server thread
    def _serve(self) -> None:
        try:
            connection, _ = self._listener.accept()
        except OSError:  # closed, or no client came
            return
        self._connection = connection
        with connection:
            connection.settimeout(WAIT_S)
            try:
                self._talk(connection)
            except OSError:  # the client hung up while the peer answered it (a refused rate)
                pass

    def _talk(self, connection: socket.socket) -> None:
        """Telnet, byte by byte: IAC commands answered, IAC IAC un-doubled, data kept and answered."""
        state, command, suboption = "data", 0, bytearray()
        in_subnegotiation = False
        refused = False
        while True:
            try:
                received = connection.recv(1024)
            except OSError:  # hung up, timed out, or closed by the test
                return
            if not received:
                return
            if self.refusal and not refused:  # the client has spoken: tell it why, then say nothing more
                connection.sendall(self.refusal)
                connection.shutdown(socket.SHUT_WR)
                refused = True
            for byte in received:
                if state == "iac":
                    if byte == IAC:
                        (suboption if in_subnegotiation else self.data).append(IAC)
                        state = "data"
                        self._data_arrived(connection, in_subnegotiation)
                    elif byte == SB:
                        in_subnegotiation, suboption, state = True, bytearray(), "data"
                    elif byte == SE:
                        in_subnegotiation, state = False, "data"
                        self._subnegotiated(connection, bytes(suboption), refused)
                    elif byte in (WILL, WONT, DO, DONT):
                        command, state = byte, "option"
                    else:
                        state = "data"
                elif state == "option":
                    # agree to whatever is asked (BINARY, SGA, ECHO, COM-PORT-OPTION); a refusal needs no answer
                    if command in (WILL, DO) and not refused:
                        connection.sendall(bytes([IAC, DO if command == WILL else WILL, byte]))
                    state = "data"
                elif byte == IAC:
                    state = "iac"
                else:
                    (suboption if in_subnegotiation else self.data).append(byte)
                    self._data_arrived(connection, in_subnegotiation)

    def _subnegotiated(self, connection: socket.socket, suboption: bytes, refused: bool) -> None:
        if suboption[:1] != bytes([COM_PORT_OPTION]) or len(suboption) < 2:
            return
        option, value = suboption[1], suboption[2:]
        with self._changed:
            self.subnegotiations.append((option, value))
            self._changed.notify_all()
        if refused or (option == SET_CONTROL and value[:1] and value[0] in MODEM_LINES):
            return
        if option == PURGE_DATA and not self.answer_purge:
            return
        if option == SET_BAUDRATE and self.baud_answer is not None:
            value = struct.pack("!I", self.baud_answer)
        answer = bytes([COM_PORT_OPTION, option + SERVER_OFFSET]) + value
        connection.sendall(bytes([IAC, SB]) + escaped(answer) + bytes([IAC, SE]))

    def _data_arrived(self, connection: socket.socket, in_subnegotiation: bool) -> None:
        if in_subnegotiation:
            return
        with self._changed:
            self._changed.notify_all()
        if self.data.endswith(PING_1):
            connection.sendall(escaped(PING_1_REPLY))


@pytest.fixture
def peer():
    server = FakePeer()
    yield server
    server.close()


@pytest.fixture
def port(peer):
    opened = open_port(peer.url, 57600)
    yield opened
    opened.close()


def settings(baud: int) -> List[Subnegotiation]:
    """The subnegotiations of a rate change: the rate, 8 data bits, no parity, 1 stop bit."""
    return [(SET_BAUDRATE, struct.pack("!I", baud)), (SET_DATASIZE, b"\x08"), (SET_PARITY, b"\x01"), (SET_STOPSIZE, b"\x01")]


def purge(what: bytes) -> Subnegotiation:
    return (PURGE_DATA, what)


def barrier(port, peer) -> List[Subnegotiation]:
    """What the client negotiated before an input purge it now sends (TCP keeps the order)."""
    port.reset_input_buffer()  # returns once the peer has acknowledged it
    negotiated = peer.take_subnegotiations()
    assert negotiated[-1:] == [purge(telnet.PURGE_RECEIVE_BUFFER)], negotiated
    return negotiated[:-1]


def wait_until(condition: Callable[[], bool], what: str) -> None:
    deadline = time.monotonic() + WAIT_S
    while not condition():
        assert time.monotonic() < deadline, f"{what} did not happen within {WAIT_S} s"
        time.sleep(0.001)


def test_opening_negotiates_once_without_waiting_for_modem_lines(peer, port):
    """The peer never answers DTR/RTS: pyserial's client waited 3 s for each, then failed the open."""
    assert isinstance(port, Rfc2217Port) and port.is_open
    assert peer.take_subnegotiations() == settings(57600) + [
        (SET_CONTROL, telnet.SET_CONTROL_USE_NO_FLOW_CONTROL),
        (SET_CONTROL, telnet.SET_CONTROL_DTR_ON),  # unanswered
        (SET_CONTROL, telnet.SET_CONTROL_RTS_ON),  # unanswered
        purge(telnet.PURGE_RECEIVE_BUFFER),
        purge(telnet.PURGE_TRANSMIT_BUFFER),
    ]
    assert port.round_trip_s is not None and port.round_trip_s > 0  # the quickest acknowledgement, for the Bus
    if hasattr(socket, "TCP_QUICKACK"):
        assert isinstance(port._socket, QuickAckSocket)  # the reader thread's receives acknowledge at once


def test_a_ping_is_written_and_its_reply_read(peer, port):
    port.write(PING_1)
    peer.wait_for(lambda: peer.data.endswith(PING_1), "the ping")  # 0xFF doubled on the wire, undone by the peer
    reply = bytearray()
    deadline = time.monotonic() + WAIT_S
    while len(reply) < len(PING_1_REPLY) and time.monotonic() < deadline:
        reply += port.read(len(PING_1_REPLY) - len(reply))
    assert bytes(reply) == PING_1_REPLY


def test_a_queued_reply_is_read_whole_at_timeout_zero(peer, port):
    """pyserial's read returned one byte at timeout 0 (the Bus's read at its deadline)."""
    port.write(PING_1)
    wait_until(lambda: port.in_waiting >= len(PING_1_REPLY), "the reply's arrival")
    port.timeout = 0
    assert port.read(len(PING_1_REPLY)) == PING_1_REPLY


def test_a_bus_ping_sends_one_purge_and_nothing_else(peer, port):
    bus = Bus(port, peer.url, retries=0, latency_s=adapter_latency_s(peer.url, port))
    peer.take_subnegotiations()
    assert bus.ping(1).model_number == 1020
    assert peer.take_subnegotiations() == [purge(telnet.PURGE_RECEIVE_BUFFER)]  # no settings with the read timeouts
    assert bus.transactions == 1


def test_setting_a_timeout_tells_the_server_nothing(peer, port):
    peer.take_subnegotiations()
    for timeout in (0.05, 0, None, 0.2):
        port.timeout = timeout
    assert barrier(port, peer) == []
    with pytest.raises(ValueError, match="Not a valid timeout"):
        port.timeout = -1


def test_a_rate_change_sends_set_baudrate_once(peer, port):
    peer.take_subnegotiations()
    port.baudrate = 1000000
    assert peer.take_subnegotiations() == settings(1000000)  # acknowledged before the setter returned; flow unchanged
    port.baudrate = 1000000
    assert barrier(port, peer) == []  # unchanged: nothing sent
    port.baudrate = 57600
    assert barrier(port, peer) == settings(57600)


def test_a_lost_connection_fails_reads_and_settings(peer, port):
    peer.hang_up()
    with pytest.raises(SerialException, match="reader thread died"):
        deadline = time.monotonic() + WAIT_S
        while time.monotonic() < deadline:  # at most one empty read first: the thread's "connection lost"
            assert port.read(1) == b""
            time.sleep(0.001)
    port.timeout = 0.05  # a local setting: nothing to send, so nothing fails (pyserial's renegotiated)
    with pytest.raises(SerialException, match="connection to the RFC 2217 server was lost"):
        port.baudrate = 57600  # unchanged, yet a lost link must fail


def test_a_server_that_refuses_is_reported_busy_with_its_reason():
    peer = FakePeer(refusal=b"Port already in use\r\n")
    try:
        with pytest.raises(PortError) as refused:
            open_port(peer.url + "?timeout=0.5", 57600)
    finally:
        peer.close()
    assert str(refused.value) == (
        f"port {peer.url}?timeout=0.5 is busy: another program (or another dxl) has it open; close it and retry"
    )
    assert "Port already in use" in str(refused.value.__cause__)


def test_an_unanswered_purge_fails_within_the_urls_timeout():
    peer = FakePeer(answer_purge=False)
    url = peer.url + "?timeout=0.2"
    try:
        with pytest.raises(PortError) as unanswered:
            open_port(url, 57600)
    finally:
        peer.close()
    assert str(unanswered.value) == (
        f"cannot open {url} at 57600 bps: the RFC 2217 server did not acknowledge a buffer purge within 0.2 s"
    )


def test_a_rate_answered_with_another_is_refused():
    peer = FakePeer(baud_answer=9600)
    try:
        with pytest.raises(PortError) as rejected:
            open_port(peer.url, 57600)
    finally:
        peer.close()
    assert str(rejected.value) == f"cannot open {peer.url} at 57600 bps: remote rejected value for option 'baudrate'"
