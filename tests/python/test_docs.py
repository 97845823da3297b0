"""The documentation cannot rot: every relative link in README.md, ARCHITECTURE.md
and docs/*.md resolves (file and #anchor), every `.venv/bin/<command>` line in
their shell code blocks is accepted by that command's argument parser, every
console command answers --help, and the README's Python example runs without
a warning.

Independent of the code under test: the links are checked against the files
and headings on disk, the commands against the entry points pip installed
(importlib.metadata), not against a list kept here.
"""

from __future__ import annotations

import argparse
import importlib
import re
import shlex
import subprocess
import sys
from importlib.metadata import entry_points
from pathlib import Path

import pytest

from axial_piston_fmus.paths import ROOT
from conftest import FMU_DIR

DOCS = [ROOT / "README.md", ROOT / "ARCHITECTURE.md", *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^```(\w*)\s*$")


def commands() -> dict[str, str]:
    """{console command: 'module:function'} of the installed package."""
    eps = entry_points(group="console_scripts")
    return {e.name: e.value for e in eps if e.value.startswith("axial_piston_fmus.")}


def slug(heading: str) -> str:
    """GitHub's anchor of a heading: lowercase, punctuation but '-' and '_' dropped, spaces to '-'."""
    h = re.sub(r"[`*]", "", heading.strip().lower())
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def anchors(md: Path) -> set[str]:
    out: set[str] = set()
    seen: dict[str, int] = {}
    in_code = False
    for line in md.read_text().splitlines():
        if FENCE.match(line):
            in_code = not in_code
        if in_code or not line.startswith("#"):
            continue
        s = slug(line.lstrip("#"))
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else f"{s}-{n}")
    return out


def links(md: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", md.read_text(), flags=re.S)  # not inside code blocks
    text = re.sub(r"`[^`\n]*`", "", text)
    return [a or b for a, b in LINK.findall(text)]


def shell_lines(md: Path) -> list[str]:
    """The logical lines (continuations joined) of the shell code blocks."""
    out: list[str] = []
    lang = None
    buf = ""
    for line in md.read_text().splitlines():
        m = FENCE.match(line.strip())
        if m:
            lang = None if lang is not None else m.group(1)
            continue
        if lang not in ("bash", "sh", "console", "shell"):
            continue
        line = line.strip().removeprefix("$ ")
        if line.endswith("\\"):
            buf += line[:-1] + " "
            continue
        out.append(buf + line)
        buf = ""
    return out


def test_docs_exist_and_are_found() -> None:
    assert (ROOT / "README.md") in DOCS and len(DOCS) >= 4, DOCS


@pytest.mark.parametrize("md", DOCS, ids=lambda p: p.name)
def test_every_relative_link_resolves(md: Path) -> None:
    bad = []
    for target in links(md):
        if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
            continue
        path, _, frag = target.partition("#")
        dest = (md.parent / path).resolve() if path else md
        if not dest.exists():
            bad.append(f"{target}: {dest} does not exist")
        elif frag and dest.suffix == ".md" and frag not in anchors(dest):
            bad.append(f"{target}: no heading '#{frag}' in {dest.name}")
    assert not bad, f"{md.name}: broken links:\n  " + "\n  ".join(bad)


class _Parsed(Exception):
    pass


def _parse_only(cmd: str, argv: list[str], monkeypatch: pytest.MonkeyPatch) -> None:
    """Run the command's main(argv) until its arguments are parsed; SystemExit
    from argparse (an unknown option, a missing argument) fails."""
    module, _, _func = commands()[cmd].partition(":")
    mod = importlib.import_module(module)
    original = argparse.ArgumentParser.parse_args

    def parse(self: argparse.ArgumentParser, args: list[str] | None = None, namespace: object = None) -> object:
        original(self, args, namespace)
        raise _Parsed

    monkeypatch.setattr(argparse.ArgumentParser, "parse_args", parse)
    with pytest.raises(_Parsed):
        mod.main(argv)


def documented_command_lines() -> list[tuple[str, str]]:
    out = []
    for md in DOCS:
        for line in shell_lines(md):
            words = shlex.split(line, comments=True)
            while words and re.match(r"^\w+=", words[0]):  # FMU_DIR=... prefixes
                words = words[1:]
            if words and words[0].startswith(".venv/bin/"):
                out.append((md.name, line))
    return out


def test_docs_show_the_package_commands() -> None:
    lines = documented_command_lines()
    assert len(lines) >= 10, f"only {len(lines)} '.venv/bin/<command>' lines in the docs"


@pytest.mark.parametrize("where,line", documented_command_lines(), ids=lambda x: x if len(x) < 60 else x[:60])
def test_documented_command_line_parses(where: str, line: str, monkeypatch: pytest.MonkeyPatch) -> None:
    words = shlex.split(line, comments=True)
    while re.match(r"^\w+=", words[0]):
        words = words[1:]
    cmd = words[0].removeprefix(".venv/bin/")
    if cmd in ("python", "pip", "pytest", "ruff"):
        return
    assert cmd in commands(), f"{where}: '{cmd}' is not a console command of the package ({sorted(commands())})"
    argv = [w for w in words[1:] if w not in ("|", ">")]
    _parse_only(cmd, argv, monkeypatch)


@pytest.mark.parametrize("md", DOCS, ids=lambda p: p.name)
def test_no_stale_script_paths_or_bare_python(md: Path) -> None:
    text = md.read_text()
    assert not re.search(r"scripts/\w+\.py", text), f"{md.name} still names a scripts/*.py file"
    for line in shell_lines(md):
        assert not re.match(r"^(python3?|pip) ", line), f"{md.name}: bare '{line.split()[0]}' (use .venv/bin/...)"


@pytest.mark.parametrize("cmd", sorted(commands()))
def test_every_command_answers_help(cmd: str) -> None:
    exe = Path(sys.executable).parent / cmd
    r = subprocess.run([str(exe), "--help"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("usage:") and len(r.stdout) > 200, r.stdout[:300]


def test_readme_python_example_runs_without_warnings() -> None:
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks, "README.md has no ```python example"
    assert (FMU_DIR / "PVplus_360.fmu").exists()
    r = subprocess.run([sys.executable, "-c", blocks[0]], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    out = r.stdout + r.stderr
    assert "arning" not in out, out
    printed = r.stdout.strip()
    claim = re.search(r"It prints `([^`]*)`", text)
    assert claim, "README.md does not say what the example prints"
    assert printed == claim.group(1), f"the example prints '{printed}', README.md says '{claim.group(1)}'"
