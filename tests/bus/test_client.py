"""bus/client.py on its own: the Bus against a fake pyserial port that answers from a script.

No simulator here: every reply is the bytes a test chose (digest vectors where
they fit), so what is checked is the Bus's own reading of them: round trips,
retries, corrupt and missing replies, stale input, the Alert bit and the
Status Return Level hook.
"""

from __future__ import annotations

import time
from typing import Callable, Dict, List, Sequence, Union

import pytest

from dxlcli.bus import Bus, PingReply
from dxlcli.errors import BadReplyError, DeviceError, InputError, NoReplyError
from dxlcli.protocol import StatusPacket, builders, encode_instruction, encode_status
from dxlcli.protocol.fast import encode_fast_reply
from tests import vectors as v

Replies = Union[bytes, Sequence[bytes]]


class FakePort:
    """Just enough of a pyserial port. A write is answered at once by ``script[request]``
    (one reply per attempt when a list; the last one repeats; nothing for an unknown
    request); a read returns at most ``size`` bytes and, like a real port, waits out its
    timeout (capped) when fewer are there."""

    def __init__(self, script: Dict[bytes, Replies], baudrate: int = 1_000_000) -> None:
        self.script = {request: [replies] if isinstance(replies, bytes) else list(replies) for request, replies in script.items()}
        self.baudrate = baudrate
        self.timeout = None
        self.portstr = "fake://"
        self.written: List[bytes] = []
        self.inbox = bytearray()
        self.reads = 0
        self.closed = False

    @property
    def in_waiting(self) -> int:
        return len(self.inbox)

    def reset_input_buffer(self) -> None:
        self.inbox.clear()

    def write(self, data: bytes) -> int:
        data = bytes(data)
        self.written.append(data)
        replies = self.script.get(data)
        if replies:
            self.inbox += replies.pop(0) if len(replies) > 1 else replies[0]
        return len(data)

    def read(self, size: int = 1) -> bytes:
        self.reads += 1
        if len(self.inbox) < size and self.timeout:
            time.sleep(min(self.timeout, 0.05))
        out = bytes(self.inbox[:size])
        del self.inbox[:size]
        return out

    def close(self) -> None:
        self.closed = True


def make_bus(script: Dict[bytes, Replies], **options) -> Bus:
    options.setdefault("timeout_s", 0.02)  # a missing reply costs 20 ms per try, not a computed window
    return Bus(FakePort(script), "fake", **options)


def status(servo_id: int, params: bytes = b"", error: int = 0) -> bytes:
    return encode_status(StatusPacket(servo_id, error, params))


def bad_crc(wire: bytes) -> bytes:
    return wire[:-1] + bytes((wire[-1] ^ 0x01,))


READ_1_132_4 = v.READ_1_132_4
VALUE_166 = bytes.fromhex("A6 00 00 00")


# ---------------------------------------------------------------- round trips
def test_ping_round_trip_gives_model_and_firmware():
    bus = make_bus({v.PING_1: v.PING_1_STATUS})
    assert bus.ping(1) == PingReply(1, v.XM430_W210_MODEL, v.XM430_W210_FIRMWARE, 0)
    assert bus.port.written == [v.PING_1]
    assert bus.transactions == 1


def test_read_round_trip_sends_the_digest_bytes_and_returns_the_data():
    bus = make_bus({READ_1_132_4: v.READ_1_STATUS_166})
    assert bus.read(1, 132, 4) == VALUE_166
    assert bus.port.written == [READ_1_132_4]


def test_write_round_trip_waits_for_its_status():
    bus = make_bus({v.WRITE_1_116_512: v.WRITE_1_STATUS})
    assert bus.write(1, 116, (512).to_bytes(4, "little")) is None
    assert bus.port.written == [v.WRITE_1_116_512]


def test_write_without_a_status_is_a_no_reply_error():
    bus = make_bus({}, retries=1)
    with pytest.raises(NoReplyError, match="no status packet from ID 1 .*2 tries"):
        bus.write(1, 116, (512).to_bytes(4, "little"))
    assert bus.port.written == [v.WRITE_1_116_512] * 2


def test_sync_read_takes_each_ids_reply():
    bus = make_bus({v.SYNC_READ_132_4_1_2: v.READ_1_STATUS_166 + v.SYNC_READ_STATUS_2_2079})
    assert bus.sync_read(132, 4, [1, 2]) == {1: VALUE_166, 2: bytes.fromhex("1F 08 00 00")}
    assert bus.port.written == [v.SYNC_READ_132_4_1_2]


def test_sync_read_names_the_id_that_never_answered():
    bus = make_bus({v.SYNC_READ_132_4_1_2: v.READ_1_STATUS_166}, retries=0)
    with pytest.raises(NoReplyError, match=r"no status packet from ID 2 "):
        bus.sync_read(132, 4, [1, 2])


def test_fast_sync_read_splits_the_combined_reply():
    request = encode_instruction(builders.sync_read(132, 4, [1, 2], fast=True))
    reply = encode_fast_reply([(1, 0, b"\x01\x00\x00\x00"), (2, 0, b"\x02\x00\x00\x00")])
    bus = make_bus({request: reply})
    assert bus.sync_read(132, 4, [1, 2], fast=True) == {1: b"\x01\x00\x00\x00", 2: b"\x02\x00\x00\x00"}


def test_a_stuffed_reply_gives_the_unstuffed_data():
    data = b"\xff\xff\xfd\x07"
    request = encode_instruction(builders.read(1, 200, 4))
    reply = status(1, data)
    assert b"\xff\xff\xfd\xfd" in reply
    assert make_bus({request: reply}).read(1, 200, 4) == data


def test_traffic_hook_sees_request_and_reply_bytes():
    seen: List[tuple] = []
    bus = make_bus({READ_1_132_4: v.READ_1_STATUS_166}, on_traffic=lambda way, data: seen.append((way, data)))
    bus.read(1, 132, 4)
    assert seen[0] == ("tx", READ_1_132_4)
    assert b"".join(data for way, data in seen if way == "rx") == v.READ_1_STATUS_166


# ---------------------------------------------------------------- corrupt and missing replies
def test_a_reply_with_a_bad_crc_is_never_reported_as_a_value():
    bus = make_bus({READ_1_132_4: bad_crc(v.READ_1_STATUS_166)}, retries=1)
    with pytest.raises(BadReplyError, match="corrupt reply from ID 1 .*CRC bad; 2 tries"):
        bus.read(1, 132, 4)
    assert bus.port.written == [READ_1_132_4] * 2


def test_a_bad_crc_then_a_good_reply_gives_the_good_value():
    fresh = status(1, b"\x11\x22\x33\x44")
    bus = make_bus({READ_1_132_4: [bad_crc(fresh), fresh]}, retries=2)
    assert bus.read(1, 132, 4) == b"\x11\x22\x33\x44"
    assert len(bus.port.written) == 2


def test_a_reply_of_the_wrong_size_is_not_taken():
    bus = make_bus({READ_1_132_4: status(1, b"\x01\x02")}, retries=0)
    with pytest.raises(NoReplyError):
        bus.read(1, 132, 4)


def test_a_reply_from_another_id_is_not_taken():
    bus = make_bus({READ_1_132_4: status(2, VALUE_166)}, retries=0)
    with pytest.raises(NoReplyError, match="no status packet from ID 1 "):
        bus.read(1, 132, 4)


def test_timeout_after_every_try():
    bus = make_bus({}, retries=2)
    start = time.monotonic()
    with pytest.raises(NoReplyError, match=r"^no status packet from ID 1 at 1000000 bps on fake within 20 ms \(3 tries\)"):
        bus.ping(1)
    assert bus.port.written == [v.PING_1] * 3
    assert time.monotonic() - start >= 3 * 0.02 * 0.9  # each try waited (about) its window


def test_probe_answers_none_for_silence():
    assert make_bus({}).probe(1) is None


def test_an_error_status_raises_a_device_error_and_is_not_retried():
    bus = make_bus({READ_1_132_4: status(1, error=0x02)}, retries=2)
    with pytest.raises(DeviceError, match="^ID 1 answered") as caught:
        bus.read(1, 132, 4)
    assert (caught.value.servo_id, caught.value.error) == (1, 0x02)
    assert bus.port.written == [READ_1_132_4]


# ---------------------------------------------------------------- stale input
def test_stale_input_is_dropped_before_the_request():
    bus = make_bus({READ_1_132_4: v.READ_1_STATUS_166})
    bus.port.inbox += status(1, b"\x99\x99\x99\x99")  # a late reply to an earlier read, still in the buffer
    assert bus.read(1, 132, 4) == VALUE_166


@pytest.mark.parametrize(
    "before",
    [b"\x00\x13\x37", b"\xff\xff\xfd", READ_1_132_4, b"\xff" + READ_1_132_4, bad_crc(status(1, VALUE_166))],
    ids=["garbage", "header-start", "echo", "ff-echo", "bad-crc-packet"],
)
def test_bytes_before_the_reply_do_not_hide_it(before):
    bus = make_bus({READ_1_132_4: before + status(1, b"\x05\x06\x07\x08")})
    assert bus.read(1, 132, 4) == b"\x05\x06\x07\x08"
    assert len(bus.port.written) == 1


# ---------------------------------------------------------------- the Alert bit
@pytest.mark.parametrize("before", [b"", b"\x00\x01"], ids=["fast-path", "parser-path"])
def test_alert_bit_is_noted_and_the_value_still_returned(before):
    bus = make_bus({READ_1_132_4: before + status(1, VALUE_166, error=0x80)})
    assert bus.read(1, 132, 4) == VALUE_166
    assert bus.alerts == {1: 0x80}


def test_no_alert_noted_for_a_plain_status():
    bus = make_bus({READ_1_132_4: v.READ_1_STATUS_166})
    bus.read(1, 132, 4)
    assert bus.alerts == {}


# ---------------------------------------------------------------- Status Return Level
def hook_setting(bus: Bus, level: int, calls: List[tuple]) -> Callable[[int], None]:
    """A hook that records (ID, packets sent so far) and sets ``level`` for that ID."""

    def learn(servo_id: int) -> None:
        calls.append((servo_id, len(bus.port.written)))
        bus.status_return_levels[servo_id] = level

    return learn


def test_level_hook_runs_once_before_the_first_write_and_level_0_means_no_wait():
    bus = make_bus({}, retries=2)  # a wait for a status would fail with NoReplyError
    calls: List[tuple] = []
    bus.learn_status_return_level = hook_setting(bus, 0, calls)
    bus.write(1, 116, (512).to_bytes(4, "little"))
    bus.write(1, 116, (512).to_bytes(4, "little"))
    assert calls == [(1, 0)]  # once, before anything was sent
    assert bus.port.written == [v.WRITE_1_116_512] * 2  # each sent once: no retries for a status that never comes
    assert bus.port.reads == 0  # and nothing read: no wait for it


def test_level_hook_is_not_called_for_reads_or_pings():
    bus = make_bus({READ_1_132_4: v.READ_1_STATUS_166, v.PING_1: v.PING_1_STATUS})
    calls: List[tuple] = []
    bus.learn_status_return_level = hook_setting(bus, 1, calls)
    bus.read(1, 132, 4)
    bus.ping(1)
    assert calls == []


def test_level_1_still_waits_for_a_reads_status():
    bus = make_bus({READ_1_132_4: v.READ_1_STATUS_166, v.WRITE_1_116_512: b""})
    calls: List[tuple] = []
    bus.learn_status_return_level = hook_setting(bus, 1, calls)
    bus.write(1, 116, (512).to_bytes(4, "little"))  # level 1: no status for a write
    assert bus.port.reads == 0
    assert bus.read(1, 132, 4) == VALUE_166
    assert calls == [(1, 0)]


def test_a_read_of_a_servo_at_level_0_is_refused_before_anything_is_sent():
    bus = make_bus({READ_1_132_4: v.READ_1_STATUS_166})
    bus.status_return_levels[1] = 0
    with pytest.raises(DeviceError, match=r"ID 1 answers pings only \(Status Return Level 0\)") as caught:
        bus.read(1, 132, 4)
    assert caught.value.servo_id == 1 and bus.port.written == []


def test_a_read_of_the_broadcast_id_is_refused_before_anything_is_sent():
    bus = make_bus({})
    with pytest.raises(InputError, match="broadcast ID 254"):
        bus.read(254, 132, 4)
    assert bus.port.written == []


def test_level_2_from_the_hook_waits_for_the_write_status():
    bus = make_bus({}, retries=0)
    bus.learn_status_return_level = hook_setting(bus, 2, [])
    with pytest.raises(NoReplyError):
        bus.write(1, 116, (512).to_bytes(4, "little"))


def test_broadcast_write_is_sent_once_without_waiting_or_the_hook():
    bus = make_bus({})
    calls: List[int] = []
    bus.learn_status_return_level = calls.append
    bus.action()  # ID 254: nobody answers a broadcast action
    assert bus.port.written == [encode_instruction(builders.action())]
    assert bus.port.reads == 0
    assert calls == []


# ---------------------------------------------------------------- port
def test_with_block_closes_the_port():
    port = FakePort({})
    with Bus(port, "fake"):
        pass
    assert port.closed


def test_window_grows_with_the_bytes_at_a_slower_rate():
    bus = Bus(FakePort({}, baudrate=57600), "fake")
    fast = Bus(FakePort({}, baudrate=1_000_000), "fake")
    assert bus.window(10, 14) > fast.window(10, 14)
    assert bus.window(10, 100) > bus.window(10, 14)
