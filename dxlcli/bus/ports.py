"""Opening ports: any pyserial port or URL, with errors that say what to do.

Every port, real or simulated, is opened by ``serial_for_url``, so
``/dev/ttyUSB0``, ``COM3``, ``socket://``, ``rfc2217://`` and ``sim://`` take
one code path. The sim handler is registered here, once. serial is imported
lazily. Never imports registry (the bus works on raw addresses).
"""

from __future__ import annotations

import errno
import os
import sys
from dataclasses import dataclass
from typing import Any, Dict, List, Optional

from dxlcli.bus.tcp import quick_ack
from dxlcli.errors import InputError, PortError

FTDI_DEFAULT_LATENCY_MS = 16
U2D2_VID_PID = (0x0403, 0x6014)
LIKELY_ADAPTERS = {
    (0x0403, 0x6014): "U2D2 (FTDI FT232H)",
    (0x0403, 0x6001): "FTDI FT232R",
    (0x0403, 0x6015): "FTDI FT-X",
    (0x16D0, 0x06A7): "OpenCR / OpenCM",
    (0x0483, 0x5740): "STM32 virtual COM (OpenCR/OpenRB)",
    (0x2F5D, 0x2202): "ROBOTIS OpenRB-150",
}


NETWORK_SCHEMES = ("socket://", "rfc2217://")
NETWORK_ALLOWANCE_S = 0.030  # a network link's latency until its round trip is learnt, and the least it is given


def is_network_url(url: str) -> bool:
    """Whether ``url`` reaches the bus over TCP (its round trip is learnt, see ``RoundTrip``)."""
    return url.lower().startswith(NETWORK_SCHEMES)


def _register_sim() -> None:
    from dxlcli.sim import register

    register()


def open_port(url: str, baud: int, *, exclusive: bool = True) -> Any:
    """Open ``url`` at ``baud`` bps, non-blocking reads (the Bus sets timeouts).

    A device path is opened exclusively on posix: pyserial's
    ``flock(LOCK_EX | LOCK_NB)``, which holds on a pty as on a USB adapter,
    so a second dxl is refused ("busy"), never interleaved. (Not TIOCEXCL:
    it outlives our close while another opener, such as ``dxl sim serve``,
    keeps the tty open, and would then lock out the next dxl.)
    ``rfc2217://`` gets ``Rfc2217Port`` (dxlcli/bus/rfc2217.py); a ``socket://``
    port sends without Nagle's delay and acknowledges at once (``quick_ack``).

    Raises:
        PortError: missing, busy, not permitted, or the rate is refused; with what to do.
    """
    import serial

    _register_sim()
    kwargs: Dict[str, Any] = {"baudrate": baud, "timeout": 0, "write_timeout": 1.0}
    local = "://" not in url and os.name == "posix"
    if exclusive and local:
        kwargs["exclusive"] = True  # a second dxl on the same adapter is refused, never interleaved
    try:
        if url.lower().startswith("rfc2217://"):
            from dxlcli.bus.rfc2217 import Rfc2217Port  # imported here: it imports serial

            kwargs["write_timeout"] = None  # pyserial's RFC 2217 client refuses any write timeout
            port = Rfc2217Port(None, **kwargs)
            port.port = url
            port.open()
            return port
        port = serial.serial_for_url(url, **kwargs)
        if url.lower().startswith("socket://") and getattr(port, "_socket", None) is not None:
            import socket

            port._socket.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)  # a request must not wait for an ACK
            port._socket = quick_ack(port._socket)
        return port
    except serial.SerialException as error:
        raise port_error(url, baud, error) from error
    except ValueError as error:
        raise PortError(f"cannot open {url} at {baud} bps: {error}") from error
    except OSError as error:
        raise port_error(url, baud, error) from error
    except NotImplementedError as error:  # a URL handler lacking a setting we ask for
        raise PortError(f"cannot open {url} at {baud} bps: {error}") from error


def port_error(url: str, baud: int, error: BaseException) -> PortError:
    """A PortError naming the cause and the way out."""
    text = str(error)
    code = getattr(error, "errno", None)
    inner = error.args[0] if error.args and isinstance(error.args[0], int) else None
    code = code or inner
    if "protocol" in text and "not known" in text:
        return PortError(f"cannot open {url}: unknown URL scheme; use a device path, socket://, rfc2217:// or sim://")
    if code == errno.ENOENT or "No such file" in text or "could not open port" in text and "FileNotFound" in text:
        return PortError(f"port {url} does not exist; run 'dxl ports' to list adapters, or try --port sim://")
    if code == errno.EACCES or "Permission denied" in text:
        hint = " (on Linux: sudo usermod -aG dialout $USER, then log in again)" if sys.platform.startswith("linux") else ""
        return PortError(f"permission denied opening {url}{hint}")
    if code in (errno.EBUSY, errno.EAGAIN) or "exclusively lock" in text or "busy" in text.lower():
        return PortError(f"port {url} is busy: another program (or another dxl) has it open; close it and retry")
    if "baud" in text.lower() or code == errno.EINVAL:
        return PortError(f"{url} refused {baud} bps: {text}; try a standard rate such as 57600 or 1000000")
    return PortError(f"cannot open {url} at {baud} bps: {text}")


SYSFS_ROOT_ENV = "DXL_SYSFS_ROOT"  # for tests: a fake sysfs tree instead of /sys
FAKE_PORTS_ENV = "DXL_FAKE_PORTS"  # for tests: a JSON file listing the ports instead of this machine's


def sysfs_root() -> str:
    """Where sysfs is: DXL_SYSFS_ROOT (for testing), else /sys."""
    return os.environ.get(SYSFS_ROOT_ENV) or "/sys"


def usb_serial_dir(tty: str, root: Optional[str] = None) -> str:
    """The sysfs folder of a USB-serial tty (``ttyUSB0``), whether or not it exists."""
    return os.path.join(root if root is not None else sysfs_root(), "bus", "usb-serial", "devices", tty)


def latency_timer_file(url: str, root: Optional[str] = None) -> Optional[str]:
    """The sysfs file of a Linux tty's latency timer, whether or not it exists; None for what is not /dev/..."""
    if not url.startswith("/dev/"):
        return None
    tty = os.path.basename(os.path.realpath(url))  # a link (/dev/serial/by-id/...) names its tty
    return os.path.join(usb_serial_dir(tty, root), "latency_timer")


def read_latency_ms(path: str) -> Optional[int]:
    """The value in a latency_timer file (ms), or None when it cannot be read."""
    try:
        with open(path, encoding="ascii") as handle:
            return int(handle.read().strip())
    except (OSError, ValueError):
        return None


def latency_timer_ms(url: str, root: Optional[str] = None) -> Optional[int]:
    """The USB-serial latency timer of a Linux tty (ms), or None when it has none."""
    path = latency_timer_file(url, root)
    return None if path is None else read_latency_ms(path)


def adapter_latency_s(url: str, port: Any = None) -> float:
    """How long the adapter may sit on received bytes before the host sees them.

    A simulated port says so itself; a Linux USB adapter is asked through
    sysfs; other USB serial ports are assumed to be FTDI at the 16 ms default;
    pseudo-terminals add nothing; network ports get a round trip allowance,
    the floor of the round trip the Bus learns (``client.RoundTrip``).
    """
    declared = getattr(port, "latency_s", None)
    if isinstance(declared, (int, float)):
        return float(declared)
    measured = latency_timer_ms(url)
    if measured is not None:
        return measured / 1000.0
    if is_network_url(url):
        return NETWORK_ALLOWANCE_S  # the floor of the round trip learnt (client.RoundTrip)
    device = os.path.realpath(url) if "://" not in url else url  # a link (--link /tmp/ttyDXL) names its target
    if device.startswith(("/dev/pts/", "/dev/pty")) or (device.startswith("/dev/") and "tty" not in os.path.basename(device)):
        return 0.0
    return FTDI_DEFAULT_LATENCY_MS / 1000.0


@dataclass(frozen=True)
class PortInfo:
    device: str
    description: str
    vid_pid: Optional[str]
    serial_number: Optional[str]
    latency_timer_ms: Optional[int]
    likely_adapter: Optional[str]


def list_ports() -> List[PortInfo]:
    """Serial ports on this machine, likely DYNAMIXEL adapters marked (DXL_FAKE_PORTS: a file's, for testing).

    Raises:
        InputError: DXL_FAKE_PORTS names a file that is not a JSON list of ports.
    """
    from serial.tools import list_ports as tools

    fake = os.environ.get(FAKE_PORTS_ENV)
    if fake:
        return _fake_ports(fake)
    found = []
    for port in sorted(tools.comports(), key=lambda p: p.device):
        vid_pid = f"{port.vid:04X}:{port.pid:04X}" if port.vid is not None else None
        likely = LIKELY_ADAPTERS.get((port.vid, port.pid)) if port.vid is not None else None
        found.append(
            PortInfo(port.device, port.description or "", vid_pid, port.serial_number, latency_timer_ms(port.device), likely)
        )
    return found


def _fake_ports(path: str) -> List[PortInfo]:
    """The ports a DXL_FAKE_PORTS file lists, read afresh on every call (a test rewrites it to "unplug" one).

    The file: a JSON list of ``{"device", "description", "vid_pid", "serial_number"}``
    (all but ``device`` optional); the latency timer is read from (fake) sysfs.
    """
    import json

    try:
        with open(path, encoding="utf-8") as handle:
            entries = json.load(handle)
        if not isinstance(entries, list) or not all(isinstance(e, dict) and isinstance(e.get("device"), str) for e in entries):
            raise ValueError('not a JSON list of {"device", ...} objects')
    except (OSError, ValueError) as error:
        raise InputError(f"{FAKE_PORTS_ENV}={path} cannot be read ({error}); unset it to list this machine's ports") from error
    found = []
    for entry in sorted(entries, key=lambda e: e["device"]):
        vid_pid = entry.get("vid_pid")
        try:
            key = tuple(int(half, 16) for half in vid_pid.split(":")) if isinstance(vid_pid, str) else None
        except ValueError:
            key = None
        found.append(PortInfo(entry["device"], entry.get("description") or "", vid_pid, entry.get("serial_number"),
                              latency_timer_ms(entry["device"]), LIKELY_ADAPTERS.get(key) if key else None))
    return found


def pick_default_port(candidates: Optional[List[PortInfo]] = None) -> PortInfo:
    """The one likely adapter when no --port is given.

    Raises:
        InputError: none, or several: lists the candidates and how to choose.
    """
    ports = list_ports() if candidates is None else candidates
    likely = [p for p in ports if p.likely_adapter]
    if len(likely) == 1:
        return likely[0]
    if not likely:
        listed = ", ".join(p.device for p in ports) or "none"
        raise InputError(f"no DYNAMIXEL adapter found (serial ports: {listed}); give --port PATH, or --port sim:// to try the simulator")
    names = ", ".join(f"{p.device} ({p.likely_adapter})" for p in likely)
    raise InputError(f"several adapters found: {names}; choose one with --port or DXL_PORT")
