"""The simulator as operations: write a bus file, serve a bus on a pseudo-terminal.

The CLI calls these; the simulator's pieces stay in dxlcli.sim.
"""

from __future__ import annotations

import random
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Set

from dxlcli.errors import InputError
from dxlcli.protocol.numbers import parse_whole


def init_bench(path: str, specs: Sequence[str], force: bool) -> List[Dict[str, Any]]:
    """Write a starting bus file (the built-in bench when ``specs`` is empty); a record per servo (id, model, baud).

    Raises:
        InputError: bad ``ID:MODEL[@BAUD]``, or PATH exists without ``force``.
    """
    from dxlcli.sim import busfile

    entries = [busfile.parse_servo_spec(spec) for spec in specs]
    bus = busfile.init_bus_file(Path(path), entries or None, force=force, labels=[f"--servo {s}" for s in specs])
    return [{"id": s.servo_id, "model": s.table.model, "model_number": s.table.number, "baud": s.baud} for s in bus.servos]


def parse_silent(values: Sequence[str]) -> Set[int]:
    """``--silent 3 --silent 4,5`` -> {3, 4, 5}.

    Raises:
        InputError: an ID outside 0..252.
    """
    ids: Set[int] = set()
    for text in values:
        for part in text.split(","):
            value = parse_whole(part, allow_hex=False)
            if value is None or not 0 <= value <= 252:
                raise InputError(f"bad --silent {text!r}; give IDs 0..252, e.g. --silent 3 or --silent 3,4")
            ids.add(value)
    return ids


def serve_bench(
    path: Optional[str],
    link: Optional[str],
    announce: Callable[[str, int], None],
    *,
    timing: str = "immediate",
    stagger: str = "back-to-back",
    drop: float = 0.0,
    corrupt: float = 0.0,
    noise: float = 0.0,
    silent: Sequence[str] = (),
    seed: Optional[int] = None,
    tap: Optional[str] = None,
) -> None:
    """Serve the bus of ``path`` (or the built-in bench) on a pty until Ctrl-C or SIGTERM.

    ``tap``: also keep a symlink of that name to a listen-only pty carrying every byte on the line.

    ``announce(device, servo_count)`` is called once the pty exists.
    """
    from dxlcli.sim import buses, pty, world

    silent_ids = parse_silent(silent)
    bus = buses.get_bus(path or "")
    faults = world.Faults(drop=drop, corrupt=corrupt, noise=noise, silent=silent_ids, rng=random.Random(seed))
    server = pty.PtyServer(bus, timing=timing, stagger=stagger, faults=faults, link=Path(link) if link else None,
                           tap=Path(tap) if tap else None)
    pty.run(server, lambda device: announce(device, len(bus.servos)))
