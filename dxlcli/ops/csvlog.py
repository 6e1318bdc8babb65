"""``--csv FILE`` of ``read --watch`` and ``plot``: one row per (sample, ID, item).

    time_s,id,item,value                    (with --units: ,value_in_unit)

``time_s`` is the sample's time from the bus exchange (ops.sampling), in
seconds from the first request, to the microsecond. A lost sample has no
rows (its gap shows in time_s); a servo that failed within a sample has none
either. Rows are flushed after each sample, so ``tail -f`` and a Ctrl-C both
see every sample taken.
"""

from __future__ import annotations

import csv
from typing import IO, Any, Dict, Optional, Sequence

from dxlcli.errors import OutputError
from dxlcli.ops.sampling import Sample

HEADER = ["time_s", "id", "item", "value"]
UNIT_COLUMN = "value_in_unit"


def _reason(error: OSError) -> str:
    return error.strerror or str(error)


class CsvLog:
    """A CSV file of samples, opened (and its header written) at once, so a bad path fails before any read."""

    def __init__(self, path: str, *, units: bool = False) -> None:
        self.path = path
        self.units = units
        self.rows = 0
        try:
            self._file: Optional[IO[str]] = open(path, "w", newline="", encoding="utf-8")
        except OSError as error:
            raise OutputError(f"cannot write the CSV file {path}: {_reason(error)}") from None
        self._writer = csv.writer(self._file, lineterminator="\n")
        self._write_rows([HEADER + ([UNIT_COLUMN] if units else [])])

    def _write_rows(self, rows: Any) -> None:
        assert self._file is not None, "CsvLog used after close"
        try:
            self._writer.writerows(rows)
            self._file.flush()
        except OSError as error:
            raise OutputError(f"writing the CSV file {self.path} failed: {_reason(error)}") from None

    def write(self, sample: Sample) -> int:
        """The sample's rows (none for a lost sample, or a servo that failed in it); how many."""
        if sample.records is None:
            return 0
        return self.write_records(sample.time_s, sample.records)

    def write_records(self, time_s: float, records: Sequence[Dict[str, Any]]) -> int:
        """Rows at ``time_s`` for ``records`` (``{"id", "item", "value"[, "value_in_unit"]}``, as read_items gives
        them; failed ones are left out); how many."""
        time_text = f"{time_s:.6f}"
        rows = []
        for record in records:
            if record.get("error") or "value" not in record:
                continue
            row = [time_text, record["id"], record["item"], record["value"]]
            if self.units:
                in_unit = record.get("value_in_unit")
                row.append("" if in_unit is None else f"{in_unit:.10g}")
            rows.append(row)
        self._write_rows(rows)
        self.rows += len(rows)
        return len(rows)

    def close(self) -> None:
        if self._file is None:
            return
        try:
            self._file.close()
        except OSError as error:
            raise OutputError(f"closing the CSV file {self.path} failed: {_reason(error)}") from None
        finally:
            self._file = None

    def __enter__(self) -> "CsvLog":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()
