"""Opening captures (files, stdin, words on the command line) and choosing what of them to show."""

from __future__ import annotations

import contextlib
import gc
from typing import Any, Iterator, Optional, Sequence, Tuple

from dxlcli.capture import Capture, hex_argument_chunks, open_capture
from dxlcli.capture.decode import Chunks
from dxlcli.capture.filters import EntryFilter
from dxlcli.capture.naming import StreamNamer
from dxlcli.errors import InputError
from dxlcli.ops.naming import stream_namer


def select_entries(
    model: Optional[str] = None,
    bus_file: Optional[str] = None,
    ids: Sequence[int] = (),
    instructions: Sequence[str] = (),
    item: Optional[str] = None,
    errors_only: bool = False,
) -> Tuple[StreamNamer, EntryFilter]:
    """The namer (--model, --bus) and the filter (--id, --instruction, --item, --errors-only) of a decode.

    Raises:
        InputError: an unreadable bus file, an unknown model, instruction or item.
    """
    namer = stream_namer(model, bus_file)
    return namer, EntryFilter(ids, instructions, item, errors_only, namer)


def open_capture_file(path: Optional[str], fmt: str, sample_rate: Optional[float] = None, stdin: Any = None) -> Tuple[Capture, Any]:
    """Open a capture file (or stdin) for streaming: ``(capture, handle)``; close the handle after.

    Raises:
        InputError: the file cannot be read, or is not in the forced format.
    """
    if path is not None:
        try:
            handle = open(path, "rb")
        except OSError as error:
            raise InputError(f"cannot read {path}: {error.strerror}") from None
        what = path
    else:
        handle, what = stdin, "stdin"
    try:
        return open_capture(handle, fmt, what, sample_rate), handle
    except BaseException:
        if path is not None:
            handle.close()
        raise


def argument_chunks(words: Sequence[str]) -> Chunks:
    """Chunks from hex given as command-line words."""
    return list(hex_argument_chunks(list(words)))


@contextlib.contextmanager
def relaxed_gc() -> Iterator[None]:
    """Collect garbage less often while decoding a large capture.

    Decoding makes millions of short-lived, cycle-free objects; the default
    thresholds run a collection every 700 of them (about 15% of the time).
    """
    old = gc.get_threshold()
    gc.set_threshold(50000, 20, 100)
    try:
        yield
    finally:
        gc.set_threshold(*old)
