"""apply, restore, diff against simulated buses."""

import json
import shutil
import threading
from pathlib import Path

import pytest
import yaml

from tests.conftest import Dxl, stderr_of

ROOT = Path(__file__).resolve().parents[2]

PLAN = """\
bus:
  baud: 57600
defaults:
  Return Delay Time: 0
servos:
  - id: 1
    model: XM430-W350
    items:
      Max Position Limit: 3500
  - id: 2
    model: XM430-W350
    items:
      Drive Mode: 1
      Profile Velocity: 30rpm
"""


@pytest.fixture
def plan(tmp_path):
    path = tmp_path / "plan.yaml"
    path.write_text(PLAN)
    return path


def test_dry_run_lists_changes_and_writes_nothing(dxl, bench, plan):
    before = bench.read_text()
    result = dxl("apply", str(plan), "--dry-run", "--json")
    assert result.exit_code == 1
    report = json.loads(result.stdout)
    assert [s["status"] for s in report["servos"]] == ["would_change", "would_change"]
    assert report["servos"][0]["changes"] == [
        {"item": "Return Delay Time", "old": 250, "new": 0, "area": "EEPROM", "verified": None},
        {"item": "Max Position Limit", "old": 4095, "new": 3500, "area": "EEPROM", "verified": None},
    ]
    assert bench.read_text() == before
    assert dxl.json("read", "1", "Return Delay Time")[0]["value"] == 250


def test_apply_verifies_and_second_run_changes_nothing(dxl, plan):
    result = dxl("apply", str(plan), "--json")
    assert result.exit_code == 0, stderr_of(result)
    report = json.loads(result.stdout)
    assert [s["status"] for s in report["servos"]] == ["changed", "changed"]
    assert all(c["verified"] for s in report["servos"] for c in s["changes"])
    assert dxl.json("read", "2", "Drive Mode", "Profile Velocity") == [
        {"id": 2, "item": "Drive Mode", "address": 10, "size": 1, "value": 1, "meaning": "Reverse, Velocity-based profile"},
        {"id": 2, "item": "Profile Velocity", "address": 112, "size": 4, "value": 131},
    ]
    again = dxl.json("apply", str(plan))
    assert [s["status"] for s in again["servos"]] == ["unchanged", "unchanged"]
    assert dxl("apply", str(plan), "--dry-run").exit_code == 0


def test_apply_backs_up_each_servo_it_changes(dxl, plan, tmp_path):
    report = json.loads(dxl("apply", str(plan), "--json").stdout)
    backups = {s["id"]: Path(s["backup"]) for s in report["servos"]}
    assert sorted(p.name.split("-")[0] for p in backups.values()) == ["id1", "id2"]
    kept = yaml.safe_load(backups[1].read_text())
    items = kept["servos"][0]["items"]
    assert items["Return Delay Time"] == 250 and items["Max Position Limit"] == 4095  # the values before the plan
    again = json.loads(dxl("apply", str(plan), "--json").stdout)
    assert [s["backup"] for s in again["servos"]] == [None, None]  # nothing changed: no backup
    assert len(list((tmp_path / "backups").iterdir())) == 2


def test_apply_dry_run_and_no_backup_write_no_backup(dxl, plan, tmp_path):
    dxl("apply", str(plan), "--dry-run")
    report = json.loads(dxl("apply", str(plan), "--json", "--no-backup").stdout)
    assert [s["status"] for s in report["servos"]] == ["changed", "changed"]
    assert [s["backup"] for s in report["servos"]] == [None, None]
    assert not (tmp_path / "backups").exists()


def test_apply_turns_torque_off_for_eeprom_and_restores_it(dxl, plan):
    dxl("torque", "1", "on")
    result = dxl("apply", str(plan))
    assert result.exit_code == 0
    assert "ID 1: torque was on; turned it off to change EEPROM" in stderr_of(result)
    assert dxl.json("read", "1", "Torque Enable", "Max Position Limit")[0]["value"] == 1


def test_a_servo_at_another_rate_is_found_and_moved(tmp_path):
    bus = tmp_path / "b.yaml"
    bus.write_text("servos:\n  - {id: 1, model: XM430-W350, baud: 57600}\n  - {id: 2, model: XM430-W350, baud: 1000000}\n")
    plan = tmp_path / "p.yaml"
    plan.write_text("bus: {baud: 1M, search: [57600]}\nservos:\n  - {id: 1, model: XM430-W350}\n  - {id: 2, model: XM430-W350}\n")
    dxl = Dxl(f"sim://{bus}")
    report = dxl.json("apply", str(plan))
    assert [(s["id"], s["status"], s["baud"]) for s in report["servos"]] == [(1, "changed", 1000000), (2, "unchanged", 1000000)]
    saved = yaml.safe_load(bus.read_text())
    assert [s["baud"] for s in saved["servos"]] == [1000000, 1000000]


def test_verification_failure_is_reported(tmp_path, plan):
    bus = tmp_path / "b.yaml"
    bus.write_text("servos:\n  - {id: 1, model: XM430-W350}\n  - {id: 2, model: XM430-W350, ignore_writes: true}\n")
    result = Dxl(f"sim://{bus}")("apply", str(plan), "--json")
    assert result.exit_code == 1
    report = json.loads(result.stdout)
    assert report["servos"][0]["status"] == "changed"
    assert report["servos"][1]["status"] == "failed"
    assert report["servos"][1]["error"] == {"message": "ID 2: wrote Return Delay Time = 0 but it reads back 250", "exit_code": 1}


def test_missing_servo_stops_the_run_untouched(tmp_path, plan):
    bus = tmp_path / "b.yaml"
    bus.write_text("servos:\n  - {id: 1, model: XM430-W350}\n")
    dxl = Dxl(f"sim://{bus}")
    result = dxl("apply", str(plan), "--json")
    assert result.exit_code == 1
    servos = json.loads(result.stdout)["servos"]
    assert [s["status"] for s in servos] == ["skipped", "missing"]
    assert servos[1]["error"] == {"message": "ID 2 (XM430-W350) does not answer at 57600 bps", "exit_code": 1}
    assert dxl.json("read", "1", "Return Delay Time")[0]["value"] == 250
    result = dxl("apply", str(plan), "--continue", "--json")
    assert [s["status"] for s in json.loads(result.stdout)["servos"]] == ["changed", "missing"]
    assert dxl.json("read", "1", "Return Delay Time")[0]["value"] == 0


def test_wrong_model_stops_the_run(tmp_path, plan):
    bus = tmp_path / "b.yaml"
    bus.write_text("servos:\n  - {id: 1, model: XM430-W350}\n  - {id: 2, model: XL430-W250}\n")
    result = Dxl(f"sim://{bus}")("apply", str(plan), "--json")
    servos = json.loads(result.stdout)["servos"]
    assert result.exit_code == 1
    assert servos[1]["status"] == "wrong_model"
    assert servos[1]["error"] == {"message": "ID 2 is XL430-W250 (model 1060), the plan says XM430-W350", "exit_code": 1}


def test_plan_errors_all_at_once_with_lines(dxl, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "bus:\n  baud: 1M\n  colour: red\n"
        "servos:\n"
        "  - id: 1\n    model: XM430-W350\n    items:\n      Goal Positon: 3\n      Present Position: 4\n"
        "  - id: 1\n    model: XM430-W350\n"
        "  - id: 2\n    model: XM999\n"
        "  - id: 3\n    model: XL430-W250\n    items:\n      Return Delay Time: 900\n"
        "new_servos:\n  assign: [3, 3]\n"
    )
    result = dxl("apply", str(bad), "--verbose")
    assert result.exit_code == 2
    lines = stderr_of(result).splitlines()
    assert lines[0] == f"Error: {bad}: 7 problems, nothing was sent:"
    assert lines[1:] == [
        f"  {bad}:3: unknown key 'colour' in bus; use port, baud, search",
        f"  {bad}:8: no item 'Goal Positon' on XM430-W350; did you mean 'Goal Position' or 'Goal Velocity'?",
        f"  {bad}:9: Present Position is read-only on XM430-W350",
        f"  {bad}:10: ID 1 is planned twice (also on line 5)",
        f"  {bad}:13: unknown model 'XM999'; run 'dxl models' to list them",
        f"  {bad}:17: 900 is out of range for Return Delay Time; use 0..254",
        f"  {bad}:19: two new servos want ID 3",
    ]


def test_plan_that_is_not_yaml(dxl, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("servos: [\n")
    result = dxl("apply", str(bad))
    assert result.exit_code == 2 and "not valid YAML" in stderr_of(result) and "Traceback" not in stderr_of(result)


def test_new_flow_one_servo_from_the_cli(tmp_path):
    bus = tmp_path / "b.yaml"
    bus.write_text("servos:\n  - {id: 1, model: XM430-W350}\n")
    plan = tmp_path / "p.yaml"
    plan.write_text("bus: {baud: 1M}\nservos:\n  - {id: 4, model: XM430-W350, items: {Return Delay Time: 0}}\nnew_servos:\n  assign: [4]\n")
    dxl = Dxl(f"sim://{bus}")
    result = dxl("apply", str(plan), "--new", "--yes", "--json")
    assert result.exit_code == 0, stderr_of(result)
    report = json.loads(result.stdout)
    assert report["new"] is True and [(s["from_id"], s["id"], s["baud"]) for s in report["servos"]] == [(1, 4, 1000000)]
    assert dxl.json("--baud", "1M", "read", "4", "Return Delay Time")[0]["value"] == 0


def test_new_flow_servos_plugged_in_one_after_another(tmp_path):
    from dxlcli.ops.connect import connect
    from dxlcli.ops.plan import load_plan
    from dxlcli.ops.provision import apply_new
    from dxlcli.ops.session import Session
    from dxlcli.registry import get_registry
    from dxlcli.sim import buses
    from dxlcli.sim.servo import SimServo

    bus_file = tmp_path / "b.yaml"
    bus_file.write_text("servos: []\n")
    plan_file = tmp_path / "p.yaml"
    plan_file.write_text(
        "bus: {baud: 57600}\nservos:\n"
        "  - {id: 11, model: XM430-W350, items: {Return Delay Time: 0}}\n"
        "  - {id: 12, model: XL430-W250, items: {Return Delay Time: 10}}\n"
        "  - {id: 13, model: XM430-W350}\n"
        "new_servos:\n  assign: [11, 12, 13]\n"
    )
    session = Session(connect(f"sim://{bus_file}", 57600))
    sim = buses.get_bus(str(bus_file))
    models = ["XM430-W350", "XL430-W250", "XM430-W350"]

    def plug_in(index, planned_id):
        # a fresh servo arrives a little later, as a person would connect it
        def later():
            sim.servos.append(SimServo(get_registry().model(models[index]), 1, 57600))
            sim.ram_values.append({})

        threading.Timer(0.05, later).start()
        return True

    done = apply_new(session, load_plan(plan_file), wait_s=5, poll_s=0.01, next_servo=plug_in)
    assert [(d["from_id"], d["id"], d["model"]) for d in done] == [(1, 11, "XM430-W350"), (1, 12, "XL430-W250"), (1, 13, "XM430-W350")]
    assert sorted(s.servo_id for s in sim.servos) == [11, 12, 13]
    assert session.bus.read(12, 9, 1) == b"\x0a"


def test_new_flow_refuses_the_wrong_model(tmp_path):
    bus = tmp_path / "b.yaml"
    bus.write_text("servos:\n  - {id: 1, model: XL430-W250}\n")
    plan = tmp_path / "p.yaml"
    plan.write_text("servos:\n  - {id: 4, model: XM430-W350}\nnew_servos:\n  assign: [4]\n")
    result = Dxl(f"sim://{bus}")("apply", str(plan), "--new", "--yes")
    assert result.exit_code == 1
    assert "the new servo is XL430-W250 (model 1060); the plan wants XM430-W350 for ID 4; nothing was changed" in stderr_of(result)


def test_dump_then_restore(dxl, tmp_path):
    saved = tmp_path / "servo1.yaml"
    saved.write_text(dxl("dump", "1", "--format", "yaml").stdout)
    dxl("write", "1", "Return Delay Time", "7")
    dxl("write", "1", "Max Position Limit", "1000")
    result = dxl("restore", str(saved), "--json")
    assert result.exit_code == 0, stderr_of(result)
    (restored,) = json.loads(result.stdout)["servos"]
    assert {(c["item"], c["old"], c["new"], c["verified"]) for c in restored["changes"]} == {
        ("Return Delay Time", 7, 250, True),
        ("Max Position Limit", 1000, 4095, True),
    }
    assert dxl.json("restore", str(saved))["servos"][0]["status"] == "unchanged"


def test_restore_backs_up_first_so_the_restore_can_be_undone(dxl, tmp_path):
    saved = tmp_path / "servo1.yaml"
    saved.write_text(dxl("dump", "1", "--format", "yaml").stdout)
    dxl("write", "1", "Return Delay Time", "7")
    result = dxl("restore", str(saved), "--json")
    (restored,) = json.loads(result.stdout)["servos"]
    backup = Path(restored["backup"])
    assert backup.parent == tmp_path / "backups" and backup.name.startswith("id1-XM430-W350-")
    assert f"ID 1: settings backed up to {backup}" in stderr_of(result)
    assert dxl.json("read", "1", "Return Delay Time")[0]["value"] == 250
    undo = dxl.json("restore", str(backup))  # the backup holds the settings before the restore
    assert [(c["item"], c["new"]) for c in undo["servos"][0]["changes"]] == [("Return Delay Time", 7)]
    assert dxl.json("read", "1", "Return Delay Time")[0]["value"] == 7


def test_restore_without_changes_or_with_no_backup_writes_no_backup(dxl, tmp_path):
    saved = tmp_path / "servo1.yaml"
    saved.write_text(dxl("dump", "1", "--format", "yaml").stdout)
    assert dxl.json("restore", str(saved))["servos"][0]["backup"] is None  # nothing differs: nothing to keep
    dxl("write", "1", "Return Delay Time", "7")
    assert dxl.json("restore", str(saved), "--no-backup")["servos"][0]["backup"] is None
    assert not (tmp_path / "backups").exists()


def test_restore_onto_another_id_and_model_check(dxl, tmp_path):
    dxl("write", "1", "Return Delay Time", "3")
    saved = tmp_path / "servo1.yaml"
    saved.write_text(dxl("dump", "1", "--format", "yaml").stdout)
    assert dxl.json("restore", str(saved), "--id", "2")["servos"][0]["changes"][0]["item"] == "Return Delay Time"
    assert dxl.json("read", "2", "Return Delay Time")[0]["value"] == 3
    result = dxl("--baud", "1M", "restore", str(saved), "--id", "3")
    assert result.exit_code == 1 and "ID 3 is XL430-W250 (model 1060); the dump is of model 1020" in stderr_of(result)


def test_restore_all_from_a_bus_dump(dxl, tmp_path):
    saved = tmp_path / "bus.yaml"
    saved.write_text(dxl("dump", "all", "--format", "yaml").stdout)
    dxl("write", "2", "Return Delay Time", "9")
    results = dxl.json("restore", str(saved))
    assert [(r["id"], r["status"]) for r in results["servos"]] == [(1, "unchanged"), (2, "changed")]


def test_restore_rejects_a_file_that_is_not_a_dump(dxl, plan):
    result = dxl("restore", str(plan))
    assert result.exit_code == 2 and "is not a dxl dump" in stderr_of(result)


def test_diff_two_dumps_and_against_the_bus(dxl, tmp_path):
    a = tmp_path / "a.yaml"
    a.write_text(dxl("dump", "1", "--format", "yaml").stdout)
    dxl("write", "1", "Return Delay Time", "5")
    b = tmp_path / "b.yaml"
    b.write_text(dxl("dump", "1", "--format", "yaml").stdout)
    result = dxl("diff", str(a), str(b), "--json")
    assert result.exit_code == 1
    document = json.loads(result.stdout)
    (servo,) = document["servos"]
    assert (document["a"], document["b"]) == (str(a), str(b))
    assert {"item": "Return Delay Time", "old": 250, "new": 5} in servo["items"]
    assert dxl("diff", str(b), "--bus").exit_code == 0
    result = dxl("diff", str(a), "--bus")
    assert result.exit_code == 1 and "Return Delay Time: 250 -> 5" in result.stdout


def test_example_arm_plan_applies_to_the_example_bus(tmp_path):
    bus = tmp_path / "arm-bus.yaml"
    shutil.copy(ROOT / "docs" / "examples" / "arm-bus.yaml", bus)
    dxl = Dxl(f"sim://{bus}")
    plan = str(ROOT / "docs" / "examples" / "arm.yaml")
    assert dxl("apply", plan, "--dry-run").exit_code == 1
    report = dxl.json("apply", plan)
    assert [s["status"] for s in report["servos"]] == ["changed"] * 6
    assert dxl("apply", plan, "--dry-run").exit_code == 0
    found = dxl.json("scan", "--baud", "57600,1M", "--ids", "0-8")
    assert [(f["id"], f["baud"]) for f in found] == [(i, 1000000) for i in range(1, 7)]
