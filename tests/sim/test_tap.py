"""`dxl sim serve --tap`: a listen-only pty with every byte of the line, for `dxl sniff`.

The server, the sniffer and the client are three processes, as on a bench
with two adapters: `dxl sim serve BUS --link L --tap T --timing wire`, then
`dxl sniff --port T --json` listening, while this process drives L with the
Bus (another client). The sniffer must hear both directions, in order, paired.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="ptys are posix")

REPO = Path(__file__).resolve().parents[2]
WAIT_S = 10.0


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    return env


def _stop(process):
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture
def tapped(tmp_path):
    link, tap = tmp_path / "ttyDXL", tmp_path / "ttyTAP"
    server = subprocess.Popen(
        [sys.executable, "-m", "dxlcli", "sim", "serve", "--link", str(link), "--tap", str(tap), "--timing", "wire"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=_env(), cwd=str(tmp_path),
    )
    try:
        deadline = time.monotonic() + WAIT_S
        while not (link.exists() and tap.exists()):
            if server.poll() is not None:
                pytest.fail(f"dxl sim serve exited {server.returncode}: {server.stderr.read().decode()}")
            if time.monotonic() > deadline:
                pytest.fail("dxl sim serve made no links in time")
            time.sleep(0.02)
        yield link, tap
    finally:
        _stop(server)
        server.stderr.close()
        assert not link.exists() and not tap.exists(), "the server removes its links when it stops"


def test_sniff_on_the_tap_hears_another_clients_traffic_both_ways(tapped, tmp_path):
    from dxlcli.ops.connect import connect

    link, tap = tapped
    sniffer = subprocess.Popen(
        [sys.executable, "-m", "dxlcli", "sniff", "--port", str(tap), "--duration", "3", "--json", "--quiet"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=_env(), cwd=str(tmp_path),
    )
    try:
        time.sleep(1.0)  # the sniffer's interpreter starts and opens the tap
        bus = connect(str(link), 57600)
        try:
            bus.ping(1)
            bus.write(1, 116, (1500).to_bytes(4, "little"))  # Goal Position
            position = int.from_bytes(bus.read(1, 116, 4), "little")
            assert bus.probe(9) is None  # nobody there
        finally:
            bus.close()
        out, err = sniffer.communicate(timeout=15)
    finally:
        _stop(sniffer)
    assert sniffer.returncode in (0, 1), err.decode()
    entries = [json.loads(line) for line in out.decode().splitlines() if line.strip()]
    seen = [(e["kind"], e["id"], e["instruction"]) for e in entries]
    assert seen[:6] == [
        ("instruction", 1, "ping"), ("status", 1, "status"),
        ("instruction", 1, "write"), ("status", 1, "status"),
        ("instruction", 1, "read"), ("status", 1, "status"),
    ], seen
    assert ("instruction", 9, "ping") in seen and ("status", 9, "status") not in seen
    read_reply = entries[5]
    assert read_reply["reply_to"] == entries[4]["index"] and read_reply["fields"]["value"] == position == 1500
    assert all(e["crc_ok"] for e in entries if e["kind"] != "skipped")
    times = [e["time"] for e in entries]
    assert times == sorted(times)


def test_a_tap_nobody_reads_never_stalls_the_bus(tapped):
    from dxlcli.ops.connect import connect

    link, _ = tapped
    bus = connect(str(link), 57600)
    try:
        # 400 pings move 9,600 bytes: more than a pty holds unread (4 KiB), so the tap must drop, not block
        replies = [bus.ping(1) for _ in range(400)]
    finally:
        bus.close()
    assert len(replies) == 400 and all(r.model_number == 1020 for r in replies)


def test_sniff_starts_listening_when_it_opens_the_tap(tapped, tmp_path):
    """Traffic from before the sniffer started sits in the tap's buffer; it must not be replayed (pyserial's posix
    open flushes it too; open_listen_port flushes for every port kind)."""
    from dxlcli.ops.connect import connect

    link, tap = tapped
    bus = connect(str(link), 57600)
    try:
        for _ in range(5):
            bus.ping(2)
        sniffer = subprocess.Popen(
            [sys.executable, "-m", "dxlcli", "sniff", "--port", str(tap), "--duration", "2.5", "--json", "--quiet"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=_env(), cwd=str(tmp_path),
        )
        try:
            time.sleep(1.0)
            bus.ping(1)
            out, err = sniffer.communicate(timeout=15)
        finally:
            _stop(sniffer)
    finally:
        bus.close()
    ids = {json.loads(line)["id"] for line in out.decode().splitlines() if line.strip()}
    assert ids == {1}, (ids, err.decode())
