"""Decoded captures: read replies without data, and Clear / Control Table Backup options.

The one-pass path for read replies (capture.decode._read_reply) must give the
same entries as the general one (decode_fields + _decorate + _summary) for
the replies that carry no data too, whatever the namer.
"""

import io

import pytest

from dxlcli.capture import open_capture
from dxlcli.capture.decode import decode_records
from dxlcli.ops.naming import stream_namer
from dxlcli.protocol import InstructionPacket, builders as b, encode
from tests import vectors as v
from tests.capture import streams as s

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

XM430_W350 = b"\xfc\x03\x34"  # ping reply: model 1020, firmware 52


def chunks(blob):
    return open_capture(io.BytesIO(blob), "auto", "test").chunks()


def stream() -> bytes:
    out = encode(b.ping(2)) + s.status(2, XM430_W350)  # ID 2 named from here on
    out += encode(b.read(2, 10, 1)) + s.status(2, b"", 0x04)  # Drive Mode: error, no data
    out += encode(b.read(3, 10, 1)) + s.status(3, b"", 0x07)  # ID 3: no model known
    out += encode(b.read(2, 132, 4)) + s.status(2, b"", 0x80)  # Alert alone, still no data
    out += encode(b.sync_read(132, 4, [2, 3])) + s.status(2, b"", 0x07) + s.status(3, s.le(9))
    out += encode(b.bulk_read([(3, 144, 2), (2, 146, 1)])) + s.status(3, b"") + s.status(2, b"", 0x01)
    out += encode(b.read(2, 64, 1)) + s.status(7, b"", 0x07)  # an ID that was not asked: answers nothing
    out += v.CLEAR_1 + v.CLEAR_ERRORS_1 + v.BACKUP_STORE_1 + v.BACKUP_STATUS_1 + v.BACKUP_RESTORE_1
    out += encode(InstructionPacket(2, 0x10, b"\x01DXL!")) + encode(InstructionPacket(2, 0x20, b"\x09CTRL"))
    return out


def plain_namer(servo_id, address, length):
    """A namer without ``describe``: the other branch of both paths."""
    return {(10, 1): "Drive Mode", (132, 4): "Present Position"}.get((address, length)) if servo_id == 2 else None


NAMERS = {"stream": lambda: stream_namer(None), "plain": lambda: plain_namer, "none": lambda: None}


@pytest.mark.parametrize("namer", NAMERS)
def test_no_data_replies_one_pass_equals_general_path(monkeypatch, namer):
    from dxlcli.capture import decode as capture_decode

    def decoded():
        return [e for _, e in decode_records(chunks(stream()), NAMERS[namer]())]

    fast = decoded()
    monkeypatch.setattr(capture_decode, "_read_reply", lambda *args: None)
    general = decoded()
    assert fast == general
    assert [list(e) for e in fast] == [list(e) for e in general]
    assert sum("no data" in e["summary"] for e in fast) == 6


def summaries(namer=None):
    return [e["summary"] for _, e in decode_records(chunks(stream()), namer)]


def test_no_data_replies_say_what_came():
    got = [line for line in summaries(stream_namer(None)) if "reply from" in line]
    assert got == [
        "Read reply from ID 2: Data Range Error, no data for Drive Mode (10)",
        "Read reply from ID 3: Access Error, no data for address 10",
        "Read reply from ID 2: Alert, no data for Present Position (132)",
        "Sync Read reply from ID 2: Access Error, no data for Present Position (132)",
        "Bulk Read reply from ID 3: no data for address 144",
        "Bulk Read reply from ID 2: Result Fail, no data for Present Temperature (146)",
    ]
    assert "Status from ID 7: Access Error" in summaries()  # unpaired: no request to read it by
    assert not any(line.endswith("= None") for line in summaries(stream_namer(None)))


def test_clear_and_backup_summaries_and_problems():
    entries = [e for _, e in decode_records(chunks(stream()), None)][-7:]
    assert [(e["summary"], e["problem"]) for e in entries] == [
        ("Clear multi-turn of ID 1", None),
        ("Clear errors of ID 1 (Error Clear)", None),
        ("Control Table Backup: store to ID 1", None),
        ("Status from ID 1: ok", None),
        ("Control Table Backup: restore to ID 1", None),
        ("Clear option 0x01 (multi-turn) to ID 2, key 44 58 4C 21",
         "wrong key for Clear multi-turn: 44 58 4C 21, expected 44 58 4C 22"),
        ("Control Table Backup option 0x09 to ID 2, key 43 54 52 4C", "unknown option 0x09 (reserved)"),
    ]
    assert [e["instruction"] for e in entries[2:5:2]] == ["control_table_backup", "control_table_backup"]
