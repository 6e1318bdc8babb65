"""Every input format gives back the exact bytes (and times) of a capture built from known packets."""

import io
import shutil
import subprocess

import pytest

from dxlcli.capture import INPUT_FORMATS, open_capture
from dxlcli.capture.detect import SAMPLE_BYTES
from dxlcli.capture.hexdump import dump_chunks
from dxlcli.errors import InputError
from tests.capture import streams as s

BUS, MARKS = s.control_loop()
DATA = bytes(BUS.data)
TIMES = BUS.times


def read_all(blob: bytes, fmt: str = "auto", sample_rate=None):
    capture = open_capture(io.BytesIO(blob), fmt, "test", sample_rate)
    data = bytearray()
    times = []
    for chunk, marks in capture.chunks():
        if marks is not None:
            times += [(len(data) + offset, t) for offset, t in marks]
        data += chunk
    return capture, bytes(data), times


def per_byte(times, size):
    """Expand (offset, time) marks into one time per byte."""
    out, j = [], 0
    for i in range(size):
        while j + 1 < len(times) and times[j + 1][0] <= i:
            j += 1
        out.append(times[j][1])
    return out


TEXT_FORMATS = [
    ("spaced hex", lambda: s.hex_lines(DATA), "hex"),
    ("unspaced hex", lambda: s.hex_lines(DATA, 20, "unspaced"), "hex"),
    ("0x comma hex", lambda: s.hex_lines(DATA, 12, "0x"), "hex"),
    ("one long line", lambda: s.spaced(DATA) + "\n", "hex"),
    ("xxd", lambda: s.xxd(DATA), "dump"),
    ("xxd -g1", lambda: s.xxd(DATA, 1), "dump"),
    ("xxd -g4 -c 24", lambda: s.xxd(DATA, 4, 24), "dump"),
    ("hexdump -C", lambda: s.hexdump_c(DATA), "dump"),
    ("hexdump", lambda: s.hexdump_words(DATA), "dump"),
    ("od -A x -t x1z", lambda: s.od_x1z(DATA), "dump"),
]


@pytest.mark.parametrize("name,make,kind", TEXT_FORMATS, ids=[f[0] for f in TEXT_FORMATS])
def test_text_formats_give_the_bytes(name, make, kind):
    capture, data, times = read_all(make().encode())
    assert capture.format == kind and not capture.timed
    assert data == DATA


@pytest.mark.parametrize(
    "text",
    ["00, 01, 02, 03\n10, 11, 12, 13\n", "0.5, 1.5\n", "fffffd0001030001194e\n000000000000\n", "00000000 00000000\n"],
)
def test_hex_text_that_looks_like_other_formats_stays_hex(text):
    assert open_capture(io.BytesIO(text.encode()), "auto", "test").format == "hex"


def test_binary_detected_and_forced():
    capture, data, _ = read_all(DATA)
    assert capture.format == "bin" and data == DATA
    capture, data, _ = read_all(b"FF FF", "bin")
    assert data == b"FF FF"


CSV_FORMATS = [
    ("Saleae Logic 2", lambda: s.logic2_csv(DATA, TIMES), None, 0.0),
    ("Saleae Logic 1", lambda: s.logic1_csv(DATA, TIMES), None, 0.0),
    ("PulseView table", lambda: s.pulseview_csv(DATA, TIMES), None, 0.0),
    ("sigrok-cli", lambda: s.sigrok_lines(DATA, TIMES), 1e8, 0.0),
    ("no header", lambda: s.headerless_csv(DATA, TIMES), None, 0.0),
    ("ISO 8601 times", lambda: s.iso_csv(DATA, TIMES), None, s.ISO_BASE),
]


@pytest.mark.parametrize("name,make,rate,base", CSV_FORMATS, ids=[f[0] for f in CSV_FORMATS])
def test_csv_formats_keep_bytes_and_times(name, make, rate, base):
    capture, data, times = read_all(make().encode(), sample_rate=rate)
    assert capture.format == "csv" and capture.timed
    assert data == DATA
    got = per_byte(times, len(DATA))
    assert got == pytest.approx([base + t for t in TIMES], abs=2e-6)


def test_sniff_save_rows_hold_several_bytes():
    capture, data, times = read_all(s.sniff_save(DATA, TIMES).encode())
    assert capture.format == "csv" and data == DATA
    assert times[:2] == [(0, pytest.approx(TIMES[0])), (7, pytest.approx(TIMES[7]))]


def test_csv_forced_and_decimal_values():
    text = "time,data\n0.1,255\n0.2,255\n0.3,253\n0.4,0\n"
    capture, data, _ = read_all(text.encode(), "csv")
    assert data == b"\xff\xff\xfd\x00"


def test_csv_skips_rows_of_other_types():
    text = 'name,type,start_time,duration,data\n"A","data",0.1,1e-5,0xFF\n"A","error",0.2,1e-5,\n"A","data",0.3,1e-5,0x01\n'
    _, data, times = read_all(text.encode())
    assert data == b"\xff\x01" and [t for _, t in times] == [0.1, 0.3]


def test_sigrok_without_a_rate_gives_no_times_and_says_so():
    capture, data, times = read_all(s.sigrok_lines(DATA, TIMES).encode())
    assert data == DATA and times == [] and not capture.timed
    assert "give --sample-rate" in capture.notes[0]


def test_hexdump_star_lines_are_expanded():
    data = bytes(range(16)) + b"\x00" * 64 + b"\xff\xff\xfd\x00\x01\x03\x00\x01\x19\x4e"
    text = s.hexdump_c(data)
    assert "*" in text
    assert read_all(text.encode())[1] == data


def test_hexdump_words_odd_length_is_trimmed():
    data = DATA[:25]
    assert read_all(s.hexdump_words(data).encode())[1] == data


@pytest.mark.skipif(not (shutil.which("xxd") and shutil.which("hexdump") and shutil.which("od")), reason="needs xxd, hexdump, od")
@pytest.mark.parametrize("argv", [["xxd"], ["xxd", "-g1"], ["xxd", "-a"], ["hexdump", "-C"], ["hexdump"], ["od", "-A", "x", "-t", "x1z"]], ids=" ".join)
def test_real_tools_output(tmp_path, argv):
    path = tmp_path / "capture.bin"
    data = DATA + b"\x00" * 64 + DATA[:33]
    path.write_bytes(data)
    text = subprocess.run(argv + [str(path)], capture_output=True, check=True).stdout
    assert read_all(text)[1] == data


def test_large_text_streams_in_chunks():
    data = DATA * 400  # well over the detection sample and a hex block
    text = s.hex_lines(data).encode()
    assert len(text) > 2 * SAMPLE_BYTES
    capture = open_capture(io.BytesIO(text), "auto", "test")
    chunks = [c for c, _ in capture.chunks()]
    assert len(chunks) > 1 and b"".join(chunks) == data


@pytest.mark.parametrize(
    "blob,fmt,message",
    [
        (b"FF FF\nFD 0Z\n", "auto", "test: not hex at line 2, column 5: 'Z'"),
        (b"FF 0Z\n", "hex", "test: not hex at column 5: 'Z'"),
        (b"FF FFF\n", "hex", "test: odd number of hex digits in 'FFF' at column 4; write each byte as two digits"),
        (b"\xff\xff\xfd\x00", "hex", "test: not hex text (binary bytes); use --format bin"),
        (b"\xff\xff\xfd\x00", "csv", "test: not text (binary bytes), so not csv output; use --format bin"),
        (b"just words here\n", "csv", "test: no time and data columns found"),
        (b"time,data\n0.1,FF\nsoon,FF\n", "auto", "test: row 3: time 'soon' is not a number of seconds or a date-time"),
        (b"time,data\n0.1,FF\n0.2,ZZ\n", "auto", "test: row 3: data 'ZZ' is not a byte in hex or decimal"),
        (b"00000000: ffff fd00  ...\nnot a dump line\n", "xxd", "test: line 2 is not a dump line (no offset column)"),
    ],
)
def test_bad_input_names_the_place(blob, fmt, message):
    with pytest.raises(InputError) as caught:
        read_all(blob, fmt)
    assert str(caught.value).startswith(message)


def test_unknown_format_refused():
    with pytest.raises(InputError, match="unknown capture format 'pcap'"):
        open_capture(io.BytesIO(b""), "pcap")
    assert "auto" in INPUT_FORMATS


def test_dump_lines_without_data_ignored():
    assert b"".join(c for c, _ in dump_chunks(["00000000: ffff  ..\n", "\n", "00000002\n"])) == b"\xff\xff"
