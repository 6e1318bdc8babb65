"""`dxl read ID[,ID...] ITEM...`"""

from __future__ import annotations

from typing import List, Optional, Tuple

import click

from dxlcli.cli.context import app
from dxlcli.cli.options import common_options
from dxlcli.cli.types import IdList, complete_item


@click.command()
@click.argument("ids", type=IdList())
@click.argument("items", nargs=-1, required=True, shell_complete=complete_item)
@click.option("--units", is_flag=True, help="Also show each value in its unit (deg, rpm, mA, V, degC, %).")
@click.option("--fast", is_flag=True, help="Several IDs: use Fast Sync/Bulk Read (firmware that has it).")
@click.option("--watch", "watch", is_flag=False, flag_value=0.5, default=None, type=click.FloatRange(min=0.02), metavar="[SECONDS]", help="Repeat every SECONDS (default 0.5) until Ctrl-C.")
@click.option("--count", type=click.IntRange(min=1), default=None, help="With --watch: stop after this many samples.")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None, metavar="FILE",
              help="With --watch: also log every sample to FILE (time_s,id,item,value[,value_in_unit]).")
@common_options
def read(ids: List[int], items: Tuple[str, ...], units: bool, fast: bool, watch: Optional[float], count: Optional[int],
         csv_path: Optional[str]) -> None:
    """Read ITEMs (names such as "Present Position", or ADDRESS:SIZE) from IDs.

    The model of each ID comes from a ping (once per run). Several items on one
    servo are read in one Read; several IDs in one Sync Read (or Bulk Read
    when their models differ). Every ID is read even when one does not
    answer: the others are shown, then the error (exit 3). With --watch, a sample whose reply is lost
    (after a first good one) is shown as failed and the watch goes on; the
    exit code is then 3. The live table says which sample it shows and
    when; --csv FILE logs each sample with its time from the bus exchange.

    \b
      dxl read 1 "Present Position" --units
      dxl read 1,2 present_position present_velocity --json
      dxl read 1 132:4 --watch 0.2
      dxl read 1,2 "Present Position" --watch 0.05 --csv log.csv
    """
    from dxlcli.cli import render
    from dxlcli.cli.outcomes import report_each
    from dxlcli.ops.items import alert_report, read_items

    settings = app()
    if csv_path is not None and watch is None:
        raise click.UsageError("--csv logs a watch: add --watch [SECONDS]")
    if watch is None:
        session = settings.session()
        failures: list = []  # a silent servo gets error records; the others are still read and shown
        records = read_items(session, ids, items, fast=fast, units=units, failures=failures)
        report_each(records, failures, lambda shown: render.item_values(shown, units), after=lambda: render.alerts(settings, alert_report(session)))
        return
    from dxlcli.ops.csvlog import CsvLog
    from dxlcli.ops.sampling import Sampler, samples

    log = CsvLog(csv_path, units=units) if csv_path is not None else None  # a path that cannot be written fails before any read
    try:
        with Sampler(settings.session(), ids, items, fast=fast, units=units) as sampler:
            failed = render.watch(samples(sampler, watch, count), units, settings.json, log)
    finally:
        if log is not None:
            log.close()
    if failed:
        from dxlcli.errors import CommunicationError

        raise CommunicationError(f"{len(failed)} sample(s) got no usable reply; the last: {failed[-1]}")
