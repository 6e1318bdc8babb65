"""--verbose shows each received packet once it is whole, however the port hands its bytes over."""

from dxlcli.cli.context import AppContext

REQUEST = bytes.fromhex("FF FF FD 00 01 07 00 02 84 00 04 00 1D 15")  # Read 132, 4 bytes, from ID 1
REPLY = bytes.fromhex("FF FF FD 00 01 08 00 55 00 00 08 00 00 1C 38")  # status: 00 08 00 00


def test_a_reply_read_in_two_pieces_is_one_line(capsys):
    app = AppContext()
    app._show_traffic("tx", REQUEST)
    app._show_traffic("rx", REPLY[:10])
    app._show_traffic("rx", REPLY[10:])
    app.close()
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 2, lines
    assert lines[0].startswith("> FF FF FD 00 01 07 00 02 84 00 04 00 1D 15 :: Read")
    assert lines[1] == "< FF FF FD 00 01 08 00 55 00 00 08 00 00 1C 38 :: Status from ID 1: data 00 08 00 00"


def test_a_reply_cut_short_is_shown_at_the_next_request(capsys):
    app = AppContext()
    app._show_traffic("tx", REQUEST)
    app._show_traffic("rx", REPLY[:12])
    app._show_traffic("tx", REQUEST)
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 3 and lines[1].startswith("< FF FF FD 00 01 08 00 55 00 00 08 00 ::") and "truncated" in lines[1]
    assert lines[2].startswith("> ")
