"""`dxl sniff` against the simulator driven by another client.

A pty or a sim:// port delivers replies only to the port that wrote, so a
second listener cannot be attached to either. The line here is pyserial's
``loop://``: whatever is written to it comes back out of its reads. A thread
plays the other client: it writes each instruction, hands it to the
simulated bus (SimBus.transact, the code behind sim://) and writes the
servos' replies after a return delay, so the sniffer hears both directions
of one half-duplex line, as a second adapter on a real bus would.
"""

import json
import re
import threading
import time

import pytest
import serial

from dxlcli.capture import ListenOnly
from dxlcli.capture.decode import record_entry
from dxlcli.ops import sniff as sniffing
from dxlcli.protocol import builders as b
from dxlcli.protocol import encode
from dxlcli.sim import buses
from tests.conftest import make_runner, stderr_of

STEPS = [
    b.ping(1),
    b.read(1, 132, 4),  # Present Position
    b.sync_read(132, 4, [1, 2]),
    b.write(1, 116, (1024).to_bytes(4, "little")),
    b.read(1, 116, 4),  # Goal Position, now 1024
    b.ping(9),  # nobody there: no reply
]


class OtherClient(threading.Thread):
    """The host program on the same line: instructions, then the simulated servos' replies."""

    def __init__(self, line, bus, start_s=0.1, gap_s=0.02, baud=57600, steps=STEPS):
        super().__init__(daemon=True)
        self.line, self.bus, self.start_s, self.gap_s, self.baud = line, bus, start_s, gap_s, baud
        self.steps = steps
        self.sent = []

    def run(self):
        time.sleep(self.start_s)
        for packet in self.steps:
            data = encode(packet)
            self.line.write(data)
            self.sent.append(data)
            for _, reply in self.bus.transact(data, self.baud):
                time.sleep(0.003)  # return delay plus the USB adapter's latency
                self.line.write(reply)
                self.sent.append(reply)
            time.sleep(self.gap_s)


@pytest.fixture
def line():
    port = serial.serial_for_url("loop://", timeout=0)
    yield port
    port.close()


@pytest.fixture
def sim_bus(bench):
    return buses.get_bus(str(bench))


class Spy:
    """A port that counts writes: the sniffer must make none."""

    def __init__(self, port):
        self.port, self.writes = port, 0

    def read(self, size=1):
        return self.port.read(size)

    @property
    def in_waiting(self):
        return self.port.in_waiting

    @property
    def timeout(self):
        return self.port.timeout

    @timeout.setter
    def timeout(self, value):
        self.port.timeout = value

    def write(self, data):
        self.writes += 1
        return self.port.write(data)

    def close(self):
        pass


def heard_all(client, sniffer, timeout_s=10.0):
    """A stop condition: the client has finished and the sniffer heard every byte it sent (or ``timeout_s`` passed)."""
    deadline = time.monotonic() + timeout_s

    def stop():
        if time.monotonic() > deadline:
            return True
        return not client.is_alive() and sniffer.bytes_in >= sum(len(data) for data in client.sent)

    return stop


def sniff_cli(monkeypatch, line, *args, client=None):
    """Run `dxl sniff` on ``line``; with ``client``, it stops once it heard all the client sent (not after a fixed time)."""
    from dxlcli.cli import cli

    spy = Spy(line)
    monkeypatch.setattr(sniffing, "open_listen_port", lambda url, baud: ListenOnly(spy))
    if client is not None:
        class UntilHeard(sniffing.Sniffer):
            def records(self, stop=None):
                done = heard_all(client, self)
                return super().records(lambda: done() or (stop is not None and stop()))

        monkeypatch.setattr(sniffing, "Sniffer", UntilHeard)
    result = make_runner().invoke(cli, ["--port", "loop://", "sniff", *args], catch_exceptions=False, prog_name="dxl")
    return result, spy


def test_sniffer_hears_both_directions_and_pairs_them(line, sim_bus):
    client = OtherClient(line, sim_bus)
    client.start()
    sniffer = sniffing.Sniffer(line)
    records = list(sniffer.records(heard_all(client, sniffer))) + sniffer.finish()
    assert not client.is_alive()
    entries = [record_entry(r) for r in records]
    assert b"".join(bytes.fromhex(e["raw"]) for e in entries) == b"".join(client.sent)
    kinds = [(e["kind"], e["id"]) for e in entries]
    assert kinds == [
        ("instruction", 1), ("status", 1),
        ("instruction", 1), ("status", 1),
        ("instruction", 254), ("status", 1), ("status", 2),
        ("instruction", 1), ("status", 1),
        ("instruction", 1), ("status", 1),
        ("instruction", 9),
    ]
    assert [e["reply_to"] for e in entries if e["kind"] == "status"] == [0, 2, 4, 4, 7, 9]
    assert entries[10]["fields"]["value"] == 1024
    assert entries[11]["missing_replies"] == [9]
    assert all(e["time"] is not None for e in entries)
    # after its request's start, never before (no speed asked); 0 when a loaded machine read the reply in the same
    # read() as its request (a live read times its bytes as one row)
    for reply in (e for e in entries if e["kind"] == "status"):
        assert 0 <= reply["latency_s"] <= reply["time"] - entries[reply["reply_to"]]["time"] + 1e-6, reply


def test_listen_port_cannot_write():
    port = sniffing.open_listen_port("loop://", 57600)
    try:
        assert isinstance(port, ListenOnly)
        with pytest.raises(RuntimeError, match="a sniffer never transmits"):
            port.write(b"\x00")
    finally:
        port.close()


def test_sniff_command_json_summary_and_save(monkeypatch, line, sim_bus, tmp_path, bench):
    saved = tmp_path / "bus.csv"
    client = OtherClient(line, sim_bus)
    client.start()
    result, spy = sniff_cli(monkeypatch, line, "--baud", "57600", "--duration", "30", "--json", "--summary", "--save", str(saved), "--bus", str(bench),
                            client=client)
    assert result.exit_code == 0, stderr_of(result)
    assert spy.writes == 0
    *packets, summary = [json.loads(text) for text in result.stdout.splitlines()]
    assert [p["instruction"] for p in packets][:4] == ["ping", "status", "read", "status"]
    assert packets[3]["summary"].startswith("Status from ID 1: Present Position (132) = ")
    assert summary["format"] == "live, loop:// at 57600 bps" and summary["missing_replies"] == 1
    assert summary["by_id"]["1"]["latency_s"]["count"] == 5
    assert "listening on loop:// at 57600 bps (never transmitting)" in stderr_of(result)
    # the saved capture decodes to the same packets, with the same times
    text = saved.read_text()
    assert text.startswith("# dxl sniff loop:// at 57600 bps, started ") and "\ntime,data\n" in text
    from dxlcli.cli import cli

    again = make_runner().invoke(cli, ["frame", "decode", "--file", str(saved), "--json", "--bus", str(bench)], catch_exceptions=False)
    replay = json.loads(again.stdout)
    keep = ("raw", "summary", "reply_to", "time", "latency_s", "missing_replies")
    assert [{k: e.get(k) for k in keep} for e in replay] == [{k: p.get(k) for k in keep} for p in packets]


@pytest.mark.parametrize("mode", [["--view", "detail"], ["--json"]], ids=["text", "jsonl"])
def test_sniff_writes_what_the_general_path_writes_of_its_saved_capture(monkeypatch, line, sim_bus, tmp_path, bench, mode):
    """Live output goes through the templates of repeated shapes (capture.shapes); it must be, byte for byte,
    what the general path (an entry per record, the writer's entry_text) gives for the very bytes and times heard."""
    import io

    from dxlcli.capture import iter_records, open_capture
    from dxlcli.cli.cmd_frame import entry_writer
    from dxlcli.ops.naming import stream_namer

    saved = tmp_path / "bus.csv"
    client = OtherClient(line, sim_bus, gap_s=0.005, steps=STEPS * 4)
    client.start()
    result, _ = sniff_cli(monkeypatch, line, "--baud", "57600", "--duration", "30", "-q", "--save", str(saved), "--bus", str(bench), *mode,
                          client=client)
    assert result.exit_code == 0, stderr_of(result)
    writer = entry_writer("jsonl" if mode == ["--json"] else "text")
    writer.out = io.StringIO()
    namer = stream_namer(bus_file=str(bench))
    with open(saved, "rb") as handle:
        for record in iter_records(open_capture(handle, "auto", str(saved)).chunks()):
            writer.write(record_entry(record, namer))
    writer.close()
    assert result.stdout == writer.out.getvalue()
    assert result.stdout.count("Present Position") >= 12


def test_sniff_filters_and_text(monkeypatch, line, sim_bus):
    client = OtherClient(line, sim_bus)
    client.start()
    result, _ = sniff_cli(monkeypatch, line, "--duration", "30", "--id", "9", "-q", client=client)
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert lines[0].startswith("@") and lines[0].endswith(" instruction :: Ping ID 9")
    assert "    no reply from ID 9" in lines
    assert stderr_of(result) == ""


def test_sniff_save_never_overwrites(monkeypatch, line, tmp_path):
    saved = tmp_path / "bus.csv"
    saved.write_text("keep me")
    result, _ = sniff_cli(monkeypatch, line, "--duration", "0.1", "--save", str(saved))
    assert result.exit_code == 2
    assert stderr_of(result).strip() == f"Error: {saved} exists; --save never overwrites a capture: give a new name"
    assert saved.read_text() == "keep me"


class Unplugged:
    """A port that delivers some traffic, then fails as an unplugged USB adapter does."""

    timeout = 0.02

    def __init__(self, chunks):
        self.chunks = list(chunks)

    @property
    def in_waiting(self):
        return 0

    def read(self, size=1):
        if not self.chunks:
            raise serial.SerialException("device reports readiness to read but returned no data (device disconnected or multiple access on port?)")
        return self.chunks.pop(0)

    def close(self):
        pass


def test_sniff_when_the_adapter_is_unplugged_decodes_what_it_heard_and_exits_4(monkeypatch, tmp_path):
    from dxlcli.cli import cli
    from dxlcli.protocol import StatusPacket, encode_status

    heard = [encode(b.ping(1)), encode_status(StatusPacket(1, 0, bytes([0xFC, 0x03, 0x30])))]  # a ping and its reply
    monkeypatch.setattr(sniffing, "open_listen_port", lambda url, baud: ListenOnly(Unplugged(heard)))
    saved = tmp_path / "bus.csv"
    result = make_runner().invoke(cli, ["--port", "loop://", "sniff", "--json", "--summary", "--save", str(saved)], prog_name="dxl")
    assert result.exit_code == 4
    *packets, summary = [json.loads(text) for text in result.stdout.splitlines()]
    assert [(p["instruction"], p["crc_ok"]) for p in packets] == [("ping", True), ("status", True)]
    assert packets[1]["reply_to"] == packets[0]["index"]
    assert summary["packets"] == 2
    message = stderr_of(result).strip().splitlines()[-1]
    assert message.startswith("Error: port loop:// failed while listening: device reports readiness to read but returned no data")
    assert re.search(r"; is the adapter still plugged in\? 24 bytes heard in \d+\.\d s; saved to ", message)
    assert message.endswith(f"saved to {saved}")
    assert "Traceback" not in stderr_of(result)
    assert saved.read_text().count("\n") >= 4  # comment, header, two rows of bytes


def test_sniff_says_when_decoding_fell_behind(monkeypatch, tmp_path):
    from dxlcli.cli import cli

    class StalledDecoder(sniffing.Sniffer):
        """A backlog of 100 bytes, and decoding that starts only once the port has been read dry."""

        def __init__(self, *args, **kwargs):
            super().__init__(*args, max_backlog=100, **kwargs)

        def records(self, stop=None):
            self._reading = True
            self.reader.start()
            self.reader._thread.join(5)
            yield from self._decode(self.reader.chunks(stop=stop))

    heard = [encode(b.ping(1))] * 50
    monkeypatch.setattr(sniffing, "open_listen_port", lambda url, baud: ListenOnly(Unplugged(heard)))
    monkeypatch.setattr(sniffing, "Sniffer", StalledDecoder)
    saved = tmp_path / "bus.csv"
    result = make_runner().invoke(cli, ["--port", "loop://", "sniff", "--summary", "--save", str(saved)], prog_name="dxl")
    assert result.exit_code == 4  # the port fails after the 50 pings
    warning = next(line for line in stderr_of(result).splitlines() if line.startswith("warning: decoding fell behind"))
    assert warning.startswith("warning: decoding fell behind the bus: 400 of the bytes heard were not decoded")
    assert f"(they are in {saved})" in warning
    assert "packets: 10 (10 instructions" in result.stdout  # the ten that fitted in the backlog
    rows = [line for line in saved.read_text().splitlines()[2:] if line]
    assert len(rows) == 50  # every byte was saved, decoded or not


def test_finish_keeps_what_it_decoded_when_the_port_failure_comes_while_draining():
    from dxlcli.protocol import StatusPacket, encode_status

    heard = [encode(b.ping(1)), encode_status(StatusPacket(1, 0, bytes([0xFC, 0x03, 0x30])))]
    sniffer = sniffing.Sniffer(Unplugged(heard))
    sniffer.reader.start()
    sniffer.reader._thread.join(5)  # read both chunks, then the failure; nothing decoded yet
    rest = sniffer.finish()
    assert [record.event.raw for record in rest] == heard
    assert rest[1].reply_to == rest[0].index
    assert isinstance(sniffer.lost, sniffing.PortLost) and "returned no data" in str(sniffer.lost)
