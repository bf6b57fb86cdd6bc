"""Atomic output files: a PNG, .npy or report is either complete or absent, never half-written.

A new file gets the mode the umask gives (0644 under umask 022), as ``open()`` would; an
overwritten file keeps its mode.  ``mkstemp`` alone would leave every output 0600.
"""

from __future__ import annotations

import errno
import io
import os
import stat
import tempfile
import threading
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import A4Error

_UMASK_LOCK = threading.Lock()


def _current_umask() -> int:
    # os.umask can only be read by setting it; the lock keeps two writers from racing.
    with _UMASK_LOCK:
        mask = os.umask(0o022)
        os.umask(mask)
    return mask


def _mode_for(path: Path) -> int:
    """The existing file's permission bits, or 0666 less the umask for a new file."""
    try:
        return stat.S_IMODE(path.stat().st_mode)
    except OSError:
        return 0o666 & ~_current_umask()


def write_atomic(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to a temporary file beside ``path``, then rename it into place.

    An interrupted run (Ctrl-C, a crash) leaves the old file or no file, and no temporary.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:
        reason = why_not(exc.errno, path.parent) if exc.errno else exc.strerror
        raise A4Error(f"cannot write the output ({reason}); choose another -o", file=path) from None
    try:
        os.fchmod(fd, _mode_for(path))
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        Path(tmp).unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise A4Error(
                f"cannot write the output ({exc.strerror}); check the free space and the "
                "permissions there, or choose another -o",
                file=path,
            ) from None
        raise
    return path


def png_bytes(image: np.ndarray) -> bytes:
    """PNG of an (H, W, 4) image: uint8 as is, floats clamped to [0, 1] and rounded."""
    from PIL import Image

    if image.dtype != np.uint8:
        image = np.round(np.clip(image, 0.0, 1.0) * 255.0).astype(np.uint8)
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image), mode="RGBA").save(buf, format="PNG")
    return buf.getvalue()


def write_png(path: str | Path, image: np.ndarray) -> Path:
    return write_atomic(path, png_bytes(image))


def write_npy(path: str | Path, array: np.ndarray) -> Path:
    buf = io.BytesIO()
    np.save(buf, array)
    return write_atomic(path, buf.getvalue())


def write_text(path: str | Path, text: str) -> Path:
    return write_atomic(path, text.encode("utf-8"))


def _folder_hint(suffix: str) -> str:
    folder = "a folder (an existing one, or a name ending in '/' to create it)"
    return f"name a {suffix} file, or {folder}"


def output_targets(
    option: str,
    value: str | Path,
    sources: Sequence[Path],
    suffix: str,
    *,
    scenes_named: bool = True,
    name: Callable[[Path], str] | None = None,
) -> list[Path]:
    """The file each of ``sources`` is written to under ``option VALUE``, by the one rule of
    every command: a name ending in ``suffix`` (``.png``, ``.npy``) is a file, an existing
    folder or a name ending in '/' is a folder (``FOLDER/STEM<suffix>``), anything else is an
    ``A4Error`` saying so.  Two sources that would share a path are refused too, all before
    any work is done."""
    text = str(value)
    out = Path(text)
    if out.suffix.lower() == suffix and not out.is_dir():
        if len(sources) != 1:
            given = (
                f"{len(sources)} scenes were given"
                if scenes_named
                else f"no SCENE was given, so all {len(sources)} bundled scenes are rendered"
            )
            raise A4Error(
                f"{option} {text} names one {suffix} file, but {given}; name one SCENE, or "
                "give a folder such as out/"
            )
        return [out]
    if not (out.is_dir() or text.endswith(("/", os.sep))):
        if out.exists():
            raise A4Error(
                f"{option} {text} is an existing file, not a {suffix} file or a folder; "
                + _folder_hint(suffix)
            )
        raise A4Error(f"{option} {text} is neither a {suffix} file name nor a folder; "
                      + _folder_hint(suffix))  # fmt: skip
    stem = name or (lambda p: p.stem)
    targets = [out / f"{stem(s)}{suffix}" for s in sources]
    refuse_shared(option, sources, targets)
    return targets


def folder_option(option: str, value: str | Path) -> Path:
    """A folder-only option (``--diff``, ``report -o``): any name but an existing file or a
    name with a file suffix of ours."""
    out = Path(value)
    if out.is_dir():
        return out
    if out.exists():
        raise A4Error(f"{option} {value} is an existing file; {option} takes a folder")
    if out.suffix.lower() in (".png", ".npy", ".md", ".csv", ".txt"):
        raise A4Error(f"{option} {value} names a file; {option} takes a folder, e.g. out/")
    return out


def refuse_shared(option: str, sources: Sequence[Any], targets: Sequence[Path]) -> None:
    """An ``A4Error`` when two sources would be written to one path."""
    seen: dict[Path, Any] = {}
    for source, target in zip(sources, targets):
        key = Path(os.path.abspath(target))
        if key in seen:
            raise A4Error(
                f"{seen[key]} and {source} would both be written to {target}; rename one "
                f"scene file, or render them in separate runs with different {option} folders"
            )
        seen[key] = source


def check_writable(paths: Iterable[Path], option: str) -> None:
    """Before any work: every path's folder exists and is writable or can be made, and no path
    is an existing folder.  Raises the ``A4Error`` that writing would raise later."""
    checked: set[Path] = set()
    for path in paths:
        path = Path(path)
        if path.is_dir():
            raise A4Error(f"cannot write the output ({os.strerror(errno.EISDIR)}); choose "
                          f"another {option}", file=path)  # fmt: skip
        folder = Path(os.path.abspath(path.parent))
        if folder in checked:
            continue
        checked.add(folder)
        existing = folder
        while not existing.exists() and existing != existing.parent:
            existing = existing.parent
        code = None
        if not existing.is_dir():
            code = errno.ENOTDIR
        else:  # the folder, or the one its missing folders would be made in
            code = _cannot_create_in(existing)
        if code is not None:
            raise A4Error(f"cannot write the output ({why_not(code, existing)}); choose "
                          f"another {option}", file=path)  # fmt: skip


def _cannot_create_in(folder: Path) -> int | None:
    """The errno of creating a file in the existing ``folder`` (tried: only that tells a
    read-only or virtual file system, or root's limits, from a writable one), or None."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=".a4wgpu-check.", dir=folder)
    except OSError as exc:
        return exc.errno or errno.EACCES
    os.close(fd)
    os.unlink(tmp)
    return None


def why_not(code: int, folder: Path) -> str:
    """Why no file can be written in ``folder``, from the errno of the attempt: what the system
    says, made specific where its words mislead."""
    if code == errno.EROFS:
        return f"{folder} is on a read-only file system"
    if code == errno.ENOENT and folder.is_dir():  # /proc, /sys: the folder is there
        return f"{folder} is on a virtual file system that takes no new files, such as /proc"
    return f"{os.strerror(code)}: {folder}"
