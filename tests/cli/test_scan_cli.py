"""`dxl scan` on a line that loses replies: the warning, the rescan, --rounds."""

import json

from tests.conftest import make_runner, stderr_of
from dxlcli.cli import cli


def scan(*args):
    return make_runner().invoke(cli, list(args), catch_exceptions=False)


def test_a_lossy_line_is_named_and_every_servo_still_found():
    result = scan("--port", "sim://?drop=0.1&seed=3", "scan", "--baud", "57600,1M", "--ids", "0-20", "--json")
    assert result.exit_code == 0
    assert {(f["id"], f["baud"]) for f in json.loads(result.stdout)} == {(1, 57600), (2, 57600), (3, 1000000)}
    err = stderr_of(result)
    assert "loses replies" in err and "test pings got no clean reply" in err and "every rate was asked again" in err


def test_a_clean_line_says_nothing():
    result = scan("--port", "sim://", "scan", "--baud", "57600,1M", "--ids", "0-20")
    assert result.exit_code == 0 and "warning" not in stderr_of(result)


def test_rounds_is_checked_and_accepted():
    assert scan("--port", "sim://", "scan", "--baud", "1M", "--ids", "0-5", "--rounds", "0").exit_code == 2
    result = scan("--port", "sim://", "scan", "--baud", "1M", "--ids", "0-5", "--rounds", "2", "--json")
    assert result.exit_code == 0 and [f["id"] for f in json.loads(result.stdout)] == [3]
