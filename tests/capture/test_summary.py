"""--summary counters, the entry filters, and the fast status decoding against decode_fields."""

import io
import json

import pytest

from dxlcli.capture import iter_records, open_capture
from dxlcli.errors import InputError
from dxlcli.ops.capture_summary import CaptureSummary, EntryFilter, instruction_names, is_error
from dxlcli.ops.frames import decode_records, record_entry
from dxlcli.ops.naming import stream_namer
from dxlcli.protocol import StatusPacket, decode_fields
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
    assert write["fields"]["unit"] == "deg" and write["fields"]["unit_value"] == pytest.approx(-90.112)
    assert write["summary"].startswith("Write Goal Position = -1024 (-90.112 deg) to ID 1")
    assert got[4]["summary"].startswith("Status from ID 1: Present Position (132) = 2048 (180.224 deg)")
