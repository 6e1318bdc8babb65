"""Every command, fed bad arguments, answers with a documented exit code and never a traceback."""

import pytest

from dxlcli.cli import COMMANDS, cli
from tests.conftest import make_runner, stderr_of

BAD_ARGUMENTS = [["--bogus"], ["x"], ["300", "x", "y"], ["-1"], [""], ["1", "", "--json"], ["all", "0x"], ["1-", "1M"]]
# commands that serve or listen until interrupted are fed only what fails before they start
LONG_RUNNING = {"sniff", "sim"}


def command_paths():
    import click

    ctx = click.Context(cli)
    for name in COMMANDS:
        command = cli.get_command(ctx, name)
        if isinstance(command, click.Group):
            for sub in command.list_commands(ctx):
                yield (name, sub)
        else:
            yield (name,)


PATHS = list(command_paths())


@pytest.mark.parametrize("path", PATHS, ids=[" ".join(p) for p in PATHS])
@pytest.mark.parametrize("arguments", BAD_ARGUMENTS, ids=[" ".join(a) or "empty" for a in BAD_ARGUMENTS])
def test_bad_arguments_never_trace(bench, path, arguments):
    if path[0] in LONG_RUNNING and arguments not in (["--bogus"], ["300", "x", "y"]):
        pytest.skip("would start serving or listening")
    result = make_runner().invoke(cli, ["--port", f"sim://{bench}", "--timeout", "5", *path, *arguments], input="", catch_exceptions=True)
    text = stderr_of(result) + result.stdout
    assert "Traceback" not in text
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    assert result.exit_code in (0, 1, 2, 3, 4), text
    if result.exit_code:
        assert "Error:" in text or "Usage:" in text
