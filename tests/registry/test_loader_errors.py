"""Bad data files: each is refused with an InputError naming the file and the key.

Every file here is written to tmp_path; nothing outside the repo is read.
"""

import copy

import pytest
import yaml

from dxlcli.errors import InputError
from dxlcli.registry.loader import load_all, load_file


def _item(name, address, size=1, access="RW"):
    return {
        "name": name, "address": address, "size": size, "access": access, "area": "RAM", "initial": 0,
        "min": None, "max": None, "unit": None, "scale": None, "signed": False, "description": "test item",
    }


GOOD = {
    "family": "TEST",
    "protocol": 2,
    "sources": ["tests"],
    "baud_rates": {0: 9600, 1: 57600},
    "items": [_item("Model Number", 0, 2, "R"), _item("ID", 7), _item("Torque Enable", 64)],
    "models": [{"name": "TEST-1", "number": 65001}],
}


def _write(folder, name, doc):
    path = folder / name
    path.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return path


def _build(path):
    """Load and build every table (tables are built lazily, so layout errors show here)."""
    return [entry.table for entry in load_file(path)]


def _refused(path):
    with pytest.raises(InputError) as caught:
        _build(path)
    assert caught.value.exit_code == 2
    assert "\n" not in str(caught.value)
    return str(caught.value)


def test_good_file_loads(tmp_path):
    (table,) = _build(_write(tmp_path, "good.yaml", GOOD))
    assert (table.model, table.number, table.family, table.source) == ("TEST-1", 65001, "TEST", "good.yaml")
    assert table.item("torque_enable").address == 64


def test_missing_item_key(tmp_path):
    doc = copy.deepcopy(GOOD)
    del doc["items"][1]["size"]
    message = _refused(_write(tmp_path, "no-size.yaml", doc))
    assert message == "control table no-size.yaml: items[1] (ID): missing 'size'"


def test_missing_top_level_key(tmp_path):
    doc = copy.deepcopy(GOOD)
    del doc["baud_rates"]
    assert _refused(_write(tmp_path, "no-baud.yaml", doc)) == "control table no-baud.yaml: top level: missing 'baud_rates'"


def test_missing_model_number(tmp_path):
    doc = copy.deepcopy(GOOD)
    del doc["models"][0]["number"]
    assert _refused(_write(tmp_path, "no-number.yaml", doc)) == "control table no-number.yaml: models[0]: missing 'number'"


def test_overlapping_items(tmp_path):
    doc = copy.deepcopy(GOOD)
    doc["items"].append(_item("Goal Position", 63, 4))
    message = _refused(_write(tmp_path, "overlap.yaml", doc))
    assert message == "control table overlap.yaml: models[0] (TEST-1): 'Torque Enable' at 64 overlaps 'Goal Position' (63+4)"


def test_unknown_access(tmp_path):
    doc = copy.deepcopy(GOOD)
    doc["items"][2]["access"] = "RO"
    message = _refused(_write(tmp_path, "access.yaml", doc))
    assert message == "control table access.yaml: items[2] (Torque Enable).access: 'RO' is not R, RW or W"


def test_unknown_access_in_override(tmp_path):
    doc = copy.deepcopy(GOOD)
    doc["models"][0]["overrides"] = {"ID": {"access": "RO"}}
    message = _refused(_write(tmp_path, "override.yaml", doc))
    assert message.startswith("control table override.yaml: models[0] (TEST-1).overrides.ID.access: 'RO'")


def test_unknown_unit(tmp_path):
    doc = copy.deepcopy(GOOD)
    doc["items"][2].update(unit="furlong", scale=1)
    message = _refused(_write(tmp_path, "unit.yaml", doc))
    assert message == "control table unit.yaml: items[2] (Torque Enable).unit: unknown unit 'furlong'"


def test_duplicate_model_number_across_files(tmp_path):
    _write(tmp_path, "a.yaml", GOOD)
    other = copy.deepcopy(GOOD)
    other["models"] = [{"name": "OTHER-1", "number": 65001}]
    _write(tmp_path, "b.yaml", other)
    with pytest.raises(InputError) as caught:
        load_all(extra_dirs=[str(tmp_path)])
    assert str(caught.value) == "control table b.yaml: model number 65001 of OTHER-1 is also in a.yaml"


def test_model_number_clashing_with_packaged_data(tmp_path):
    doc = copy.deepcopy(GOOD)
    doc["models"] = [{"name": "MY-XM430", "number": 1020}]
    _write(tmp_path, "mine.yaml", doc)
    with pytest.raises(InputError) as caught:
        load_all(extra_dirs=[str(tmp_path)])
    assert str(caught.value) == "control table mine.yaml: model number 1020 of MY-XM430 is also in x430.yaml"


def test_duplicate_model_name_across_files(tmp_path):
    _write(tmp_path, "a.yaml", GOOD)
    other = copy.deepcopy(GOOD)
    other["models"] = [{"name": "test 1", "number": 65002}]  # same name once normalised
    _write(tmp_path, "b.yaml", other)
    with pytest.raises(InputError, match=r"^control table b\.yaml: model name test1 of test 1 is also in a\.yaml$"):
        load_all(extra_dirs=[str(tmp_path)])


def test_extra_folder_adds_models(tmp_path):
    _write(tmp_path, "extra.yaml", GOOD)
    names = [entry.name for entry in load_all(extra_dirs=[str(tmp_path)])]
    assert "TEST-1" in names and "XM430-W350" in names


def test_yaml_syntax_error(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("family: [TEST\nbaud_rates: {0: 9600}\n", encoding="utf-8")
    message = _refused(path)
    assert message.startswith("control table broken.yaml: YAML line 1 ('family'): ")
    assert "flow sequence" in message


def test_yaml_bad_indentation(tmp_path):
    path = tmp_path / "indent.yaml"
    path.write_text("family: TEST\n  items: - a\n", encoding="utf-8")
    assert _refused(path).startswith("control table indent.yaml: YAML line 2 ('items'): mapping values are not allowed")


def test_not_a_mapping(tmp_path):
    path = tmp_path / "list.yaml"
    path.write_text("- 1\n- 2\n", encoding="utf-8")
    assert _refused(path) == "control table list.yaml: top level: expected a mapping"


def test_not_utf8(tmp_path):
    path = tmp_path / "binary.yaml"
    path.write_bytes(b"\xff\xfe\x00")
    assert _refused(path).startswith("control table binary.yaml: file: not UTF-8 text")
