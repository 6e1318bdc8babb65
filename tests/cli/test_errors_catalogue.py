"""docs/errors.md holds: every row's command gives exactly that exit code and message, and no traceback."""

import os
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import make_errors_doc  # noqa: E402

ROW = re.compile(r"^\| `dxl (?P<command>.+)` \| (?P<code>\d+) \| `(?P<message>.*)` \|$")


def catalogue():
    rows = []
    for line in (ROOT / "docs" / "errors.md").read_text().splitlines():
        match = ROW.match(line)
        if match:
            rows.append((match["command"], int(match["code"]), match["message"].replace("\\|", "|")))
    return rows


ROWS = catalogue()


def test_catalogue_is_big_and_matches_the_case_list():
    assert len(ROWS) >= 40
    assert [command for command, _, _ in ROWS] == [command for _, command in make_errors_doc.read_cases()]


@pytest.fixture
def in_catalogue_folder(tmp_path):
    old = os.getcwd()
    os.chdir(tmp_path)
    make_errors_doc.prepare(tmp_path)
    yield tmp_path
    os.chdir(old)


@pytest.mark.parametrize("command,code,message", ROWS, ids=[r[0] for r in ROWS])
def test_row(in_catalogue_folder, command, code, message):
    got_code, got_message, traceback = make_errors_doc.run_case(command)
    assert not traceback
    assert (got_code, got_message) == (code, message)
