"""Where the shader sources live: inside the installed package, or at the repository root."""

from __future__ import annotations

import hashlib
import time
from collections.abc import Iterable
from functools import cache
from pathlib import Path

from ..errors import ShaderError

_PACKAGE = Path(__file__).resolve().parents[1]


@cache
def source_dir(name: str) -> Path:
    """The ``wgsl``, ``glsl_ref`` or ``scenes`` folder: inside the wheel, or the checkout's root."""
    for candidate in (_PACKAGE / name, _PACKAGE.parent / name):
        if candidate.is_dir():
            return candidate
    raise ShaderError(f"the {name}/ folder is missing from the installation; reinstall a4wgpu")


def read_source(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ShaderError("shader file not found", file=path) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ShaderError(f"cannot read the shader file ({exc})", file=path) from None


#: A file modified this close (seconds) to when it was last hashed may change again within the
#: file system's timestamp granularity without its (size, mtime) changing: hash it again.
_RACY_SECONDS = 2.0
_DIGESTS: dict[Path, tuple[tuple[int, int], float, bytes]] = {}


def content_version(paths: Iterable[Path]) -> tuple[tuple[str, bytes], ...]:
    """A version of the files' contents: per file, the digest of its bytes (a missing file:
    empty).  A file is read and hashed again only when its size or modification time changed,
    or when it was modified within ``_RACY_SECONDS`` of its last hashing (as git treats "racily
    clean" entries) — so an unchanged source tree costs one ``stat`` per file, and two edits
    within one timestamp tick are still told apart."""
    out = []
    for path in paths:
        try:
            st = path.stat()
        except OSError:
            out.append((str(path), b""))
            continue
        stamp = (st.st_size, st.st_mtime_ns)
        known = _DIGESTS.get(path)
        if known is None or known[0] != stamp or st.st_mtime_ns / 1e9 > known[1] - _RACY_SECONDS:
            now = time.time()
            digest = hashlib.blake2b(path.read_bytes(), digest_size=16).digest()
            _DIGESTS[path] = known = (stamp, now, digest)
        out.append((str(path), known[2]))
    return tuple(out)
