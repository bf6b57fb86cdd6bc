"""Assembles the WGSL text of a variant: the shader file, its chunks and its providers."""

from __future__ import annotations

from pathlib import Path

from .interface import wgsl_light_count
from .preprocess import Origin, preprocess, preprocess_mapped
from .providers import SAMPLER_BINDING, TEXTURE_BINDINGS
from .sources import source_dir
from .variants import Variant


def wgsl_shader_path(shader: str, shader_file: Path | None = None) -> Path:
    """The WGSL file of a built-in shader, or the user's ``NAME.wgsl``."""
    if shader_file is not None:
        return shader_file
    return source_dir("wgsl") / f"{shader}.wgsl"


def scan_wgsl(shader: str, shader_file: Path | None, flags: frozenset[str]) -> str:
    """The shader text before providers are generated (used to see which ones it calls)."""
    return _preprocess(wgsl_shader_path(shader, shader_file), flags, providers="")


def wgsl_providers(variant: Variant) -> str:
    """The provider functions (and their bindings) a variant needs: ``#include`` lines of the
    templates in wgsl/providers/ with their parameters, pasted by the preprocessor."""
    lines = []
    if variant.texture_slots:
        lines.append(f"#include <providers/sampler> BINDING={SAMPLER_BINDING}")
    for slot, kind in variant.providers:
        getter = f"get{slot.capitalize()}Color"
        if kind == "texture":
            texture = f"t{slot.capitalize()}"
            args = f"BINDING={TEXTURE_BINDINGS[slot]} TEXTURE={texture} GETTER={getter}"
        elif kind == "constant":
            args = f"GETTER={getter} COLOR={slot}Color"
        else:  # the cube map: one slot, its names written in the template
            args = f"BINDING={TEXTURE_BINDINGS[slot]}"
        template = {"texture": "texture", "constant": "constant", "cube": "environment"}[kind]
        lines.append(f"#include <providers/{template}> {args}")
    return "\n".join(lines) + "\n" if lines else ""


def assemble_wgsl(variant: Variant) -> str:
    """The complete WGSL module (vertex entry ``vs_main``, fragment entry ``fs_main``)."""
    return assemble_wgsl_mapped(variant)[0]


def assemble_wgsl_mapped(variant: Variant) -> tuple[str, list[Origin]]:
    """The module and, per line, the (file, line) it came from (for error messages)."""
    path = wgsl_shader_path(variant.shader, variant.shader_file)
    generated = {
        "providers": wgsl_providers(variant),
        "light_count": wgsl_light_count(variant.lights),
    }
    return preprocess_mapped(path, source_dir("wgsl") / "chunks", variant.flags, generated)


def _preprocess(path: Path, flags: frozenset[str], providers: str) -> str:
    return preprocess(path, source_dir("wgsl") / "chunks", flags, {"providers": providers})
