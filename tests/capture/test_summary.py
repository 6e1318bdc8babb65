"""--summary counters, the entry filters, and the fast status decoding against decode_fields."""

import io
import json

import pytest

from dxlcli.capture import iter_records, open_capture
from dxlcli.errors import InputError
from dxlcli.capture.decode import decode_records, record_entry
from dxlcli.capture.filters import EntryFilter, is_error
from dxlcli.capture.run import DecodeRun
from dxlcli.capture.summary import CaptureSummary
from dxlcli.ops.naming import stream_namer
from dxlcli.protocol import InstructionPacket, StatusPacket, decode_fields
from dxlcli.protocol.names import instruction_names
from tests.capture import streams as s

pytestmark = pytest.mark.usefixtures("both_parsers")  # C speed-up and pure Python

BUS, MARKS = s.control_loop()
DATA = bytes(BUS.data)


def chunks(blob):
    return open_capture(io.BytesIO(blob), "auto", "test").chunks()


def summary_of(blob):
    totals = CaptureSummary("test")
    totals.add_all(iter_records(chunks(blob)))
    return totals.document()


def test_summary_counts_the_control_loop():
    doc = summary_of(DATA)
    assert doc["bytes"] == len(DATA)
    assert (doc["instructions"], doc["statuses"]) == (14, 15)  # the cut-off read at the end is not counted
    assert doc["crc_failures"] == 2 and doc["status_errors"] == 1
    assert doc["skipped"] == {"runs": 2, "bytes": 5 + 11, "by_reason": {"garbage": 1, "truncated": 1}}
    assert (doc["retries"], doc["missing_replies"], doc["unsolicited_replies"]) == (2, 2, 2)
    assert doc["by_instruction"]["sync_read"] == 3 and doc["by_instruction"]["status"] == 15
    assert doc["by_id"]["3"]["missing_replies"] == 1 and doc["by_id"]["2"]["missing_replies"] == 1
    assert doc["by_id"]["254"]["by_instruction"] == {"fast_sync_read": 1, "status": 1, "sync_read": 3, "sync_write": 3}
    assert doc["duration_s"] is None and doc["by_id"]["1"]["latency_s"] is None
    json.dumps(doc)


def test_summary_latency_per_id_with_times():
    doc = summary_of(s.logic1_csv(DATA, BUS.times).encode())
    latency = doc["by_id"]["1"]["latency_s"]
    assert latency["count"] == 6  # good replies from ID 1 (the damaged one has no trustworthy ID)
    assert latency["min"] <= latency["median"] <= latency["max"]
    assert 190e-6 < latency["min"] < 260e-6
    assert doc["duration_s"] == pytest.approx(BUS.times[BUS.expect[-1].offset] - BUS.times[0], abs=1e-6)


def entries(blob, **options):
    namer = stream_namer(options.pop("model", None))
    selected = EntryFilter(namer=namer, **options)
    return [e for _, e in decode_records(chunks(blob), namer) if selected(e)]


def test_filter_by_id_includes_group_instructions_naming_it():
    got = entries(DATA, ids=[3])
    assert {e["instruction"] for e in got} >= {"sync_read", "sync_write", "status"}
    assert all(e["id"] == 3 or 3 in (e["fields"] or {}).get("ids", [3]) or e["id"] == 254 for e in got)


def test_filter_by_instruction_keeps_the_replies():
    got = entries(DATA, instructions=["read"])
    kinds = [(e["kind"], e["instruction"]) for e in got]
    assert ("instruction", "read") in kinds and ("status", "status") in kinds
    assert all(e["instruction"] in ("read", "status") for e in got)
    replies = [e for e in got if e["kind"] == "status"]
    reads = {e["index"] for e in got if e["kind"] == "instruction"}
    assert all(e["reply_to"] in reads for e in replies)


def test_filter_by_item_needs_a_model_and_matches_spans():
    got = entries(DATA, item="Goal Position", model="XM430-W350")
    assert {e["instruction"] for e in got} == {"sync_write", "write", "status"}
    got = entries(DATA, item="Present Position", model="XM430-W350")
    assert {e["instruction"] for e in got} >= {"sync_read", "read", "fast_sync_read", "status"}
    with pytest.raises(InputError, match="no item 'Goal Postion' on XM430-W350; did you mean 'Goal Position'"):
        entries(DATA, item="Goal Postion", model="XM430-W350")


def test_errors_only():
    got = entries(DATA, errors_only=True)
    assert all(is_error(e) for e in got)
    reasons = {e["kind"] if e["kind"] == "skipped" else ("crc" if not e["crc_ok"] else "flag") for e in got}
    assert reasons == {"skipped", "crc", "flag"}
    assert any(e.get("retry_of") is not None for e in got) and any(e.get("unsolicited") for e in got)


def test_instruction_names():
    assert instruction_names(["write", "Sync Write", "sync-read", "0x82", "status", "85"]) == [
        "write", "sync_write", "sync_read", "sync_read", "status", "status",
    ]
    with pytest.raises(InputError, match="unknown instruction 'teleport'; use one of: "):
        instruction_names(["teleport"])


def test_fast_status_decoding_equals_decode_fields():
    # the replies of the bench stream, decoded by the fast path and by protocol.decode_fields
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
    from bench_decode import realistic_stream

    checked = 0
    for record in iter_records([(realistic_stream(300_000), None)]):
        packet = getattr(record.event, "packet", None)
        if isinstance(packet, StatusPacket):
            entry = record_entry(record)
            fields, problem = decode_fields(packet, record.request)
            assert (entry["fields"], entry["problem"]) == (fields, problem)
            checked += 1
    assert checked > 5000


def test_units_and_signed_values_named():
    from dxlcli.protocol import builders as b, encode

    data = encode(b.ping(1)) + s.status(1, b"\xfc\x03\x34") + encode(b.write(1, 116, s.le(-1024))) + encode(b.read(1, 132, 4)) + s.status(1, s.le(2048))
    namer = stream_namer(None)
    got = [e for _, e in decode_records(chunks(data), namer, units=True)]
    write = got[2]
    assert write["fields"]["item"] == "Goal Position" and write["fields"]["item_value"] == -1024
    assert write["fields"]["unit"] == "deg" and write["fields"]["value_in_unit"] == pytest.approx(-90.112)
    assert write["summary"].startswith("Write Goal Position = -1024 (-90.112 deg) to ID 1")
    assert got[4]["summary"].startswith("Status from ID 1: Present Position (132) = 2048 (180.224 deg)")


def _bench_stream(size: int) -> bytes:
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
    from bench_decode import realistic_stream

    return realistic_stream(size)


def _odd_replies() -> bytes:
    """Replies the one-pass path must hand back or get right: wrong sizes, errors, IDs not asked, a request with a twin ID."""
    from dxlcli.protocol import builders as b, crc16, encode

    out = encode(b.ping(2)) + s.status(2, b"\xfc\x03\x34")  # ID 2 is an XM430-W350 from here on
    out += encode(b.sync_read(132, 4, [1, 2])) + s.status(1, s.le(-5)) + s.status(2, b"\x01\x02") + s.status(7, s.le(9))
    out += encode(b.read(2, 126, 2)) + s.status(2, b"\x10\x80", 0x80) + encode(b.read(2, 10, 1)) + s.status(2, b"", 0x04)
    out += encode(b.read(2, 65, 1)) + s.status(2, b"\x01\x02\x03")  # more than asked
    out += encode(b.read(2, 126, 2)) + s.status(2, s.le(5))  # Present Current asked; 4 bytes reach Present Velocity
    out += encode(b.bulk_read([(2, 132, 4), (1, 146, 1)])) + s.status(2, s.le(4000)) + s.status(1, b"\x28")
    twin = bytes.fromhex("FF FF FD 00 FE 09 00 82 84 00 04 00 01 01")  # ID 1 listed twice: no layout
    twin += crc16(twin).to_bytes(2, "little")
    out += twin + s.status(1, s.le(3)) + s.status(1, s.le(4))
    out += encode(b.sync_write(116, 4, {2: s.le(-100), 5: s.le(7)}))  # ID 2 named, ID 5 not
    out += encode(b.sync_write(64, 1, {2: b"\x01"})) + encode(b.sync_write(0, 10, {2: bytes(10)}))  # one byte; too long for a value
    return out + encode(InstructionPacket(0xFE, 0x83, bytes.fromhex("74 00 04 00 02 01 02 03 04 02 01 02 03 04")))  # ID 2 twice


@pytest.mark.parametrize("units", [False, True])
def test_one_pass_read_replies_and_sync_writes_equal_the_general_path(monkeypatch, units):
    from dxlcli.capture import decode as capture_decode

    data = _odd_replies() + DATA + _bench_stream(150_000)

    def decoded():
        return [e for _, e in decode_records(chunks(data), stream_namer(None), units=units)]

    fast = decoded()
    monkeypatch.setattr(capture_decode, "_read_reply", lambda *args: None)
    monkeypatch.setattr(capture_decode, "_sync_write", lambda *args: None)
    general = decoded()
    assert fast == general
    assert [list(e) for e in fast] == [list(e) for e in general]  # the same key order: the JSON is the same text
    named = [e for e in fast if e["kind"] == "status" and "item" in (e["fields"] or {})]
    assert len(named) > 1000 and any(e["problem"] for e in fast if e["kind"] == "status")
    writes = [e for e in fast if e.get("instruction") == "sync_write"]
    assert any("item" in w for e in writes for w in e["fields"]["writes"]) and any(e["problem"] for e in writes)


FILTERS = [
    {"ids": [3]}, {"ids": [2, 254]}, {"ids": [9]}, {"errors_only": True}, {"ids": [1], "errors_only": True},
    {"ids": [3], "instructions": ["sync-write"]}, {"item": "Present Position"}, {"errors_only": True, "item": "Present Position"},
    {"instructions": ["read"]}, {"instructions": ["status"]}, {"instructions": ["write", "sync-read"], "errors_only": True},
    {"instructions": ["read"], "ids": [2]}, {"instructions": ["ping"]}, {"instructions": ["bulk-read", "status"], "ids": [1]},
    {"item": "Goal Position"}, {"item": "Goal Position", "instructions": ["sync-write", "write"]},
    {"item": "Present Position", "ids": [2]}, {"item": "Present Temperature", "errors_only": True}, {"item": "ID"},
    {"item": "Present Velocity"},
]


@pytest.mark.parametrize("options", FILTERS, ids=lambda o: ",".join(f"{k}={v}" for k, v in o.items()))
def test_records_decided_before_decoding_give_what_the_filter_gives_on_entries(monkeypatch, options):
    data = _odd_replies() + DATA + _bench_stream(60_000)

    def run():
        namer = stream_namer(None)
        decode = DecodeRun(namer, EntryFilter(namer=namer, **options), summary=True)
        shown = list(decode.entries(iter_records(chunks(data))))
        return shown, decode.summary(), decode.clean, decode.item_unknown()

    early = run()
    monkeypatch.setattr(EntryFilter, "decide", lambda self, record: None)
    assert early == run()
    shown = early[0]
    assert (not shown) if options.get("ids") == [9] else (0 < len(shown) < 5000)
