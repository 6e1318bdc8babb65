"""Moved to dxlcli.yamlfile (the simulator's bus files need it too); kept for importers of the old place."""

from dxlcli.yamlfile import MAX_FILE_BYTES, Lines, line_of, load_with_lines, read_text

__all__ = ["MAX_FILE_BYTES", "Lines", "line_of", "load_with_lines", "read_text"]
