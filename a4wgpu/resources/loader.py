"""Builds the meshes, textures and cube maps a scene declares — lazily, once, cached.

A resource is built only when a drawn material or object asks for it (a declared but unused
texture is never decoded).  The cache key is the declaration's content — a file's path, size
and modification time, or a generator's type and parameters — so two scenes sharing a
resource share one copy, and an edited file is reloaded.  The caches evict: a file has one slot
(its path), so its new version replaces the old one, and the slots are a bounded LRU, so a long
live-reload session or many generator parameters do not grow memory without bound.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import A4Error
from ..scene.model import CubeMapDecl, GeneratorRef, MeshDecl, TextureDecl
from .mesh import Mesh
from .registry import CUBEMAPS, MESHES, TEXTURES, Registry


@contextmanager
def located(decl: TextureDecl | CubeMapDecl | MeshDecl) -> Iterator[None]:
    """Give an A4Error raised inside the resource's file (or its declaration's line)."""
    try:
        yield
    except A4Error as exc:
        if exc.file is not None:
            raise
        file = getattr(decl, "file", None) or getattr(decl, "directory", None)
        where = {"file": file} if file else {"file": decl.origin.file, "line": decl.origin.line}
        raise A4Error(exc.detail, **where) from None


def _file_key(path: Path) -> tuple[str, int, int]:
    stat = path.stat()
    return (str(path), stat.st_size, stat.st_mtime_ns)


def decl_key(decl: TextureDecl | CubeMapDecl | MeshDecl) -> tuple[Any, ...]:
    """Content key of a declaration (independent of its name)."""
    path = getattr(decl, "file", None) or getattr(decl, "directory", None)
    kind = type(decl).__name__
    if path is not None:
        return (kind, "file", *_file_key(path))
    assert decl.generator is not None
    return (kind, "gen", decl.generator.type, decl.generator.params)


def decl_slot(decl: TextureDecl | CubeMapDecl | MeshDecl) -> tuple[tuple[Any, ...], Any]:
    """(slot, version) of a declaration: a file's slot is its path and its version its size and
    modification time; a generator's slot is its type and parameters (one version)."""
    key = decl_key(decl)
    if key[1] == "file":
        return key[:3], key[3:]
    return key, None


class SlotCache:
    """Values by slot, one version each, the least recently used dropped beyond ``maxsize``.

    ``get(slot, version, build)`` returns the cached value when the slot holds that version,
    else builds it and replaces whatever the slot held (an edited file's old decode goes)."""

    def __init__(self, maxsize: int) -> None:
        self.maxsize = maxsize
        self._items: OrderedDict[Hashable, tuple[Any, Any]] = OrderedDict()

    def get(self, slot: Hashable, version: Any, build: Callable[[], Any]) -> Any:
        found = self._items.get(slot)
        if found is not None and found[0] == version:
            self._items.move_to_end(slot)
            return found[1]
        value = build()
        self._items[slot] = (version, value)
        self._items.move_to_end(slot)
        while len(self._items) > self.maxsize:
            self._items.popitem(last=False)
        return value

    def __len__(self) -> int:
        return len(self._items)

    def pop(self, slot: Hashable) -> None:
        """Forget ``slot`` (the next ``get`` builds it again)."""
        self._items.pop(slot, None)

    def clear(self) -> None:
        self._items.clear()


#: Decoded resources kept per cache (the least recently used beyond go; a scene needs a few).
RESOURCE_SLOTS = 64


class ResourceCache:
    """Process-wide cache of decoded resources; ``log`` records every decode/generation."""

    def __init__(self, maxsize: int = RESOURCE_SLOTS) -> None:
        self._items = SlotCache(maxsize)
        self.log: list[str] = []

    def _get(self, decl: Any, extra: tuple[Any, ...], label: str, build: Callable[[], Any]) -> Any:
        slot, version = decl_slot(decl)

        def logged() -> Any:
            value = build()
            self.log.append(label)
            return value

        return self._items.get((*slot, *extra), version, logged)

    def __len__(self) -> int:
        return len(self._items)

    def mesh(self, decl: MeshDecl, *, tangents: bool = False) -> Mesh:
        """The mesh of ``decl``; with per-vertex tangents when ``tangents``."""
        base = self._get(decl, (), f"mesh {decl.name}", lambda: _build_mesh(decl))
        if not tangents:
            return base
        from .tangents import with_tangents

        return self._get(
            decl, ("tangents",), f"mesh {decl.name} tangents", lambda: with_tangents(base)
        )

    def texture(self, decl: TextureDecl) -> np.ndarray:
        """(H, W, 4) uint8, row 0 = v 0."""
        return self._get(decl, (), f"texture {decl.name}", lambda: _build_texture(decl))

    def cubemap(self, decl: CubeMapDecl) -> np.ndarray:
        """(6, S, S, 4) uint8, layers +X −X +Y −Y +Z −Z."""
        return self._get(decl, (), f"cubemap {decl.name}", lambda: _build_cubemap(decl))


def _generate(registry: Registry, ref: GeneratorRef) -> Any:
    return registry.build(ref.type, ref.kwargs())


def _build_mesh(decl: MeshDecl) -> Mesh:
    if decl.file is not None:
        from .obj import load_obj

        return load_obj(decl.file)
    from . import meshes  # noqa: F401  (registers the mesh generators)

    assert decl.generator is not None
    return _generate(MESHES, decl.generator)


def _build_texture(decl: TextureDecl) -> np.ndarray:
    from .images import load_image

    if decl.file is not None:
        return load_image(decl.file)
    assert decl.generator is not None
    return _generate(TEXTURES, decl.generator)


def _build_cubemap(decl: CubeMapDecl) -> np.ndarray:
    from . import cubemaps

    if decl.directory is not None:
        return cubemaps.load_cubemap_dir(decl.directory)
    assert decl.generator is not None
    return _generate(CUBEMAPS, decl.generator)


def register_all() -> None:
    """Import every generator module so the registries are complete (for parsing scenes)."""
    import importlib

    for name in ("cubemaps", "meshes", "textures"):
        importlib.import_module(f"{__package__}.{name}")
