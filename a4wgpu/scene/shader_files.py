"""The one naming rule for user shaders, used by every command that finds them (``render``,
``compare``, ``export``, ``view`` and ``plan`` through the scene loader, ``grade`` through its
submission reader).

A material of type NAME runs a user shader when the shader folder holds ``NAME.wgsl`` or the
pair ``NAME.vert`` + ``NAME.frag``.  Names compare **case-insensitively**, suffix included
(``cooktorrance.frag`` and ``COOKTORRANCE.FRAG`` name the CookTorrance fragment shader, as they
would on the course's Windows and macOS machines); where several files match, the exact
spelling wins, then the first in sorted order — the same file on every run and every system.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

#: The file suffixes of user shaders: WGSL, or the GLSL 1.20 vertex + fragment pair.
SUFFIXES = (".wgsl", ".vert", ".frag")


def shader_file_key(file_name: str) -> str:
    """What two file names must share to name the same shader file: the name case-folded."""
    return file_name.casefold()


def pick(file_names: Iterable[str], wanted: str) -> str | None:
    """The one of ``file_names`` that names the file ``wanted`` (e.g. ``CookTorrance.frag``)
    under the rule: the exact spelling, else the first case-insensitive match in sorted order;
    None when none matches."""
    key = shader_file_key(wanted)
    matches = sorted(n for n in file_names if shader_file_key(n) == key)
    if wanted in matches:
        return wanted
    return matches[0] if matches else None


def folder_files(folder: Path) -> list[str]:
    """The names of the regular files directly in ``folder`` (none when it cannot be read)."""
    try:
        with os.scandir(folder) as entries:
            return [e.name for e in entries if e.is_file()]
    except OSError:
        return []


def find_shader_file(folder: Path, shader: str, suffix: str) -> Path | None:
    """``folder``'s file that holds ``shader`` + ``suffix`` under the rule, or None."""
    name = pick(folder_files(folder), f"{shader}{suffix}")
    return folder / name if name is not None else None


def expected_files(shader: str) -> str:
    """How a message names the files a user shader NAME is looked up as."""
    return f"{shader}.wgsl or {shader}.vert + {shader}.frag"
