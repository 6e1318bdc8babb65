"""Only the optional C speed-up lives here; everything else is in pyproject.toml.

``optional=True``: with no C compiler (or no Python headers) the build says
so and goes on, and dxlcli runs its pure-Python parser (same events, slower).
"""

from setuptools import Extension, setup

setup(ext_modules=[Extension("_dxlcli_speedups", ["dxlcli/protocol/_speedups.c", "dxlcli/ops/_entry_json.c"], optional=True)])
