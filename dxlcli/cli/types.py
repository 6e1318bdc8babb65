"""Click parameter types shared by the commands, each with its TAB completion.

Imports only click at module level: the registry (and yaml with it) is imported
inside the functions that need it, so `dxl --help` and completion of other
words stay light. Never imports rich, serial, ops or errors.
"""

from __future__ import annotations

from typing import Any, List, Optional

import click
from click.shell_completion import CompletionItem


def _matches(incomplete: str, names: List[str]) -> List[str]:
    """Names that start with ``incomplete`` in the registry's spelling rules.

    ``xm430w`` and ``XM430-W`` both complete to ``XM430-W350``: the comparison
    goes through the same normaliser the lookups use.
    """
    from dxlcli.registry import normalise

    key = normalise(incomplete)
    return [name for name in names if normalise(name).startswith(key)]


def complete_model(ctx: Optional[click.Context], param: Optional[click.Parameter], incomplete: str) -> List[CompletionItem]:
    """Completions for a model name: every known model whose name starts like ``incomplete``.

    Usable as ``shell_complete=`` on any argument or option; a broken data file
    yields no completions rather than a traceback in the user's shell.
    """
    from dxlcli.registry import get_registry

    try:
        registry = get_registry()
    except ValueError:  # InputError from a bad data file: complete nothing, `dxl models` will say why
        return []
    by_name = {entry.name: entry for entry in registry.entries}
    return [
        CompletionItem(name, help=f"{by_name[name].family}, model number {by_name[name].number}")
        for name in _matches(incomplete, list(by_name))
    ]


def complete_family(ctx: Optional[click.Context], param: Optional[click.Parameter], incomplete: str) -> List[CompletionItem]:
    """Completions for a family name (``X430``, ``DYNAMIXEL-P`` ...)."""
    from dxlcli.registry import get_registry

    try:
        families = sorted({entry.family for entry in get_registry().entries})
    except ValueError:  # InputError from a bad data file, as in complete_model
        return []
    return [CompletionItem(family) for family in _matches(incomplete, families)]


class ModelName(click.ParamType):
    """A model name or number, as typed (``xm430-w350``, ``XM430W350``, ``1020``).

    The value is passed on unchanged: the command resolves it through the
    registry, whose InputError carries the "did you mean" suggestion and exit
    code 2. Completion offers the known names.
    """

    name = "model"

    def convert(self, value: Any, param: Optional[click.Parameter], ctx: Optional[click.Context]) -> str:
        text = str(value).strip()
        if not text:
            self.fail("a model name or number is required (e.g. XM430-W350 or 1020)", param, ctx)
        return text

    def shell_complete(self, ctx: click.Context, param: click.Parameter, incomplete: str) -> List[CompletionItem]:
        return complete_model(ctx, param, incomplete)


class FamilyName(click.ParamType):
    """A family name as typed; the command checks it. Completion offers the known families."""

    name = "family"

    def shell_complete(self, ctx: click.Context, param: click.Parameter, incomplete: str) -> List[CompletionItem]:
        return complete_family(ctx, param, incomplete)


MODEL = ModelName()
FAMILY = FamilyName()


class BaudRate(click.ParamType):
    """A baud rate: ``57600``, ``57.6k``, ``1M``, ``1000000``, ``4.5M``."""

    name = "rate"

    def convert(self, value: Any, param: Optional[click.Parameter], ctx: Optional[click.Context]) -> int:
        if isinstance(value, int):
            return value
        from dxlcli.errors import InputError
        from dxlcli.protocol.rates import parse_baud

        try:
            return parse_baud(value)
        except InputError as error:
            self.fail(str(error), param, ctx)

    def shell_complete(self, ctx: click.Context, param: click.Parameter, incomplete: str) -> List[CompletionItem]:
        rates = ["9600", "57600", "115200", "1M", "2M", "3M", "4M", "4.5M", "6M", "10.5M"]
        return [CompletionItem(r) for r in rates if r.lower().startswith(incomplete.lower())]


class IdList(click.ParamType):
    """Servo IDs: ``1``, ``1,2,5``, ``1-20,30`` (and ``all`` where the command allows it)."""

    name = "ids"

    def __init__(self, allow_all: bool = False) -> None:
        self.allow_all = allow_all

    def convert(self, value: Any, param: Optional[click.Parameter], ctx: Optional[click.Context]) -> Any:
        if isinstance(value, list) or value is None:
            return value
        if self.allow_all and str(value).strip().lower() == "all":
            return "all"  # not None: click 8.1 would take None for a missing argument
        from dxlcli.errors import InputError
        from dxlcli.ops.targets import parse_ids

        try:
            return parse_ids(value)
        except InputError as error:
            self.fail(str(error), param, ctx)


def complete_item(ctx: click.Context, param: click.Parameter, incomplete: str) -> List[CompletionItem]:
    """Item names from the registry (the --model given, else the X430 table), as one shell word."""
    from dxlcli.registry import get_registry

    try:
        registry = get_registry()
        model = (ctx.params.get("model") if ctx and ctx.params else None) or "XM430-W350"
        table = registry.model(model)
    except ValueError:
        return []
    names = [item.name for item in table.items]
    return [CompletionItem(name) for name in _matches(incomplete, names)]


def complete_instruction(ctx: Optional[click.Context], param: Optional[click.Parameter], incomplete: str) -> List[CompletionItem]:
    """Instruction names `dxl frame encode` takes (ping, write, sync-read ...), each with its arguments as help.

    The names are the keys of ENCODE_FORMS, the table build_packet looks the
    (lower-cased) word up in, so completion offers exactly what encode accepts.
    """
    from dxlcli.ops.frame_build import ENCODE_FORMS

    return [
        CompletionItem(name, help=ENCODE_FORMS[name].split(" ", 1)[1])
        for name in _matches(incomplete, list(ENCODE_FORMS))
    ]
