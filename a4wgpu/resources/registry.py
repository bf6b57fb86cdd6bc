"""Registries of the generator types a scene may name (meshes, textures, cube maps).

Only types registered here are ever instantiated: a scene's ``type="..."`` is looked up by its
short name (``MeshGenSphere``) or a fully qualified course name (``cs4620.mesh.gen.MeshGenSphere``),
never imported as an arbitrary class.  Each generator declares its parameters with type, default
and valid range, so a scene is validated at load, before any work is done.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ..errors import A4Error, did_you_mean

# Prefixes under which the course framework (and this package) spell fully qualified type names.
QUALIFIED_PREFIXES = ("cs4620.", "a4wgpu.")


@dataclass(frozen=True)
class Param:
    """One generator parameter: XML element name, Python type, default, inclusive range."""

    name: str
    kind: type  # int, float, bool or str
    default: Any
    min: float | None = None
    max: float | None = None
    doc: str = ""

    def parse(self, text: str) -> Any:
        """Convert the XML text of this parameter, raising ``ValueError`` with a reason."""
        text = text.strip()
        if self.kind is bool:
            low = text.lower()
            if low in ("true", "1", "yes"):
                return True
            if low in ("false", "0", "no"):
                return False
            raise ValueError(f"expected true or false, got {text!r}")
        if self.kind is str:
            return text
        try:
            value = self.kind(float(text)) if self.kind is int else float(text)
            if self.kind is int and float(text) != int(float(text)):
                raise ValueError
        except (ValueError, OverflowError):  # OverflowError: int(float("1e400"))
            kind = "an integer" if self.kind is int else "a number"
            raise ValueError(f"expected {kind}, got {text!r}") from None
        if isinstance(value, float) and not math.isfinite(value):
            raise ValueError(f"expected a finite number, got {text!r}")
        if self.min is not None and value < self.min:
            raise ValueError(f"must be at least {self.min:g}, got {text}")
        if self.max is not None and value > self.max:
            raise ValueError(f"must be at most {self.max:g}, got {text}")
        return value


@dataclass(frozen=True)
class Generator:
    """A registered generator: ``fn(**params)`` returns the resource (see each registry)."""

    name: str
    params: tuple[Param, ...]
    fn: Callable[..., Any]
    doc: str = ""

    def defaults(self) -> dict[str, Any]:
        return {p.name: p.default for p in self.params}

    def param(self, name: str) -> Param | None:
        for p in self.params:
            if p.name == name:
                return p
        return None

    def __call__(self, **params: Any) -> Any:
        merged = self.defaults()
        merged.update(params)
        return self.fn(**merged)


class Registry:
    """Name → Generator for one resource kind ("mesh", "texture", "cube map")."""

    def __init__(self, kind: str):
        self.kind = kind
        self._items: dict[str, Generator] = {}

    def register(
        self, name: str, *params: Param
    ) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
        """Decorator: ``@MESHES.register("MeshGenSphere", Param(...), ...)``."""

        def deco(fn: Callable[..., Any]) -> Callable[..., Any]:
            doc = (fn.__doc__ or "").strip().split("\n")[0]
            self._items[name] = Generator(name, tuple(params), fn, doc)
            return fn

        return deco

    def names(self) -> list[str]:
        return sorted(self._items)

    def get(self, type_name: str) -> Generator | None:
        """Look up a short or fully qualified name; None when unknown."""
        return self._items.get(short_type_name(type_name))

    def lookup(
        self, type_name: str, *, file: str | None = None, line: int | None = None
    ) -> Generator:
        gen = self.get(type_name)
        if gen is None:
            close = did_you_mean(short_type_name(type_name), self.names())
            raise A4Error(
                f"unknown {self.kind} generator type {type_name!r}"
                f"{f' (did you mean {close!r}?)' if close else ''}; known types: "
                f"{', '.join(self.names())} (short names, or prefixed with cs4620.…)",
                file=file,
                line=line,
            )
        return gen

    def build(self, type_name: str, params: Mapping[str, Any] | None = None) -> Any:
        return self.lookup(type_name)(**dict(params or {}))


def short_type_name(type_name: str) -> str:
    """``cs4620.mesh.gen.MeshGenSphere`` → ``MeshGenSphere``; short names pass through."""
    name = type_name.strip()
    if name.startswith(QUALIFIED_PREFIXES):
        return name.rsplit(".", 1)[-1]
    return name


MESHES = Registry("mesh")
TEXTURES = Registry("texture")
CUBEMAPS = Registry("cube map")
