"""Who holds a bus file or a `dxl sim serve --link` name: locks between processes.

A process that opens ``sim://FILE`` (or serves FILE) holds FILE's lock from
its first open until it exits or ``buses.forget_buses()`` drops the bus, so
a second process waits ``DXL_SIM_LOCK_WAIT`` seconds (default 2) and is then
refused, never left to overwrite the first one's changes with its own copy.
A server holds the lock of each link it makes, so a second server cannot
take a live link over.

The lock is a sidecar file, ``.NAME.lock`` next to FILE (or the link), held
with ``flock`` (posix) or ``msvcrt.locking`` (Windows). A sidecar and not
FILE itself: every save replaces FILE by a rename, so a lock on FILE would
stay on the old inode. The kernel drops a lock when its holder dies, so a
lock file left by a killed process blocks nobody: only a held lock counts.
The holder writes one JSON line in it (PID, and for a server its pty and
link) so a refused process can say who has it.
Imports errors only.
"""

from __future__ import annotations

import atexit
import errno
import json
import os
import threading
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Dict, Iterator, Optional, Set, Tuple

from dxlcli.errors import InputError, PortError

WAIT_ENV = "DXL_SIM_LOCK_WAIT"
DEFAULT_WAIT_S = 2.0  # longer than a typical command on the simulator, short enough to fail fast
POLL_S = 0.05  # how often a waiting process tries again (it sleeps in between)
RECORD_BYTES = 4096
WINDOWS_LOCK_OFFSET = 1 << 30  # msvcrt locks are mandatory: lock a byte far past the record, which stays readable


class LockHeld(PortError):
    """Another process holds the bus file or link this process wants (exit 4, as a busy port)."""


def lock_path(path: Path) -> Path:
    """The sidecar that guards ``path``: ``.NAME.lock`` in the same folder (the folder is not resolved)."""
    path = Path(os.path.abspath(str(path)))
    return path.with_name(f".{path.name}.lock")


def wait_s() -> float:
    """Seconds to wait for a held lock: DXL_SIM_LOCK_WAIT, else DEFAULT_WAIT_S.

    Raises:
        InputError: DXL_SIM_LOCK_WAIT is not a number of seconds >= 0.
    """
    text = os.environ.get(WAIT_ENV, "").strip()
    if not text:
        return DEFAULT_WAIT_S
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0.0 <= value < float("inf"):
        raise InputError(f"{WAIT_ENV}={text!r} is not a number of seconds >= 0; unset it or give e.g. {DEFAULT_WAIT_S:g}")
    return value


def _try_lock(fd: int) -> bool:
    """Take the exclusive lock on ``fd`` without waiting; False when another open file holds it."""
    if os.name == "nt":
        import msvcrt

        os.lseek(fd, WINDOWS_LOCK_OFFSET, os.SEEK_SET)
        try:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
        except OSError:
            return False
        return True
    import fcntl

    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    return True


def _alive(pid: int) -> bool:
    if os.name == "nt":
        return True  # os.kill(pid, 0) would terminate it there; trust the record
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # someone else's process, alive
    return True


def read_record(path: Path) -> Optional[Dict[str, Any]]:
    """What the holder of the lock file ``path`` wrote in it, or None (nothing yet, unreadable,
    or a PID that is gone: a record left by a killed holder)."""
    try:
        with open(path, "rb") as handle:
            data = handle.read(RECORD_BYTES)
        record = json.loads(data.decode("utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(record, dict) or not isinstance(record.get("pid"), int) or not _alive(record["pid"]):
        return None
    return record


class FileLock:
    """An exclusive lock on the file ``path`` (created if missing), held until ``release``."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.fd: Optional[int] = None
        self.writable = False
        self.owner_pid: Optional[int] = None

    @property
    def held(self) -> bool:
        return self.fd is not None

    def acquire(self, wait: float) -> bool:
        """Take the lock, trying for ``wait`` seconds; False when another process kept it.

        A stale record from an earlier holder is erased. Raises OSError when the
        lock file can be neither created nor opened (a folder we may not write).
        """
        deadline = time.monotonic() + wait
        while True:
            fd, writable = self._open()
            if _try_lock(fd):
                if self._still_named(fd):
                    break
                os.close(fd)  # its holder removed it as we opened it: lock the new one
                continue
            os.close(fd)
            left = deadline - time.monotonic()
            if left <= 0:
                return False
            time.sleep(min(POLL_S, left))
        self.fd, self.writable, self.owner_pid = fd, writable, os.getpid()
        _HELD.add(self)
        self.write_record({})
        return True

    def _open(self) -> Tuple[int, bool]:
        # never through a symlink: one planted in a shared folder (/tmp, for links) would have us truncate its target
        nofollow = getattr(os, "O_NOFOLLOW", 0)
        try:
            return os.open(str(self.path), os.O_RDWR | os.O_CREAT | nofollow, 0o644), True
        except PermissionError:
            # another user's lock file in a folder we share: a read-only open can be locked too
            return os.open(str(self.path), os.O_RDONLY | nofollow), False

    def _still_named(self, fd: int) -> bool:
        """Whether ``path`` is still the file ``fd`` locked (a releasing holder unlinks it)."""
        if os.name == "nt":
            return True  # an open file cannot be removed there
        try:
            named = os.stat(str(self.path))
        except FileNotFoundError:
            return False
        mine = os.fstat(fd)
        return (named.st_dev, named.st_ino) == (mine.st_dev, mine.st_ino)

    def write_record(self, record: Dict[str, Any]) -> None:
        """Replace the record with ``record`` plus our PID (or nothing, for an empty ``record``)."""
        if self.fd is None or not self.writable:
            return
        data = json.dumps(dict(record, pid=os.getpid()), sort_keys=True).encode("utf-8") + b"\n" if record else b""
        try:
            os.ftruncate(self.fd, 0)
            os.lseek(self.fd, 0, os.SEEK_SET)
            os.write(self.fd, data)
        except OSError:
            pass  # the record is a courtesy: the lock itself holds

    def release(self) -> None:
        """Let go: the lock file is removed first (while still held), so no waiter locks a file
        nobody else will see. A forked child that inherited the lock only closes its copy."""
        fd, self.fd = self.fd, None
        _HELD.discard(self)
        if fd is None:
            return
        try:
            if self.owner_pid == os.getpid() and os.name != "nt" and self._still_named(fd):
                os.unlink(str(self.path))
        except OSError:
            pass  # left behind, it blocks nobody
        finally:
            os.close(fd)


_HELD: Set[FileLock] = set()  # every lock this process holds, released at exit


@atexit.register
def _release_all() -> None:
    for lock in list(_HELD):
        lock.release()


# ---------------------------------------------------------------- bus files
_BUS_LOCKS: Dict[str, FileLock] = {}
_BUS_LOCKS_GUARD = threading.Lock()


def busy_message(what: str, record: Optional[Dict[str, Any]], todo: str) -> str:
    """'WHAT is in use by ...; TODO', naming the holder from its record when it left one."""
    if record is None:
        return f"{what} is in use by another process; {todo}"
    if record.get("role") == "serve":
        where = record.get("link") or record.get("device")
        if where:
            return f"{what} is in use by dxl sim serve (PID {record['pid']}); use --port {where} while it serves, or stop it and retry"
        return f"{what} is in use by dxl sim serve (PID {record['pid']}); stop it and retry"
    return f"{what} is in use by PID {record['pid']}; {todo}"


def hold_bus_file(path: Path, shown: str) -> None:
    """Hold the lock of the bus file ``path`` for the rest of this process (a no-op when held).

    Taken before the file is read, so a process that waited reads the other's changes.
    ``shown`` is the name as the user typed it, for the message.

    Raises:
        LockHeld: another process kept it for the whole wait.
        InputError: a bad DXL_SIM_LOCK_WAIT.
    """
    key = str(path)
    with _BUS_LOCKS_GUARD:
        if key in _BUS_LOCKS and _BUS_LOCKS[key].held:
            return
        lock = FileLock(lock_path(path))
        try:
            taken = lock.acquire(wait_s())
        except OSError as error:
            if isinstance(error, (PermissionError, FileNotFoundError)) or error.errno == errno.EROFS:
                # no lock file can be made here (a folder we may not write, or none): nor can this
                # process save the bus file there, so it can overwrite nobody's changes; go on unlocked
                return
            raise PortError(f"cannot lock bus file {shown}: {error.strerror} on {lock.path}; remove {lock.path} and retry") from None
        if not taken:
            raise LockHeld(busy_message(f"bus file {shown}", read_record(lock.path), "wait for it to finish and retry"))
        lock.write_record({"role": "command", "bus": key})
        _BUS_LOCKS[key] = lock


def release_bus_file(path: Path) -> None:
    """Let go of the bus file ``path`` (its bus was dropped, or never loaded)."""
    with _BUS_LOCKS_GUARD:
        lock = _BUS_LOCKS.pop(str(path), None)
    if lock is not None:
        lock.release()


def release_bus_files() -> None:
    """Let go of every bus file this process holds."""
    with _BUS_LOCKS_GUARD:
        held = list(_BUS_LOCKS.values())
        _BUS_LOCKS.clear()
    for lock in held:
        lock.release()


@contextmanager
def bus_file_held(path: Path, shown: str) -> Iterator[None]:
    """Hold the bus file ``path`` for a block (`dxl sim init`); kept if this process held it already.

    Raises:
        LockHeld: another process kept it for the whole wait.
    """
    key = str(Path(path).resolve())
    with _BUS_LOCKS_GUARD:
        before = key in _BUS_LOCKS
    hold_bus_file(Path(key), shown)
    try:
        yield
    finally:
        if not before:
            release_bus_file(Path(key))


def note_server(path: Path, device: str, link: Optional[Path]) -> None:
    """Record in the bus file's lock that ``dxl sim serve`` holds it, on ``device`` (and ``link``)."""
    with _BUS_LOCKS_GUARD:
        lock = _BUS_LOCKS.get(str(path))
    if lock is not None:
        lock.write_record({"role": "serve", "bus": str(path), "device": device,
                           "link": os.path.abspath(str(link)) if link is not None else None})


# ---------------------------------------------------------------- links
def claim_link(link: Path, option: str) -> FileLock:
    """The lock of a `dxl sim serve` link name, held, or the refusal naming the server that has it.

    Raises:
        LockHeld: a live server holds ``link`` (its PID and pty in the message).
        InputError: no lock file can be made next to ``link``, or a bad DXL_SIM_LOCK_WAIT.
    """
    lock = FileLock(lock_path(link))
    try:
        taken = lock.acquire(wait_s())
    except OSError as error:
        raise InputError(f"cannot use {option} {link}: cannot make its lock file {lock.path} ({error.strerror}); "
                         f"remove that file, or choose another {option} name in a folder you can write") from None
    if not taken:
        record = read_record(lock.path)
        if record is None:
            raise LockHeld(f"{option} {link} is in use by another dxl sim serve; stop it, or choose another {option} name")
        device = f" on {record['device']}" if record.get("device") else ""
        raise LockHeld(f"{option} {link} is in use by dxl sim serve (PID {record['pid']}){device}; "
                          f"use it as the port, stop that server, or choose another {option} name")
    return lock
