"""Raw binary captures: the bytes as they crossed the wire, no timestamps.

What a second adapter records with ``cat /dev/ttyUSB1 > bus.bin`` (or a
terminal program's "save raw"). Read in fixed chunks, so a capture of any size
streams in constant memory. Imports only the stdlib.
"""

from __future__ import annotations

from typing import BinaryIO, Iterator, Tuple

CHUNK_BYTES = 1 << 16


def binary_chunks(handle: BinaryIO, first: bytes = b"", size: int = CHUNK_BYTES) -> Iterator[Tuple[bytes, None]]:
    """``(bytes, None)`` chunks: ``first`` (already read while detecting), then the rest of ``handle``."""
    if first:
        yield first, None
    while True:
        data = handle.read(size)
        if not data:
            return
        yield bytes(data), None
