"""How many examples each hypothesis test tries: a third by default, all with DXLCLI_THOROUGH=1.

The default run is the one every change pays for (the README's test
command, CI); the properties and the inputs they draw from are the same in
both, only the number of random inputs differs. Run the thorough count
before a release or after touching the parser, the C speed-ups or a loader:

    DXLCLI_THOROUGH=1 python -m pytest -n 4 tests/fuzz tests/protocol tests/ops tests/capture
"""

import os

THOROUGH = os.environ.get("DXLCLI_THOROUGH", "") not in ("", "0")


def examples(thorough: int) -> int:
    """``thorough`` examples in a thorough run, a third of them (at least 10) otherwise."""
    return thorough if THOROUGH else max(10, thorough // 3)
