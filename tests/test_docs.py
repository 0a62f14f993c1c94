"""The README and docs/ are true: every ```python block runs, every shown `truckdyn` command
parses, every relative link resolves.

Blocks of one file run in order in one fresh interpreter from the repository root (as a
reader pastes them); ``console``/``bash``/``yaml`` blocks are shown, not run.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PAGES = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
BLOCK = re.compile(r"^```python\n(.*?)^```", re.M | re.S)
LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")


def _ids(pages):
    return [str(p.relative_to(REPO)) for p in pages]


@pytest.mark.parametrize(
    "page",
    [p for p in PAGES if BLOCK.search(p.read_text())],
    ids=_ids([p for p in PAGES if BLOCK.search(p.read_text())]),
)
def test_python_blocks_run(page):
    code = "\n\n".join(BLOCK.findall(page.read_text(encoding="utf-8")))
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, f"{page.name}:\n{done.stderr[-3000:]}"


@pytest.mark.parametrize("page", PAGES, ids=_ids(PAGES))
def test_relative_links_resolve(page):
    missing = [
        target
        for target in LINK.findall(page.read_text(encoding="utf-8"))
        if "://" not in target and not (page.parent / target).exists()
    ]
    assert not missing, f"{page.name} links to missing files: {missing}"


def test_nothing_points_outside_the_repository():
    """No file of the product or its tests reads or cites a folder beside the repository (any
    sibling of the clone, as a path ``../NAME/`` or ``NAME/docs``, ``NAME/data``), nor the
    reference documents the project was written from by their file names."""
    siblings = [p.name for p in REPO.parent.iterdir() if p.is_dir() and p != REPO]
    paths = [rf"\b{re.escape(n)}/(?:docs|data)/" for n in siblings]
    documents = r"\b(?:MODEL|DESIGN|TYRES|STANDARDS|VEHICLE-DATA(?:-SOURCES)?)\.md"
    pattern = re.compile("|".join([*paths, documents]))
    relative = re.compile(r"(?:\.\./)+[\w.-]+")

    def outside(path, line):
        """A ``../``-path that, read from the file's folder, leaves the repository."""
        return any(
            not (path.parent / target).resolve().is_relative_to(REPO.resolve())
            for target in relative.findall(line)
        )

    tracked = subprocess.run(
        ["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True
    ).stdout.split()
    me = Path(__file__).relative_to(REPO).as_posix()
    found = []
    for name in tracked:
        path = REPO / name
        if (
            name == me
            or path.suffix not in {".py", ".md", ".yaml", ".yml", ".toml", ".tir", ".txt", ""}
            or not path.is_file()
        ):
            continue
        for n, line in enumerate(
            path.read_text(encoding="utf-8", errors="replace").splitlines(), 1
        ):
            if pattern.search(line) or outside(path, line):
                found.append(f"{name}:{n}: {line.strip()[:80]}")
    assert not found, f"{len(found)} lines point outside the repository:\n" + "\n".join(found[:40])


SHELL = re.compile(r"^```(?:console|bash|sh)\n(.*?)^```", re.M | re.S)


def _command_lines():
    for page in PAGES:
        for block in SHELL.findall(page.read_text(encoding="utf-8")):
            for line in block.splitlines():
                if line.startswith("$ truckdyn "):
                    yield page.name, line[2:].split("#")[0].strip()


@pytest.mark.parametrize(("page", "line"), list(_command_lines()))
def test_shown_commands_parse(page, line):
    """Every ``$ truckdyn ...`` line shown is a command with options that exist (parsed by
    the command line itself, not run: some need files the reader brings)."""
    import shlex

    import typer

    from truckdyn.cli import app

    command = typer.main.get_command(app)
    args = shlex.split(line)[1:]
    context = command.make_context("truckdyn", list(args))
    while hasattr(command, "get_command"):  # a group: descend into the named command
        rest = [*context._protected_args, *context.args]
        name, rest = rest[0], rest[1:]
        command = command.get_command(context, name)
        assert command is not None, f"{page}: no command {name!r} in {line!r}"
        context = command.make_context(name, rest, parent=context)
