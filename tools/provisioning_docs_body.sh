cat <<'EOF'
# Provisioning: plans, backups, restore, diff

Setting up dozens of servos the same way (IDs, baud rate, return delay,
limits, operating mode, gains) is one declarative file that can be checked,
diffed, applied, verified and re-applied safely.

## The plan file

```yaml
bus:
  port: sim://arm-bus.yaml    # optional; --port (or DXL_PORT) wins
  baud: 1M                    # the rate every servo ends at (default 57600)
  search: [57600]             # other rates where servos may be now (default [57600])
defaults:                     # items every servo gets (a servo's own items win)
  Return Delay Time: 0
servos:                       # each with its ID, expected model and items
  - id: 1
    model: XM430-W350
    items:
      Operating Mode: 3       # raw numbers ...
      Profile Velocity: 30rpm # ... or values with their unit (deg, rpm, mA, V, degC, %, us, ms)
new_servos:                   # optional: factory-fresh servos, in the order they are connected
  from: {id: 1, baud: 57600}  # where a fresh servo answers (the factory default)
  assign: [1, 2]              # the plan IDs they become, in order
```

| key | type | meaning |
|---|---|---|
| `bus.port` | string | port or URL, used when no `--port` is given |
| `bus.baud` | rate | `57600`, `1M`, `1000000` ...: every servo's final rate |
| `bus.search` | list of rates | where to look for servos not at `bus.baud` |
| `defaults` | mapping item -> value | applied to every servo |
| `servos[].id` | 0..252 | the servo's ID (unique in the plan) |
| `servos[].model` | model name | the model it must be (`dxl models`) |
| `servos[].items` | mapping item -> value | item names as in `dxl table MODEL`, any spelling |
| `new_servos.from` | `{id, baud}` | where factory-fresh servos answer |
| `new_servos.assign` | list of IDs | plan IDs given to fresh servos, in connection order |

ID and Baud Rate are not items of a plan: they come from `id` and
`bus.baud`. Plans are data: read with the safe YAML loader, at most 1 MiB.

The whole file is checked before the bus is touched: unknown model, unknown
item (with a suggestion), value out of range or of the wrong unit, read-only
item, an ID planned twice, two new servos wanting one ID. Every problem is
listed, each with its line:
EOF
cat > bad-plan.yaml <<'EOF2'
bus:
  baud: 1M
servos:
  - id: 1
    model: XM430-W350
    items:
      Goal Positon: 3
      Present Position: 4
  - id: 1
    model: XM430-W350
  - id: 2
    model: XM999
  - id: 3
    model: XL430-W250
    items:
      Return Delay Time: 900
      Profile Velocity: 30deg
EOF2
run dxl apply bad-plan.yaml
cat <<'EOF'
## dxl apply PLAN.yaml --dry-run

Reads the bus and prints, per servo and item, what would change (old -> new);
exit status 0 when nothing would, 1 when something would. The example plan
for a six-servo arm, [examples/arm.yaml](examples/arm.yaml), against a
simulated arm fresh out of the box, [examples/arm-bus.yaml](examples/arm-bus.yaml)
(CI applies it in `tests/cli/test_provisioning.py`):
EOF
cp "$root/docs/examples/arm-bus.yaml" arm-bus.yaml
cp "$root/docs/examples/arm.yaml" arm.yaml
export DXL_PORT=sim://arm-bus.yaml
run dxl apply arm.yaml --dry-run
cat <<'EOF'
## dxl apply PLAN.yaml

1. Every planned servo is found (at `bus.baud`, then at the `search` rates)
   and its model checked **before anything is written**: a servo that is
   missing or of the wrong model stops the run with a clear message, and the
   others are not touched, unless `--continue`.
2. Per servo, in a safe order: torque off where an EEPROM item changes;
   EEPROM items, then RAM items, each read back; torque restored where it was
   on (unless the plan sets Torque Enable); the baud rate last, the port
   following it (the servo is pinged at the new rate).
3. A summary; `--json` for a report.

It is idempotent: a second run finds nothing to change.
EOF
run dxl apply arm.yaml
run dxl apply arm.yaml --dry-run
cat <<'EOF'
The second run here finds the RAM items (gains, profile) to set again:
RAM does not survive a power cycle, and on `sim://FILE` every command is a
fresh power-up (on a real bus, or under `dxl sim serve`, RAM lasts until the
power goes). EEPROM items (limits, modes, return delay, IDs, rates) stay.
Re-apply a plan with RAM items after every power-up.

The JSON report:
EOF
run "dxl apply arm.yaml --json | head -40"
cat <<'EOF'
Each servo's `status` is `unchanged`, `changed`, `would_change` (dry run),
`missing`, `wrong_model`, `failed` (with `error`: a write that did not read
back, an error status) or `skipped` (not touched because another servo of
the plan was missing or wrong). Exit status 1 for any but the first two.

## dxl apply PLAN.yaml --new

The one-servo-at-a-time flow for factory-fresh servos: waits (`--wait`,
default 300 s) for a servo to answer at `new_servos.from` (ID 1 at 57600),
checks its model against the plan, gives it the next ID of `assign` (as
`set-id` does: verified), applies its items and the plan's rate (verified),
then asks for the next one; with `--yes` it keeps waiting until the plan is
complete. Connect one new servo at a time.

## Backups: dxl dump, dxl restore

    dxl dump 3 --format yaml > servo3.yaml      # one servo
    dxl dump all --format yaml > bus.yaml       # every servo a broadcast ping finds
    dxl restore servo3.yaml                     # back onto ID 3
    dxl restore servo3.yaml --id 7              # onto another servo of the same model

`restore` writes back the writable items that differ, each read back, with
the same safety rules: torque off for EEPROM writes and back on after, the
servo must be the dump's model, a different Baud Rate restored last with the
port following. EEPROM settings by default; `--with-ram` adds RAM settings
(gains, profiles), never goals, LED or torque, which would move the robot.
`dxl reset` writes such a backup before every factory reset, and `dxl
apply` and `dxl restore` before they change a servo: the servo's settings as
they were, in the backup folder (`$DXL_BACKUP_DIR`, else
`~/.local/state/dxlcli/backups`, one new file each time, never overwritten),
named on stderr and as `"backup"` in the `--json` report. `dxl restore FILE`
undoes the change. `--no-backup` skips it; servos that do not change, dry
runs and `apply --new`'s factory-fresh servos get none.
EOF
run "dxl --baud 1M dump 4 --format yaml > servo4.yaml"
run dxl --baud 1M write 4 '"Max Position Limit"' 3000
run dxl --baud 1M restore servo4.yaml
cat <<'EOF'
## dxl diff A.yaml B.yaml, dxl diff A.yaml --bus

Item-level differences between two dumps (servos matched by ID), or between
a dump and the live bus (items that change by themselves, `Present ...`,
`Moving`, `Realtime Tick`, are left out). Exit status 0 when nothing
differs, 1 when something does.
EOF
run dxl --baud 1M write 4 '"Max Position Limit"' 3000
run dxl --baud 1M diff servo4.yaml --bus
