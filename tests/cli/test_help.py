"""Every command and group has --help, imports cleanly, and documents itself."""

import click
import pytest

from dxlcli.cli import COMMAND_SUMMARIES, COMMANDS, cli
from tests.conftest import make_runner


def all_paths():
    ctx = click.Context(cli)
    yield ()
    for name in COMMANDS:
        yield (name,)
        command = cli.get_command(ctx, name)
        if isinstance(command, click.Group):
            for sub in command.list_commands(ctx):
                yield (name, sub)


PATHS = list(all_paths())


@pytest.mark.parametrize("path", PATHS, ids=[" ".join(p) or "dxl" for p in PATHS])
def test_help(path):
    result = make_runner().invoke(cli, [*path, "--help"])
    assert result.exit_code == 0, result.output
    assert result.stdout.startswith("Usage: ")
    assert len(result.stdout.splitlines()) > 3


def test_every_command_has_a_summary_and_the_root_help_lists_exit_codes():
    assert set(COMMAND_SUMMARIES) == set(COMMANDS)
    text = make_runner().invoke(cli, ["--help"]).stdout
    for name in COMMANDS:
        assert name in text
    assert "Exit codes:" in text and "70  internal error" in text
