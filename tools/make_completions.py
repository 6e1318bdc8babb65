"""Write completions/dxl.{bash,zsh,fish} from click (tests/cli/test_completions.py keeps them in sync).

    python tools/make_completions.py
"""

from pathlib import Path

from click.shell_completion import get_completion_class

from dxlcli.cli import cli

OUT = Path(__file__).resolve().parent.parent / "completions"


def source(shell: str) -> str:
    completion = get_completion_class(shell)(cli, {}, "dxl", "_DXL_COMPLETE")
    return completion.source()


def main() -> None:
    OUT.mkdir(exist_ok=True)
    for shell in ("bash", "zsh", "fish"):
        (OUT / f"dxl.{shell}").write_text(source(shell))


if __name__ == "__main__":
    main()
