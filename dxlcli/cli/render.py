"""Output: JSON for scripts, text for people. The only module that writes results.

Results go to stdout; progress and notes go to stderr. Rich is imported only
by the functions that draw tables, so plain commands stay light.
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any, Dict, Iterable, List, Optional, Sequence

import click


def emit_json(document: Any) -> None:
    """One JSON document on stdout."""
    click.echo(json.dumps(document, indent=2, sort_keys=False))


def emit_json_line(document: Any) -> None:
    """One line of NDJSON on stdout (streams)."""
    click.echo(json.dumps(document, separators=(",", ":")))


def emit_text(text: str = "") -> None:
    click.echo(text)


def note(text: str) -> None:
    """A remark for people, on stderr (never mixed into results)."""
    click.echo(text, err=True)


def use_color() -> bool:
    return sys.stdout.isatty() and "NO_COLOR" not in os.environ


def table(title: Optional[str], columns: Sequence[str], rows: Iterable[Sequence[Any]], justify: Optional[Dict[str, str]] = None) -> None:
    """A table: rich on a terminal, aligned plain text otherwise."""
    rows = [["" if cell is None else str(cell) for cell in row] for row in rows]
    if use_color():
        from rich.console import Console
        from rich.table import Table

        grid = Table(title=title, header_style="bold")
        for column in columns:
            grid.add_column(column, justify=(justify or {}).get(column, "left"))
        for row in rows:
            grid.add_row(*row)
        Console().print(grid)
        return
    widths = [max([len(c)] + [len(r[i]) for r in rows]) for i, c in enumerate(columns)]
    if title:
        click.echo(title)
    lines = [columns] + rows
    for line in lines:
        cells = []
        for i, cell in enumerate(line):
            right = (justify or {}).get(columns[i]) == "right"
            cells.append(cell.rjust(widths[i]) if right else cell.ljust(widths[i]))
        click.echo("  ".join(cells).rstrip())


# ---------------------------------------------------------------- frames
def _field_lines(fields: Dict[str, Any]) -> List[str]:
    lines = []
    for key, value in fields.items():
        if key == "error_text":
            continue
        if isinstance(value, list) and value and isinstance(value[0], dict):
            lines.append(f"{key}:")
            for item in value:
                lines.append("  - " + ", ".join(f"{k} {v}" for k, v in item.items() if v is not None))
        elif isinstance(value, list):
            lines.append(f"{key}: {', '.join(str(v) for v in value)}")
        elif value is not None:
            lines.append(f"{key}: {value}")
    return lines


def frame_entries(entries: Iterable[Dict[str, Any]]) -> None:
    """Each frame as a block: headline `raw :: meaning`, then its parts."""
    first = True
    for entry in entries:
        if not first:
            click.echo()
        first = False
        where = f"@{entry['offset']}"
        if entry.get("time") is not None:
            where = f"t={entry['time']}"
        if entry["kind"] == "skipped":
            click.echo(f"{where} skipped {entry['length']} byte(s) :: {entry['reason']}")
            click.echo(f"    raw: {entry['raw']}")
            continue
        click.echo(f"{where} {entry['kind']} :: {entry['summary']}")
        head = f"    ID {entry['id']}, {entry['instruction']} (0x{entry['instruction_code']:02X})"
        if entry["kind"] == "status" and entry.get("error") is not None:
            head += f", error 0x{entry['error']:02X} ({entry['error_text']})"
        click.echo(head)
        if entry["crc_ok"]:
            for line in _field_lines(entry["fields"] or {}):
                click.echo(f"    {line}")
            crc = entry["raw"][-5:]
            stuffing = "stuffed" if entry["stuffed"] else "not stuffed"
            click.echo(f"    CRC ok ({crc}), {stuffing}")
            if entry.get("reply_to") is not None:
                click.echo(f"    answers frame #{entry['reply_to']}")
        else:
            click.echo(f"    CRC bad: expected {entry['crc_expected']}, received {entry['crc_received']}; values not shown")
        if entry.get("problem") and entry["crc_ok"]:
            click.echo(f"    malformed: {entry['problem']}")
        click.echo(f"    raw: {entry['raw']}")
