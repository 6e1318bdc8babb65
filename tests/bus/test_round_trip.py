"""A network link's round trip: the estimator, and the Bus windows built on it.

The estimator (``RoundTrip``) is checked with numbers alone. The Bus is run
on the simulator with ``timing=wire&latency=MS`` standing in for a slow link,
given a RoundTrip as a socket:// or rfc2217:// URL would get one; serial
ports and sim:// keep their fixed windows. Nothing here asserts how fast
anything is: only what is learnt, what is sent and what is answered.
"""

from __future__ import annotations

import socket
import time

import pytest

from dxlcli.bus import Bus, RoundTrip, is_network_url, open_port
from dxlcli.protocol.rates import wire_time
from dxlcli.bus.client import DEFAULT_RETURN_DELAY_S, MARGIN_S, ROUND_TRIP_CEILING_S, ROUND_TRIP_KEEP
from dxlcli.bus.ports import NETWORK_ALLOWANCE_S, adapter_latency_s
from dxlcli.bus.tcp import QuickAckSocket, quick_ack
from dxlcli.errors import NoReplyError

FLOOR = NETWORK_ALLOWANCE_S


# ---------------------------------------------------------------- the estimator
def test_before_any_reply_the_first_exchange_gets_the_ceiling():
    trip = RoundTrip(FLOOR)
    assert trip.learning and trip.samples == 0 and trip.median_s is None
    assert trip.allowance_s == ROUND_TRIP_CEILING_S


def test_a_miss_with_nothing_learnt_falls_back_to_the_floor():
    trip = RoundTrip(FLOOR)
    trip.missed()
    assert not trip.learning and trip.allowance_s == FLOOR
    trip.add(0.100)
    trip.missed()  # once something is learnt, a miss (an absent ID) changes nothing
    assert trip.allowance_s == pytest.approx(0.200)


def test_a_fast_link_keeps_the_floor():
    trip = RoundTrip(FLOOR)
    for sample in (0.0008, 0.0011, 0.0009, 0.0030):
        trip.add(sample)
    assert trip.median_s == pytest.approx(0.0010)
    assert trip.allowance_s == FLOOR


def test_a_slow_link_gets_twice_its_median():
    trip = RoundTrip(FLOOR)
    for sample in (0.080, 0.082, 0.079):
        trip.add(sample)
    assert trip.median_s == pytest.approx(0.080)
    assert trip.allowance_s == pytest.approx(0.160)


def test_an_outlier_that_was_survived_is_allowed_for_until_it_ages_out():
    trip = RoundTrip(FLOOR)
    trip.add(0.300)  # one reply that took 300 ms (Wi-Fi roaming, say)
    for _ in range(ROUND_TRIP_KEEP - 1):
        trip.add(0.040)
    assert trip.median_s == pytest.approx(0.040)
    assert trip.allowance_s == pytest.approx(0.300)  # the longest kept beats twice the median
    trip.add(0.040)  # the 300 ms sample is now the oldest past ``keep``
    assert trip.samples == ROUND_TRIP_KEEP
    assert trip.allowance_s == pytest.approx(0.080)


def test_the_ceiling_bounds_what_is_learnt():
    trip = RoundTrip(FLOOR)
    trip.add(2.0)
    assert trip.allowance_s == ROUND_TRIP_CEILING_S


def test_the_median_of_an_even_count_and_negative_samples():
    trip = RoundTrip(0.0)
    trip.add(-0.001)  # a reply quicker than the wire time computed (a simulator, clock rounding)
    trip.add(0.004)
    assert trip.median_s == pytest.approx(0.002)


def test_a_seed_is_the_first_sample():
    trip = RoundTrip(FLOOR, seed_s=0.050)
    assert not trip.learning and trip.samples == 1
    assert trip.allowance_s == pytest.approx(0.100)


def test_a_new_floor_keeps_the_samples():
    trip = RoundTrip(FLOOR)
    trip.add(0.001)
    trip.set_floor(0.010)
    assert trip.samples == 1 and trip.allowance_s == 0.010


# ---------------------------------------------------------------- which links learn
class _FakePort:
    baudrate = 57600
    timeout = 0

    def __init__(self, round_trip_s=None):
        if round_trip_s is not None:
            self.round_trip_s = round_trip_s


@pytest.mark.parametrize("url", ["socket://bench:2217", "rfc2217://bench:2217", "RFC2217://bench:2217"])
def test_network_urls_learn_from_the_network_allowance_up(url):
    assert is_network_url(url)
    bus = Bus(_FakePort(), url, latency_s=adapter_latency_s(url))
    assert bus.round_trip is not None and bus.round_trip.floor_s == NETWORK_ALLOWANCE_S


def test_an_rfc2217_ports_acknowledgement_time_seeds_the_estimate():
    bus = Bus(_FakePort(round_trip_s=0.070), "rfc2217://bench:2217", latency_s=FLOOR)
    assert bus.round_trip.samples == 1
    assert bus.latency_s == pytest.approx(0.140)


@pytest.mark.parametrize("url, latency_s", [("/dev/ttyUSB0", 0.016), ("/dev/pts/3", 0.0), ("sim://", 0.0), ("COM3", 0.016)])
def test_serial_ports_and_the_simulator_keep_todays_windows_exactly(url, latency_s):
    assert not is_network_url(url)
    bus = Bus(_FakePort(), url, latency_s=latency_s)
    assert bus.round_trip is None and bus.latency_s == latency_s
    assert bus.window(10, 14) == wire_time(24, 57600) + DEFAULT_RETURN_DELAY_S + latency_s + MARGIN_S


def test_a_given_timeout_still_wins_on_a_network_link():
    bus = Bus(_FakePort(), "socket://bench:2217", latency_s=FLOOR, timeout_s=0.150)
    bus.round_trip.add(0.400)
    assert bus.window(10, 14) == 0.150


def test_setting_the_latency_of_a_network_bus_sets_the_floor():
    bus = Bus(_FakePort(), "socket://bench:2217", latency_s=FLOOR)
    bus.latency_s = 0.060
    bus.round_trip.add(0.001)
    assert bus.latency_s == 0.060


# ---------------------------------------------------------------- the Bus on a slow link
def _slow_link(bench, latency_ms: int, **kwargs) -> Bus:
    """The simulated bench behind a link that holds every reply ``latency_ms`` (wire timing),
    timed as a network URL's Bus would time it."""
    port = open_port(f"sim://{bench}?timing=wire&latency={latency_ms}", 57600)
    return Bus(port, "sim", latency_s=FLOOR, round_trip=RoundTrip(FLOOR), **kwargs)


def test_a_slow_link_is_learnt_from_the_first_reply_and_nothing_is_retried(bench):
    bus = _slow_link(bench, 60)  # twice the network allowance: a fixed window misses every reply
    assert bus.ping(1).model_number == 1020
    for _ in range(5):
        bus.read(1, 132, 4)
        bus.ping(2)
    assert bus.transactions == 11  # one request each: no retries
    assert bus.round_trip.samples == 11
    assert bus.round_trip.median_s >= 0.060  # the simulated latency, learnt
    assert bus.latency_s >= 2 * 0.060


def test_the_same_link_with_the_fixed_allowance_misses_the_reply(bench):
    port = open_port(f"sim://{bench}?timing=wire&latency=60", 57600)
    bus = Bus(port, "sim", latency_s=FLOOR, retries=0)  # no RoundTrip: today's window for a LAN
    with pytest.raises(NoReplyError):
        bus.ping(1)


def test_a_sync_read_on_a_slow_link_is_learnt_too(bench):
    bus = _slow_link(bench, 60)
    assert set(bus.sync_read(132, 4, [1, 2])) == {1, 2}
    assert bus.transactions == 1 and bus.round_trip.median_s >= 0.060


def test_an_absent_id_on_an_unlearnt_link_stops_the_ceiling(bench):
    bus = _slow_link(bench, 60, retries=2)
    with pytest.raises(NoReplyError):
        bus.ping(9)  # nobody: the first attempt waited the ceiling, the retries the floor
    assert bus.transactions == 3
    assert not bus.round_trip.learning and bus.latency_s == FLOOR


def test_after_a_miss_a_slow_reply_caught_by_a_retry_teaches_the_link(bench):
    bus = _slow_link(bench, 60, retries=4)
    bus.round_trip.missed()  # as after an absent ID: the floor, nothing learnt
    bus.ping(1)  # found only by a retry, late: timed from the first attempt
    assert bus.round_trip.samples == 1 and bus.round_trip.median_s >= 0.060
    before = bus.transactions
    bus.ping(2)
    assert bus.transactions == before + 1  # learnt: no retry


class _StalledPurge:
    """A port whose input purge takes ``stall_s``, as an RFC 2217 PURGE does when TCP holds up
    ser2net's acknowledgement (a delayed ACK, ~40 ms); everything else is the port's own."""

    def __init__(self, port, stall_s: float) -> None:
        object.__setattr__(self, "_port", port)
        object.__setattr__(self, "_stall_s", stall_s)

    def reset_input_buffer(self) -> None:
        time.sleep(self._stall_s)
        self._port.reset_input_buffer()

    def __getattr__(self, name):
        return getattr(self._port, name)

    def __setattr__(self, name, value):
        setattr(self._port, name, value)


def test_a_slow_purge_does_not_eat_the_reply_window(bench):
    """The cause of the loss seen through ser2net: the window was counted from before the purge."""
    port = _StalledPurge(open_port(f"sim://{bench}?timing=wire&latency=5", 57600), stall_s=0.050)
    bus = Bus(port, "sim", latency_s=FLOOR, retries=0)  # a ~37 ms window, shorter than the stall
    for servo_id in (1, 2, 1, 2):
        assert bus.ping(servo_id).servo_id == servo_id
    assert bus.read(1, 132, 4) == (2048).to_bytes(4, "little")
    assert bus.transactions == 5


# ---------------------------------------------------------------- TCP acknowledgements
@pytest.mark.skipif(not hasattr(socket, "TCP_QUICKACK"), reason="TCP_QUICKACK is Linux only")
def test_quick_ack_socket_receives_and_passes_the_rest_through():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as listener:
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        client = socket.create_connection(listener.getsockname(), timeout=5)
        server, _ = listener.accept()
        try:
            wrapped = quick_ack(client)
            assert isinstance(wrapped, QuickAckSocket) and quick_ack(wrapped) is wrapped
            server.sendall(b"\xff\xff\xfd\x00")
            assert wrapped.recv(16) == b"\xff\xff\xfd\x00"
            assert wrapped.fileno() == client.fileno()
            wrapped.sendall(b"ok")
            server.settimeout(5)
            assert server.recv(16) == b"ok"
        finally:
            server.close()
            client.close()
