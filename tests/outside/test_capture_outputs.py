"""`dxl frame decode`'s output, run as a user runs it, against the general path computed here.

The command takes the fast paths (capture.counting for --summary,
capture.templated and capture.shapes for every other mode); the expected output comes from the
general path (a record per packet, an entry per record, the writer's own
entry_text; CaptureSummary.add_all), on a capture with damage, retries and
silence and a stretch of the bench's mixed stream. Run once, not per parser
mode: the command chooses its own (the C speed-ups when they are built).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from tests.capture.test_counting import cut as counting_cut
from tests.capture.test_counting import general as counted_generally
from tests.capture.test_counting import retries_and_silence
from tests.capture.test_shapes import NAMED, _bench, cut, general, signed_and_odd


@pytest.mark.parametrize("mode", [["--format", "jsonl"], ["--json"], [], ["--units"]], ids=["jsonl", "json", "text", "units"])
def test_dxl_frame_decode_writes_what_the_general_path_writes(tmp_path, mode):
    """From the outside: the installed command's output, byte for byte, against the general path."""
    data = NAMED + signed_and_odd() + _bench("mixed", 60_000)
    capture = tmp_path / "capture.bin"
    capture.write_bytes(data)
    command = [sys.executable, "-m", "dxlcli", "frame", "decode", "--file", str(capture), *mode]
    if mode == ["--json"]:
        command = [sys.executable, "-m", "dxlcli", "--json", "frame", "decode", "--file", str(capture)]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert done.returncode == 1, done.stderr  # the stream has damaged packets
    chunks = cut(data, range(65536, len(data), 65536))
    expected = general(chunks, "jsonl" if mode[:1] == ["--format"] else "json" if mode == ["--json"] else "text", units=mode == ["--units"])
    assert done.stdout == expected
    if mode == ["--json"]:
        assert len(json.loads(done.stdout)) > 3000


@pytest.mark.parametrize("pure", ["", "1"], ids=["as-installed", "pure-python"])
def test_dxl_frame_decode_summary_is_the_general_paths_document(tmp_path, pure):
    """From the outside: the installed command's --summary equals what the general path counts, with the C
    speed-ups where they are built and without them (capture.count_loop), as with no compiler at install."""
    data = retries_and_silence() + _bench("mixed", 80_000) + _bench("loop", 40_000)
    capture = tmp_path / "capture.bin"
    capture.write_bytes(data)
    env = {**os.environ, "DXLCLI_PURE_PYTHON": pure}
    done = subprocess.run([sys.executable, "-m", "dxlcli", "frame", "decode", "--file", str(capture), "--summary", "--json"],
                          capture_output=True, text=True, timeout=60, env=env)
    assert done.returncode == 1, done.stderr  # the stream has damaged packets
    document = json.loads(done.stdout)
    expected = counted_generally(counting_cut(data, range(65536, len(data), 65536)))[1]
    expected["format"] = document["format"]
    assert document == expected
