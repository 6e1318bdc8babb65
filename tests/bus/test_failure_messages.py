"""A failed exchange says how many tries it made: the retries asked for, not the Bus's default."""

import pytest

from dxlcli.errors import NoReplyError
from dxlcli.ops.connect import connect


@pytest.mark.parametrize("retries, tries", [(0, 1), (1, 2), (None, 3)])
def test_no_reply_counts_the_tries_made(retries, tries):
    bus = connect("sim://", 57600)
    try:
        sent = bus.transactions
        with pytest.raises(NoReplyError, match=rf"\({tries} tries\)"):
            bus.ping(9, retries=retries)
        assert bus.transactions - sent == tries
    finally:
        bus.close()
