"""A reply that comes after its window must never pass for the answer to the next request."""

from dxlcli.bus import Bus, open_port


def test_late_replies_do_not_answer_the_next_read(bench):
    port = open_port(f"sim://{bench}?timing=wire&latency=8", 57600)
    bus = Bus(port, "sim", retries=2, timeout_s=0.005)  # each reply comes ~12 ms after its request: after a 5 ms window
    bus.write(1, 116, (1000).to_bytes(4, "little"))  # Goal Position
    bus.write(1, 112, (50).to_bytes(4, "little"))  # Profile Velocity
    for _ in range(5):
        assert int.from_bytes(bus.read(1, 116, 4), "little") == 1000
        assert int.from_bytes(bus.read(1, 112, 4), "little") == 50
