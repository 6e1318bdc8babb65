"""Sampling IDS x ITEMS once per period, each sample stamped with when its reply arrived.

What ``dxl read --watch`` and ``dxl plot`` run. Every sample is one
``read_items`` (one Sync Read for several IDs of one layout, a Bulk Read when
they differ, one Read for one servo: the fastest path the servos allow). Its
time is the moment the last reply byte came off the port, taken by the bus's
traffic hook during the exchange, relative to the moment the first request
went out; not the moment a caller got round to drawing it, which lags by the
render time and jitters with it.
"""

from __future__ import annotations

import queue
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence

from dxlcli.errors import CommunicationError
from dxlcli.ops.items import read_items
from dxlcli.ops.session import Session

Clock = Callable[[], float]


@dataclass(frozen=True)
class Sample:
    """One read of every (ID, item): ``records`` as ``read_items`` gives them, or None when it was lost."""

    number: int  # 1, 2, ...
    time_s: float  # when the reply arrived, seconds after the first request was sent
    records: Optional[List[Dict[str, Any]]]
    problem: Optional[str] = None  # why a lost sample was lost
    problem_code: int = 0
    sent_s: float = field(default=0.0, compare=False)  # when this sample's read began (same origin)

    @property
    def lost(self) -> bool:
        return self.records is None


class ExchangeClock:
    """The time the last bytes arrived on ``bus``, read from its traffic hook.

    Chains whatever hook was there (``--verbose``'s frame printer) and puts it
    back on ``close``.
    """

    def __init__(self, bus: Any, clock: Clock = time.monotonic) -> None:
        self.bus = bus
        self.clock = clock
        self.last_rx: Optional[float] = None
        self.first_tx: Optional[float] = None
        self._previous = bus.on_traffic
        bus.on_traffic = self._on_traffic

    def _on_traffic(self, direction: str, data: bytes) -> None:
        now = self.clock()
        if direction == "rx":
            self.last_rx = now
        elif self.first_tx is None:
            self.first_tx = now
        if self._previous is not None:
            self._previous(direction, data)

    def forget(self) -> None:
        """Before a new exchange: what arrived before it is not its reply."""
        self.last_rx = None
        self.first_tx = None

    def close(self) -> None:
        if self.bus.on_traffic == self._on_traffic:
            self.bus.on_traffic = self._previous


class Sampler:
    """Reads ``specs`` of ``ids`` on demand (``take``); times each read from its exchange."""

    def __init__(self, session: Session, ids: Sequence[int], specs: Sequence[str], *, fast: bool = False, units: bool = False,
                 clock: Clock = time.monotonic, read: Optional[Callable[[], List[Dict[str, Any]]]] = None) -> None:
        self.clock = clock
        self.exchange = ExchangeClock(session.bus, clock)
        self._read = read or (lambda: read_items(session, ids, specs, fast=fast, units=units))
        self.start: Optional[float] = None  # when the first request went out: time 0
        self.taken = 0
        self.last_error: Optional[CommunicationError] = None  # the error of the last lost sample

    def take(self) -> Sample:
        """One sample. A lost reply is a Sample with ``records`` None (its error kept), not an exception.

        Raises:
            any other DxlError of the read (a bad item, the port gone).
        """
        self.taken += 1
        self.exchange.forget()
        asked = self.clock()
        try:
            records, problem, code = self._read(), None, 0
        except CommunicationError as error:
            records, problem, code = None, str(error), error.exit_code
            self.last_error = error
        sent = self.exchange.first_tx if self.exchange.first_tx is not None else asked
        if self.start is None:
            self.start = sent
        # no byte seen (a hook-less bus, a reply that never came): the end of the exchange is the best there is
        arrived = self.exchange.last_rx if self.exchange.last_rx is not None else self.clock()
        return Sample(self.taken, arrived - self.start, records, problem, code, sent_s=sent - self.start)

    def close(self) -> None:
        self.exchange.close()

    def __enter__(self) -> "Sampler":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def samples(sampler: Sampler, every_s: float, count: Optional[int] = None, *, sleep: Callable[[float], None] = time.sleep) -> Iterator[Sample]:
    """``sampler``'s samples, one per ``every_s`` seconds (``count`` of them, or until the caller stops).

    Periods are kept against a fixed schedule (from the end of the first
    sample), so a slow consumer (a redraw) does not make the rate drift; a sample that comes late is taken at once
    and the schedule starts again from it. The first sample lost means nothing
    ever answered (a wrong ID or rate, not a noisy line): it is raised.

    Raises:
        CommunicationError: the first sample got no usable reply.
    """
    due: Optional[float] = None
    while count is None or sampler.taken < count:
        if due is not None:
            wait = due - sampler.clock()
            if wait > 0:
                sleep(wait)
        sample = sampler.take()
        if sample.lost and sample.number == 1:
            raise sampler.last_error or CommunicationError(sample.problem or "no reply")
        yield sample
        # the first read also pinged each servo (to learn its model): the schedule starts after it
        due = (due + every_s) if due is not None else sampler.clock() + every_s
        if due < sampler.clock():  # far behind: start the schedule again rather than catch up in a burst
            due = sampler.clock()


def rate_per_s(taken: int, elapsed_s: float) -> float:
    """Samples a second over a run: ``taken`` samples in ``elapsed_s`` (the first at 0) -> intervals / time."""
    return (taken - 1) / elapsed_s if taken > 1 and elapsed_s > 0 else 0.0


class InBackground:
    """Samples taken in a thread of their own, so that a slow consumer (drawing a chart: 20-300 ms a
    frame) neither delays them nor thins them out; the consumer takes what came with ``drain``.

    ``start(sleep)`` gives the samples (``samples(..., sleep=sleep)``): its pauses end at once on
    ``stop``. An error of the samples (the port gone, a first sample lost) is raised by ``drain``.
    Signals are the main thread's: Ctrl-C lands in the consumer, which calls ``stop``.
    """

    _END = object()

    def __init__(self, start: Callable[[Callable[[float], Any]], Iterator[Sample]]) -> None:
        self._queue: "queue.Queue[Any]" = queue.Queue()
        self._stopping = threading.Event()
        self._thread = threading.Thread(target=self._run, args=(start,), name="dxl-sampler", daemon=True)
        self.done = False
        self._thread.start()

    def _run(self, start: Callable[[Callable[[float], Any]], Iterator[Sample]]) -> None:
        try:
            for sample in start(self._stopping.wait):
                self._queue.put(sample)
                if self._stopping.is_set():
                    break
        except BaseException as error:  # handed to the consumer, which raises it in the main thread
            self._queue.put(error)
        finally:
            self._queue.put(self._END)

    def drain(self, wait_s: float) -> List[Sample]:
        """The samples that came since the last call, waiting up to ``wait_s`` for a first one; ``done`` once they end."""
        got: List[Sample] = []
        timeout: Optional[float] = wait_s
        while not self.done:
            try:
                item = self._queue.get(timeout=timeout) if timeout else self._queue.get_nowait()
            except queue.Empty:
                break
            timeout = None  # after the first, only what is already there
            if item is self._END:
                self.done = True
            elif isinstance(item, BaseException):
                self.done = True
                raise item
            else:
                got.append(item)
        return got

    def stop(self) -> None:
        """End the samples: the one in flight finishes (a bus exchange is never cut), then the thread ends."""
        self._stopping.set()
        self._thread.join(timeout=10)
