"""Output: JSON for scripts, text for people. The only module that writes results.

Results go to stdout; progress and notes go to stderr. Rich is imported only
by the functions that draw tables, so plain commands stay light.
"""

from __future__ import annotations

import json
import os
import re
import sys
from typing import Any, Dict, Iterable, List, Optional, Sequence

import click

from dxlcli.cli.context import AppContext


def emit_json(document: Any) -> None:
    """One JSON document on stdout."""
    click.echo(json.dumps(document, indent=2, sort_keys=False))


def emit_json_line(document: Any) -> None:
    """One line of NDJSON on stdout (streams)."""
    click.echo(json.dumps(document, separators=(",", ":")))


def emit_text(text: str = "") -> None:
    click.echo(text)


def note(text: str) -> None:
    """A remark for people, on stderr (never mixed into results); --quiet drops it."""
    ctx = click.get_current_context(silent=True)
    settings = ctx.find_object(AppContext) if ctx is not None else None
    if settings is not None and settings.quiet:
        return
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
        if key == "status_error_text":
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


# ---------------------------------------------------------------- bus commands
def id_ranges(ids: Sequence[int]) -> str:
    """[0, 1, 2, 5, 7, 8] -> '0-2,5,7-8'."""
    parts, run = [], []
    for servo_id in sorted(ids):
        if run and servo_id == run[-1] + 1:
            run.append(servo_id)
            continue
        if run:
            parts.append(f"{run[0]}-{run[-1]}" if len(run) > 1 else str(run[0]))
        run = [servo_id]
    if run:
        parts.append(f"{run[0]}-{run[-1]}" if len(run) > 1 else str(run[0]))
    return ",".join(parts)


def _baud_text(rate: int) -> str:
    from dxlcli.ops.targets import format_baud

    return format_baud(rate)


class ScanStream:
    """Scan output as it happens: a progress bar over rates (stderr), a line per servo (stdout)."""

    def __init__(self, json: bool, quiet: bool, total: int) -> None:
        self.json, self.quiet, self.total = json, quiet, total
        self.progress: Any = None
        self.task: Any = None
        self.header_done = False

    def __enter__(self) -> "ScanStream":
        if not self.quiet and sys.stderr.isatty() and "NO_COLOR" not in os.environ:
            from rich.progress import Progress

            self.progress = Progress(transient=True, console=_stderr_console())
            self.progress.start()
            self.task = self.progress.add_task("scanning", total=self.total)
        return self

    def __exit__(self, *exc: Any) -> None:
        if self.progress is not None:
            self.progress.stop()

    def rate(self, url: str, rate: int) -> None:
        if self.progress is not None:
            if self.header_done or self.progress.tasks[0].completed:
                self.progress.advance(self.task)
            self.progress.update(self.task, description=f"{url} at {_baud_text(rate)}")
            self.header_done = True

    def found(self, found: Any) -> None:
        if self.json:
            return
        line = f"ID {found.servo_id:>3}  {found.model or '?':<18} model {found.model_number:<5}  firmware {found.firmware:<3}  {_baud_text(found.baud):<10}  {found.port}"
        if found.alert:
            line += "  ALERT"
        if getattr(found, "protocol", 2) == 1:
            line += "  Protocol 1.0"
        if self.progress is not None and sys.stdout.isatty():
            # stdout and the bar share the terminal: print above the bar, once
            self.progress.console.print(line, highlight=False, markup=False, soft_wrap=True)
            return
        click.echo(line)  # results on stdout (a file or pipe while the bar runs on stderr)


def _stderr_console() -> Any:
    from rich.console import Console

    return Console(stderr=True)


def scan_summary(found: Sequence[Any], results: Sequence[Any]) -> None:
    by_rate: Dict[int, int] = {}
    for f in found:
        by_rate[f.baud] = by_rate.get(f.baud, 0) + 1
    rates = ", ".join(f"{count} at {_baud_text(rate)}" for rate, count in by_rate.items())
    ports = ", ".join(r.port for r in results)
    note(f"{len(found)} servo(s) found on {ports}: {rates}")


def alerts(settings: Any, report: Sequence[Dict[str, Any]]) -> None:
    for entry in report:
        names = ", ".join(entry["errors"]) or "no bits readable"
        settings.note(f"warning: ID {entry['id']} reports a hardware alert: {names}; 'dxl reboot {entry['id']}' clears it once the cause is fixed")


def _value_text(record: Dict[str, Any], units: bool) -> List[str]:
    if record.get("error"):  # a servo that did not answer: its error follows on stderr
        return ["failed"] + ([""] if units else []) + [""]
    cells = [str(record["value"])]
    if units:
        cells.append("" if record.get("value_in_unit") is None else f"{record['value_in_unit']:g} {record['unit']}")
    cells.append(record.get("meaning", ""))
    return cells


def item_values(records: Sequence[Dict[str, Any]], units: bool) -> None:
    columns = ["ID", "Item", "Value"] + (["In units"] if units else []) + ["Meaning"]
    rows = [[r["id"], r["item"]] + _value_text(r, units) for r in records]
    if not any(r.get("meaning") for r in records):
        columns = columns[:-1]
        rows = [row[:-1] for row in rows]
    table(None, columns, rows, {"ID": "right", "Value": "right", "In units": "right"})


def written(records: Sequence[Dict[str, Any]]) -> None:
    for r in records:
        if r.get("error"):
            click.echo(f"ID {r['id']}: {r['item']} = {r['value']} failed")
            continue
        state = "verified" if r.get("verified") else ("held until Action" if r.get("registered") else "written")
        if r.get("status_return_level") == 0 and not r.get("registered"):
            state = "sent, not verifiable (Status Return Level 0: the servo answers pings only)"
        extra = " (torque off for the write, back on)" if r.get("torque_restored") else ""
        click.echo(f"ID {r['id']}: {r['item']} = {r['value']} {state}{extra}")


def dump_table(dump: Dict[str, Any], match: Optional[str] = None, show_all: bool = True) -> None:
    """A servo's dump as a table; ``match`` keeps the items whose name contains it, and unless
    ``show_all`` the Indirect Address/Data blocks are folded to a line each (see fold_indirect)."""
    title = f"ID {dump['id']}: {dump['model']} (model {dump['model_number']}, firmware {dump['firmware']}), {dump['reads']} read(s)"
    rows = []
    for r in fold_indirect(matching(dump["items"], match), show_all, with_values=True):
        if isinstance(r, Folded):
            rows.append([r.span, r.name, "", "", "", "", r.note, ""])
            continue
        unit = "" if r["value_in_unit"] is None else f"{r['value_in_unit']:g} {r['unit']}"
        rows.append([r["address"], r["name"] + (" *" if r["differs"] else ""), r["access"], r["area"], r["value"], unit, r.get("meaning", ""), "" if r["initial"] is None else r["initial"]])
    table(title, ["Addr", "Item", "Access", "Area", "Value", "In units", "Meaning", "Initial"], rows, {"Addr": "right", "Value": "right", "In units": "right", "Initial": "right"})


def matching(rows: Sequence[Any], text: Optional[str]) -> List[Any]:
    """The rows (dicts with "name", or Items) whose name contains ``text``, compared as the registry
    compares names (case, spaces and punctuation ignored: "goal" finds "Goal Position")."""
    from dxlcli.registry import normalise

    if not text:
        return list(rows)
    wanted = normalise(text)
    return [row for row in rows if wanted in normalise(_name(row))]


def _name(row: Any) -> str:
    return row["name"] if isinstance(row, dict) else row.name


def _field(row: Any, key: str) -> Any:
    return row.get(key) if isinstance(row, dict) else getattr(row, key)


_INDIRECT = re.compile(r"^(Indirect (?:Address|Data)) (\d+)$")


def fold_indirect(rows: Sequence[Any], show_all: bool, with_values: bool) -> List[Any]:
    """``rows`` with each run of Indirect Address/Data items (two or more, numbered in a row) replaced by a
    Folded line, unless ``show_all``. With values, the block's items that differ from their initial value
    still follow that line, which says how many there are ("all at default", "2 set, listed below")."""
    if show_all:
        return list(rows)
    out: List[Any] = []
    block: List[Any] = []

    def number(row: Any) -> int:
        return int(_INDIRECT.match(_name(row)).group(2))

    def flush() -> None:
        if len(block) < 2:
            out.extend(block)
        else:
            first, last = block[0], block[-1]
            kind = _INDIRECT.match(_name(first)).group(1)
            span = f"{_field(first, 'address')}-{_field(last, 'address') + _field(last, 'size') - 1}"
            if with_values:
                changed = [row for row in block if _set(row, data_at)]
                note = f"{len(changed)} set, listed below" if changed else "all at default"
                out.append(Folded(f"{kind} {number(first)}..{number(last)}", span, len(block), note))
                out.extend(changed)
            else:
                out.append(Folded(f"{kind} {number(first)}..{number(last)}", span, len(block), "--all lists them"))
        block.clear()

    data_at = {int(m.group(2)): _field(row, "address") for row in rows for m in [_INDIRECT.match(_name(row))] if m and m.group(1) == "Indirect Data"}
    for row in rows:
        found = _INDIRECT.match(_name(row))
        if found and block and found.group(1) == _INDIRECT.match(_name(block[-1])).group(1) and number(row) == number(block[-1]) + 1:
            block.append(row)
            continue
        flush()
        if found:
            block.append(row)
        else:
            out.append(row)
    flush()
    return out


def _set(row: Dict[str, Any], data_at: Dict[int, int]) -> bool:
    """Whether an Indirect item holds something: it differs from its initial value, or, where the registry
    has none, from the e-manual's default (an Indirect Address points at its own Indirect Data; 0 on the
    simulator; Indirect Data 0)."""
    if row.get("initial") is not None:
        return bool(row.get("differs"))
    found = _INDIRECT.match(row["name"])
    defaults = {0}
    if found.group(1) == "Indirect Address" and int(found.group(2)) in data_at:
        defaults.add(data_at[int(found.group(2))])
    return row.get("value") not in defaults


class Folded:
    """One line standing for a block of Indirect items: its name ("Indirect Data 1..28"), addresses, count, note."""

    def __init__(self, name: str, span: str, count: int, note: str) -> None:
        self.name, self.span, self.count, self.note = name, span, count, note

    def __str__(self) -> str:
        return f"{self.name} (addresses {self.span}): {self.note}"


def paged(emit: Any) -> None:
    """Run ``emit`` (which prints a result); on a terminal, through a pager when the output is taller than it.

    Never in a pipe or a test: only when stdout is a terminal is the output first drawn plain to measure it.
    """
    if not sys.stdout.isatty():
        emit()
        return
    import contextlib
    import io
    import shutil

    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        emit()
    text = buffer.getvalue()
    if text.count("\n") >= shutil.get_terminal_size().lines:
        click.echo_via_pager(text)
    else:
        emit()


def watch(samples: Iterable[Any], units: bool, as_json: bool, log: Any = None) -> List[str]:
    """Show ``samples`` (ops.sampling.Sample, one per period) until they end or Ctrl-C: a live table, or NDJSON lines.

    A sample whose reply was lost (a lost or garbled reply on a noisy bus,
    after a first good one) is shown as failed and the watch goes on; the
    messages of those samples are returned. A first sample that fails, or any
    other error (the port gone, a bad item), ends the watch (``samples``
    raises it). ``log`` (ops.csvlog.CsvLog) gets every sample as it comes.
    """
    import time

    failed: List[str] = []
    live = None
    widths: Dict[str, int] = {}  # the widest cell seen per column: the table keeps its shape between frames
    taken, last_time_s = 0, 0.0
    try:
        if not as_json and use_color():
            from rich.live import Live

            live = Live(auto_refresh=False)
            live.start()
        last: Any = None
        for sample in samples:
            taken, last_time_s = sample.number, sample.time_s
            if sample.lost:
                failed.append(sample.problem)
            if log is not None:
                log.write(sample)
            if as_json:
                line: Dict[str, Any] = {"time": round(time.time(), 3), "values": sample.records if not sample.lost else []}
                if sample.lost:  # an error record, as everywhere (docs/json.md)
                    line["error"] = {"message": sample.problem, "exit_code": sample.problem_code}
                emit_json_line(line)
            elif live is not None:
                last = sample.records if not sample.lost else last
                live.update(_rich_values(last or [], units, sample.problem, caption=watch_caption(sample), widths=widths), refresh=True)
            elif sample.lost:
                click.echo(f"sample failed: {sample.problem}")
            else:
                click.echo("  ".join(f"ID {r['id']} {r['item']}={r['value']}" for r in sample.records))
    except KeyboardInterrupt:  # Ctrl-C is how a watch ends: say how far it got, exit as the samples decide
        if live is not None:
            live.stop()
            live = None
        note(f"stopped after {taken} sample(s) in {last_time_s:.1f} s" + (f"; {log.rows} row(s) in {log.path}" if log is not None else ""))
    finally:
        if live is not None:
            live.stop()
    return failed


def watch_caption(sample: Any) -> str:
    """'sample 12 at 14:03:07.250 (t 5.502 s) · Ctrl-C to stop': when the reply came, local time and since the start."""
    import datetime

    now = datetime.datetime.now().strftime("%H:%M:%S.%f")[:-3]
    return f"sample {sample.number} at {now} (t {sample.time_s:.3f} s) · Ctrl-C to stop"


def _rich_values(records: Sequence[Dict[str, Any]], units: bool, problem: Optional[str] = None, *, caption: Optional[str] = None,
                 widths: Optional[Dict[str, int]] = None) -> Any:
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    # a failed sample keeps the last values on screen, with why this one failed under them; the lines go
    # under the table rather than in its caption, which would wrap to the table's width
    lines = ([Text(f"last sample failed: {problem}", style="red")] if problem else []) + ([Text(caption)] if caption else [])
    grid = Table(header_style="bold")
    columns = ["ID", "Item", "Value"] + (["In units"] if units else [])
    rows = [[str(r["id"]), r["item"], *_value_text(r, units)[: 2 if units else 1]] for r in records]
    widths = widths if widths is not None else {}
    for i, column in enumerate(columns):
        widths[column] = max([widths.get(column, len(column))] + [len(row[i]) for row in rows])
        grid.add_column(column, justify="left" if column == "Item" else "right", min_width=widths[column])
    for row in rows:
        grid.add_row(*row)
    return Group(grid, *lines) if lines else grid


def doctor_report(report: Dict[str, Any]) -> None:
    marks = {"ok": "ok  ", "warning": "warn", "problem": "FAIL"}
    click.echo(f"dxl doctor: {report['port']}")
    for s in report["servos"]:
        click.echo(f"  found ID {s['id']} {s['model']} at {_baud_text(s['baud'])}")
    for f in report["findings"]:
        click.echo(f"[{marks[f['level']]}] {f['check']}: {f['finding']}")
        if f.get("next_step"):
            click.echo(f"       next: {f['next_step']}")


def plan_report(report: Dict[str, Any]) -> None:
    words = {"unchanged": "unchanged", "changed": "changed, verified", "would_change": "would change",
             "missing": "MISSING", "wrong_model": "WRONG MODEL", "failed": "FAILED", "skipped": "not touched"}
    for servo in report["servos"]:
        click.echo(f"ID {servo['id']} ({servo['model']}): {words.get(servo['status'], servo['status'])}")
        for change in servo["changes"]:
            mark = " ok" if change.get("verified") else ""
            click.echo(f"    {change['item']}: {change['old']} -> {change['new']}{mark}")
        if servo.get("error"):
            click.echo(f"    {servo['error']['message']}")
    counts = ", ".join(f"{n} {status.replace('_', ' ')}" for status, n in report["counts"].items())
    note(("dry run: " if report["dry_run"] else "") + counts)


def diff_report(differences: Sequence[Dict[str, Any]], labels: Sequence[str]) -> None:
    if not differences:
        note(f"no differences between {labels[0]} and {labels[1]}")
        return
    for servo in differences:
        if servo["only_in"]:
            click.echo(f"ID {servo['id']}: only in {labels[0] if servo['only_in'] == 'a' else labels[1]}")
            continue
        click.echo(f"ID {servo['id']}:")
        for item in servo["items"]:
            click.echo(f"    {item['item']}: {item['old']} -> {item['new']}")


# ---------------------------------------------------------------- captures (frame decode, sniff)
def _when(entry: Dict[str, Any]) -> str:
    where = f"@{entry['offset']}"
    if entry.get("time") is not None:
        where += f" t={entry['time']:.6f}"
    return where


def _ids_text(ids: Sequence[int]) -> str:
    return ("ID " if len(ids) == 1 else "IDs ") + ", ".join(str(i) for i in ids)


def frame_entry_lines(entry: Dict[str, Any]) -> List[str]:
    """The lines of one frame's block: headline, ID and instruction, fields, CRC, pairing, raw bytes."""
    where = _when(entry)
    if entry["kind"] == "skipped":
        return [f"{where} skipped {entry['length']} byte(s) :: {entry['reason']}", f"    raw: {entry['raw']}"]
    lines = [f"{where} {entry['kind']} :: {entry['summary']}"]
    head = f"    ID {entry['id']}, {entry['instruction']} (0x{entry['instruction_code']:02X})"
    if entry["kind"] == "status" and entry.get("status_error") is not None:
        head += f", error 0x{entry['status_error']:02X} ({entry['status_error_text']})"
    lines.append(head)
    if entry["crc_ok"]:
        fields = dict(entry["fields"] or {})
        fields.pop("item", None)  # the headline names it
        if fields.get("item_value") == fields.get("value"):
            fields.pop("item_value", None)
        lines += [f"    {line}" for line in _field_lines(fields)]
        stuffing = "stuffed" if entry["stuffed"] else "not stuffed"
        lines.append(f"    CRC ok ({entry['raw'][-5:]}), {stuffing}")
    else:
        lines.append(f"    CRC bad: expected {entry['crc_expected']}, received {entry['crc_received']}; values not shown")
    if entry.get("reply_to") is not None:
        latency = entry.get("latency_s")
        after = f", {latency * 1000:.3f} ms after it" if latency is not None else ""
        lines.append(f"    answers frame #{entry['reply_to']}{after}")
    if entry.get("unsolicited"):
        lines.append("    answers nothing: no instruction just before it asked this ID for a reply")
    if entry.get("missing_replies"):
        lines.append(f"    no reply from {_ids_text(entry['missing_replies'])}")
    if entry.get("retry_of") is not None:
        lines.append(f"    retry of frame #{entry['retry_of']}, which got no good reply")
    if entry.get("problem") and entry["crc_ok"]:
        lines.append(f"    malformed: {entry['problem']}")
    lines.append(f"    raw: {entry['raw']}")
    return lines


class EntryWriter:
    """Writes entries as they come: text blocks, one JSON list (streamed), or JSON lines.

    The JSON list holds one compact object a line (``jq .`` indents it): written
    item by item, so a capture of any size never has to fit in memory, and by
    ops.entry_json (json's text, written by the C speed-up when it was built;
    indenting is pure Python, and was 2x slower than the bus).
    """

    def __init__(self, mode: str, flush: bool = False) -> None:
        self.mode = mode  # text | json | jsonl
        self.flush = flush
        self.count = 0
        self.out = sys.stdout  # the stream of this run (a test runner swaps it)
        from dxlcli.ops.entry_json import entry_json

        self._dumps = entry_json

    def entry_text(self, entry: Dict[str, Any]) -> str:
        """One entry as this writer writes it, without what separates entries: a JSON object, or a text block."""
        if self.mode == "text":
            return "\n".join(frame_entry_lines(entry)) + "\n"
        return self._dumps(entry)

    def write(self, entry: Dict[str, Any]) -> None:
        self.write_texts([self.entry_text(entry)])

    def write_texts(self, texts: List[str]) -> None:
        """Entries already rendered by ``entry_text`` (or from its templates: capture.shapes), written in one go."""
        if not texts:
            return
        out = self.out
        if self.mode == "jsonl":
            out.write("\n".join(texts) + "\n")
        elif self.mode == "json":
            out.write(("[\n" if not self.count else ",\n") + ",\n".join(texts))
        else:
            out.write(("\n" if self.count else "") + "\n".join(texts))
        self.count += len(texts)
        if self.flush:
            out.flush()

    def close(self) -> None:
        if self.mode == "json":
            self.out.write("\n]\n" if self.count else "[]\n")
        self.out.flush()


def _ms(seconds: Optional[float]) -> str:
    return "" if seconds is None else f"{seconds * 1000:.3f}"


def capture_summary(doc: Dict[str, Any]) -> None:
    """The --summary report: totals, then counts per instruction, then a table per ID."""
    span = f", {doc['duration_s']:.6f} s from first to last packet" if doc.get("duration_s") is not None else ""
    fmt = f" ({doc['format']})" if doc.get("format") else ""
    click.echo(f"capture: {doc['bytes']} bytes{fmt}{span}")
    click.echo(
        f"packets: {doc['packets']} ({doc['instructions']} instructions, {doc['statuses']} status), "
        f"{doc['crc_failures']} failed their CRC, {doc['status_errors']} status with an error"
    )
    skipped = doc["skipped"]
    reasons = ", ".join(f"{reason} {count}" for reason, count in skipped["by_reason"].items())
    click.echo(f"skipped: {skipped['bytes']} bytes in {skipped['runs']} run(s)" + (f" ({reasons})" if reasons else ""))
    click.echo(
        f"exchanges: {doc['missing_replies']} missing replies, {doc['retries']} retries, "
        f"{doc['unsolicited_replies']} replies answering nothing"
    )
    if doc["by_instruction"]:
        click.echo("by instruction: " + ", ".join(f"{key} {count}" for key, count in doc["by_instruction"].items()))
    rows = []
    for servo_id, per in doc["by_id"].items():
        latency = per["latency_s"] or {}
        rows.append([
            servo_id, per["instructions"], per["statuses"], per["crc_failures"], per["status_errors"],
            per["missing_replies"], per["retries"], per["unsolicited_replies"],
            _ms(latency.get("min")), _ms(latency.get("median")), _ms(latency.get("p99")), _ms(latency.get("max")),
        ])
    if rows:
        columns = ["ID", "Sent", "Status", "CRC bad", "Errors", "Missing", "Retries", "Unasked", "Lat min ms", "median", "p99", "max"]
        table(None, columns, rows, {c: "right" for c in columns})
    capture_figures(doc)


def capture_figures(doc: Dict[str, Any]) -> None:
    """What a sick bus shows first: the busiest instructions, the errors by kind per ID, a latency histogram."""
    busiest = doc.get("busiest") or []
    if busiest:
        click.echo("busiest: " + ", ".join(f"{b['instruction']} {b['count']}" for b in busiest))
    troubled = [(servo_id, per["errors"]) for servo_id, per in doc["by_id"].items() if per.get("errors")]
    if troubled:
        click.echo("errors by kind:")
        for servo_id, errors in troubled:
            click.echo(f"  ID {servo_id}: " + ", ".join(f"{kind} {count}" for kind, count in errors.items()))
    latency = doc.get("latency_s")
    if latency and latency.get("histogram"):
        click.echo(f"reply latency ({latency['count']} replies, median {_ms(latency['median'])} ms, "
                   f"p99 {_ms(latency['p99'])} ms, max {_ms(latency['max'])} ms):")
        for line in latency_histogram_lines(latency["histogram"]):
            click.echo(line)


def latency_histogram_lines(buckets: Sequence[Dict[str, Any]], width: int = 40) -> List[str]:
    """``  0.200-0.249 ms  ########  3``: one line per bucket, the bars scaled to the fullest."""
    most = max((b["count"] for b in buckets), default=0) or 1
    labels = [f"{_ms(b['from_s'])}-{_ms(b['to_s'] - 1e-6)} ms" for b in buckets]
    pad = max(len(label) for label in labels)
    return [f"  {label.rjust(pad)}  {('#' * max(1 if b['count'] else 0, round(b['count'] * width / most))).ljust(width)}  {b['count']}".rstrip()
            for label, b in zip(labels, buckets)]


# ---------------------------------------------------------------- captures, compact view: one line per exchange
_KEYED = ("factory_reset", "clear", "control_table_backup")  # their summary says what the option did


def _compact_value(part: Dict[str, Any]) -> str:
    """A value as the compact line shows it: signed when the item says so, with its unit when asked."""
    value = part.get("item_value", part.get("value"))
    if value is None and part.get("data") is not None:
        return f"data {part['data']}"
    if part.get("value_in_unit") is not None:
        return f"{value} ({part['value_in_unit']:g} {part['unit']})"
    return str(value)


def _compact_label(part: Dict[str, Any], address: Any = None, length: Any = None) -> str:
    """"Present Position", or "address 132 (4 bytes)" when no model names it."""
    if part.get("item"):
        return part["item"]
    address = part.get("address", address)
    length = part.get("length", length)
    if address is None:
        return "?"
    return f"address {address}" + (f" ({length} byte{'s' if length != 1 else ''})" if length is not None else "")


def _compact_title(entry: Dict[str, Any]) -> str:
    """"Sync Read" from the entry's key "sync_read" (the cli layer does not read the protocol's tables)."""
    if entry["kind"] == "status" or entry.get("instruction_code") is None:
        return "Status"
    return " ".join(word.capitalize() if word.isalpha() else word for word in entry["instruction"].split("_"))


def _compact_who(entry: Dict[str, Any]) -> str:
    fields = entry.get("fields") or {}
    ids = fields.get("ids") or [part["id"] for part in fields.get("reads") or fields.get("writes") or ()]
    tag = "[1.0] " if entry.get("protocol") == 1 else ""
    if ids and entry["kind"] == "instruction":
        return tag + _ids_text(ids).replace(", ", ",")
    if entry.get("id") is None:
        return tag + "ID ?"
    return tag + ("broadcast" if entry["id"] == 254 and entry["kind"] == "instruction" else f"ID {entry['id']}")


def _compact_request(entry: Dict[str, Any]) -> str:
    """What an instruction asked, in a few words: "Read Present Position", "Write Goal Position = 512"."""
    title = _compact_title(entry)
    if not entry["crc_ok"]:
        return f"{title}  CRC bad"
    fields = entry.get("fields") or {}
    key = entry["instruction"]
    if key in _KEYED:
        return entry["summary"]
    if fields.get("writes"):
        address, length = fields.get("address"), fields.get("length")
        if "address" in fields and all("address" not in w for w in fields["writes"]):  # one span for every ID: a Sync Write
            label = fields.get("item") or _compact_label({}, address, length)
            return f"{title} {label}: " + ", ".join(f"{w['id']} = {_compact_value(w)}" for w in fields["writes"])
        return f"{title} " + ", ".join(f"{w['id']}: {_compact_label(w, address, length)} = {_compact_value(w)}" for w in fields["writes"])
    if fields.get("reads"):
        return f"{title} " + ", ".join(f"{r['id']}: {_compact_label(r)}" for r in fields["reads"])
    if "address" in fields and key in ("write", "reg_write"):
        return f"{title} {_compact_label(fields)} = {_compact_value(fields)}"
    if "address" in fields and "length" in fields:
        return f"{title} {_compact_label(fields)}"
    return title


def _compact_reply(reply: Dict[str, Any], is_read: bool) -> str:
    """A reply's outcome: its value ("2048"), "ok", its error, or "CRC bad"."""
    if not reply["crc_ok"]:
        return "CRC bad"
    fields = reply.get("fields") or {}
    error = reply["status_error_text"] if reply.get("status_error") else None
    if "model_number" in fields:
        shown = f"model {fields['model_number']}, firmware {fields['firmware']}"
    elif fields.get("slots"):
        shown = ", ".join(f"{s['id']}: " + (_compact_value(s) if s["crc_ok"] else "CRC bad")
                          + (f" {s['status_error_text']}" if s.get("status_error") else "") for s in fields["slots"])
    elif fields.get("data") is not None and (fields.get("length") or fields.get("address") is None):
        shown = _compact_value(fields)
    else:
        shown = None
    if reply.get("problem"):
        shown = (f"{shown}, " if shown else "") + f"malformed: {reply['problem']}"
    if shown is not None and error:
        return f"{shown} {error}"
    return shown or error or ("no data" if is_read else "ok")


_READ_KEYS = {"read", "sync_read", "bulk_read", "fast_sync_read", "fast_bulk_read", "ping"}


def compact_line(entry: Dict[str, Any], replies: Sequence[Dict[str, Any]] = ()) -> str:
    """One line for an exchange (an instruction and the replies shown with it), a lone status, or a skipped run.

    ``  0.012345  ID 1  Read Present Position -> 2048  (0.250 ms)``: the time
    (when the capture has times), who, what was asked, what came back, the
    first reply's latency.
    """
    when = f"{entry['time']:10.6f}  " if entry.get("time") is not None else ""
    if entry["kind"] == "skipped":
        return f"{when}skipped {entry['length']} byte{'s' if entry['length'] != 1 else ''}: {entry['reason']}"
    if entry["kind"] == "status":  # not shown with its request: unasked, or its request was filtered out
        outcome = _compact_reply(entry, False)
        line = f"{when}{_compact_who(entry)}  Status" + (f"  {outcome}" if outcome == "ok" or outcome == entry.get("status_error_text")
                                                         or not entry["crc_ok"] else f" -> {outcome}")
        if entry.get("unsolicited"):
            line += "  answers nothing"
        elif entry.get("reply_to") is not None:
            line += f"  reply to #{entry['reply_to']}"
        if entry.get("latency_s") is not None:
            line += f"  ({entry['latency_s'] * 1000:.3f} ms)"
        return line
    line = f"{when}{_compact_who(entry)}  {_compact_request(entry)}"
    if entry["crc_ok"] and entry.get("problem"):
        line += f"  malformed: {entry['problem']}"
    is_read = entry["instruction"] in _READ_KEYS
    asks_data = is_read and entry["instruction"] != "ping"  # a 1.0 ping reply carries nothing: "ok"
    many = len(replies) > 1 or bool(replies and entry.get("missing_replies")) or (
        entry["instruction"] in ("sync_read", "bulk_read") and entry.get("missing_replies") and len(entry["missing_replies"]) > 1)
    outcome = []
    if many:
        by_id = [(r.get("id"), _compact_reply(r, asks_data)) for r in replies] + [(i, "no reply") for i in entry.get("missing_replies") or ()]
        outcome.append(", ".join(f"{servo_id}: {text}" for servo_id, text in by_id))
    elif replies:
        outcome.append(_compact_reply(replies[0], asks_data))
    elif entry.get("missing_replies"):
        outcome.append("no reply")
    if outcome:
        line += (" -> " if is_read and (replies or many) else "  ") + outcome[0]
    if entry.get("retry_of") is not None:
        line += "  retry"
    latency = next((r["latency_s"] for r in replies if r.get("latency_s") is not None), None)
    if latency is not None:
        line += f"  ({latency * 1000:.3f} ms)"
    return line
