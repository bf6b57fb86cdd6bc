"""The providers of docs/design.md §3: ``getDiffuseColor`` & co., generated per material.

Each provider is emitted only when the shader calls it, as a texture lookup when the material's
input is a texture and as a constant (a uniform holding colour/255) otherwise.  Binding slots of
the material group (group 2) are fixed, so WGSL and GLSL agree and a slot exists only when used.
"""

from __future__ import annotations

import re

# Provider function → material slot.
PROVIDERS = {
    "getDiffuseColor": "diffuse",
    "getSpecularColor": "specular",
    "getNormalColor": "normal",
    "getEnvironmentColor": "environment",
}

#: The slots whose provider each built-in shader calls, declared: the float64 reference takes its
#: providers from here, not from the product's text (tests/test_providers.py checks that the
#: WGSL and the GLSL shaders call exactly these).
BUILTIN_PROVIDERS = {
    "Ambient": ("diffuse",),
    "Phong": ("diffuse", "specular"),
    "CookTorrance": ("diffuse", "specular"),
    "ReflectionMap": ("environment",),
    "Environment": ("environment",),
    "NormalMapped": ("diffuse", "specular", "normal"),
    "DispMapped": ("diffuse", "specular", "normal"),
}

# group 2 binding numbers
MATERIAL_UNIFORM_BINDING = 0
SAMPLER_BINDING = 1
TEXTURE_BINDINGS = {"diffuse": 2, "specular": 3, "normal": 4, "environment": 5}

_CALL = re.compile(r"\b(" + "|".join(PROVIDERS) + r")\s*\(")
_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)


def strip_comments(source: str) -> str:
    """Source without // and /* */ comments (newlines kept, so line numbers stay)."""
    return _COMMENTS.sub(lambda m: "\n" * m.group(0).count("\n"), source)


def called_providers(source: str) -> list[str]:
    """The slots whose provider the (comment-free) shader source calls, in a fixed order."""
    called = {PROVIDERS[name] for name in _CALL.findall(strip_comments(source))}
    return [slot for slot in TEXTURE_BINDINGS if slot in called]
