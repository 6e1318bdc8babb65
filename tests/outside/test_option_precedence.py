"""--port and --baud: the command line beats DXL_PORT/DXL_BAUD, wherever the option stands; the later of two wins.

A matrix over every bus command: a nonexistent device in one place and the
simulator in the other must give exit 4 or 0 as the rule says (for --baud:
no servo at 57600 and the servo at 1 Mbps give 3 or 0). Run as a user would:
the installed `dxl`, the environment set.
"""

from __future__ import annotations

import shutil

import pytest

from tests.outside import clean_env, error_line, run_dxl, run_many

pytestmark = pytest.mark.slow  # many dxl subprocesses, shells or pty servers: -m 'not slow' skips it in a quick loop

BAD_PORT = "/dev/ttyNOPE0"
PORT_COMMANDS = {
    "scan": ["scan", "--ids", "1", "--baud", "1M"],
    "ping": ["ping", "1"],
    "read": ["read", "1", "ID"],
    "write": ["write", "1", "LED", "1"],
    "dump": ["dump", "1"],
    "set-id": ["set-id", "1", "2", "--yes"],
    "set-baud": ["set-baud", "1", "2M", "--yes"],
    "reset": ["reset", "1", "--yes"],
    "reboot": ["reboot", "1"],
    "clear": ["clear", "1"],
    "doctor": ["doctor"],
    "apply": ["apply", "plan.yaml"],
    "restore": ["restore", "dump.yaml"],
    "diff": ["diff", "dump.yaml", "--bus"],
    "torque": ["torque", "1", "off"],
    "action": ["action"],
    "sniff": ["sniff", "--duration", "0.2"],
}
# a wrong rate must show as "no reply" (exit 3): commands that do not listen for a reply, or look
# everywhere (action, doctor, sniff, apply: the plan names its own rates; scan: its --baud is a list) are left out
BAUD_COMMANDS = {name: args for name, args in PORT_COMMANDS.items() if name not in ("action", "doctor", "sniff", "apply", "scan")}


@pytest.fixture(scope="module")
def bench_folder(tmp_path_factory):
    """A bus file with one servo at 1 Mbps, its dump, and a plan for it."""
    folder = tmp_path_factory.mktemp("precedence")
    assert run_dxl(["sim", "init", "bench.yaml", "--servo", "1:XM430-W350@1M"], cwd=folder).returncode == 0
    dumped = run_dxl(["--port", "sim://bench.yaml", "--baud", "1M", "dump", "1", "--format", "yaml"], cwd=folder)
    assert dumped.returncode == 0
    (folder / "dump.yaml").write_bytes(dumped.stdout)
    (folder / "plan.yaml").write_text("bus: {baud: 1M}\nservos:\n  - {id: 1, model: XM430-W350, items: {LED: 0}}\n")
    return folder


def _cases(option, good, bad, commands, env_name):
    """(command, position, argv, env, expect_good) for the five positions of the rule.

    Each position puts the wrong value where it must be used, or the right one
    where it must win over the wrong one, so that obeying the wrong source fails.
    """
    before = lambda value, args: [option, value] + args  # noqa: E731
    after = lambda value, args: args + [option, value]  # noqa: E731
    for command, args in commands.items():
        yield command, "option before", before(bad, args), {}, False
        yield command, "option after", after(bad, args), {}, False
        yield command, "env only", args, {env_name: bad}, False
        yield command, "env + option before (the option wins)", before(bad, args), {env_name: good}, False
        yield command, "env + option after (the option wins)", after(good, args), {env_name: bad}, True


def _run_matrix(folder, tmp_path, cases, extra_env):
    calls, names = [], []
    for index, case in enumerate(cases):
        work = tmp_path / f"case{index}"
        work.mkdir()
        for name in ("bench.yaml", "dump.yaml", "plan.yaml"):
            shutil.copy(folder / name, work / name)
        calls.append({"args": case[2], "env": clean_env(DXL_BACKUP_DIR=str(work / "backups"), **extra_env, **case[3]), "cwd": work})
        names.append(case)
    return list(zip(names, run_many(calls)))


def _port_used(command, result, expect_good):
    """Whether the run used the port the rule says: exit 0 on the simulator, exit 4 naming the missing device."""
    if expect_good:
        return result.returncode == 0
    if command == "doctor":  # a diagnosis, not a failure to open: it reports the missing device and exits 1
        return result.returncode == 1 and BAD_PORT in result.stdout.decode()
    return result.returncode == 4 and BAD_PORT in error_line(result)


@pytest.mark.parametrize("command", sorted(PORT_COMMANDS))
def test_port_matrix(bench_folder, tmp_path, command):
    """One command in the five positions (one test per command, so that test workers share the matrix out)."""
    cases = list(_cases("--port", "sim://bench.yaml", BAD_PORT, {command: PORT_COMMANDS[command]}, "DXL_PORT"))
    wrong = [
        f"{command} [{position}] {env} dxl {' '.join(argv)}: exit {result.returncode}: {error_line(result)}"
        for (command, position, argv, env, expect_good), result in _run_matrix(bench_folder, tmp_path, cases, {"DXL_BAUD": "1M"})
        if not _port_used(command, result, expect_good)
    ]
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("command", sorted(BAUD_COMMANDS))
def test_baud_matrix(bench_folder, tmp_path, command):
    cases = list(_cases("--baud", "1M", "57600", {command: BAUD_COMMANDS[command]}, "DXL_BAUD"))
    wrong = []
    for (command, position, argv, env, expect_good), result in _run_matrix(bench_folder, tmp_path, cases, {"DXL_PORT": "sim://bench.yaml"}):
        used = result.returncode == 0 if expect_good else (result.returncode == 3 and "57600" in error_line(result))
        if not used:
            wrong.append(f"{command} [{position}] {env} dxl {' '.join(argv)}: exit {result.returncode}: {error_line(result)}")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("first,second,code", [("/dev/ttyNOPE0", "sim://", 0), ("sim://", "/dev/ttyNOPE0", 4)])
@pytest.mark.parametrize("command", [["ping", "1"], ["scan", "--ids", "1", "--baud", "57600"], ["sniff", "--duration", "0.2"]])
def test_given_twice_the_later_wins(command, first, second, code):
    assert run_dxl(["--port", first] + command + ["--port", second]).returncode == code


def test_scan_takes_the_rate_typed_before_it_but_not_dxl_baud(bench_folder):
    """`dxl --baud 57600 scan` scans only 57600 (finds nothing: exit 3); DXL_BAUD is not a scan's rate list."""
    env = clean_env(DXL_PORT="sim://bench.yaml")
    assert run_dxl(["--baud", "57600", "scan", "--ids", "1"], cwd=bench_folder, env=env).returncode == 3
    assert run_dxl(["--baud", "1M", "scan", "--ids", "1"], cwd=bench_folder, env=env).returncode == 0
    assert run_dxl(["scan", "--ids", "1", "--baud", "57600,1M"], cwd=bench_folder, env=dict(env, DXL_BAUD="57600")).returncode == 0


def test_a_bad_dxl_baud_is_named_and_breaks_only_what_needs_a_rate(bench_folder):
    env = clean_env(DXL_PORT="sim://bench.yaml", DXL_BAUD="fast")
    assert run_dxl(["models"], env=env).returncode == 0
    assert run_dxl(["ping", "1", "--baud", "1M"], cwd=bench_folder, env=env).returncode == 0
    result = run_dxl(["ping", "1"], cwd=bench_folder, env=env)
    assert result.returncode == 2 and "DXL_BAUD='fast'" in error_line(result)


@pytest.mark.parametrize("argv", [
    ["--json", "models"], ["--json", "table", "XM430-W350"], ["--json", "frame", "encode", "ping", "1"],
    ["-q", "models"], ["--json", "sim", "init", "x.yaml"],
])
def test_global_output_options_are_honoured(tmp_path, argv):
    result = run_dxl(argv, cwd=tmp_path)
    assert result.returncode == 0, error_line(result)
    if "--json" in argv:
        import json

        json.loads(result.stdout)  # a document, not text


@pytest.mark.parametrize("argv,flag", [
    (["--port", "sim://", "models"], "--port"), (["--baud", "1M", "table", "XM430-W350"], "--baud"),
    (["-v", "models"], "--verbose"), (["--yes", "ping", "1"], "--yes"), (["--port", "sim://", "frame", "encode", "ping", "1"], "--port"),
    (["--dry-run", "set-id", "1", "2"], "--dry-run"),
])
def test_a_global_option_a_command_does_not_take_is_refused(argv, flag):
    result = run_dxl(argv, env=clean_env(DXL_PORT="sim://"))
    assert result.returncode == 2 and flag in error_line(result) and "does not take" in error_line(result)


def test_yes_before_the_command_is_taken(tmp_path):
    env = clean_env(DXL_PORT="sim://", DXL_BACKUP_DIR=str(tmp_path))
    assert run_dxl(["--yes", "reset", "1"], env=env).returncode == 0
    assert run_dxl(["--yes", "set-id", "1", "9"], env=env).returncode == 0


@pytest.mark.parametrize("plan_port,env,argv_port,code", [
    ("sim://bench.yaml", {}, None, 0),  # the plan's own port, when nothing else names one
    ("/dev/ttyNOPE0", {"DXL_PORT": "sim://bench.yaml"}, None, 0),  # DXL_PORT beats the plan: try a plan on the simulator
    ("sim://bench.yaml", {"DXL_PORT": "/dev/ttyNOPE0"}, None, 4),
    ("sim://bench.yaml", {"DXL_PORT": "sim://bench.yaml"}, "/dev/ttyNOPE0", 4),  # --port beats both
])
def test_a_plans_port_comes_after_the_command_line_and_dxl_port(bench_folder, tmp_path, plan_port, env, argv_port, code):
    shutil.copy(bench_folder / "bench.yaml", tmp_path / "bench.yaml")
    (tmp_path / "plan.yaml").write_text(f"bus: {{port: '{plan_port}', baud: 1M}}\nservos:\n  - {{id: 1, model: XM430-W350, items: {{LED: 0}}}}\n")
    argv = ["apply", "plan.yaml"] + (["--port", argv_port] if argv_port else [])
    result = run_dxl(argv, cwd=tmp_path, env=clean_env(DXL_BACKUP_DIR=str(tmp_path / "b"), **env))
    assert result.returncode == code, error_line(result)
