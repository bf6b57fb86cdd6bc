"""Names and tables of the two dialects: built-ins, renamed words, texture calls."""

from __future__ import annotations

import re

from ..attributes import ATTRIBUTES
from ..providers import TEXTURE_BINDINGS

STAGES = ("vertex", "fragment")
PREFIX = "a4_"  # names the translator invents or renames start with this
FRAG_OUT = PREFIX + "FragColor"
SAMPLER = "sLinear"
# The framework's texture uniforms, one per material slot, by their prelude names.
TEXTURE_UNIFORMS = {
    ("cubeMap" if slot == "environment" else f"tex{slot.capitalize()}"): (
        slot, "samplerCube" if slot == "environment" else "sampler2D"
    )
    for slot in TEXTURE_BINDINGS
}  # fmt: skip

# Built-in variables that exist in Vulkan GLSL 450 with the same meaning, per stage.
ALLOWED_BUILTINS = {
    "vertex": {"gl_Position", "gl_PointSize"},
    "fragment": {"gl_FragCoord", "gl_FrontFacing", "gl_PointCoord", "gl_FragDepth"},
}
# Legal identifiers in GLSL 1.20 that are keywords or types in Vulkan GLSL 450: renamed.
_RENAMED_WORDS = (
    "sample buffer shared texture smooth layout patch subroutine common partition active "
    "resource precise coherent restrict readonly writeonly noperspective uint uvec2 uvec3 "
    "uvec4 sampler samplerShadow texture1D texture3D textureCube texture2DArray "
    "subpassInput atomic_uint image1D image2D image3D imageCube lowp mediump highp precision"
)
RENAMED = frozenset(_RENAMED_WORDS.split())
# Texture functions on the framework's textures: name → (sampler type, kind, arguments).
# texelFetch and textureSize are GLSL 1.30, accepted as an extension of the dialect because the
# displaced-normal variant reads exact texels, as its WGSL twin does with textureLoad.
TEXTURE_CALLS = {
    "texture2D": ("sampler2D", "sample", 2),
    "texture2DLod": ("sampler2D", "lod", 3),
    "textureCube": ("samplerCube", "sample", 2),
    "textureCubeLod": ("samplerCube", "lod", 3),
    "texelFetch": ("sampler2D", "fetch", 3),
    "textureSize": ("sampler2D", "size", 2),
}
UNSUPPORTED_CALLS = {
    "texture1D", "texture1DLod", "texture1DProj", "texture2DProj", "texture2DProjLod",
    "texture3D", "texture3DLod", "texture3DProj", "shadow1D", "shadow2D", "shadow1DProj",
    "shadow2DProj", "shadow1DLod", "shadow2DLod", "ftransform",
}  # fmt: skip
QUALIFIERS = frozenset(
    ("const", "uniform", "attribute", "varying", "centroid", "invariant", "in", "out", "inout")
)
PRECISIONS = frozenset(("highp", "mediump", "lowp"))

# Vertex inputs by the framework's semantics (``// Sem (NAME 0)``); COLOR, BLENDINDICES and
# BLENDWEIGHT exist in the framework, but its meshes supply nothing for them.
BITANGENT = "vBitangent"  # derived in the shader: w · cross(normal, tangent), see tangents.py
SEMANTICS = {
    "POSITION": "vPosition", "NORMAL": "vNormal", "TEXCOORD": "vUV", "TANGENT": "vTangent",
    "BINORMAL": BITANGENT, "COLOR": None, "BLENDINDICES": None, "BLENDWEIGHT": None,
}  # fmt: skip
SEMANTIC_OF = {v: k for k, v in SEMANTICS.items() if v is not None}
# the framework's regex for the binding comment, applied to the declaration's line
SEM_COMMENT = re.compile(r"(\w+)\s*;\s*//\s*sem\s*\(\s*(\w+)\s*(\d+)\s*\)\s*$", re.I)
# names bound without a comment: the framework's own shaders' names and every attribute of the
# table (``shaders/attributes.py``), located where the variant streams it
FALLBACK_ATTRIBUTES = frozenset((*SEMANTIC_OF, *ATTRIBUTES))
VARYING_TYPES = frozenset(
    [
        "float",
        "vec2",
        "vec3",
        "vec4",
        "mat2",
        "mat3",
        "mat4",
        "mat2x2",
        "mat2x3",
        "mat2x4",
        "mat3x2",
        "mat3x3",
        "mat3x4",
        "mat4x2",
        "mat4x3",
        "mat4x4",
    ]
)

# GLSL 1.20's reserved words (§3.6) that a 450 compiler would take as real keywords or types;
# the translator refuses them as glslangValidator does for #version 120.
RESERVED_120 = frozenset(
    "asm class union enum typedef template this packed goto switch case default inline noinline "  # noqa: SIM905
    "volatile public static extern external interface long short double half fixed unsigned "
    "input output hvec2 hvec3 hvec4 dvec2 dvec3 dvec4 fvec2 fvec3 fvec4 sampler2DRect "
    "sampler3DRect sampler2DRectShadow sizeof cast namespace using dmat2 dmat3 dmat4".split()
)
# precision qualifiers came with GLSL ES and desktop 1.30: plain identifiers in 1.20
NOT_IN_120 = frozenset(("highp", "mediump", "lowp", "precision"))
#: (message, fix) for a word of NOT_IN_120: the translator's, also where glslang only says
#: "syntax error" of it
PRECISION_ERROR = (
    "'{word}' is not part of GLSL 1.20 (precision qualifiers came with GLSL ES and 1.30)",
    "remove it: desktop GLSL 1.20 computes in full float",
)
#: (message, fix) for an operator of BIT_OPERATORS
BIT_OPERATOR_ERROR = (
    "'{word}' is not part of GLSL 1.20 (integer bit operators and % came in 1.30)",
    "use mod() on floats, or arithmetic (* 2, / 2) for shifts",
)
# integer bit operators and % arrived in GLSL 1.30
BIT_OPERATORS = frozenset("% %= & &= | |= ^ ^= ~ << <<= >> >>=".split())  # noqa: SIM905
