"""Backends: ``wgsl`` (the product), ``glsl`` (the translated reference), ``numpy`` (the
float64 reference of the same pipeline) and ``oracle`` (an independent float64 ray-caster of
the analytic shapes, for the scenes it supports)."""

from __future__ import annotations

from typing import Any, Protocol

from ..errors import A4Error

BACKENDS = ("wgsl", "glsl", "numpy", "oracle")
CPU_BACKENDS = ("numpy", "oracle")
GPU_BACKENDS = ("wgsl", "glsl")


class ShaderBackend(Protocol):
    """What the GPU renderer needs from a shader language."""

    name: str

    def scan_source(self, shader: str, shader_file: Any, flags: frozenset[str]) -> str:
        """Shader text before providers are added (its provider calls decide the variant)."""

    def source_text(self, variant: Any) -> str:
        """The final text handed to naga (printed by ``a4wgpu plan``)."""

    def create_modules(self, device: Any, variant: Any) -> tuple[Any, str, Any, str]:
        """(vertex module, entry point, fragment module, entry point)."""


def shader_backend(name: str) -> ShaderBackend:
    """The shader backend called ``name`` (``wgsl`` or ``glsl``)."""
    if name == "wgsl":
        from .wgsl import WGSL

        return WGSL
    if name == "glsl":
        from .glsl import GLSL

        return GLSL
    raise A4Error(f"unknown backend {name!r}; choose one of {', '.join(BACKENDS)}")
