"""One decode run: records in, the selected entries out, counted for --summary.

What `dxl frame decode` and `dxl sniff` do with a stream, wherever it comes
from (a file, hex words, a live port). Imports capture only.
"""

from __future__ import annotations

from typing import Any, Dict, Iterable, List, Optional

from dxlcli.capture.decode import Entry, entry_is_clean, record_entry
from dxlcli.capture.filters import EntryFilter
from dxlcli.capture.pairing import Record
from dxlcli.capture.summary import CaptureSummary


TEXTS_AT_ONCE = 512  # records whose texts are written in one go: fewer calls, and the texts held stay small


class DecodeRun:
    """Records in, selected entries out, counted: what `frame decode` and `sniff` do with a stream.

    ``take(record)`` returns the record's entry when it is to be shown (None when
    the filters drop it, or when ``show`` is off), and counts it when ``summary``.
    Counting without showing or filtering never builds the entries: the fast path.
    """

    def __init__(
        self,
        namer: Any = None,
        selected: Optional[EntryFilter] = None,
        units: bool = False,
        summary: bool = False,
        capture_format: Optional[str] = None,
        show: bool = True,
    ) -> None:
        self.namer = namer
        self.selected = selected if selected is not None else EntryFilter()
        self.units = units
        self.show = show
        self.totals = CaptureSummary(capture_format) if summary else None
        self.seen = 0  # records taken
        self.clean = True  # no shown packet failed its CRC or was malformed, no bytes skipped
        self._shapes: Any = None  # the ShapeRenderer of write_batches, kept from one call to the next

    @property
    def counting_only(self) -> bool:
        """Nothing to show or filter: records are only counted, no entry is built."""
        return self.totals is not None and not self.show and not self.selected.active

    def take(self, record: Record) -> Optional[Entry]:
        self.seen += 1
        totals = self.totals
        if self.counting_only:
            totals.add(record)
            if self.clean and not totals.clean:
                self.clean = False
            return None
        selected = self.selected
        verdict = selected.decide(record) if selected.active else True
        if verdict is False:
            return None
        entry = record_entry(record, self.namer, self.units)
        if verdict is None and not selected(entry):
            return None
        if self.clean and not entry_is_clean(entry):
            self.clean = False
        if totals is not None:
            totals.add(record)
        return entry if self.show else None

    def entries(self, records: Iterable[Record]) -> Iterable[Entry]:
        """The entries to show, from ``records`` (consumed even when nothing is shown)."""
        if self.counting_only:  # the records go to the counters in one loop
            self.seen += self.totals.add_all(records)
            self.clean = self.clean and self.totals.clean
            return
        take = self.take
        for record in records:
            entry = take(record)
            if entry is not None:
                yield entry

    def count_chunks(self, chunks: Any, max_length: int, protocol: Any = 2, byte_s: Optional[float] = None) -> None:
        """Count a whole capture of ``(bytes, marks)`` chunks (``counting_only`` runs): no record is made for
        the common exchanges (capture.counting)."""
        from dxlcli.capture.counting import count_chunks

        self.seen += count_chunks(chunks, self.totals, max_length, protocol, byte_s)
        self.clean = self.clean and self.totals.clean

    @property
    def shows_all(self) -> bool:
        """Every record is shown, nothing counted: what write_batches is for."""
        return self.show and not self.selected.active and self.totals is None

    def _shape_renderer(self, writer: Any) -> Any:
        from dxlcli.capture.shapes import ShapeRenderer

        shapes = self._shapes
        if shapes is None or shapes.render != writer.entry_text:
            shapes = self._shapes = ShapeRenderer(writer.entry_text, writer.mode != "text", self.namer, self.units)
        return shapes

    def write_chunks(self, chunks: Any, writer: Any, max_length: int, protocol: Any = 2, byte_s: Optional[float] = None) -> None:
        """Every record of a whole capture of ``(bytes, marks)`` chunks shown (``shows_all`` runs) to ``writer``
        (``entry_text``, ``write_texts``, ``mode``): the common exchanges written from templates with no record
        made (capture.templated), the rest as write_batches writes them."""
        from dxlcli.capture.templated import write_chunks

        shapes = self._shape_renderer(writer)
        self.seen += write_chunks(chunks, shapes, writer.write_texts, max_length, protocol, byte_s)
        self.clean = self.clean and shapes.clean

    def write_batches(self, batches: Iterable[List[Record]], writer: Any) -> None:
        """Every record shown, a batch at a time, to ``writer`` (``entry_text``, ``write_texts``, ``mode``): the
        repeated shapes from templates (capture.shapes), the rest by the writer's own ``entry_text``."""
        shapes = self._shape_renderer(writer)
        for records in batches:
            for start in range(0, len(records), TEXTS_AT_ONCE):  # a 64 KiB chunk holds some 3000 packets
                part = records[start : start + TEXTS_AT_ONCE] if len(records) > TEXTS_AT_ONCE else records
                writer.write_texts(shapes.texts(part))
            self.seen += len(records)
        self.clean = self.clean and shapes.clean  # (every record so far: shapes.clean is kept across calls)

    def summary(self) -> Optional[Dict[str, Any]]:
        return self.totals.document() if self.totals is not None else None

    def item_unknown(self) -> bool:
        """True when --item was given but no model was ever known to look it up."""
        selected = self.selected
        return selected.item is not None and not selected.item_checked and not getattr(self.namer, "knows_any", False)
