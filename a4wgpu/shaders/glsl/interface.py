"""The framework interface as GLSL: uniform blocks, the prelude's providers."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

from ..providers import PROVIDERS, TEXTURE_BINDINGS, called_providers

# --- the interface (docs/design.md §3), described once in a4wgpu/shaders/interface.py ----------


@dataclass(frozen=True)
class Member:
    name: str  # GLSL name (the framework's, e.g. colDiffuse)
    type: str  # GLSL type
    array: int | None  # array length, or None


@dataclass(frozen=True)
class Block:
    name: str  # GLSL block name
    group: int
    binding: int
    members: tuple[Member, ...]


@cache
def interface_blocks() -> tuple[Block, ...]:
    """The uniform blocks of the interface description (``interface.UNIFORM_BLOCKS``) as GLSL
    std140 blocks: the layout the WGSL backend's structs and the packed buffers also follow."""
    from ..interface import UNIFORM_BLOCKS

    return tuple(
        Block(
            b.glsl_name,
            b.group,
            b.binding,
            tuple(Member(f.glsl_name, f.type, f.count) for f in b.fields),
        )
        for b in UNIFORM_BLOCKS
    )


# The course framework's prelude names for the material inputs (its shaders may use them
# directly): a texture ``texX`` or a constant ``colX`` per slot, and ``cubeMap``.
PRELUDE_TEXTURES = {"texDiffuse": "diffuse", "texSpecular": "specular", "texNormal": "normal"}
PRELUDE_CUBE = "cubeMap"
# Names the package's own first translator gave the textures; still accepted in glsl_ref/.
LEGACY_TEXTURES = {"tDiffuse": "texDiffuse", "tSpecular": "texSpecular",
                   "tNormal": "texNormal", "tEnvironment": "cubeMap"}  # fmt: skip
_PRELUDE_NAME = re.compile(
    r"\b(tex(?:Diffuse|Specular|Normal)|col(?:Diffuse|Specular|Normal)|cubeMap)\b"
)


def interface_uniforms() -> dict[str, tuple[Block, Member]]:
    """GLSL name → (block, member) of every uniform the framework sets."""
    return {m.name: (b, m) for b in interface_blocks() for m in b.members}


def used_slots(text: str) -> list[str]:
    """Material slots a (comment-free) stage text uses: through a provider call or a prelude
    name (``texNormal``, ``colSpecular``, ``cubeMap``) read directly."""
    used = set(called_providers(text))
    for name in _PRELUDE_NAME.findall(text):
        used.add("environment" if name == PRELUDE_CUBE else name[3:].lower())
    return [slot for slot in TEXTURE_BINDINGS if slot in used]


def type_text(type_: str, array: int | None) -> str:
    return f"{type_}[{array}]" if array is not None else type_


# --- providers, written as the course framework wrote them ---------------------------------------


def provider_source(stage_providers: Sequence[tuple[str, str]]) -> str:
    """GLSL 1.20 text of the prelude for the slots a stage uses, ``(slot, texture|constant|cube)``,
    written with the course framework's names (``texX``/``colX``, ``cubeMap``)."""
    lines = []
    for slot, kind in stage_providers:
        fn = next(name for name, s in PROVIDERS.items() if s == slot)
        cap = slot.capitalize()
        if kind == "constant":
            lines += [
                f"uniform vec4 col{cap};",
                f"vec4 {fn}(vec2 uv) {{",
                f"    return col{cap};",
                "}",
            ]
        elif kind == "cube":
            lines += [
                f"uniform samplerCube {PRELUDE_CUBE};",
                "// The raw world-space direction, Vulkan cube convention (+X -X +Y -Y +Z -Z).",
                f"vec4 {fn}(vec3 dir) {{",
                f"    return textureCube({PRELUDE_CUBE}, dir);",
                "}",
            ]
        else:
            lines += [
                f"uniform sampler2D tex{cap};",
                f"vec4 {fn}(vec2 uv) {{",
                f"    return texture2D(tex{cap}, uv);",
                "}",
            ]
    return "\n".join(lines) + ("\n" if lines else "")


def fiber_source(text: str) -> str:
    """The prelude's FiberColor / FiberDirection inputs where a stage uses them: the framework
    had them for its hair materials; a4wgpu's materials have no such input, so their colour is
    a uniform nothing sets (it reads zero, with a warning)."""
    lines = []
    for name in ("FiberColor", "FiberDirection"):
        if re.search(rf"\b(get{name}Color|col{name})\b", text):
            lines.append(f"uniform vec4 col{name}; vec4 get{name}Color(vec2 uv) {{ return "
                         f"col{name}; }}")  # fmt: skip
    return "\n".join(lines) + ("\n" if lines else "")


def framework_prelude(textures: Sequence[str]) -> str:
    """The course framework's prelude, one line, for a material whose ``textures`` slots are
    textures (the others constants): what glslangValidator is given before a student's file."""
    parts = ["uniform samplerCube cubeMap; vec4 getEnvironmentColor(vec3 v) { return "
             "textureCube(cubeMap, v); }"]  # fmt: skip
    for name in ("Diffuse", "Normal", "Specular", "FiberColor", "FiberDirection"):
        if name.lower() in textures:
            parts.append(f"uniform sampler2D tex{name}; vec4 get{name}Color(vec2 uv) {{ return "
                         f"texture2D(tex{name}, uv); }}")  # fmt: skip
        else:
            parts.append(f"uniform vec4 col{name}; vec4 get{name}Color(vec2 uv) {{ return "
                         f"col{name}; }}")  # fmt: skip
    return " ".join(parts)
