"""``Rfc2217Port``: pyserial's RFC 2217 client with waits sized for a servo bus.

pyserial's client (``serial/rfc2217.py``, 3.4 and 3.5) renegotiates every
port setting (rate, data bits, parity, stop bits, flow control) whenever
``timeout`` is set, and the Bus sets it before every read; each answer is
looked for only every 50 ms, and ``reset_input_buffer`` (a PURGE, before
every request) waits the same. That made every DYNAMIXEL exchange take over
100 ms. Here a timeout is only a local setting (reads wait on the local
queue), the settings go to the server only when they change, and
acknowledgements are polled every millisecond, within the same bound
(``?timeout=S`` in the URL, 3 s by default). The quickest acknowledgement is
kept as ``round_trip_s``: the Bus's first estimate of the network's round
trip. The socket acknowledges at once (``QuickAckSocket``).

This subclass leans on pyserial's private attributes and methods (named
where used: ``_socket``, ``_thread``, ``_read_buffer``, ``_network_timeout``,
``_rfc2217_port_settings``, ``_rfc2217_options``, ``_telnet_read_loop``,
``_internal_raw_write``...): they are what pyserial offers no public hook
for. pyproject.toml bounds pyserial to the versions
tests/bus/test_rfc2217_peer.py was run against.

Imported only where an ``rfc2217://`` URL is opened (``ports.open_port``),
which keeps serial out of import time.
"""

from __future__ import annotations

import struct
import threading
import time
import warnings
from queue import Empty
from typing import Any, List, Optional, Tuple

from serial import rfc2217 as pyserial_rfc2217
from serial.serialutil import SerialBase, SerialException

from dxlcli.bus.tcp import quick_ack

POLL_S = 0.001  # how often to look for the server's acknowledgement (pyserial: 50 ms)

# DTR/RTS settings, which no DYNAMIXEL bus uses: never waited for (see Rfc2217Port.rfc2217_set_control)
MODEM_LINE_CONTROLS = frozenset({
    pyserial_rfc2217.SET_CONTROL_DTR_ON, pyserial_rfc2217.SET_CONTROL_DTR_OFF,
    pyserial_rfc2217.SET_CONTROL_RTS_ON, pyserial_rfc2217.SET_CONTROL_RTS_OFF,
})


def await_answers(port: "Rfc2217Port", items: List[Any], what: str, start: float) -> None:
    """Wait for the server to acknowledge ``items`` (pyserial ``TelnetSubnegotiation``), set at ``start``.

    ``start`` is taken before they were sent: the reader thread may take the
    answer while the sender still holds the GIL. The quickest wait is kept as
    ``port.round_trip_s``.

    Raises:
        SerialException: the server hung up, or did not answer within the URL's ``timeout``.
        ValueError: the server answered with another value (pyserial's ``active`` raises it).
    """
    deadline = time.monotonic() + port._network_timeout  # pyserial's: 3 s, or ?timeout=S in the URL
    while True:
        if all(item.active for item in items):
            taken = time.monotonic() - start
            if port.round_trip_s is None or taken < port.round_trip_s:
                port.round_trip_s = taken  # the quickest: TCP and polling only ever add to a round trip
            return
        if port._thread is None or not port._thread.is_alive():
            raise SerialException(f"the RFC 2217 server hung up before it acknowledged {what}")
        if time.monotonic() >= deadline:
            raise SerialException(f"the RFC 2217 server did not acknowledge {what} within {port._network_timeout:g} s")
        time.sleep(POLL_S)


class Rfc2217Port(pyserial_rfc2217.Serial):
    """RFC 2217 client: settings sent when they change, answers polled every millisecond."""

    _sent_settings: Optional[Tuple[int, int, str, float]] = None  # (rate, data bits, parity, stop bits) the server has
    _sent_flow: Optional[bytes] = None  # the flow control SET-CONTROL value the server has
    round_trip_s: Optional[float] = None  # the quickest acknowledgement from the server, seconds

    def _set_timeout(self, timeout: Optional[float]) -> None:
        if timeout is not None and timeout < 0:
            raise ValueError(f"Not a valid timeout: {timeout!r}")
        # SerialBase's setter calls _reconfigure_port (a full renegotiation); read() waits on
        # the local queue, so there is nothing to tell the server
        self._timeout = timeout

    timeout = property(SerialBase.timeout.fget, _set_timeout)

    def open(self) -> None:
        """pyserial's open, negotiating through the overrides below; a server's reason for refusing is reported.

        Raises:
            SerialException: refused (with what the server said), unreachable, or not answering.
        """
        self._sent_settings = self._sent_flow = self.round_trip_s = None
        try:
            with warnings.catch_warnings():  # pyserial calls Thread.setDaemon(), deprecated since Python 3.10
                warnings.simplefilter("ignore", DeprecationWarning)
                super().open()
        except (SerialException, OSError, ValueError) as error:
            said = self._text_received()
            if said:  # ser2net, its port taken: "Port already in use", then it hangs up
                busy = " (port busy)" if "in use" in said.lower() or "busy" in said.lower() else ""
                raise SerialException(f"the RFC 2217 server refused the connection{busy}: {said!r}") from error
            raise

    def read(self, size: int = 1) -> bytes:
        """pyserial's read, then whatever is already queued, up to ``size``, taken at once.

        pyserial's stops after one byte once its timeout has expired, and with
        timeout 0 always: a reply already in at the deadline (``Bus._final_events``,
        a process woken late) came back one byte, and was thrown away as truncated.
        """
        data = bytearray(super().read(size))
        queue = self._read_buffer  # pyserial's: the reader thread puts received bytes here, one a byte
        while len(data) < size and queue is not None:
            try:
                chunk = queue.get_nowait()
            except Empty:
                break
            if chunk is None:  # the reader thread's "connection lost": leave it for the next read
                queue.put(None)
                break
            data += chunk
        return bytes(data)

    def _text_received(self) -> str:
        """What the server sent as data before hanging up, as text (its reason, if any)."""
        chunks = bytearray()
        queue = self._read_buffer
        while queue is not None and queue.qsize():
            chunk = queue.get(False)
            if chunk is None:
                break
            chunks += chunk
        return chunks.decode("ascii", "replace").strip()[:200]

    def _internal_raw_write(self, data: bytes) -> None:
        """pyserial's send of telnet commands, its socket errors made SerialException (pyserial lets OSError out)."""
        try:
            super()._internal_raw_write(data)
        except OSError as error:
            if threading.current_thread() is self._thread:
                return  # answering the server as it hangs up: read what it said, then stop
            raise SerialException(f"connection failed (socket error): {error}") from error

    def _telnet_read_loop(self) -> None:
        """pyserial's reader thread, on a quick-ack socket, ending with "connection lost" instead of a traceback."""
        if self._socket is not None:  # this thread does every receive: wrap before the first
            self._socket = quick_ack(self._socket)
        try:
            super()._telnet_read_loop()
        except Exception:  # the server hung up while this thread answered it (EPIPE):
            if self._read_buffer is not None:  # read() then fails with "reader thread died"
                self._read_buffer.put(None)  # instead of a traceback from the thread

    def _reconfigure_port(self) -> None:
        """Send the settings that changed since the server last acknowledged them, and wait for the answers.

        Replaces pyserial's, which sends all of them every time and refuses any
        write timeout. A lost connection fails even when nothing changed.

        Raises:
            SerialException: not open, the connection is lost, or the server does not answer.
            ValueError: an impossible rate, a refused value, or both flow controls at once.
        """
        if self._socket is None:
            raise SerialException("Can only operate on open ports")
        if self._thread is None or not self._thread.is_alive():  # even for an unchanged rate:
            raise SerialException("the connection to the RFC 2217 server was lost")  # a lost port fails
        if not 0 < self._baudrate < 2 ** 32:
            raise ValueError(f"invalid baudrate: {self._baudrate!r}")
        wanted = (self._baudrate, self._bytesize, self._parity, self._stopbits)
        if wanted != self._sent_settings:
            settings = self._rfc2217_port_settings  # pyserial's TelnetSubnegotiation per setting, made by open()
            start = time.monotonic()
            settings["baudrate"].set(struct.pack("!I", self._baudrate))
            settings["datasize"].set(struct.pack("!B", self._bytesize))
            settings["parity"].set(struct.pack("!B", pyserial_rfc2217.RFC2217_PARITY_MAP[self._parity]))
            settings["stopsize"].set(struct.pack("!B", pyserial_rfc2217.RFC2217_STOPBIT_MAP[self._stopbits]))
            await_answers(self, list(settings.values()), f"{self._baudrate} bps {self._bytesize}{self._parity}{self._stopbits}", start)
            self._sent_settings = wanted
        if self._rtscts and self._xonxoff:
            raise ValueError("xonxoff and rtscts together are not supported")
        flow = (
            pyserial_rfc2217.SET_CONTROL_USE_HW_FLOW_CONTROL if self._rtscts
            else pyserial_rfc2217.SET_CONTROL_USE_SW_FLOW_CONTROL if self._xonxoff
            else pyserial_rfc2217.SET_CONTROL_USE_NO_FLOW_CONTROL
        )
        if flow != self._sent_flow:
            self.rfc2217_set_control(flow)
            self._sent_flow = flow

    def rfc2217_set_control(self, value: bytes) -> None:
        """Send a SET-CONTROL; wait for its answer unless it sets a modem line (or ``?ign_set_control``)."""
        item = self._rfc2217_options["control"]
        start = time.monotonic()
        item.set(value)
        if self._ignore_set_control_answer or value in MODEM_LINE_CONTROLS:
            # DYNAMIXEL uses no modem lines, and a server whose device has none (ser2net
            # 4.3 on a pty) never answers DTR/RTS: pyserial waited 3 s, then failed the open
            return
        await_answers(self, [item], "a control line setting", start)

    def rfc2217_send_purge(self, value: bytes) -> None:
        """Send a PURGE-DATA and wait for its answer, polled every millisecond (pyserial: 50 ms)."""
        item = self._rfc2217_options["purge"]
        start = time.monotonic()
        item.set(value)
        await_answers(self, [item], "a buffer purge", start)
