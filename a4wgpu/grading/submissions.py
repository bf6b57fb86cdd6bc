"""Reading a class's submissions as hostile input: only regular files, never a symbolic link,
never more than ``MAX_SHADER_BYTES`` read, text that must be UTF-8 — and nothing in a
submission is ever executed (its shader text goes to the translator and the GPU compiler only).
"""

from __future__ import annotations

import errno
import os
import stat
from dataclasses import dataclass
from pathlib import Path

from ..scene.shader_files import shader_file_key

# The assignment's shader names (course order); each is a NAME.vert + NAME.frag pair.
COURSE_SHADERS = ("CookTorrance", "ReflectionMap", "Environment", "NormalMapped", "DispMapped",
                  "Phong")  # fmt: skip
MAX_SHADER_BYTES = 256 * 1024  # the course's own shaders are ~4 KB
MAX_DEPTH = 3  # shaders may sit in a sub-folder (src/, shaders/ ...) up to this deep
MAX_ENTRIES = 20_000  # a folder with more entries than this is not walked further


@dataclass(frozen=True)
class ShaderPair:
    """A submission's NAME.vert + NAME.frag: their text, or why they cannot be graded."""

    shader: str
    vert_name: str = ""  # path shown in messages: SUBMISSION/…/NAME.vert
    frag_name: str = ""
    vert: str = ""
    frag: str = ""
    error: str = ""  # not empty: the pair is refused (verdict "does not compile")
    missing: bool = False  # neither file is there


@dataclass(frozen=True)
class Submission:
    name: str  # the sub-folder's name
    path: Path
    pairs: tuple[ShaderPair, ...]


def display_name(name: str) -> str:
    """A file name as text: bytes that are not UTF-8 (decoded by Python as surrogates) shown as
    U+FFFD, so reports and messages can always be written."""
    return name.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def find_submissions(root: Path) -> list[Submission]:
    """Every sub-folder of ``root`` (sorted by name) with its course shader pairs."""
    subs: list[Submission] = []
    names: set[str] = set()
    for entry in sorted(os.scandir(root), key=lambda e: e.name):
        if entry.name.startswith("."):
            continue
        name = display_name(entry.name)
        while name in names:  # two names that differ only in their non-UTF-8 bytes
            name += "_"
        if entry.is_symlink():
            why = f"{name} is a symbolic link; grading never follows one"
            pairs = tuple(ShaderPair(s, missing=True, error=why) for s in COURSE_SHADERS)
            subs.append(Submission(name, Path(entry.path), pairs))
        elif entry.is_dir(follow_symlinks=False):
            subs.append(read_submission(Path(entry.path), name))
        else:
            continue
        names.add(name)
    return subs


def read_submission(folder: Path, name: str | None = None) -> Submission:
    """The course shader pairs of one submission folder (``name``: as shown in the report)."""
    name = name or display_name(folder.name)
    found = _course_files(folder)
    pairs = []
    for shader in COURSE_SHADERS:
        vert, frag = found.get(f"{shader}.vert"), found.get(f"{shader}.frag")
        pairs.append(_pair(folder, name, shader, vert, frag))
    return Submission(name, folder, tuple(pairs))


def _course_files(folder: Path) -> dict[str, Path]:
    """``NAME.vert``/``NAME.frag`` (course names, under the naming rule of
    ``a4wgpu.scene.shader_files``: case-insensitive, the exact spelling first) → the shallowest
    match.

    os.walk with followlinks=False never enters a linked folder; a linked file is returned
    (and refused when read) so the report can say why it was not graded."""
    wanted = {shader_file_key(f"{s}.{e}"): f"{s}.{e}" for s in COURSE_SHADERS
              for e in ("vert", "frag")}  # fmt: skip
    found: dict[str, tuple[int, str, Path]] = {}
    seen = 0
    for dirpath, dirnames, filenames in os.walk(folder, followlinks=False):
        depth = len(Path(dirpath).relative_to(folder).parts)
        dirnames[:] = (
            sorted(d for d in dirnames if not d.startswith(".")) if depth < MAX_DEPTH else []
        )
        seen += len(dirnames) + len(filenames)
        for name in filenames:
            canonical = wanted.get(shader_file_key(name))
            if canonical is None:
                continue
            # exact spelling first, then shallowest, then by path: the same choice every run
            rank = (name != canonical, depth, os.path.join(dirpath, name))
            if canonical not in found or rank < found[canonical][:3]:
                found[canonical] = (*rank, Path(dirpath) / name)  # type: ignore[assignment]
        if seen > MAX_ENTRIES:
            break
    return {k: v[-1] for k, v in found.items()}  # type: ignore[misc]


def _pair(folder: Path, name: str, shader: str, vert: Path | None, frag: Path | None) -> ShaderPair:
    if vert is None and frag is None:
        return ShaderPair(shader, missing=True)
    names = [display_name(f"{name}/{p.relative_to(folder)}") if p else "" for p in (vert, frag)]
    if vert is None or frag is None:
        have, lack = (names[0], f"{shader}.frag") if frag is None else (names[1], f"{shader}.vert")
        return ShaderPair(shader, *names, error=f"{lack} is missing (found {have}); a GLSL "
                          "shader needs both stages")  # fmt: skip
    texts = []
    for path, name in zip((vert, frag), names):
        text, error = read_limited(path, name)
        if error:
            return ShaderPair(shader, *names, error=error)
        texts.append(text)
    return ShaderPair(shader, names[0], names[1], texts[0], texts[1])


def read_limited(path: Path, name: str, limit: int = MAX_SHADER_BYTES) -> tuple[str, str]:
    """(text, "") or ("", why not): a regular file, not a link, at most ``limit`` bytes, UTF-8.

    O_NOFOLLOW refuses a link even when it appears between the walk and the read; O_NONBLOCK
    keeps a FIFO named like a shader from blocking the run; at most limit + 1 bytes are read."""
    flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        if exc.errno == errno.ELOOP or path.is_symlink():
            return "", f"{name} is a symbolic link; grading never follows one"
        return "", f"{name} cannot be read ({exc.strerror})"
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            return "", f"{name} is not a regular file"
        if info.st_size > limit:
            return "", (f"{name} is {info.st_size:,} bytes; shaders over {limit:,} bytes are "
                        "not graded")  # fmt: skip
        data = os.read(fd, limit + 1)
    finally:
        os.close(fd)
    if len(data) > limit:
        return "", f"{name} is over {limit:,} bytes; shaders that large are not graded"
    try:
        return data.decode("utf-8"), ""
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        return "", (f"{name}:{line}: not UTF-8 text (byte 0x{data[exc.start]:02x}); save the "
                    "file as UTF-8 or plain ASCII")  # fmt: skip
