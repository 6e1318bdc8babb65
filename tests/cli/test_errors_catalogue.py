"""docs/errors.md holds: every row's command gives exactly that exit code and message, and no traceback."""

import os
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import make_errors_doc  # noqa: E402

pytestmark = pytest.mark.slow  # many dxl subprocesses, shells or pty servers: -m 'not slow' skips it in a quick loop

ROW = re.compile(r"^\| `(?P<env>(?:[A-Z_]+=\S* )*)dxl (?P<command>.+)` \| (?P<code>\d+) \| `(?P<message>.*)` \|$")


def catalogue():
    rows = []
    for line in (ROOT / "docs" / "errors.md").read_text().splitlines():
        match = ROW.match(line)
        if match:
            rows.append((match["env"] + match["command"], int(match["code"]), match["message"].replace("\\|", "|")))
    return rows


ROWS = catalogue()


def test_catalogue_is_big_and_matches_the_case_list():
    assert len(ROWS) >= 40
    assert [command for command, _, _ in ROWS] == [command for _, command in make_errors_doc.read_cases()]


@pytest.fixture(scope="module")
def catalogue_folder(tmp_path_factory):
    """The files the rows use (bus files, plans, a held bus file), once per test process."""
    folder = tmp_path_factory.mktemp("catalogue")
    old = os.getcwd()
    os.chdir(folder)
    try:
        make_errors_doc.prepare(folder)
    finally:
        os.chdir(old)
    return folder


@pytest.mark.parametrize("command,code,message", ROWS, ids=[r[0] for r in ROWS])
def test_row(catalogue_folder, monkeypatch, command, code, message):
    """Each row is its own test (so test workers share the rows out): the installed `dxl` in a subprocess."""
    monkeypatch.chdir(catalogue_folder)
    got_code, got_message, traceback = make_errors_doc.run_case(command)
    assert not traceback
    assert (got_code, got_message) == (code, message)
