"""Readers that turn captured byte streams (hex text, binary, ...) into bytes."""

from dxlcli.capture.hextext import parse_hex, parse_hex_token

__all__ = ["parse_hex", "parse_hex_token"]
