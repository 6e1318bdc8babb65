"""Spot checks from the e-manual (tests/registry/emanual_samples/*.yaml) against the registry data.

The samples were copied by hand from the e-manual, independently of the data
files, so an address, size or access typo in either shows up here.
"""

from pathlib import Path

import pytest
import yaml

from dxlcli.registry import Registry
from dxlcli.registry.loader import MODELS_DIR, load_all

SAMPLES_DIR = Path(__file__).with_name("emanual_samples")
SAMPLE_FILES = sorted(SAMPLES_DIR.glob("*.yaml"))
REGISTRY = Registry(load_all(extra_dirs=[]))  # packaged data only, never DXL_MODELS_PATH


def _samples():
    for path in SAMPLE_FILES:
        for sample in yaml.safe_load(path.read_text(encoding="utf-8"))["samples"]:
            yield pytest.param(sample, id=f"{path.stem}:{sample['model']}")


def test_samples_exist_for_every_data_file():
    data_files = {path.name for path in MODELS_DIR.glob("*.yaml")}
    assert data_files == {path.name for path in SAMPLE_FILES}


@pytest.mark.parametrize("sample", list(_samples()))
def test_sample_matches_registry(sample):
    table = REGISTRY.model(sample["model"])
    assert table.model == sample["model"]
    assert table.number == sample["number"]
    assert REGISTRY.model(sample["number"]).model == sample["model"]
    mismatches = []
    for name, address, size, access in sample["items"]:
        item = table.find(name)
        if item is None:
            mismatches.append(f"{name}: missing")
        elif (item.name, item.address, item.size, item.access) != (name, address, size, access):
            mismatches.append(f"{name}: e-manual {address}/{size}/{access}, registry {item.address}/{item.size}/{item.access}")
    assert not mismatches, f"{table.model} ({table.source}): " + "; ".join(mismatches)
