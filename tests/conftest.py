"""Shared fixtures: a CliRunner on `dxl`, and a fresh simulated bus file per test."""

from __future__ import annotations

import json
from pathlib import Path
from typing import List, Optional

import pytest
from click.testing import CliRunner
from hypothesis import settings

from tests.examples import examples

# tests that name no count: hypothesis's 100 in a thorough run, fewer by default (tests/examples.py)
settings.register_profile("dxlcli", max_examples=examples(100))
settings.load_profile("dxlcli")

BENCH = """\
servos:
  - {id: 1, model: XM430-W350, baud: 57600}
  - {id: 2, model: XM430-W350, baud: 57600}
  - {id: 3, model: XL430-W250, baud: 1000000}
"""


@pytest.fixture(autouse=True)
def backups_in_tmp(tmp_path, monkeypatch):
    """Backups written by commands under test land in the test's folder, not the user's;
    and a user's own DXL_PORT, DXL_BAUD or DXL_MODELS_PATH does not reach the tests."""
    monkeypatch.setenv("DXL_BACKUP_DIR", str(tmp_path / "backups"))
    for name in ("DXL_PORT", "DXL_BAUD", "DXL_MODELS_PATH"):
        monkeypatch.delenv(name, raising=False)


@pytest.fixture(autouse=True)
def fresh_simulator():
    """Every test starts with no in-process simulated bus (bus files are read again)."""
    from dxlcli.sim import buses
    buses.forget_buses()
    yield
    buses.forget_buses()


def make_runner() -> CliRunner:
    try:
        return CliRunner(mix_stderr=False)  # click 8.1 (Python 3.9)
    except TypeError:
        return CliRunner()  # click 8.2+ keeps stderr apart


def stderr_of(result) -> str:
    return result.stderr if result.stderr_bytes is not None else result.output


@pytest.fixture
def bench(tmp_path: Path) -> Path:
    """A bus file: IDs 1 and 2 (XM430-W350) at 57600, ID 3 (XL430-W250) at 1 Mbps."""
    path = tmp_path / "bench.yaml"
    path.write_text(BENCH)
    return path


NO_BUS_COMMANDS = ("ports", "models", "table", "frame", "sim")


class Dxl:
    """Runs `dxl` in process against a simulated port."""

    def __init__(self, port: str) -> None:
        self.port = port
        self.runner = make_runner()

    def __call__(self, *args: str, port: Optional[str] = None, input: Optional[str] = None):
        from dxlcli.cli import cli

        # commands with no bus refuse --port (`dxl --port X models` is exit 2), so none is given them
        no_bus = bool(args) and args[0] in NO_BUS_COMMANDS
        target = port or self.port
        argv: List[str] = ([] if no_bus else ["--port", target]) + list(args)
        if not no_bus and target.startswith("/") and "--timeout" not in args and args and args[0] != "sniff":
            # a real pty server (`dxl sim serve`) shares two cores with the other test workers: its replies
            # may come tens of ms late, which is not what these tests are about (timing has its own tests)
            argv = ["--timeout", "250"] + argv
        return self.runner.invoke(cli, argv, catch_exceptions=False, prog_name="dxl", input=input)

    def json(self, *args: str, **kwargs):
        result = self(*args, "--json", **kwargs)
        assert result.exit_code == 0, stderr_of(result)
        return json.loads(result.stdout)


@pytest.fixture
def dxl(bench: Path) -> Dxl:
    return Dxl(f"sim://{bench}")


@pytest.fixture(scope="module", params=["c", "python"])
def both_parsers(request):
    """Runs a module twice: with the parser's C speed-up (skipped when it was not
    built) and in pure Python. Module-scoped, so hypothesis tests can use it.

    The third decoder, the Bus's fast path for one reply (``parser.clean_status``),
    has no switch: ``tests.fuzz.helpers.check_status_paths`` holds it equal to the
    parser in whichever mode this sets (and, in the C run, the C events equal to
    pure Python's), so a module using both checks all three paths against each other."""
    import dxlcli.protocol.parser  # noqa: F401  (its import is what loads the C speed-up into accel)
    from dxlcli.protocol import accel

    if request.param == "c" and accel.take_frames is None:
        pytest.skip(f"C speed-up not in use: {accel.why_not}")
    saved = {name: getattr(accel, name) for name in accel.ENTRY_POINTS}
    if request.param == "python":
        for name in accel.ENTRY_POINTS:
            setattr(accel, name, None)
    yield request.param
    for name, function in saved.items():
        setattr(accel, name, function)
