"""Bus files (sim/busfile.py): read, checked and built into servos; `dxl sim init` writes them.

Saving a bus (what a bus file keeps after a write) is SimBus's, in test_world.py.
"""


import pytest
import yaml
from click.testing import CliRunner

from dxlcli.cli import cli
from dxlcli.errors import InputError
from dxlcli.sim import busfile
from dxlcli.sim.world import SimBus


@pytest.mark.parametrize(
    "text, message",
    [
        (None, "does not exist; create one with 'dxl sim init"),
        ("servos: [", "not valid YAML"),
        ("- 1\n- 2\n", "expected a mapping with a 'servos' list"),
        ("servos:\n- {id: 1, model: XM999}\n", "servos[0]: unknown model 'XM999'"),
        ("servos:\n- {id: 300, model: XM430-W350}\n", "servos[0]: id 300 must be 0..252"),
        ("servos:\n- {id: 1, model: XM430-W350, baud: 12345}\n", "cannot run at 12345 bps"),
        ("servos:\n- {id: 1, model: XM430-W350, colour: red}\n", "unknown key(s) ['colour']"),
        ("servos:\n- {id: 1, model: XM430-W350, values: {Goal Postion: 1}}\n", "did you mean 'Goal Position'"),
    ],
)
def test_bad_bus_files_are_refused_naming_the_file(tmp_path, text, message):
    path = tmp_path / "bad.yaml"
    if text is not None:
        path.write_text(text)
    with pytest.raises(InputError) as caught:
        busfile.load_bus_file(path)
    assert message in str(caught.value)
    assert str(path) in str(caught.value)


# ---------------------------------------------------------------- dxl sim init
def run_dxl(*args):
    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


def test_sim_init_writes_the_builtin_bench(tmp_path):
    path = tmp_path / "bench.yaml"
    result = run_dxl("sim", "init", str(path))
    assert result.exit_code == 0, result.output
    doc = yaml.safe_load(path.read_text())
    assert doc == {"servos": [{"id": e["id"], "model": e["model"], "baud": e["baud"]} for e in busfile.DEFAULT_BENCH]}
    assert len(busfile.load_bus_file(path).servos) == 3


def test_sim_init_with_servos(tmp_path):
    path = tmp_path / "arm.yaml"
    result = run_dxl("sim", "init", str(path), "--servo", "4:XL330-M288@1M", "--servo", "5:xm430w350")
    assert result.exit_code == 0, result.output
    doc = yaml.safe_load(path.read_text())
    assert doc["servos"] == [
        {"id": 4, "model": "XL330-M288", "baud": 1000000},
        {"id": 5, "model": "XM430-W350", "baud": 57600},
    ]


def test_sim_init_refuses_to_overwrite_without_force(tmp_path):
    path = tmp_path / "bench.yaml"
    path.write_text("keep me")
    result = run_dxl("sim", "init", str(path))
    assert result.exit_code == 2
    assert result.output.strip().splitlines() == [f"Error: {path} already exists; use --force to overwrite it"]
    assert path.read_text() == "keep me"
    assert run_dxl("sim", "init", str(path), "--force").exit_code == 0
    assert "servos" in yaml.safe_load(path.read_text())


@pytest.mark.parametrize(
    "spec, message",
    [
        ("1", "bad --servo '1'; give --servo as ID:MODEL[@BAUD]"),
        ("x:XM430-W350", "ID 'x' is not a number"),
        ("1:XM999", "unknown model 'XM999'"),
        ("1:XM430-W350@fast", "bad --servo '1:XM430-W350@fast': baud rate 'fast' is not a number; use e.g. 57600, 1M or 4.5M"),
        ("1:XM430-W350@inf", "baud rate 'inf' is not a number"),
        ("1:XM430-W350@0.5", "baud rate '0.5' is not a whole number of bps"),
        ("1:XM430-W350@", "bad --servo '1:XM430-W350@'"),
        ("1:XM430-W350@12345", "XM430-W350 cannot run at 12345 bps"),
        ("999:XM430-W350", "id 999 must be 0..252"),
    ],
)
def test_sim_init_bad_servo_is_one_line_exit_2(tmp_path, spec, message):
    path = tmp_path / "bench.yaml"
    result = run_dxl("sim", "init", str(path), "--servo", spec)
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("Error: ") and message in lines[0], lines
    assert not path.exists()


# ---------------------------------------------------------------- the functions themselves
@pytest.mark.parametrize(
    "spec, entry",
    [
        ("1:XM430-W350", {"id": 1, "model": "XM430-W350", "baud": 57600}),
        ("7:XL330-M288@1M", {"id": 7, "model": "XL330-M288", "baud": 1000000}),
        (" 12 : XM540-W270 @4.5M", {"id": 12, "model": "XM540-W270", "baud": 4500000}),
    ],
)
def test_a_servo_spec_becomes_a_bus_file_entry(spec, entry):
    assert busfile.parse_servo_spec(spec) == entry


def test_values_are_split_into_eeprom_and_power_up_ram():
    servos, ram = busfile.build_servos(
        [{"id": 5, "model": "XM430-W350", "values": {"Temperature Limit": 70, "LED": 1}}], "test"
    )
    (servo,) = servos
    assert servo.servo_id == 5 and servo.get(servo.table.item("Temperature Limit")) == 70
    assert servo.get(servo.table.item("LED")) == 1
    assert ram == [{"LED": 1}]  # only RAM values are kept apart: EEPROM ones persist in the servo


@pytest.mark.parametrize(
    "entry, message",
    [
        ({"id": 1}, "each servo needs 'id' and 'model'"),
        ({"id": True, "model": "XM430-W350"}, "id True must be 0..252"),
        ({"id": 1, "model": "XM430-W350", "baud": "fast"}, "baud 'fast' must be a whole number of bps"),
        ({"id": 1, "model": "XM430-W350", "firmware": 256}, "firmware 256 must be a whole number 0..255"),
        ({"id": 1, "model": "XM430-W350", "values": [1]}, "values must be a mapping"),
        ({"id": 1, "model": "XM430-W350", "values": {"ID": 3}}, "set ID with the servo's 'id' and 'baud' keys"),
        ({"id": 1, "model": "XM430-W350", "values": {"LED": 1.5}}, "LED = 1.5 must be a whole number"),
        ({"id": 1, "model": "XM430-W350", "values": {"Temperature Limit": 500}}, "Temperature Limit"),
    ],
)
def test_a_bad_entry_is_named_by_where_it_is(entry, message):
    with pytest.raises(InputError) as caught:
        busfile.build_servos([entry], "bus file b.yaml")
    assert str(caught.value).startswith("bus file b.yaml: servos[0]: ") and message in str(caught.value)


def test_protocol1_devices_are_built_with_their_defaults():
    devices = busfile.build_protocol1([{"id": 3}, {"id": 4, "model_number": 29, "baud": 57600}], "test")
    assert [(d.servo_id, d.model_number, d.baud) for d in devices] == [(3, 12, 1000000), (4, 29, 57600)]


@pytest.mark.parametrize("entries", [{"id": 3}, [{"id": 254}], [{"id": 3, "baud": "x"}]])
def test_bad_protocol1_entries_are_refused(entries):
    with pytest.raises(InputError, match="protocol1"):
        busfile.build_protocol1(entries, "bus file b.yaml")


def test_a_bus_file_round_trips_through_init_and_load(tmp_path):
    path = tmp_path / "arm.yaml"
    written = busfile.init_bus_file(path, [{"id": 9, "model": "XL430-W250", "baud": 1000000, "values": {"Return Delay Time": 0}}])
    loaded = busfile.load_bus_file(path)
    assert isinstance(loaded, SimBus) and loaded.path == path
    assert [(s.servo_id, s.table.model, s.baud) for s in loaded.servos] == [(9, "XL430-W250", 1000000)]
    delay = loaded.servos[0].table.item("Return Delay Time")
    assert loaded.servos[0].get(delay) == written.servos[0].get(delay) == 0


def test_init_refuses_a_folder_and_a_missing_folder(tmp_path):
    (tmp_path / "dir").mkdir()
    with pytest.raises(InputError, match="is a directory"):
        busfile.init_bus_file(tmp_path / "dir", force=True)
    with pytest.raises(InputError, match="folder .*missing does not exist"):
        busfile.init_bus_file(tmp_path / "missing" / "bench.yaml")


def test_a_bus_file_larger_than_the_limit_is_refused(tmp_path):
    path = tmp_path / "big.yaml"
    path.write_text("servos: []\n" + "#" * busfile.MAX_BUS_FILE_BYTES)
    with pytest.raises(InputError, match="big.yaml"):
        busfile.load_bus_file(path)


def test_the_default_bus_is_the_default_bench_without_a_file():
    bus = busfile.default_bus()
    assert bus.path is None
    assert [(s.servo_id, s.table.model, s.baud) for s in bus.servos] == [(e["id"], e["model"], e["baud"]) for e in busfile.DEFAULT_BENCH]
