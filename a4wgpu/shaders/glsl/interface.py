"""The framework interface as GLSL: uniform blocks, the prelude's providers."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

from ...errors import ShaderError
from ..providers import PROVIDERS, TEXTURE_BINDINGS, called_providers
from ..sources import read_source, source_dir

# --- the interface (docs/design.md §3), read from wgsl/chunks/interface.wgsl ---------------------


@dataclass(frozen=True)
class Member:
    name: str
    type: str  # GLSL type
    array: int | None  # array length, or None


@dataclass(frozen=True)
class Block:
    name: str  # GLSL block name
    group: int
    binding: int
    members: tuple[Member, ...]


_WGSL_TYPES = {
    "f32": "float", "i32": "int", "u32": "uint", "vec2<f32>": "vec2", "vec3<f32>": "vec3",
    "vec4<f32>": "vec4", "mat3x3<f32>": "mat3", "mat4x4<f32>": "mat4", "vec4<i32>": "ivec4",
}  # fmt: skip


@cache
def interface_blocks() -> tuple[Block, ...]:
    """The uniform blocks of the WGSL interface chunk, as GLSL std140 blocks (one source of
    truth for both backends' layouts)."""
    path = source_dir("wgsl") / "chunks" / "interface.wgsl"
    text = re.sub(r"//[^\n]*", "", read_source(path))
    structs = {
        m.group(1): m.group(2) for m in re.finditer(r"struct\s+(\w+)\s*\{(.*?)\}", text, re.S)
    }
    blocks = []
    for m in re.finditer(
        r"@group\((\d+)\)\s*@binding\((\d+)\)\s*var<uniform>\s*\w+\s*:\s*(\w+)\s*;", text
    ):
        group, binding, struct = int(m.group(1)), int(m.group(2)), m.group(3)
        members = []
        for field_text in _split_fields(structs[struct]):
            name, _, wtype = field_text.partition(":")
            name, wtype = name.strip(), re.sub(r"\s+", "", wtype)
            arr = re.fullmatch(r"array<(.+),(\d+)>", wtype)
            gtype = _WGSL_TYPES.get(arr.group(1) if arr else wtype)
            if gtype is None:
                raise ShaderError(f"interface field {name}: no GLSL type for {wtype}", file=path)
            members.append(Member(name, gtype, int(arr.group(2)) if arr else None))
        blocks.append(Block(f"A4{struct}", group, binding, tuple(members)))
    if not blocks:
        raise ShaderError("no uniform blocks found", file=path)
    return tuple(blocks)


def _split_fields(body: str) -> list[str]:
    """``a: f32, b: array<vec3<f32>, 16>,`` → the fields (commas inside <...> kept)."""
    fields, depth, cur = [], 0, ""
    for ch in body:
        depth += (ch == "<") - (ch == ">")
        if ch == "," and depth == 0:
            fields.append(cur)
            cur = ""
        else:
            cur += ch
    return [f.strip() for f in [*fields, cur] if f.strip()]


# The course framework's prelude names for the material inputs (its shaders may use them
# directly): a texture ``texX`` or a constant ``colX`` per slot, and ``cubeMap``.
PRELUDE_TEXTURES = {"texDiffuse": "diffuse", "texSpecular": "specular", "texNormal": "normal"}
PRELUDE_CUBE = "cubeMap"
# the framework's constant colours → the material block's members of the same meaning
PRELUDE_COLORS = {"colDiffuse": "diffuseColor", "colSpecular": "specularColor",
                  "colNormal": "normalColor"}  # fmt: skip
# Names the package's own first translator gave the textures; still accepted in glsl_ref/.
LEGACY_TEXTURES = {"tDiffuse": "texDiffuse", "tSpecular": "texSpecular",
                   "tNormal": "texNormal", "tEnvironment": "cubeMap"}  # fmt: skip
_PRELUDE_NAME = re.compile(
    r"\b(tex(?:Diffuse|Specular|Normal)|col(?:Diffuse|Specular|Normal)|cubeMap)\b"
)


def glsl_name(member: str) -> str:
    """The GLSL name of an interface member (the framework's ``colX`` for the colours)."""
    return next((g for g, m in PRELUDE_COLORS.items() if m == member), member)


def interface_uniforms() -> dict[str, tuple[Block, Member]]:
    """GLSL name → (block, member) of every uniform the framework sets."""
    return {glsl_name(m.name): (b, m) for b in interface_blocks() for m in b.members}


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
