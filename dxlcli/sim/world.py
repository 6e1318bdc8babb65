"""SimBus: the simulated servos behind one target, shared by every port opened on it.

Buses live in this module, keyed by target (like python-can's virtual
``channels``), so a port reopened at another baud rate finds the same servos.
A bus file (YAML, read and built in busfile.py) gives the servos; EEPROM
changes are written back to it. The process that loads a bus file holds its
lock (locks.py) until it exits or ``buses.forget_buses`` drops it, so another
process is refused rather than saving over its changes.
``transact`` takes the bytes a host wrote and returns the bytes the servos
send back, each with its start time relative to the end of the request.

A bus may mix Protocol 2.0 servos (servo.py) and Protocol 1.0 ones
(servo1.py), in ``servos`` alike (``servo.protocol`` tells them apart), and
ping-only 1.0 devices (``protocol1``: a model number the registry does not
know). The 2.0 parser reads every request; only a bus with 1.0 devices also
has a 1.0 parser (``StreamParser1(role="instruction", both=True)``, whose
2.0 frames are dropped: the 2.0 parser has them). So a 2.0 packet reaches
only 2.0 servos and a 1.0 packet only 1.0 ones, and two servos may share an
ID across protocols.
Imports protocol, registry, errors and sim.locks; never serial.
"""

from __future__ import annotations

import os
import random
import struct
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Set, Tuple

from dxlcli.protocol import (
    BROADCAST_ID,
    BadFrame,
    Frame,
    Instruction,
    InstructionPacket,
    StatusPacket,
    StreamParser,
    encode_status,
    parse_all,
)
from dxlcli.protocol import protocol1 as p1
from dxlcli.protocol.fast import encode_fast_reply
from dxlcli.protocol.parser import BAD_CRC
from dxlcli.protocol.parser1 import BAD_CHECKSUM, StreamParser1, parse_all1
from dxlcli.protocol.rates import wire_time
from dxlcli.sim.servo import CRC_ERROR, Response, SimServo
from dxlcli.sim.servo1 import CHECKSUM_ERROR, SimServo1

DEFAULT_PROTOCOL1_DELAY_S = 0.0005  # 1.0 firmware's default Return Delay Time (250 x 2 us)
STAGGER_MODELS = ("back-to-back", "slot", "3ms")
STAGGER_3MS_S = 0.003
PING_REPLY_BYTES = 14
FAST_READS = (Instruction.FAST_SYNC_READ, Instruction.FAST_BULK_READ)
EEPROM_CHANGERS = frozenset(
    (Instruction.WRITE, Instruction.ACTION, Instruction.FACTORY_RESET, Instruction.SYNC_WRITE, Instruction.BULK_WRITE,
     Instruction.CONTROL_TABLE_BACKUP)  # a restore brings EEPROM back from the backup area
)
EEPROM_CHANGERS_1 = frozenset(
    (p1.Instruction1.WRITE, p1.Instruction1.ACTION, p1.Instruction1.FACTORY_RESET, p1.Instruction1.SYNC_WRITE)
)
CORRUPT_FROM = {2: 7, 1: 4}  # the first byte a corrupted reply may have flipped: the one after the length field

@dataclass
class Faults:
    """Wire faults, drawn from ``rng`` so a seed repeats them."""

    drop: float = 0.0  # a reply is lost
    corrupt: float = 0.0  # one byte of a reply is flipped
    noise: float = 0.0  # garbage bytes before a reply
    silent: Set[int] = field(default_factory=set)  # IDs that never answer
    rng: random.Random = field(default_factory=random.Random)

    def apply(self, reply: bytes, protocol: int = 2) -> bytes:
        """What of ``reply`` reaches the host: nothing (drop), one byte flipped (corrupt),
        garbage in front (noise). Each is drawn independently, in that order."""
        if self.drop and self.rng.random() < self.drop:
            return b""
        if self.corrupt and self.rng.random() < self.corrupt:
            # a byte after the length field: the header still syncs, so the host sees a CRC
            # (1.0: checksum) failure (a flipped header or length would look like garbage or a cut packet)
            data = bytearray(reply)
            data[self.rng.randrange(min(CORRUPT_FROM[protocol], len(data) - 1), len(data))] ^= self.rng.randrange(1, 256)
            reply = bytes(data)
        if self.noise and self.rng.random() < self.noise:
            reply = bytes(self.rng.randrange(256) for _ in range(self.rng.randrange(1, 9))) + reply
        return reply


def collide(replies: Sequence[bytes], protocol: int = 2) -> bytes:
    """What two transmitters talking at once leave on the line: bytes that form no packet.

    The later transmitter is a byte late (clocks and return delays never match
    exactly); overlapping bytes AND together, as on an open-drain line. The
    header survives (FF FF FD 00 AND FF FF FF FD), but the ID reads 00 and
    length, data and CRC are mixed, so no receiver accepts it. Should the mix
    ever pass a CRC by chance, its CRC is spoiled: a collision is never a packet.
    Protocol 1.0 replies (``protocol=1``) mix the same way; a mix that passes
    the 1.0 checksum has its checksum spoiled.
    """
    out = bytearray(replies[0])
    for reply in replies[1:]:
        late = b"\xff" + reply
        if len(late) > len(out):
            out += b"\xff" * (len(late) - len(out))
        for i, byte in enumerate(late):
            out[i] &= byte
    if protocol == 1:
        for event in parse_all1(bytes(out), "status"):
            if isinstance(event, Frame):
                out[event.offset + len(event.raw) - 1] ^= 0xFF
        return bytes(out)
    for event in parse_all(bytes(out)):
        if isinstance(event, Frame):
            out[event.offset + len(event.raw) - 1] ^= 0xFF
    return bytes(out)


@dataclass
class Protocol1Device:
    """A device on Protocol 1.0 firmware whose model the registry does not know: it answers only a
    1.0 ping addressed to its ID at its rate (never a broadcast one, as 1.0 firmware does)."""

    servo_id: int
    model_number: int
    baud: int

    protocol = 1
    return_delay_s = DEFAULT_PROTOCOL1_DELAY_S

    def to_document(self) -> Dict[str, Any]:
        return {"id": self.servo_id, "model_number": self.model_number, "baud": self.baud}

    def handle(self, packet: InstructionPacket, now: float) -> Optional[Response]:
        return Response() if packet.instruction == p1.PING and not packet.params else None

    def answers(self, code: int, broadcast: bool) -> bool:
        return code == p1.PING and not broadcast

    def error_byte(self, error: int) -> int:
        return error


class SimBus:
    """The servos on one simulated bus.

    ``servos`` holds the full servos of both protocols (SimServo, SimServo1), ``ram_values``
    their RAM power-up values from the bus file; ``protocol1`` the ping-only 1.0 devices. Full
    1.0 servos given in ``protocol1`` (the bus file's alias) join ``servos``.
    """

    def __init__(
        self,
        servos: List[SimServo],
        path: Optional[Path] = None,
        ram_values: Optional[List[Dict[str, int]]] = None,
        protocol1: Optional[List["Protocol1Device | SimServo1"]] = None,
    ) -> None:
        self.servos: List[Any] = servos
        self.path = path
        self.ram_values = ram_values or [{} for _ in servos]
        self.protocol1: List[Protocol1Device] = []
        for device in protocol1 or []:
            if isinstance(device, Protocol1Device):
                self.protocol1.append(device)
            else:
                self.servos.append(device)
                self.ram_values.append({})
        self.clock: Callable[[], float] = time.monotonic
        self.lock = threading.Lock()
        self._split_key: Optional[Tuple[int, int, int]] = None
        self._servos1: List[Any] = []  # the 1.0 servos and devices, as of _split_key
        self._parser = StreamParser(max_length=4096)
        self._parser1: Optional[StreamParser1] = None
        self._split()

    def _split(self) -> List[Any]:
        """The 1.0 servos and devices (looked again only when ``servos`` or ``protocol1`` changed)."""
        key = (id(self.servos), len(self.servos), len(self.protocol1))
        if key != self._split_key:
            self._split_key = key
            self._servos1 = [s for s in self.servos if s.protocol == 1] + list(self.protocol1)
            if self._servos1 and self._parser1 is None:
                self._parser1 = StreamParser1("instruction", both=True)
        return self._servos1

    @property
    def has_protocol1(self) -> bool:
        return bool(self._split())

    # ------------------------------------------------------------ wire
    def transact(self, data: bytes, baud: int, faults: Optional[Faults] = None, stagger: str = "back-to-back") -> List[Tuple[float, bytes]]:
        """Feed host bytes; return ``[(start_s, reply_bytes)]``, start relative to the request's end."""
        faults = faults or Faults()
        out: List[Tuple[float, bytes]] = []
        with self.lock:
            events = self._parser.feed(data)
            servos1 = self._split()
            events1 = self._parser1.feed(data) if servos1 and self._parser1 is not None else []
            # EEPROM is compared before and after only when an instruction can change it
            changing = self.path is not None and (
                any(isinstance(e, Frame) and not isinstance(e.packet, StatusPacket) and e.packet.instruction in EEPROM_CHANGERS
                    for e in events)
                or any(isinstance(e, Frame) and isinstance(e.packet, p1.InstructionPacket1) and e.packet.instruction in EEPROM_CHANGERS_1
                       for e in events1)
            )
            before = self._eeprom_snapshot() if changing else None
            for event in events:
                out += self._dispatch(event, baud, faults, stagger)
            for event in events1:
                out += self._dispatch1(event, baud, faults)
            if before is not None and self._eeprom_snapshot() != before:
                self.save()
        return out

    def reset_parser(self) -> None:
        """A port was (re)opened: bytes half-received before are gone."""
        self._parser = StreamParser(max_length=4096)
        if self._parser1 is not None:
            self._parser1 = StreamParser1("instruction", both=True)

    def listening(self, baud: int, faults: Faults) -> List[SimServo]:
        """The 2.0 servos that can hear the host at ``baud`` (the others see only garbage)."""
        if self._servos1:
            return [s for s in self.servos if s.baud == baud and s.protocol == 2]
        return [s for s in self.servos if s.baud == baud]

    def listening1(self, baud: int) -> List[Any]:
        """The 1.0 servos and devices that can hear the host at ``baud``."""
        return [s for s in self._split() if s.baud == baud]

    def _dispatch(self, event, baud: int, faults: Faults, stagger: str) -> List[Tuple[float, bytes]]:
        now = self.clock()
        hearing = self.listening(baud, faults)
        if isinstance(event, BadFrame):
            # a CRC Error reply goes only to an instruction addressed to one servo; a
            # corrupted status packet (another device's reply) is ignored like a good one
            if event.kind != BAD_CRC or event.servo_id == BROADCAST_ID or event.instruction == Instruction.STATUS:
                return []
            targets = [s for s in hearing if s.servo_id == event.servo_id]
            replies = [(s, Response(CRC_ERROR)) for s in targets if s.answers(event.instruction or 0, False)]
            return self._send(replies, baud, faults, 0.0)
        packet = event.packet
        if isinstance(packet, StatusPacket):
            return []  # another device's reply: servos ignore it
        code = packet.instruction
        if code in (Instruction.SYNC_READ, Instruction.BULK_READ) + FAST_READS:
            return self._group_read(packet, hearing, baud, faults, now)
        if code in (Instruction.SYNC_WRITE, Instruction.BULK_WRITE):
            self._group_write(packet, hearing, now)
            return []
        broadcast = packet.servo_id == BROADCAST_ID
        if broadcast and code == Instruction.FACTORY_RESET and packet.params == b"\xff":
            return []  # firmware 42+ ignores a broadcast reset-all
        targets = sorted(
            (s for s in hearing if broadcast or s.servo_id == packet.servo_id), key=lambda s: s.servo_id
        )
        replies = []
        for servo in targets:
            response = servo.handle(packet, now)
            if response is not None:
                replies.append((servo, response))
        if broadcast and code == Instruction.PING:
            return self._broadcast_ping(replies, baud, faults, stagger)
        if broadcast:
            for _, response in replies:
                if response.after:
                    response.after()
            return []
        answering = [(s, r) for s, r in replies if s.answers(code, False)]
        out = self._send(answering, baud, faults, 0.0)
        for _, response in replies:
            if response.after:
                response.after()
        return out

    def _reply_bytes(self, servo: SimServo, response: Response) -> bytes:
        if servo.protocol == 1:
            return p1.encode_status(p1.StatusPacket1(servo.servo_id, servo.error_byte(response.error), response.params))
        return encode_status(StatusPacket(servo.servo_id, servo.error_byte(response.error), response.params))

    def _send(self, replies, baud: int, faults: Faults, start: float) -> List[Tuple[float, bytes]]:
        """One reply slot: several servos answering at once collide."""
        return self._slot(replies, baud, faults, start)[0]

    def _slot(self, replies, baud: int, faults: Faults, free_at: float) -> Tuple[List[Tuple[float, bytes]], float]:
        """The reply of the servos in ``replies`` (one ID) once the line is free at ``free_at``.

        Returns ``([(start_s, bytes)], end_s)``: the reply starts after the Return Delay
        Time and the line is busy until ``end_s``. Silent servos send nothing and take no
        time; a dropped reply was still sent, so its time passes; noise lengthens it.
        """
        speaking = [(s, r) for s, r in replies if s.servo_id not in faults.silent]
        if not speaking:
            return [], free_at
        start = free_at + max(s.return_delay_s for s, _ in speaking)
        protocol = speaking[0][0].protocol
        raw = [self._reply_bytes(s, r) for s, r in speaking]
        clean = raw[0] if len(raw) == 1 else collide(raw, protocol)
        wire = faults.apply(clean, protocol)
        end = start + wire_time(len(wire or clean), baud)
        return ([(start, wire)] if wire else []), end

    def _broadcast_ping(self, replies, baud: int, faults: Faults, stagger: str) -> List[Tuple[float, bytes]]:
        """Every servo answers, in ID order; ``stagger`` says when each one's turn comes.

        back-to-back: right after the previous reply. slot: ID i's turn is at
        i x (14-byte reply time + its Return Delay Time). 3ms: ID i's turn is at
        i x 3 ms. A turn never starts while an earlier reply is on the line; each
        reply then waits its own Return Delay Time.
        """
        by_id: Dict[int, list] = {}
        for servo, response in replies:
            by_id.setdefault(servo.servo_id, []).append((servo, response))
        out: List[Tuple[float, bytes]] = []
        reply_time = wire_time(PING_REPLY_BYTES, baud)
        line_free = 0.0
        for servo_id in sorted(by_id):
            group = by_id[servo_id]
            delay = max(s.return_delay_s for s, _ in group)
            if stagger == "slot":
                turn = servo_id * (reply_time + delay)
            elif stagger == "3ms":
                turn = servo_id * STAGGER_3MS_S
            else:
                turn = 0.0
            sent, line_free = self._slot(group, baud, faults, max(turn, line_free))
            out += sent
        return out

    def _group_entries(self, packet: InstructionPacket) -> List[Tuple[int, int, int]]:
        params = packet.params
        if packet.instruction in (Instruction.SYNC_READ, Instruction.FAST_SYNC_READ):
            if len(params) < 5:
                return []
            address, length = struct.unpack("<HH", params[:4])
            return [(i, address, length) for i in params[4:]]
        if len(params) % 5:
            return []
        return [struct.unpack("<BHH", params[i : i + 5]) for i in range(0, len(params), 5)]

    def _group_read(self, packet, hearing: List[SimServo], baud: int, faults: Faults, now: float) -> List[Tuple[float, bytes]]:
        entries = self._group_entries(packet)
        fast = packet.instruction in FAST_READS
        out: List[Tuple[float, bytes]] = []
        cursor = 0.0
        slots = []
        complete = True
        for servo_id, address, length in entries:
            group = [s for s in hearing if s.servo_id == servo_id and s.status_return_level >= 1]
            responses = []
            for servo in group:
                servo.update(now)
                responses.append((servo, servo.read(address, length)))
            if fast:
                speaking = [(s, r) for s, r in responses if s.servo_id not in faults.silent]
                if len(speaking) != 1 or not complete:
                    complete = False  # absent or colliding: the chain stops here
                    continue
                servo, response = speaking[0]
                data = response.params if not response.error else bytes(length)
                slots.append((servo_id, servo.error_byte(response.error), data))
                continue
            if responses:  # each reply waits for the one before it to end
                sent, cursor = self._slot(responses, baud, faults, cursor)
                out += sent
        if fast and slots:
            # the first servo announces the whole chain's length; a missing servo cuts it short
            declared = 1 + sum(length + 4 for _, _, length in entries)
            full = encode_fast_reply(slots, None if complete else declared)
            delay = max(s.return_delay_s for s in hearing if s.servo_id == slots[0][0])
            wire = faults.apply(full)
            return [(delay, wire)] if wire else []
        return out

    def _group_write(self, packet: InstructionPacket, hearing: List[SimServo], now: float) -> None:
        params = packet.params
        blocks: List[Tuple[int, int, bytes]] = []
        if packet.instruction == Instruction.SYNC_WRITE:
            if len(params) < 4:
                return
            address, length = struct.unpack("<HH", params[:4])
            step = 1 + length
            rest = params[4:]
            blocks = [(rest[i], address, rest[i + 1 : i + step]) for i in range(0, len(rest) - step + 1, step)]
        else:
            i = 0
            while i + 5 <= len(params):
                servo_id, address, length = struct.unpack("<BHH", params[i : i + 5])
                blocks.append((servo_id, address, params[i + 5 : i + 5 + length]))
                i += 5 + length
        for servo_id, address, data in blocks:
            for servo in hearing:
                if servo.servo_id == servo_id:
                    servo.update(now)
                    if not servo.check_write(address, data):
                        after = servo.apply_write(address, data)
                        if after:
                            after()

    # ------------------------------------------------------------ Protocol 1.0
    def _dispatch1(self, event, baud: int, faults: Faults) -> List[Tuple[float, bytes]]:
        """One event of the 1.0 parser: a 1.0 request for the 1.0 servos at ``baud`` (its 2.0 frames are dropped)."""
        if isinstance(event, BadFrame):
            # a Checksum Error status goes only to an instruction addressed to one servo (as its
            # instruction would be answered); ping-only devices never send one
            if event.kind != BAD_CHECKSUM or event.servo_id in (None, p1.BROADCAST_ID_1):
                return []
            targets = [s for s in self.listening1(baud) if s.servo_id == event.servo_id and isinstance(s, SimServo1)]
            return self._send([(s, Response(CHECKSUM_ERROR)) for s in targets if s.answers(event.instruction or 0, False)],
                              baud, faults, 0.0)
        packet = event.packet
        if not isinstance(packet, p1.InstructionPacket1):
            return []  # a 2.0 packet: the 2.0 parser has it
        now = self.clock()
        hearing = self.listening1(baud)
        code = packet.instruction
        broadcast = packet.servo_id == p1.BROADCAST_ID_1
        if broadcast and code == p1.Instruction1.BULK_READ:
            return self._bulk_read1(packet, hearing, baud, faults, now)
        if broadcast and code == p1.Instruction1.SYNC_WRITE:
            self._sync_write1(packet, hearing, now)
            return []
        if broadcast and code in (p1.Instruction1.FACTORY_RESET, p1.Instruction1.PING):
            return []  # a broadcast reset is ignored; a broadcast ping gets no reply in 1.0
        targets = sorted((s for s in hearing if broadcast or s.servo_id == packet.servo_id), key=lambda s: s.servo_id)
        replies = []
        for servo in targets:
            response = servo.handle(packet, now)
            if response is not None:
                replies.append((servo, response))
        out = [] if broadcast else self._send([(s, r) for s, r in replies if s.answers(code, False)], baud, faults, 0.0)
        for _, response in replies:  # after the reply: a baud change, a reset, a reboot
            if response.after:
                response.after()
        return out

    def _bulk_read1(self, packet, hearing: List[Any], baud: int, faults: Faults, now: float) -> List[Tuple[float, bytes]]:
        """Bulk Read (MX): each listed servo answers once the one listed before it has (protocol1 "Bulk
        Read": it watches the line for the preceding ID's status). So a listed ID that does not
        answer (absent, silent, not an MX, Status Return Level 0) stops the chain there; an ID
        listed twice is read once (the e-manual: only its first entry counts)."""
        params = packet.params
        if not p1.params_fit(packet.instruction, packet.servo_id, params):
            return []
        out: List[Tuple[float, bytes]] = []
        cursor = 0.0
        seen: Set[int] = set()
        for at in range(1, len(params), 3):
            length, servo_id, address = params[at], params[at + 1], params[at + 2]
            if servo_id in seen:
                continue
            seen.add(servo_id)
            responses = []
            for servo in hearing:
                if (servo.servo_id == servo_id and isinstance(servo, SimServo1) and servo.has_bulk_read
                        and servo.status_return_level >= 1):
                    servo.update(now)
                    responses.append((servo, servo.read(address, length)))
            if not any(s.servo_id not in faults.silent for s, _ in responses):
                break  # nobody answers for this ID: the next servo waits for it forever
            sent, cursor = self._slot(responses, baud, faults, cursor)
            out += sent
        return out

    def _sync_write1(self, packet, hearing: List[Any], now: float) -> None:
        """Sync Write: each listed 1.0 servo applies its data (no status: it is a broadcast)."""
        params = packet.params
        if not p1.params_fit(packet.instruction, packet.servo_id, params):
            return
        address, length = params[0], params[1]
        step = 1 + length
        for at in range(2, len(params) - step + 1, step):
            servo_id, data = params[at], params[at + 1 : at + step]
            for servo in hearing:
                if servo.servo_id == servo_id and isinstance(servo, SimServo1):
                    servo.update(now)
                    if not servo.check_write(address, data):
                        after = servo.apply_write(address, data)
                        if after:
                            after()

    # ------------------------------------------------------------ persistence
    def _eeprom_snapshot(self) -> list:
        return [(s.servo_id, s.baud, tuple(sorted(s.eeprom_values().items()))) for s in self.servos]

    def to_document(self) -> Dict[str, Any]:
        servos = []
        for servo, ram in zip(self.servos, self.ram_values):
            entry: Dict[str, Any] = {"id": servo.servo_id, "model": servo.table.model, "baud": servo.baud}
            if servo.firmware != 48:
                entry["firmware"] = servo.firmware
            values = dict(ram)
            values.update({k: v for k, v in servo.eeprom_values().items() if servo.table.role("id").name != k and servo.table.role("baud").name != k})
            if values:
                entry["values"] = values
            if servo.ignore_writes:
                entry["ignore_writes"] = True
            servos.append(entry)
        document: Dict[str, Any] = {"servos": servos}
        if self.protocol1:
            document["protocol1"] = [device.to_document() for device in self.protocol1]
        return document

    def save(self) -> None:
        """Write the bus file atomically (a crash never leaves half a file)."""
        import tempfile  # here, not at the top: it loads shutil and the compressors, 9 ms of a command that only reads

        import yaml

        assert self.path is not None
        text = "# dxlcli simulated bus: servos and their EEPROM (RAM values are power-up values)\n"
        text += yaml.safe_dump(self.to_document(), sort_keys=False)
        fd, tmp = tempfile.mkstemp(prefix=".bus-", dir=str(self.path.parent))
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as handle:
                handle.write(text)
            try:  # mkstemp makes the file 0600: keep the bus file's own mode
                os.chmod(tmp, self.path.stat().st_mode & 0o777)
            except FileNotFoundError:
                os.chmod(tmp, 0o644)
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
