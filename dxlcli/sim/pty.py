"""`dxl sim serve`: a SimBus behind a pseudo-terminal, for programs that open a tty.

Any program that talks to a U2D2 by device path (ROBOTIS' dynamixel-sdk,
a C++ tool, minicom) can open the pty's slave side. The server reads what
the client writes from the master side, feeds it to the same SimBus that
``sim://`` uses (``buses.get_bus(target)``), and writes the replies back.

The baud rate is the one the client set on its end of the terminal, read
from the slave side at each request: the TCGETS2 ioctl (struct termios2,
``c_ispeed``) sees the non-standard rates pyserial sets through
TCSETS2/BOTHER; when it fails, ``termios.tcgetattr`` and the B* constants.
Servos at another rate stay silent, as on a real bus.

With ``tap``, a second pty carries a copy of every byte on the line, both
directions in order (requests as they arrive, replies when they are due): a
listen-only port for `dxl sniff`, as a second adapter on a real bus. A tap
nobody reads loses bytes rather than stalling the bus.

One ``select()`` with a timeout waits for requests and for the next reply to
be due. A wake-up from ``select()`` comes tens of microseconds late on an
idle machine and milliseconds late on a loaded one, so it is asked to wake a
little before a reply is due and the rest is spun (``spin_s``: as long as
recent wake-ups have needed, at most ``SPIN_MAX_S``). A reply is built when
its request arrives, and its due time counts from that arrival (the moment
``select()`` returned), not from when the work was done. Everything a first
reply would pay for (the CRC's wide table, the parser, registry lookups
cached on first use) is paid in ``open()``, before the pty exists
(``warm_up``). Posix only.

A link belongs to the server holding its lock (``.NAME.lock`` next to it,
see locks.py), not to whoever made the symlink last: a second server is
refused a live server's link, and a server removes its link on exit only
if it still points to its own pty. A lock and not a PID file or a scan of
/proc: the kernel drops it when the server dies, so a killed server's link is
known stale at once, and a recycled PID or pts number cannot fake a live one.
Imports protocol, sim.world, sim.busfile, sim.locks and errors; never serial, click or rich.
"""

from __future__ import annotations

import array
import fcntl
import gc
import os
import select
import signal
import sys
import termios
import threading
import time
import tty
from collections import deque
from pathlib import Path
from typing import Callable, Deque, List, Optional, Tuple

from dxlcli.errors import InputError
from dxlcli.protocol import builders, crc, encode
from dxlcli.sim import locks
from dxlcli.protocol.rates import wire_time
from dxlcli.sim.world import Faults, SimBus

# Linux asm-generic: _IOR('T', 0x2A, struct termios2), sizeof(struct termios2) == 44
TCGETS2 = 0x802C542A
TERMIOS2_WORDS = 11  # c_iflag c_oflag c_cflag c_lflag | c_line c_cc[19] | c_ispeed c_ospeed (as ints)
ISPEED_WORD = 9
OSPEED_WORD = 10
IDLE_WAIT_S = 0.5  # select() timeout when nothing is due: wakes to notice a stop request
READ_CHUNK = 4096
# The last stretch before a reply is due is spun, not slept: select() wakes 50-150 us late on an
# idle machine (timer slack, scheduling, a VM's idle vCPU) and up to milliseconds under load. The
# spin covers most recent wake-ups (their 90th percentile, plus a margin) within these bounds:
# longer would buy the rare slow wake-up (a loaded machine's milliseconds) with a core's time at
# every reply.
SPIN_START_S = 0.0003
SPIN_MIN_S = 0.0001
SPIN_MAX_S = 0.0005
SPIN_MARGIN_S = 0.00005
WAKE_QUANTILE = 0.9
WAKE_HISTORY = 40  # wake-ups remembered
TIMER_SLACK_NS = 1000  # the kernel's default 50 us slack would be added to every wake-up

# termios B* constant -> bits per second, for the tcgetattr fallback
B_RATES = {
    getattr(termios, name): int(name[1:])
    for name in dir(termios)
    if name.startswith("B") and name[1:].isdigit() and int(name[1:]) > 0
}


def termios2_speed(fd: int) -> Optional[int]:
    """The input rate (bps) of the tty ``fd`` from TCGETS2, or None when the ioctl fails."""
    buf = array.array("I", [0] * (TERMIOS2_WORDS + 5))  # spare room: the kernel writes 44 bytes
    try:
        fcntl.ioctl(fd, TCGETS2, buf, True)
    except (OSError, ValueError):
        return None
    speed = buf[ISPEED_WORD] or buf[OSPEED_WORD]  # c_ispeed 0 means "same as output"
    return int(speed) or None


def tcgetattr_speed(fd: int) -> Optional[int]:
    """The input rate (bps) of ``fd`` from tcgetattr's B* constant, or None (BOTHER, or no tty)."""
    try:
        attrs = termios.tcgetattr(fd)
    except termios.error:
        return None
    return B_RATES.get(attrs[4]) or B_RATES.get(attrs[5])


def tty_speed(fd: int) -> Optional[int]:
    """The baud rate a client set on the terminal ``fd`` (TCGETS2, else tcgetattr)."""
    return termios2_speed(fd) or tcgetattr_speed(fd)


class PtyServer:
    """A SimBus served on a new pseudo-terminal.

    ``timing`` is "immediate" (replies written at once) or "wire" (each reply
    written when its last byte would arrive on a real bus: the request at 10
    bits a byte, then the offset ``SimBus.transact`` gives, then the reply's
    own bytes), the same model as the ``sim://`` port.
    """

    def __init__(
        self,
        bus: SimBus,
        *,
        timing: str = "immediate",
        stagger: str = "back-to-back",
        faults: Optional[Faults] = None,
        link: Optional[Path] = None,
        tap: Optional[Path] = None,
    ) -> None:
        if timing not in ("immediate", "wire"):
            raise InputError(f"timing {timing!r} is not one of immediate, wire")
        self.bus = bus
        self.timing = timing
        self.stagger = stagger
        self.faults = faults or Faults()
        self.link = Path(link) if link is not None else None
        self.tap_link = Path(tap) if tap is not None else None
        self.tap_master: Optional[int] = None
        self.tap_slave: Optional[int] = None
        self.tap_device: Optional[str] = None
        self.master: Optional[int] = None
        self.slave: Optional[int] = None
        self._wake_r: Optional[int] = None
        self._wake_w: Optional[int] = None
        self.device: Optional[str] = None
        self._pending: List[Tuple[float, bytes]] = []  # (when to write, bytes), sorted
        self._line_end = 0.0  # when the last request byte received so far is off the (modelled) wire
        self.spin_s = SPIN_START_S  # how long before a reply is due select() is asked to return
        self._wake_lags: Deque[float] = deque(maxlen=WAKE_HISTORY)
        self._stopping = False
        self._claims: List[locks.FileLock] = []  # the locks of our link names, held while serving

    # ------------------------------------------------------------ life cycle
    def open(self) -> str:
        """Create the pty (slave in raw mode) and the link; return the slave's path.

        Each link name is claimed first (locks.claim_link): one that a live
        server holds is refused; a stale one (dangling, or its server gone) is
        replaced. The bus file's lock then records this pty and link, so a
        ``sim://`` user refused the file is told where the server is.

        Raises:
            InputError: the link path is taken by something that is not a symlink.
            locks.LockHeld: a live server holds the link (a PortError naming its PID).
        """
        warm_up(self.bus, self.stagger)  # before the pty and its link exist: no client can be waiting yet
        for link, option in ((self.link, "--link"), (self.tap_link, "--tap")):
            if link is not None and link.exists() and not link.is_symlink():
                raise InputError(f"{option} {link} exists and is not a symlink; remove it or choose another name")
        try:
            claims = {}  # option -> the held lock of that link name, taken before any link is touched
            for link, option in ((self.link, "--link"), (self.tap_link, "--tap")):
                if link is not None:
                    claims[option] = locks.claim_link(link, option)
                    self._claims.append(claims[option])
            self.master, self.slave = os.openpty()
            self._wake_r, self._wake_w = os.pipe()  # stop() writes here, so select() returns at once
            tty.setraw(self.slave)  # no echo, no line editing, no CR/LF translation: bytes pass as sent
            self.device = os.ttyname(self.slave)
            bus_path = str(self.bus.path) if self.bus.path is not None else None
            if self.tap_link is not None:
                self.tap_master, self.tap_slave = os.openpty()
                tty.setraw(self.tap_slave)
                os.set_blocking(self.tap_master, False)
                self.tap_device = os.ttyname(self.tap_slave)
                claims["--tap"].write_record({"role": "serve", "device": self.tap_device, "bus": bus_path})
                _replace_link(self.tap_link, self.tap_device)
            if self.link is not None:
                claims["--link"].write_record({"role": "serve", "device": self.device, "bus": bus_path})
                _replace_link(self.link, self.device)
            if self.bus.path is not None:
                locks.note_server(self.bus.path, self.device, self.link)
        except BaseException:
            self.close()  # a refused link is left alone: it is not ours (device unset)
            raise
        return self.device

    def close(self) -> None:
        """Remove the links (if they are still ours), let go of their names, close the ptys."""
        for link, device in ((self.link, self.device), (self.tap_link, self.tap_device)):
            if link is not None and device is not None and link.is_symlink():
                try:
                    if os.readlink(link) == device:
                        link.unlink()
                except OSError:
                    pass
        while self._claims:  # after the links are gone, so the next server never finds ours
            self._claims.pop().release()
        for fd in (self.master, self.slave, self.tap_master, self.tap_slave, self._wake_r, self._wake_w):
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
        self.master = self.slave = self.tap_master = self.tap_slave = self._wake_r = self._wake_w = None

    def stop(self) -> None:
        """Ask ``serve`` to return (from a signal handler or another thread)."""
        self._stopping = True
        if self._wake_w is not None:
            try:
                os.write(self._wake_w, b"x")
            except OSError:
                pass

    def __enter__(self) -> "PtyServer":
        if self.master is None:
            self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------ serving
    def baud(self) -> Optional[int]:
        """The rate the client has set, read now (it may change between requests)."""
        assert self.slave is not None
        return tty_speed(self.slave)

    def serve(self, until: Optional[Callable[[], bool]] = None) -> None:
        """Answer requests until ``stop()``, ``until()`` is true, or an interrupt.

        KeyboardInterrupt is the caller's to catch; the pty stays open until ``close()``.
        """
        assert self.master is not None, "open() first"
        watched = [self.master, self._wake_r] + ([self.tap_master] if self.tap_master is not None else [])
        while not self._stopping and not (until and until()):
            wait, wake_at = IDLE_WAIT_S, None
            if self._pending:
                wake_at = self._pending[0][0] - self.spin_s
                wait = max(0.0, min(wait, wake_at - time.monotonic()))
            readable, _, _ = select.select(watched, [], [], wait)
            woke = time.monotonic()  # the request's arrival: before any work on it
            if self.master in readable:
                self._receive(woke)
            elif not readable and wake_at is not None and wait > 0:
                self._track_wake_lag(woke - wake_at)
            if self.tap_master is not None and self.tap_master in readable:
                self._drain_tap()
            if self._pending and self._pending[0][0] - woke <= self.spin_s + SPIN_MIN_S:
                _spin_until(self._pending[0][0])
            self._flush_due()

    def _track_wake_lag(self, lag: float) -> None:
        """Follow how late select() wakes: the spin covers all but the slowest 10 % of recent wake-ups."""
        self._wake_lags.append(lag)
        ordered = sorted(self._wake_lags)
        typical = ordered[min(len(ordered) - 1, int(len(ordered) * WAKE_QUANTILE))]
        self.spin_s = min(SPIN_MAX_S, max(SPIN_MIN_S, typical + SPIN_MARGIN_S))

    def _receive(self, arrived: float) -> None:
        """Read what arrived at ``arrived`` and queue the replies, each due by the wire model.

        Request bytes the client wrote faster than the wire would carry them are on the
        modelled wire one after the other, so a request that came in pieces ends
        ``T(its length)`` after its first piece, not after its last one.
        """
        assert self.master is not None
        try:
            data = os.read(self.master, READ_CHUNK)
        except OSError:  # EIO: no client has the slave open (we hold it, so rare)
            time.sleep(0.01)
            return
        if not data:
            return
        self._to_tap(data)
        baud = self.baud() or 0
        wire = self.timing == "wire" and baud > 0
        if wire:
            self._line_end = max(self._line_end, arrived) + wire_time(len(data), baud)
        replies = self.bus.transact(data, baud, self.faults, self.stagger)
        for offset, reply in replies:
            due = self._line_end + offset + wire_time(len(reply), baud) if wire else arrived
            self._pending.append((due, reply))
        self._pending.sort(key=lambda pair: pair[0])

    def _flush_due(self) -> None:
        """Write every reply now due, together in one ``os.write`` (a reply is never split)."""
        assert self.master is not None
        now = time.monotonic()
        count = 0
        while count < len(self._pending) and self._pending[count][0] <= now:
            count += 1
        if not count:
            return
        data = b"".join(reply for _, reply in self._pending[:count])
        del self._pending[:count]
        self._to_tap(data)
        view = memoryview(data)
        while view:
            try:
                written = os.write(self.master, view)
            except BlockingIOError:
                select.select([], [self.master], [], IDLE_WAIT_S)
                continue
            view = view[written:]

    def _to_tap(self, data: bytes) -> None:
        """Copy line bytes to the tap; what its reader has not taken yet is dropped, never waited for."""
        if self.tap_master is None:
            return
        try:
            os.write(self.tap_master, data)
        except (BlockingIOError, OSError):
            pass

    def _drain_tap(self) -> None:
        """A listener has nothing to say on the line: what it writes is read and dropped."""
        try:
            os.read(self.tap_master, READ_CHUNK)
        except OSError:
            pass


def _spin_until(when: float) -> None:
    """Busy-wait until ``time.monotonic()`` reaches ``when``; callers bound it to the spin's length."""
    while time.monotonic() < when:
        pass


def _less_timer_slack() -> None:
    """Ask the kernel for timers that expire on time (Linux adds 50 us of slack by default).

    Through /proc rather than prctl, which would need ctypes. The file is the
    process's, i.e. its main thread's: a server on another thread (tests) keeps
    the default. Where there is no such file (not Linux, an old kernel) nothing
    changes. ``run`` calls it before announcing: the first call costs up to 0.5 ms.
    """
    if threading.current_thread() is not threading.main_thread():
        return
    try:
        fd = os.open("/proc/self/timerslack_ns", os.O_WRONLY)
    except OSError:
        return
    try:
        os.write(fd, str(TIMER_SLACK_NS).encode())
    except OSError:
        pass
    finally:
        os.close(fd)


def warm_up(bus: SimBus, stagger: str = "back-to-back") -> None:
    """Pay now what a first reply would otherwise pay while its client waits.

    The CRC's 65,536-entry table (20-45 ms to build, first needed by a reply of
    16 bytes or more), the parser, status and Fast Read encoders, registry
    lookups cached on first use and the imports of the reply path (a reply to a
    write that changes EEPROM waits for the bus file's save: yaml's and
    tempfile's imports and the dumper are warmed too): each kind of
    read (ping, broadcast ping, read, sync, bulk and fast reads, a bad CRC; on
    Protocol 1.0 servos ping, read, bulk read and a bad checksum; a ping to each
    ping-only 1.0 device) is answered once by a twin of ``bus``: the same models,
    IDs, rates and values, with no bus file, so the servos, their file and the
    fault generator's draws are left as they were. The twin holds one servo of
    each model at each rate, per protocol.
    """
    crc.wide_table()
    import importlib

    import yaml

    importlib.import_module("tempfile")  # a save's imports: a first EEPROM write would pay them before its reply

    from dxlcli.protocol import protocol1
    from dxlcli.sim import busfile

    document = bus.to_document()
    yaml.safe_dump(document, sort_keys=False)  # the dumper's first use, as a save makes it
    kept: List[Tuple[int, dict]] = []  # (protocol, entry); to_document lists the servos in bus.servos' order
    for entry, servo in zip(document["servos"], bus.servos):  # one of each model at each rate, each ID once per protocol
        if all(protocol != servo.protocol or ((other["model"], other["baud"]) != (entry["model"], entry["baud"])
                                              and other["id"] != entry["id"]) for protocol, other in kept):
            kept.append((servo.protocol, entry))
    entries = [entry for _, entry in kept]
    try:
        servos, ram = busfile.build_servos(entries, "warm-up")
        twin = SimBus(servos, None, ram, busfile.build_protocol1(document.get("protocol1") or [], "warm-up"))
    except InputError:  # a servo the bus file format cannot describe: the tables above are still warm
        return
    servos2 = [servo for servo in twin.servos if servo.protocol == 2]
    for baud in sorted({servo.baud for servo in servos2}):
        ids = [servo.servo_id for servo in servos2 if servo.baud == baud]
        packets = [builders.ping(ids[0]), builders.ping(builders.BROADCAST_ID), builders.read(ids[0], 0, 4),
                   builders.sync_read(0, 4, ids), builders.fast_sync_read(0, 4, ids),
                   builders.bulk_read([(i, 0, 4) for i in ids]), builders.fast_bulk_read([(i, 0, 4) for i in ids])]
        for packet in packets:
            twin.transact(encode(packet), baud, Faults(), stagger)
        bad = bytearray(encode(builders.ping(ids[0])))
        bad[-1] ^= 0xFF  # the CRC Error reply
        twin.transact(bytes(bad), baud, Faults(), stagger)
    servos1 = [servo for servo in twin.servos if servo.protocol == 1]
    for baud in sorted({servo.baud for servo in servos1}):
        ids = [servo.servo_id for servo in servos1 if servo.baud == baud]
        packets = [protocol1.ping(ids[0]), protocol1.read(ids[0], 0, 4), protocol1.bulk_read([(i, 0, 4) for i in ids])]
        for packet in packets:
            twin.transact(protocol1.encode(packet), baud, Faults(), stagger)
        bad = bytearray(protocol1.encode(protocol1.ping(ids[0])))
        bad[-1] ^= 0xFF  # the Checksum Error reply
        twin.transact(bytes(bad), baud, Faults(), stagger)
    for device in twin.protocol1:
        twin.transact(protocol1.encode(protocol1.ping(device.servo_id)), device.baud, Faults(), stagger)


def _replace_link(link: Path, device: str) -> None:
    """Point ``link`` at ``device`` (temp name, then rename); the caller holds the link's lock,
    so what was there is stale: a link from a killed server, or one left dangling."""
    tmp = link.with_name(f".{link.name}.{os.getpid()}")
    if tmp.is_symlink():
        tmp.unlink()
    os.symlink(device, tmp)
    os.replace(tmp, link)


def run(server: PtyServer, announce: Callable[[str], None]) -> None:
    """Open ``server``, hand its device path to ``announce``, serve until Ctrl-C, SIGINT or SIGTERM.

    When ``announce`` is called the server is ready to answer at once: the reply
    path is warm (see ``warm_up``) and the first reply is as punctual as any other.

    Both signals are turned into KeyboardInterrupt so they leave through one
    path: the link is removed and the pty closed before returning. SIGINT is
    handled even when the parent left it ignored (a job started with ``&``
    from a script inherits it so), or ``kill -INT`` would do nothing.
    """

    def on_stop(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    stops = (signal.SIGTERM, signal.SIGINT) if sys.platform != "win32" else ()
    previous = {signum: signal.signal(signum, on_stop) for signum in stops}
    try:
        try:
            with server:  # open() warms the reply path (warm_up) before the pty exists
                # what was built so far lives as long as the server: out of the collector's sight, so
                # a full collection (4-5 ms over the registry's objects) cannot land between a
                # request and its reply
                gc.collect()
                gc.freeze()
                _less_timer_slack()  # the thread that serves: this one
                announce(server.device or "")
                server.serve()
        except KeyboardInterrupt:  # at any moment, even while announcing or closing: a clean stop
            server.close()
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
