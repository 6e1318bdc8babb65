"""Lookups (models, items, addresses), suggestions, value conversion and the pre-send checks."""

import pytest

from dxlcli.errors import InputError
from dxlcli.registry import (
    Registry,
    check_range,
    check_writable,
    from_bytes,
    parse_value,
    signed_value,
    to_bytes,
    to_unit,
)
from dxlcli.registry.loader import load_all

REGISTRY = Registry(load_all(extra_dirs=[]))  # packaged data only, never DXL_MODELS_PATH
XM430 = REGISTRY.model("XM430-W350")


@pytest.mark.parametrize("key", ["xm430-w350", "XM430W350", "XM430-W350", "xm430_w350", " XM430 W350 ", 1020, "1020"])
def test_model_in_every_spelling(key):
    table = REGISTRY.model(key)
    assert (table.model, table.number, table.family) == ("XM430-W350", 1020, "X430")


def test_model_by_number_and_names():
    assert REGISTRY.by_number(350).model == "XL-320"
    assert REGISTRY.by_number(9999) is None
    assert "XM430-W350" in REGISTRY.names()


def test_unknown_model_suggests():
    with pytest.raises(InputError) as caught:
        REGISTRY.model("XM430-W35")
    assert str(caught.value) == "unknown model 'XM430-W35'; did you mean 'XM430-W350' or 'XH430-W350' or 'XM540-W150'?"
    assert caught.value.exit_code == 2


def test_unknown_model_without_a_close_name():
    with pytest.raises(InputError, match=r"^unknown model 'zzz'; run 'dxl models' to list them$"):
        REGISTRY.model("zzz")
    with pytest.raises(InputError, match=r"^no model with number 9999; run 'dxl models' to list them$"):
        REGISTRY.model("9999")


@pytest.mark.parametrize("name", ["Goal Position", "goal_position", "goal-position", "GoalPosition", "GOAL POSITION"])
def test_item_in_every_spelling(name):
    item = XM430.item(name)
    assert (item.name, item.address, item.size, item.access, item.area) == ("Goal Position", 116, 4, "RW", "RAM")


def test_item_by_address():
    assert XM430.at(116).name == "Goal Position"
    assert XM430.at(117) is None  # inside Goal Position, not the start of an item
    assert XM430.at(132).name == "Present Position"
    assert XM430.name_of(116, 4) == "Goal Position"
    assert XM430.name_of(128, 8) == "Present Velocity .. Present Position"
    assert [i.name for i in XM430.covering(124, 4)] == ["Present PWM", "Present Current"]


def test_item_typo_suggests():
    with pytest.raises(InputError) as caught:
        XM430.item("Goal Positon")
    assert str(caught.value) == "no item 'Goal Positon' on XM430-W350; did you mean 'Goal Position' or 'Goal Velocity'?"


def test_item_nothing_close():
    with pytest.raises(InputError) as caught:
        XM430.item("Flux Capacitor")
    assert str(caught.value) == "no item 'Flux Capacitor' on XM430-W350; run 'dxl table XM430-W350' to list the items"


def test_area_filter():
    assert {i.area for i in XM430.area("eeprom")} == {"EEPROM"}
    assert {i.area for i in XM430.area("ram")} == {"RAM"}
    assert len(XM430.area("eeprom")) + len(XM430.area("ram")) == len(XM430.area(None))


def test_signed_raw_to_value_to_unit():
    velocity = XM430.item("Present Velocity")
    assert signed_value(velocity, 0xFFFFFFF6) == -10
    assert signed_value(velocity, 10) == 10
    assert from_bytes(velocity, bytes.fromhex("f6ffffff")) == -10
    assert to_bytes(velocity, -10) == bytes.fromhex("f6ffffff")
    assert to_unit(velocity, -10) == pytest.approx(-2.29)
    assert to_unit(XM430.item("ID"), 5) is None  # no unit


def test_unsigned_item_keeps_raw():
    temperature = XM430.item("Present Temperature")
    assert signed_value(temperature, 200) == 200
    assert from_bytes(temperature, b"\xc8") == 200


def test_unit_to_raw():
    goal = XM430.item("Goal Position")
    assert parse_value(goal, "90deg") == round(90 / 0.088)
    assert parse_value(goal, "-90 deg") == -round(90 / 0.088)
    assert parse_value(goal, "512") == 512
    assert parse_value(goal, "0x200") == 512
    assert to_unit(goal, round(90 / 0.088)) == pytest.approx(90, abs=0.088)
    assert parse_value(XM430.item("Goal Velocity"), "22.9rpm") == 100


def test_wrong_unit_refused():
    with pytest.raises(InputError, match=r"^Goal Position is in deg, not 'rpm'; e\.g\. 10deg$"):
        parse_value(XM430.item("Goal Position"), "30rpm")
    with pytest.raises(InputError, match="has no unit"):
        parse_value(XM430.item("ID"), "5deg")


def test_out_of_range_refused():
    with pytest.raises(InputError, match=r"^253 is out of range for ID; use 0\.\.252$"):
        parse_value(XM430.item("ID"), "253")
    with pytest.raises(InputError, match=r"^2000 is out of range for Goal Current; use -1193\.\.1193$"):
        check_range(XM430.item("Goal Current"), 2000)
    with pytest.raises(InputError, match=r"^256 is out of range for LED; use 0\.\.1$"):
        check_range(XM430.item("LED"), 256)
    check_range(XM430.item("Goal Current"), -1193)  # the ends are allowed


def test_size_limit_refused_without_documented_range():
    velocity = XM430.item("Present Velocity")  # min/max null: the 4 signed bytes bound it
    with pytest.raises(InputError, match=r"use -2147483648\.\.2147483647$"):
        check_range(velocity, 1 << 31)
    with pytest.raises(InputError, match="does not fit Present Velocity"):
        to_bytes(velocity, 1 << 31)
    with pytest.raises(InputError, match=r"use -1048575\.\.1048575$"):
        check_range(XM430.item("Goal Position"), 1048576)  # the widest documented range (extended mode)


def test_read_only_refused():
    with pytest.raises(InputError) as caught:
        check_writable(XM430.item("Present Position"), XM430.model)
    assert str(caught.value) == "Present Position is read-only on XM430-W350; it cannot be written"
    check_writable(XM430.item("Goal Position"), XM430.model)


def test_baud_code():
    assert XM430.baud_code(57600) == 1
    assert XM430.baud_code(4_500_000) == 7
    assert REGISTRY.model("XL-320").baud_code(1_000_000) == 3
    with pytest.raises(InputError) as caught:
        XM430.baud_code(12345)
    assert str(caught.value) == (
        "XM430-W350 cannot run at 12345 bps; it supports 9600, 57600, 115200, 1000000, 2000000, 3000000, 4000000, 4500000"
    )
