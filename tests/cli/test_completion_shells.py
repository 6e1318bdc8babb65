"""The shipped completion scripts in real bash, zsh and fish: what a TAB inserts on the line.

Each shell runs interactively on a pseudo-terminal with the shipped file
installed the README's way: bash sourcing it, or bash-completion loading it
from the user's completions dir; zsh finding it on fpath as ``_dxl`` through
compinit; fish autoloading it from its completions dir. The test types a
line, presses TAB, then a key bound to append the shell's line buffer to a
file, and compares that line with what the TAB should have made of it.
The ``dxl`` the scripts run is the installed one (this Python's bin).

A shell that is not installed skips its tests, saying so (.ci/run installs
bash-completion, zsh and fish with apt-get).
"""

from __future__ import annotations

import fcntl
import json
import os
import pty
import shutil
import struct
import subprocess
import sys
import termios
import threading
import time
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import pytest

from dxlcli.ops.frame_build import ENCODE_FORMS

pytestmark = pytest.mark.slow  # a real bash, zsh and fish per session: -m 'not slow' skips it in a quick loop

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "completions"
BASH_COMPLETION = Path("/usr/share/bash-completion/bash_completion")
TIMEOUT = 30.0  # seconds for any one step; one TAB runs dxl once, well under a second
READY = "READY-42"  # the shell prints it for "echo READY-$((40+2))"; the echoed command line does not match
DUMP_KEY = "\x18\x10"  # Ctrl-X Ctrl-P, bound in each shell to append the line buffer to a file
CLEAR_LINE = "\x15"  # Ctrl-U: bash, zsh and fish (cursor at the end) all empty the line


def installed_dxl_dir() -> Optional[str]:
    """The directory of the installed ``dxl``: next to this Python (the venv's bin), else on PATH."""
    beside = Path(sys.executable).parent / "dxl"
    if beside.is_file() and os.access(str(beside), os.X_OK):
        return str(beside.parent)
    found = shutil.which("dxl")
    return str(Path(found).parent) if found else None


def need(program: str) -> str:
    """The path of ``program``; the test is skipped, with the reason, when it or dxl is missing."""
    path = shutil.which(program)
    if path is None:
        pytest.skip(f"{program} is not installed (apt-get install {program}): its completion is untested")
    if installed_dxl_dir() is None:
        pytest.skip("no installed dxl next to this Python or on PATH (pip install -e .)")
    return path


def shell_env(home: Path, bin_dir: Optional[str] = None) -> Dict[str, str]:
    """A clean environment with a scratch HOME: no user rc, history or completion cache is read or written.

    ``dxl`` on PATH is the installed one, unless ``bin_dir`` puts another first.
    """
    return {
        "PATH": os.pathsep.join([bin_dir or installed_dxl_dir() or "", os.environ.get("PATH", os.defpath)]),
        "HOME": str(home),
        "XDG_CONFIG_HOME": str(home / ".config"),
        "XDG_DATA_HOME": str(home / ".local" / "share"),
        "ZDOTDIR": str(home),
        "TERM": "xterm",
        "LANG": "C.UTF-8",
    }


def install(name: str, where: Path) -> Path:
    """Copy the shipped ``completions/<name>`` to ``where`` (a file path), as a user would."""
    where.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(str(SHIPPED / name), str(where))
    return where


# ---------------------------------------------------------------- a shell on a pseudo-terminal
def _take_terminal() -> None:
    # in the child, after setsid: the pty becomes its controlling terminal, as at a login
    fcntl.ioctl(0, termios.TIOCSCTTY, 0)


class Terminal:
    """An interactive shell on a pty: keys go in, its output is drained (a full pty would block it)."""

    def __init__(self, argv: Sequence[str], env: Dict[str, str], cwd: Path) -> None:
        master, slave = pty.openpty()
        # wide, so no line editor wraps or scrolls the line
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 250, 0, 0))
        self.proc = subprocess.Popen(
            list(argv), stdin=slave, stdout=slave, stderr=slave, env=env, cwd=str(cwd),
            start_new_session=True, preexec_fn=_take_terminal,
        )
        os.close(slave)
        self.master = master
        self.output = bytearray()
        self.reader = threading.Thread(target=self._drain, daemon=True)
        self.reader.start()

    def _drain(self) -> None:
        while True:
            try:
                data = os.read(self.master, 65536)
            except OSError:  # EIO: the shell has exited
                return
            if not data:
                return
            self.output += data

    def send(self, keys: str) -> None:
        os.write(self.master, keys.encode())

    def screen(self) -> str:
        """The tail of what the terminal showed, for failure messages."""
        return self.output.decode(errors="replace")[-3000:]

    def wait_until(self, done: Callable[[], bool], what: str) -> None:
        deadline = time.monotonic() + TIMEOUT
        while not done():
            if time.monotonic() > deadline or self.proc.poll() is not None:
                raise AssertionError(f"{what}: not within {TIMEOUT:.0f}s; the terminal showed:\n{self.screen()}")
            time.sleep(0.02)

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.wait(timeout=TIMEOUT)
        self.reader.join(timeout=5)
        os.close(self.master)


# ---------------------------------------------------------------- each shell, set up as the README says
Setup = Tuple[List[str], List[str]]  # argv, then the lines typed before the test lines


def bash_setup(home: Path, dump: Path, loader: bool) -> Setup:
    lines = ["PS1='$ '", "bind 'set bell-style none'"]
    if loader:
        # README: cp completions/dxl.bash ~/.local/share/bash-completion/completions/dxl
        install("dxl.bash", home / ".local" / "share" / "bash-completion" / "completions" / "dxl")
        lines.append(f"source {BASH_COMPLETION}")
    else:
        lines.append(f"source {install('dxl.bash', home / 'dxl.bash')}")
    lines.append(f"bind -x '\"\\C-x\\C-p\": printf \"%s\\n\" \"$READLINE_LINE\" >> {dump}'")
    lines.append("echo READY-$((40+2))")
    return [need("bash"), "--norc", "--noprofile", "-i"], lines


def zsh_setup(home: Path, dump: Path) -> Setup:
    # README: cp completions/dxl.zsh ~/.zfunc/_dxl, with ~/.zfunc on fpath before compinit
    install("dxl.zsh", home / ".zfunc" / "_dxl")
    lines = [
        "PS1='%% '",
        "bindkey -e",
        f"fpath=({home / '.zfunc'} $fpath)",
        "autoload -Uz compinit && compinit -u -D",
        f"dump() {{ print -r -- \"$BUFFER\" >> {dump} }}",
        "zle -N dump",
        "bindkey '^X^P' dump",
        "echo READY-$((40+2))",
    ]
    return [need("zsh"), "-f", "-i"], lines


def fish_setup(home: Path, dump: Path) -> Setup:
    # README: cp completions/dxl.fish ~/.config/fish/completions/dxl.fish (autoloaded on the first TAB)
    install("dxl.fish", home / ".config" / "fish" / "completions" / "dxl.fish")
    lines = [
        "set -g fish_greeting",
        f"bind \\cx\\cp 'commandline >> {dump}'",
        "echo READY-(math 40 + 2)",
    ]
    return [need("fish"), "-i"], lines


def tab_each(shell: str, home: Path, typed: Sequence[str], env: Optional[Dict[str, str]] = None) -> Tuple[Dict[str, str], str]:
    """``{line typed: the line after one TAB}`` for each of ``typed``, in one session of ``shell``, and what the terminal showed.

    ``env`` replaces ``shell_env(home)``, the installed dxl's.
    """
    dump = home / "lines.txt"
    if shell == "bash":
        argv, setup = bash_setup(home, dump, loader=False)
    elif shell == "bash-completion":
        if not BASH_COMPLETION.is_file():
            pytest.skip(f"bash-completion is not installed ({BASH_COMPLETION}; apt-get install bash-completion)")
        argv, setup = bash_setup(home, dump, loader=True)
    elif shell == "zsh":
        argv, setup = zsh_setup(home, dump)
    else:
        argv, setup = fish_setup(home, dump)

    def dumped() -> List[str]:
        return dump.read_text().split("\n")[:-1] if dump.exists() else []

    term = Terminal(argv, env or shell_env(home), home)
    try:
        for line in setup:
            term.send(line + "\r")
        term.wait_until(lambda: READY in term.output.decode(errors="replace"), f"{shell} starting")
        for count, line in enumerate(typed, 1):
            # one case at a time: the next keys go in only once this line is dumped
            term.send(CLEAR_LINE + line + "\t" + DUMP_KEY)
            term.wait_until(lambda: len(dumped()) >= count, f"{shell}: TAB after {line!r}")
        return dict(zip(typed, dumped())), term.output.decode(errors="replace")
    finally:
        term.close()


def unique_prefixes(names: Sequence[str]) -> Dict[str, str]:
    """The shortest prefix (two letters or more) that only ``name`` starts with, for each name."""
    out = {}
    for name in names:
        for end in range(2, len(name) + 1):
            if [other for other in names if other.startswith(name[:end])] == [name]:
                out[name] = name[:end]
                break
    return out


# (typed, the line after one TAB); item names hold a space, so they must go in escaped or inside the quote
CORE_CASES: List[Tuple[str, str]] = [
    ("dxl sc", "dxl scan "),
    ("dxl scan --po", "dxl scan --port "),
    ("dxl table xm430-w3", "dxl table XM430-W350 "),
    ("dxl read 1 present\\ po", "dxl read 1 Present\\ Position "),
    ("dxl read 1 'Present Po", "dxl read 1 'Present Position' "),
    ('dxl read 1 "Goal Po', 'dxl read 1 "Goal Position" '),
    ("dxl frame encode wr", "dxl frame encode write "),
]
# every name `frame encode` accepts (build_packet looks the word up in ENCODE_FORMS), each by a prefix only it has
INSTRUCTION_CASES: List[Tuple[str, str]] = [
    (f"dxl frame encode {prefix}", f"dxl frame encode {name} ")
    for name, prefix in unique_prefixes(list(ENCODE_FORMS)).items()
]
# dxl's own matching (case, _ and - ignored). zsh (compadd -U) and bash take dxl's words as they are;
# fish keeps only words the typed one is a prefix or part of, whatever dxl answers, so these cannot pass there
DXL_SPELLING_CASES: List[Tuple[str, str]] = [
    ("dxl read 1 present_po", "dxl read 1 Present\\ Position "),
    ("dxl table xm430w3", "dxl table XM430-W350 "),
    ("dxl frame encode SYNC_W", "dxl frame encode sync-write "),
]
# fish adds no space after a word ending in "/"
PORT_CASE = ("dxl scan --port si", "dxl scan --port sim://")

SESSIONS: Dict[str, List[Tuple[str, str]]] = {
    "bash": CORE_CASES + INSTRUCTION_CASES + DXL_SPELLING_CASES + [(PORT_CASE[0], PORT_CASE[1] + " ")],
    # the loader finds the file: the rest is the same script as "bash"
    "bash-completion": CORE_CASES + [(PORT_CASE[0], PORT_CASE[1] + " ")],
    "zsh": CORE_CASES + INSTRUCTION_CASES + DXL_SPELLING_CASES + [(PORT_CASE[0], PORT_CASE[1] + " ")],
    "fish": CORE_CASES + INSTRUCTION_CASES + [PORT_CASE],
}


@pytest.fixture(scope="module")
def after_tab(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str], Tuple[Dict[str, str], str]]:
    """One session per shell for all its cases; a failed or skipped session is not run again."""
    results: Dict[str, object] = {}

    def get(shell: str) -> Tuple[Dict[str, str], str]:
        if shell not in results:
            typed = [line for line, _ in SESSIONS[shell]]
            try:
                results[shell] = tab_each(shell, tmp_path_factory.mktemp(shell), typed)
            except BaseException as error:  # pytest's Skipped too: kept like a result
                results[shell] = error
        if isinstance(results[shell], BaseException):
            raise results[shell]  # type: ignore[misc]
        return results[shell]  # type: ignore[return-value]

    return get


def test_every_encode_instruction_has_a_case():
    named = {line.split()[-1] for line, _ in INSTRUCTION_CASES}
    assert len(named) == len(ENCODE_FORMS) == len(INSTRUCTION_CASES)


@pytest.mark.parametrize("shell, typed, expected", [
    # one worker per shell: its session (the shell started once, every line typed) is not run again by another
    pytest.param(shell, typed, expected, id=f"{shell}: {typed}", marks=pytest.mark.xdist_group(f"shell-{shell}"))
    for shell, cases in SESSIONS.items() for typed, expected in cases
])
def test_tab_inserts(after_tab, shell, typed, expected):
    assert after_tab(shell)[0][typed] == expected


# how each shell names a script that fails: "_dxl:12: ...", "dxl.fish (line 5): ...", "_dxl_completion: line 3: ..."
ERROR_MARKS = {"bash": "_dxl_completion: ", "bash-completion": "_dxl_completion: ", "zsh": "_dxl:", "fish": "dxl.fish (line"}


@pytest.mark.parametrize("shell", SESSIONS)
def test_no_tab_prints_an_error(after_tab, shell):
    screen = after_tab(shell)[1]
    assert ERROR_MARKS[shell] not in screen, screen[-3000:]


# ---------------------------------------------------------------- each click version's output
STUB = """#!{python}
# dxl as a given click version answers a completion request: the response for the word before the cursor
import json, os, sys

words = os.environ.get("COMP_WORDS", "").split()
sys.stdout.write(json.loads(os.environ["DXL_STUB_RESPONSES"]).get(words[-1] if words else "", ""))
"""


def stub_dxl(home: Path) -> str:
    """A bin dir holding a stub ``dxl`` that prints canned completion output (chosen by DXL_STUB_RESPONSES)."""
    bin_dir = home / "stub-bin"
    bin_dir.mkdir()
    (bin_dir / "dxl").write_text(STUB.format(python=sys.executable))
    (bin_dir / "dxl").chmod(0o755)
    return str(bin_dir)


def test_zsh_reads_colons_as_every_click_writes_them(tmp_path):
    # a value with a colon and help: click 8.3+ escapes the colon for _describe, click 8.0-8.2 does not
    need("zsh")
    env = dict(shell_env(tmp_path, stub_dxl(tmp_path)), DXL_STUB_RESPONSES=json.dumps({
        "old": "plain\nsim://old\nthe simulator",
        "new": "plain\nsim\\://new\nthe simulator",
    }))
    after, _ = tab_each("zsh", tmp_path, ["dxl old", "dxl new"], env)
    assert after == {"dxl old": "dxl sim://old ", "dxl new": "dxl sim://new "}


@pytest.mark.parametrize("response", [
    pytest.param("plain,write\tID ADDRESS DATA\nplain,a,b\nplain,-n\n", id="click 8.0-8.3, 8.4.2+"),
    pytest.param("plain\nwrite\nID ADDRESS DATA\nplain\na,b\n_\nplain\n-n\n_\n", id="click 8.4.0-8.4.1"),
])
def test_fish_reads_every_click_format(tmp_path, response):
    fish = need("fish")
    script = f"source {SHIPPED / 'dxl.fish'}; complete -C 'dxl '"
    env = dict(shell_env(tmp_path, stub_dxl(tmp_path)), DXL_STUB_RESPONSES=json.dumps({"dxl": response}))
    out = subprocess.run([fish, "--no-config", "-c", script], env=env, capture_output=True, text=True, timeout=TIMEOUT)
    assert out.stderr == ""
    # a comma inside the value and a value that looks like an echo option come out whole (fish sorts them)
    assert sorted(out.stdout.splitlines()) == ["-n", "a,b", "write\tID ADDRESS DATA"]


# ---------------------------------------------------------------- loading: no error output
def test_zsh_compinit_binds_dxl_to_the_file_on_fpath(tmp_path):
    zsh = need("zsh")
    install("dxl.zsh", tmp_path / "zfunc" / "_dxl")
    script = f"fpath=({tmp_path / 'zfunc'} $fpath); autoload -Uz compinit && compinit -u -D; print -r -- $_comps[dxl]"
    out = subprocess.run([zsh, "-f", "-c", script], env=shell_env(tmp_path), capture_output=True, text=True, timeout=TIMEOUT)
    assert (out.stdout, out.stderr) == ("_dxl\n", "")


@pytest.mark.parametrize("shell", ["bash", "zsh", "fish"])
def test_sourcing_the_file_prints_nothing(tmp_path, shell):
    # where the shell can complete without a terminal, complete "dxl sc" too: errors showed up on every TAB
    program = need(shell)
    shipped = SHIPPED / f"dxl.{shell}"
    if shell == "bash":
        script = f"source {shipped}; COMP_WORDS=(dxl sc); COMP_CWORD=1; _dxl_completion dxl; printf '%s\\n' \"${{COMPREPLY[@]}}\""
        argv, printed = [program, "--norc", "--noprofile", "-c", script], "scan\n"
    elif shell == "zsh":
        script = f"autoload -Uz compinit && compinit -u -D; source {shipped}; print -r -- $_comps[dxl]"
        argv, printed = [program, "-f", "-c", script], "_dxl\n"
    else:
        argv, printed = [program, "--no-config", "-c", f"source {shipped}; complete -C 'dxl sc'"], "scan\t"
    out = subprocess.run(argv, env=shell_env(tmp_path), capture_output=True, text=True, timeout=TIMEOUT)
    assert (out.stderr, out.returncode) == ("", 0)
    assert out.stdout.startswith(printed)
