"""A reply that comes after its window must never pass for the answer to the next request."""

from dxlcli.bus import Bus, open_port


def test_late_replies_do_not_answer_the_next_read(bench):
    port = open_port(f"sim://{bench}?timing=wire&latency=8", 57600)
    # each reply comes ~12 ms after its request: after a 5 ms window. A retry of the same read may take the
    # late reply of an earlier try (it says the same); 7 windows cover a reply delayed to 35 ms by a loaded machine
    bus = Bus(port, "sim", retries=6, timeout_s=0.005)
    bus.write(1, 116, (1000).to_bytes(4, "little"))  # Goal Position
    bus.write(1, 112, (50).to_bytes(4, "little"))  # Profile Velocity
    for _ in range(5):
        assert int.from_bytes(bus.read(1, 116, 4), "little") == 1000
        assert int.from_bytes(bus.read(1, 112, 4), "little") == 50


def test_a_reply_late_past_a_failed_read_does_not_answer_the_next_one(bench):
    """Silence, then the reply comes: the next read of the same ID (another item, same size) must not take it."""
    from dxlcli.errors import NoReplyError

    port = open_port(f"sim://{bench}?timing=wire&latency=8", 57600)
    bus = Bus(port, "sim", retries=0, timeout_s=0.010)  # replies come ~12 ms after the request: after a 10 ms window
    (servo,) = [s for s in port.bus.servos if s.servo_id == 1]
    servo.memory[116:120] = (1000).to_bytes(4, "little")  # Goal Position
    servo.memory[112:116] = (50).to_bytes(4, "little")  # Profile Velocity
    failed_first = 0
    for _ in range(10):
        try:
            bus.read(1, 116, 4)  # fails in silence at 10 ms; its reply lands at ~12 ms
            continue  # a loaded machine woke after the reply came: no late reply to mistake this time
        except NoReplyError:
            failed_first += 1
        try:
            value = int.from_bytes(bus.read(1, 112, 4), "little")
        except NoReplyError:
            continue  # as slow as the first: an error, fine
        assert value == 50, "took the late reply of the failed read"
    assert failed_first, "no read ever missed its window: the case was not exercised"


def test_only_a_different_request_waits_out_a_failed_ones_late_reply(bench, monkeypatch):
    """The same ping again goes at once (a late answer says the same); a read of that ID first waits."""
    import sys
    import time

    import pytest

    from dxlcli.bus import client
    from dxlcli.errors import NoReplyError

    waits = []
    real_sleep = time.sleep

    def sleep(seconds):  # the simulator sleeps too: count only the Bus waiting out a late reply
        if sys._getframe(1).f_code.co_name == "_await_owed":
            waits.append(seconds)
        real_sleep(seconds)

    monkeypatch.setattr(client.time, "sleep", sleep)
    bus = Bus(open_port(f"sim://{bench}", 57600), "sim", retries=0, timeout_s=0.050)
    for _ in range(2):
        with pytest.raises(NoReplyError):
            bus.ping(9)  # nobody has ID 9
    assert waits == []
    with pytest.raises(NoReplyError):
        bus.read(9, 132, 4)
    assert len(waits) == 1 and 0 < waits[0] <= 0.050
    with pytest.raises(NoReplyError):
        bus.ping(1 + 9)  # another ID owes nothing
    assert len(waits) == 1


def test_after_a_failed_sync_read_every_id_asked_is_waited_for(bench):
    """A retried Sync Read that fails may leave a late reply from an ID that did answer an earlier attempt."""
    import pytest

    from dxlcli.errors import NoReplyError

    bus = Bus(open_port(f"sim://{bench}", 57600), "sim", retries=1, timeout_s=0.020)
    with pytest.raises(NoReplyError):
        bus.sync_read(132, 4, [1, 2, 9])  # 9: nobody
    assert set(bus._owed) == {1, 2, 9}
    bus.read(1, 132, 4)  # waits, then reads
    assert set(bus._owed) == {2, 9}
