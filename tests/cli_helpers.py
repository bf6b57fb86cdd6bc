"""Helpers of the tests that drive the command line in-process."""

from __future__ import annotations

from pathlib import Path

from a4wgpu.cli import main


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    """``a4wgpu ARGV…`` in this process: (exit code, stdout, stderr)."""
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def listing(folder: Path) -> list[str]:
    """The names in ``folder``, sorted; [] when it does not exist."""
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []
