"""`dxl frame encode|decode`: every form, JSON fields, exit codes, bad input."""

import json

import pytest

from tests import vectors as v
from tests.conftest import make_runner, stderr_of


def run(*args, input=None):
    from dxlcli.cli import cli

    return make_runner().invoke(cli, list(args), catch_exceptions=False, prog_name="dxl", input=input)


def spaced(data: bytes) -> str:
    return data.hex(" ").upper()


@pytest.mark.parametrize(
    "args,wire",
    [
        (["ping", "1"], v.PING_1),
        (["ping", "broadcast"], v.PING_BROADCAST),
        (["read", "1", "132", "4"], v.READ_1_132_4),
        (["write", "1", "116", "00020000"], v.WRITE_1_116_512),
        (["write", "1", "116", "00", "02", "00", "00"], v.WRITE_1_116_512),
        (["write", "1", "0x74", "0x00,0x02,0x00,0x00"], v.WRITE_1_116_512),
        (["reg-write", "1", "104", "C8000000"], v.REG_WRITE_1_104_200),
        (["action", "1"], v.ACTION_1),
        (["factory-reset", "1", "0x01"], v.FACTORY_RESET_1_01),
        (["factory-reset", "1", "keep-id"], v.FACTORY_RESET_1_01),
        (["reboot", "1"], v.REBOOT_1),
        (["clear", "1"], v.CLEAR_1),
        (["sync-read", "132", "4", "1", "2"], v.SYNC_READ_132_4_1_2),
        (["sync-write", "116", "4", "1:96000000", "2:AA000000"], v.SYNC_WRITE_116_4),
        (["bulk-read", "1:144:2", "2:146:1"], v.BULK_READ),
        (["bulk-write", "1:32:A000", "2:31:50"], v.BULK_WRITE),
        (["status", "1", "0", "06 04 26"], v.PING_1_STATUS),
        (["status", "1", "0"], v.WRITE_1_STATUS),
    ],
)
def test_encode_prints_the_vector(args, wire):
    result = run("frame", "encode", *args)
    assert result.exit_code == 0, stderr_of(result)
    assert result.stdout == spaced(wire) + "\n"


def test_encode_fast_forms():
    result = run("frame", "encode", "fast-sync-read", "132", "4", "1", "2")
    assert result.stdout.split()[7] == "8A"
    result = run("frame", "encode", "fast-bulk-read", "1:132:4", "2:146:1", "--json")
    document = json.loads(result.stdout)
    assert document["instruction"] == "fast_bulk_read" and document["instruction_code"] == 0x9A


def test_encode_json_fields():
    document = json.loads(run("frame", "encode", "write", "1", "116", "00020000", "--json").stdout)
    assert document == {
        "hex": spaced(v.WRITE_1_116_512),
        "length": 16,
        "id": 1,
        "instruction": "write",
        "instruction_code": 3,
        "params": "74 00 00 02 00 00",
        "crc": "CA 89",
        "stuffed": False,
    }


def test_encode_item_name_and_number_with_model():
    result = run("frame", "encode", "write", "1", "Goal Position", "512", "--model", "XM430-W350")
    assert result.stdout.strip() == spaced(v.WRITE_1_116_512)
    result = run("frame", "encode", "read", "1", "present_position", "4", "--model", "xm430w350")
    assert result.stdout.strip() == spaced(v.READ_1_132_4)
    result = run("frame", "encode", "write", "1", "Goal Position", "-1", "--model", "XM430-W350")
    assert result.stdout.split()[10:14] == ["FF", "FF", "FF", "FF"]


def test_encode_stuffs():
    document = json.loads(run("frame", "encode", "write", "1", "116", "FFFFFD00", "--json").stdout)
    assert document["stuffed"] is True and "FF FF FD FD 00" in document["hex"]


@pytest.mark.parametrize(
    "args,message",
    [
        (["ping", "300"], "Error: ID 300 is out of range; use 0..252 or 254 (broadcast)"),
        (["read", "1", "132"], "Error: read takes ID ADDRESS LENGTH; got 2 argument(s)"),
        (["write", "1", "116", "0G"], "Error: DATA: not hex at column 2: 'G'"),
        (["write", "1", "Goal Position", "512"], "Error: ADDRESS 'Goal Position' is not a number; to use an item name, say which model with --model"),
        (["bulk-read", "1:2"], "Error: '1:2' is not of the form ID:ADDRESS:LENGTH"),
        (["sync-write", "116", "4", "1:0000"], "Error: sync write data for ID 1 is 2 bytes; every device needs exactly 4"),
        (["teleport", "1"], "Error: unknown instruction 'teleport'; use one of: ping, read, write, reg-write, action, factory-reset, reboot, clear, sync-read, fast-sync-read, sync-write, bulk-read, fast-bulk-read, bulk-write, status"),
    ],
)
def test_encode_bad_input(args, message):
    result = run("frame", "encode", *args)
    assert result.exit_code == 2
    assert stderr_of(result).strip() == message


def test_decode_arguments_block():
    result = run("frame", "decode", spaced(v.WRITE_1_116_512), "--model", "XM430-W350")
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert lines[0] == "@0 instruction :: Write Goal Position = 512 to ID 1"
    assert "    CRC ok (CA 89), not stuffed" in lines


def test_decode_json_fields_and_pairing():
    stream = v.PING_1 + v.PING_1_STATUS + v.READ_1_132_4 + v.READ_1_STATUS_166
    result = run("frame", "decode", "--json", input=spaced(stream))
    entries = json.loads(result.stdout)
    assert result.exit_code == 0
    first = entries[0]
    for key in ("kind", "id", "instruction", "instruction_code", "params", "crc_ok", "stuffed", "raw", "fields"):
        assert key in first
    assert (first["kind"], first["id"], first["instruction"], first["instruction_code"]) == ("instruction", 1, "ping", 1)
    status = entries[1]
    assert status["kind"] == "status" and status["error"] == 0 and status["reply_to"] == 0
    assert status["fields"]["model_number"] == 1030
    reply = entries[3]
    assert reply["fields"]["value"] == 166 and reply["summary"] == "Status from ID 1: Present Position (132) = 166"


def test_decode_bad_crc_shows_no_values_and_exits_1():
    corrupt = bytearray(v.READ_1_STATUS_166)
    corrupt[-1] ^= 0xFF
    result = run("frame", "decode", "--json", spaced(v.READ_1_132_4), spaced(bytes(corrupt)))
    assert result.exit_code == 1
    bad = json.loads(result.stdout)[1]
    assert bad["crc_ok"] is False and bad["params"] is None and bad["fields"] is None
    assert bad["crc_expected"] == "0xC08C" and bad["crc_received"] == "0x3F8C"


def test_decode_skipped_bytes_and_exit_1():
    result = run("frame", "decode", "--json", "00 11", spaced(v.PING_1))
    entries = json.loads(result.stdout)
    assert result.exit_code == 1
    assert entries[0] == {"kind": "skipped", "offset": 0, "raw": "00 11", "length": 2, "reason": "no packet header (FF FF FD 00) in these bytes", "reason_code": "garbage", "index": 0}


@pytest.mark.parametrize(
    "text",
    [
        "FFFFFD000103000119 4E",
        "0xFF,0xFF,0xFD,0x00,0x01,0x03,0x00,0x01,0x19,0x4E",
        "ff ff fd 00\n01 03 00 01 19 4e\n",
        "[0xff, 0xff, 0xfd, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4e]",
    ],
)
def test_decode_hex_shapes_from_stdin(text):
    result = run("frame", "decode", "--json", input=text)
    assert result.exit_code == 0
    assert json.loads(result.stdout)[0]["raw"] == spaced(v.PING_1)


def test_decode_binary_file(tmp_path):
    capture = tmp_path / "capture.bin"
    capture.write_bytes(v.PING_1 + v.PING_1_STATUS)
    result = run("frame", "decode", "--file", str(capture), "--json")
    assert [e["kind"] for e in json.loads(result.stdout)] == ["instruction", "status"]


def test_decode_names_items_from_a_ping_reply_seen_earlier():
    stream = v.PING_1 + v.PING_1_STATUS + v.WRITE_1_116_512
    result = run("frame", "decode", "--json", spaced(stream))
    assert json.loads(result.stdout)[2]["summary"] == "Write Goal Position = 512 to ID 1"


def test_decode_not_hex_names_the_place():
    result = run("frame", "decode", "FF", "FG")
    assert result.exit_code == 2
    assert stderr_of(result).strip() == "Error: argument 2 ('FG'): not hex at column 2: 'G'"
    result = run("frame", "decode", input="FF FF\nFD 0Z\n")
    assert result.exit_code == 2 and stderr_of(result).strip() == "Error: stdin: not hex at line 2, column 5: 'Z'"


def test_decode_missing_file():
    result = run("frame", "decode", "--file", "/nonexistent/capture.bin")
    assert result.exit_code == 2 and stderr_of(result).strip() == "Error: cannot read /nonexistent/capture.bin: No such file or directory"


def test_decode_stuffed_packet_is_marked():
    wire = bytes.fromhex(json.loads(run("frame", "encode", "write", "1", "116", "FFFFFD00", "--json").stdout)["hex"])
    entry = json.loads(run("frame", "decode", "--json", spaced(wire)).stdout)[0]
    assert entry["stuffed"] is True and entry["fields"]["data"] == "FF FF FD 00"
