"""Plan, bus and dump files are data: safe YAML only, sizes bounded, backups never overwrite, no shell.

A source scan (``ast``) keeps dangerous calls out of dxlcli; the loaders are
fed oversized files and YAML carrying python tags (which must be refused
with an InputError, and run nothing); backups are created with O_EXCL.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path
from typing import Dict, List

import pytest

from dxlcli.errors import InputError

PACKAGE = Path(__file__).resolve().parents[1] / "dxlcli"
ONE_MIB = 1 << 20
SAFE_LOADERS = {"SafeLoader", "CSafeLoader", "BaseLoader", "CBaseLoader"}
UNSAFE_YAML = {"unsafe_load", "unsafe_load_all", "full_load", "full_load_all", "Loader", "UnsafeLoader", "FullLoader",
               "CLoader", "CUnsafeLoader", "CFullLoader"}
SHELL_CALLS = {("os", "system"), ("os", "popen"), ("asyncio", "create_subprocess_shell"), ("subprocess", "getoutput"),
               ("subprocess", "getstatusoutput")}
BANNED_IMPORTS = {"pickle", "marshal", "shelve"}  # files are data: nothing that revives objects


# ---------------------------------------------------------------- the source scan
def _dotted(node: ast.AST) -> str:
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        return f"{_dotted(node.value)}.{node.attr}"
    return ""


def _names_in(node: ast.AST) -> set:
    """Loader-ish names in an expression: attributes, bare names and strings (getattr(yaml, "CSafeLoader", ...))."""
    found = set()
    for child in ast.walk(node):
        if isinstance(child, ast.Attribute):
            found.add(child.attr)
        elif isinstance(child, ast.Name) and child.id not in ("yaml", "getattr"):
            found.add(child.id)
        elif isinstance(child, ast.Constant) and isinstance(child.value, str):
            found.add(child.value)
    return found


def scan(source: str, filename: str = "<source>") -> List[str]:
    """Every dangerous call or name in ``source``, as "file:line: what"."""
    tree = ast.parse(source, filename)
    assigned: Dict[str, ast.AST] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign):
            for target in node.targets:
                if isinstance(target, ast.Name):
                    assigned[target.id] = node.value
    problems = []

    def bad(node: ast.AST, what: str) -> None:
        problems.append(f"{filename}:{node.lineno}: {what}")

    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            modules = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            for module in modules:
                if module.split(".")[0] in BANNED_IMPORTS:
                    bad(node, f"imports {module}")
            if isinstance(node, ast.ImportFrom) and node.module == "yaml":
                for alias in node.names:
                    if alias.name in UNSAFE_YAML or alias.name in ("load", "load_all"):
                        bad(node, f"imports yaml.{alias.name} (use yaml.safe_load)")
        if isinstance(node, ast.Attribute) and _dotted(node.value) == "yaml" and node.attr in UNSAFE_YAML:
            bad(node, f"uses yaml.{node.attr}")
        if not isinstance(node, ast.Call):
            continue
        name = _dotted(node.func)
        if name in ("eval", "exec", "builtins.eval", "builtins.exec", "__import__"):
            bad(node, f"calls {name}")
        if tuple(name.split(".")[-2:]) in SHELL_CALLS:
            bad(node, f"calls {name}")
        for keyword in node.keywords:
            if keyword.arg == "shell" and not (isinstance(keyword.value, ast.Constant) and keyword.value.value is False):
                bad(node, f"calls {name or 'something'} with shell={ast.unparse(keyword.value)}")
        if name in ("yaml.load", "yaml.load_all", "yaml.compose", "yaml.compose_all", "yaml.parse"):
            loader = next((k.value for k in node.keywords if k.arg == "Loader"), node.args[1] if len(node.args) > 1 else None)
            if isinstance(loader, ast.Name) and loader.id in assigned:
                loader = assigned[loader.id]
            names = _names_in(loader) & (SAFE_LOADERS | UNSAFE_YAML) if loader is not None else set()
            if not names or not names <= SAFE_LOADERS:
                bad(node, f"calls {name} without a safe Loader")
    return problems


def test_scan_catches_what_it_looks_for():
    """The scan is not vacuous: each forbidden form in a snippet is reported."""
    snippet = """
import yaml, os, subprocess, pickle
from yaml import unsafe_load
yaml.load(text)
yaml.load(text, Loader=yaml.Loader)
yaml.load(text, Loader=yaml.FullLoader)
yaml.unsafe_load(text)
loader = getattr(yaml, "CLoader", yaml.Loader)
yaml.load(text, Loader=loader)
eval("1")
exec("x = 1")
os.system("ls")
os.popen("ls")
subprocess.run("ls", shell=True)
subprocess.Popen(["ls"], shell=flag)
"""
    found = scan(snippet)
    lines = sorted({int(p.split(":")[1]) for p in found})
    assert lines == list(range(2, 16)), found


def test_scan_accepts_the_safe_forms():
    snippet = """
import yaml, subprocess
yaml.safe_load(text)
yaml.load(text, Loader=yaml.SafeLoader)
loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
yaml.load(text, Loader=loader)
yaml.compose(text, Loader=yaml.SafeLoader)
subprocess.run(["ser2net", "-v"], shell=False)
"""
    assert scan(snippet) == []


def test_no_module_of_dxlcli_loads_unsafely_or_runs_a_shell():
    problems = []
    files = sorted(PACKAGE.rglob("*.py"))
    assert len(files) > 30
    for path in files:
        problems += scan(path.read_text(encoding="utf-8"), str(path.relative_to(PACKAGE.parent)))
    assert problems == []


# ---------------------------------------------------------------- sizes
def _big(path: Path, size: int) -> Path:
    """A YAML file of exactly ``size`` bytes (a comment: valid, and meaningless)."""
    path.write_bytes(b"#" + b"x" * (size - 2) + b"\n")
    assert path.stat().st_size == size
    return path


def _load_plan(path: Path):
    from dxlcli.ops.plan import load_plan

    return load_plan(path)


def _load_dump(path: Path):
    from dxlcli.ops.restore import load_dump

    return load_dump(path)


def _load_bus(path: Path):
    from dxlcli.sim.busfile import load_bus_file

    return load_bus_file(path)


LOADERS = {"plan": _load_plan, "dump": _load_dump, "bus file": _load_bus}


def test_read_text_refuses_more_than_one_mib(tmp_path):
    from dxlcli.yamlfile import MAX_FILE_BYTES, read_text

    assert MAX_FILE_BYTES == ONE_MIB
    assert len(read_text(_big(tmp_path / "ok.yaml", ONE_MIB), "plan")) == ONE_MIB
    with pytest.raises(InputError, match=r": more than the 1048576 bytes allowed"):
        read_text(_big(tmp_path / "big.yaml", ONE_MIB + 1), "plan")


@pytest.mark.parametrize("kind", sorted(LOADERS))
def test_files_over_one_mib_are_refused(tmp_path, kind):
    big = _big(tmp_path / "big.yaml", ONE_MIB + 1)
    with pytest.raises(InputError, match=r": more than the 1048576 bytes allowed"):
        LOADERS[kind](big)


def test_oversized_plan_is_refused_by_the_cli_with_exit_2(tmp_path, dxl):
    from tests.conftest import stderr_of

    big = _big(tmp_path / "big.yaml", ONE_MIB + 1)
    result = dxl("apply", str(big))
    assert result.exit_code == 2
    assert stderr_of(result).strip().splitlines() == [
        f"Error: plan {big}: more than the 1048576 bytes allowed; is it the right file?"
    ]


# ---------------------------------------------------------------- python tags
TAGS = [
    '!!python/object/apply:os.system ["echo hi > {marker}"]',
    '!!python/object/new:os.system ["echo hi > {marker}"]',
    "!!python/name:os.system",
    '!!python/object/apply:subprocess.check_output [["touch", "{marker}"]]',
]
DOCUMENTS = {
    "plan": "bus:\n  baud: {value}\nservos:\n  - id: 1\n    model: XM430-W350\n",
    "dump": "dxlcli_dump: 1\nservos:\n  - id: 1\n    model_number: 1020\n    items:\n      Return Delay Time: {value}\n",
    "bus file": "servos:\n  - id: 1\n    model: XM430-W350\n    baud: {value}\n",
}


def _tag_cases():
    for kind in sorted(LOADERS):
        for name, tag in zip(["apply", "new", "name", "subprocess"], TAGS):
            yield pytest.param(kind, tag, id=f"{kind}-{name}")


@pytest.mark.parametrize("kind,tag", list(_tag_cases()))
def test_python_tags_are_refused_and_nothing_runs(tmp_path, kind, tag):
    marker = tmp_path / "ran"
    value = tag.format(marker=marker)
    for name, text in (("nested.yaml", DOCUMENTS[kind].format(value=value)), ("whole.yaml", value + "\n")):
        path = tmp_path / name
        path.write_text(text)
        with pytest.raises(InputError) as caught:
            LOADERS[kind](path)
        assert not marker.exists(), f"{kind} loader ran {tag}"
        message = str(caught.value)
        assert str(path) in message and "python/" in message, message  # refused for its tag, not by luck


def test_python_tag_in_a_plan_is_a_one_line_error_from_the_cli(tmp_path, dxl):
    from tests.conftest import stderr_of

    marker = tmp_path / "ran"
    plan = tmp_path / "plan.yaml"
    plan.write_text(DOCUMENTS["plan"].format(value=TAGS[0].format(marker=marker)))
    result = dxl("apply", str(plan))
    assert not marker.exists()
    assert result.exit_code == 2
    [line] = stderr_of(result).strip().splitlines()
    assert line.startswith(f"Error: {plan}:") and "python/object/apply:os.system" in line


ALIAS_BOMB = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{n}: &{n} [{', '.join([f'*{p}'] * 9)}]\n" for p, n in zip("abcdef", "bcdefg")
) + "servos: [*g, *g, *g, *g, *g, *g, *g, *g, *g]\n"  # ~400 bytes, 9**8 nodes when walked


@pytest.mark.parametrize("kind", ["plan", "dump"])
def test_alias_bomb_is_refused_quickly(tmp_path, kind):
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(ALIAS_BOMB)
    assert bomb.stat().st_size < 1024
    code = (
        "import resource, sys\n"
        "resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))\n"
        "from pathlib import Path\n"
        "from dxlcli.errors import InputError\n"
        f"from tests.test_security import LOADERS\n"
        "try:\n"
        f"    LOADERS[{kind!r}](Path(sys.argv[1]))\n"
        "except InputError as error:\n"
        "    print('InputError', error)\n"
    )
    try:
        done = subprocess.run(
            # the guard is against a loader that never ends; 10 s leaves room for a machine shared with test workers
            [sys.executable, "-c", code, str(bomb)], capture_output=True, text=True, timeout=10,
            cwd=str(PACKAGE.parent),
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"the {kind} loader was still walking a {bomb.stat().st_size}-byte file after 10 s")
    assert done.stdout.startswith("InputError"), done.stderr[-500:]


def test_bus_file_loader_refuses_an_alias_bomb(tmp_path):
    """Bus files go through the same bounded reader as plans and dumps."""
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(ALIAS_BOMB)
    with pytest.raises(InputError, match=r"more than 100000 values \(anchors and aliases repeated\?\)"):
        _load_bus(bomb)


# ---------------------------------------------------------------- backups
def test_write_new_file_never_overwrites(tmp_path):
    from dxlcli.ops.backups import write_new_file

    path = tmp_path / "backups" / "id1.yaml"
    assert write_new_file(path, "first\n") == path
    with pytest.raises(InputError, match=r"already exists; choose another path \(backups are never overwritten\)"):
        write_new_file(path, "second\n")
    assert path.read_text() == "first\n"


@pytest.mark.parametrize("target_exists", [True, False], ids=["to-a-file", "dangling"])
def test_write_new_file_does_not_follow_a_symlink(tmp_path, target_exists):
    from dxlcli.ops.backups import write_new_file

    target = tmp_path / "precious.txt"
    if target_exists:
        target.write_text("keep me\n")
    link = tmp_path / "backup.yaml"
    link.symlink_to(target)
    with pytest.raises(InputError, match="already exists"):
        write_new_file(link, "dump\n")
    assert (target.read_text() == "keep me\n") if target_exists else not target.exists()


def test_reset_refuses_an_existing_backup_path_before_touching_the_servo(tmp_path):
    from tests.conftest import Dxl, stderr_of

    bench = tmp_path / "bench.yaml"
    bench.write_text("servos:\n  - {id: 1, model: XM430-W350, baud: 57600, values: {Return Delay Time: 0}}\n")
    existing = tmp_path / "mine.yaml"
    existing.write_text("not a backup\n")
    dxl = Dxl(f"sim://{bench}")
    result = dxl("reset", "1", "--backup", str(existing), "--yes")
    assert result.exit_code == 2
    assert stderr_of(result).strip().splitlines()[-1] == (
        f"Error: {existing} already exists; choose another path (backups are never overwritten)"
    )
    assert existing.read_text() == "not a backup\n"
    assert dxl.json("read", "1", "Return Delay Time")[0]["value"] == 0  # not reset
