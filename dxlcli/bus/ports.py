"""Opening ports: any pyserial port or URL, with errors that say what to do.

Every port, real or simulated, is opened by ``serial_for_url``, so
``/dev/ttyUSB0``, ``COM3``, ``socket://``, ``rfc2217://`` and ``sim://`` take
one code path. The sim handler is registered here, once. serial is imported
lazily. Never imports registry (the bus works on raw addresses).
"""

from __future__ import annotations

import errno
import glob
import os
import sys
from dataclasses import dataclass
from typing import Any, List, Optional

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


def _register_sim() -> None:
    from dxlcli.sim import register

    register()


def open_port(url: str, baud: int, *, exclusive: bool = True) -> Any:
    """Open ``url`` at ``baud`` bps, non-blocking reads (the Bus sets timeouts).

    Raises:
        PortError: missing, busy, not permitted, or the rate is refused; with what to do.
    """
    import serial

    _register_sim()
    kwargs = {"baudrate": baud, "timeout": 0, "write_timeout": 1.0}
    if exclusive and "://" not in url and os.name == "posix":
        kwargs["exclusive"] = True  # a second dxl on the same adapter is refused, never interleaved
    try:
        return serial.serial_for_url(url, **kwargs)
    except serial.SerialException as error:
        raise port_error(url, baud, error) from error
    except ValueError as error:
        raise PortError(f"cannot open {url} at {baud} bps: {error}") from error
    except OSError as error:
        raise port_error(url, baud, error) from error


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


def latency_timer_ms(url: str) -> Optional[int]:
    """The USB-serial latency timer of a Linux tty (ms), or None when it has none."""
    if not url.startswith("/dev/"):
        return None
    tty = os.path.basename(os.path.realpath(url))
    path = f"/sys/bus/usb-serial/devices/{tty}/latency_timer"
    try:
        with open(path, encoding="ascii") as handle:
            return int(handle.read().strip())
    except (OSError, ValueError):
        return None


def adapter_latency_s(url: str, port: Any = None) -> float:
    """How long the adapter may sit on received bytes before the host sees them.

    A simulated port says so itself; a Linux USB adapter is asked through
    sysfs; other USB serial ports are assumed to be FTDI at the 16 ms default;
    pseudo-terminals add nothing; network ports get a round trip allowance.
    """
    declared = getattr(port, "latency_s", None)
    if isinstance(declared, (int, float)):
        return float(declared)
    measured = latency_timer_ms(url)
    if measured is not None:
        return measured / 1000.0
    if url.startswith(("socket://", "rfc2217://")):
        return 0.030
    if url.startswith(("/dev/pts/", "/dev/pty")) or (url.startswith("/dev/") and "tty" not in os.path.basename(url)):
        return 0.0
    if url.startswith("/dev/") and os.path.realpath(url).startswith("/dev/pts/"):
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
    """Serial ports on this machine, likely DYNAMIXEL adapters marked."""
    from serial.tools import list_ports as tools

    found = []
    for port in sorted(tools.comports(), key=lambda p: p.device):
        vid_pid = f"{port.vid:04X}:{port.pid:04X}" if port.vid is not None else None
        likely = LIKELY_ADAPTERS.get((port.vid, port.pid)) if port.vid is not None else None
        found.append(
            PortInfo(port.device, port.description or "", vid_pid, port.serial_number, latency_timer_ms(port.device), likely)
        )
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
