"""Variant keys: what a material needs built, derived from the material, its mesh and target.

As in Bevy and pygfx, values go in uniforms and only *presence* goes in the key — which
providers the shader calls and whether each is a texture or a constant, flags such as
tangent-space normal mapping, the vertex layout, the target format and sample count — so
variants stay few and pipelines are cached by the key.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ..errors import A4Error
from ..scene.model import MaterialDecl, Scene
from .attributes import streamed
from .providers import BUILTIN_PROVIDERS, called_providers, strip_comments

#: What a variant without flags streams.
BASE_ATTRIBUTES = streamed(())
_TANGENT = re.compile(r"\bvTangent\b")
_MATERIAL = re.compile(r"\bmaterial\.")
#: Built-in WGSL shaders that never read the normal (attribute or varying): flag NO_NORMAL.
NORMAL_FREE = frozenset({"Ambient", "Environment"})
#: Built-in WGSL shaders that read the uv only through providers: with no 2D texture among
#: them, they stream no uv and pass none (flag NO_UV).
UV_THROUGH_PROVIDERS = frozenset(
    {"Ambient", "Environment", "ReflectionMap", "Phong", "CookTorrance"}
)
#: A call of the light count (its definition, ``fn num_lights()``, is not one).
_LIGHT_LOOP = re.compile(r"(?<!fn )\bnum_lights\s*\(")


@dataclass(frozen=True)
class Variant:
    """Everything that selects a distinct pipeline; hashable, used as the cache key."""

    shader: str
    backend: str
    providers: tuple[tuple[str, str], ...]  # (slot, "texture" | "constant" | "cube"), called only
    flags: frozenset[str] = frozenset()
    target_format: str = "rgba8unorm"
    sample_count: int = 1
    shader_file: Path | None = None  # a user shader; None for the built-in ones
    lights: int | None = None  # the light count, where the shader loops over the lights
    material_uniform: bool = True  # binds the Material block (read by the shader or a provider)

    @property
    def attributes(self) -> tuple[str, ...]:
        """Vertex attributes streamed, in shader-location order (``attributes.ATTRIBUTES``)."""
        return streamed(self.flags)

    @property
    def bindings(self) -> tuple[str, ...]:
        """What the material group (group 2) binds: ``uniform`` (the Material block, where a
        constant provider or the shader reads it), ``sampler``, then each textured slot."""
        out = ("uniform",) if self.material_uniform else ()
        if self.texture_slots:
            out += ("sampler",)
        return out + self.texture_slots

    @property
    def texture_slots(self) -> tuple[str, ...]:
        """Slots bound to a texture (2D or cube), in binding order."""
        return tuple(slot for slot, kind in self.providers if kind != "constant")

    @property
    def key(self) -> str:
        """A readable form of the key, as printed by ``a4wgpu plan``."""
        providers = " ".join(f"{slot}={kind}" for slot, kind in self.providers) or "no-providers"
        flags = "".join(f" +{f}" for f in sorted(self.flags))
        user = f" ({self.shader_file})" if self.shader_file else ""
        lights = "" if self.lights is None else f" lights={self.lights}"
        return (
            f"{self.shader}/{self.backend}{user} [{providers}]{flags}{lights} "
            f"attrs={','.join(self.attributes)} {self.target_format}x{self.sample_count}"
        )


def material_flags(material: MaterialDecl) -> frozenset[str]:
    """Feature flags a material turns on, independent of the backend."""
    flags = set()
    if material.shader == "NormalMapped" and material.normal_space == "tangent":
        flags.add("TANGENTS")
    if (
        material.shader == "DispMapped"
        and material.displaced_normals
        and material.normal.is_texture
    ):
        # A constant height has no gradient: the recomputed normal would be the mesh normal,
        # so only a height texture turns the flag on (and the shader may then use tNormal).
        flags.add("DISPLACED_NORMALS")
    return frozenset(flags)


def provider_kinds(
    scene: Scene, material: MaterialDecl, slots: list[str] | tuple[str, ...]
) -> list[tuple[str, str]]:
    """(slot, kind) of each called provider: ``cube`` for the environment (refused where the
    scene declares no cube map), else ``texture`` or ``constant`` as the material's input."""
    providers = []
    for slot in slots:
        if slot == "environment":
            if scene.environment is None:
                raise A4Error(
                    f"material {material.name!r} uses shader {material.shader}, which samples the "
                    "environment (getEnvironmentColor), but the scene declares no <cubemap>; "
                    "add one or use another shader",
                    file=material.origin.file,
                    line=material.origin.line,
                )
            providers.append((slot, "cube"))
        else:
            inp = material.inputs()[slot]
            providers.append((slot, "texture" if inp.is_texture else "constant"))
    return providers


def declared_variant(
    scene: Scene,
    material: MaterialDecl,
    backend: str = "numpy",
    *,
    target_format: str = "rgba8unorm",
    sample_count: int = 1,
) -> Variant:
    """The variant of a built-in shader from declared data alone (``BUILTIN_PROVIDERS``, the
    material's flags), no shader text read: what the float64 reference draws."""
    if material.shader_file is not None:
        raise A4Error(
            f"material {material.name!r} uses the user shader {material.shader_file}; the "
            "numpy backend only has float64 versions of the seven built-in shaders — "
            "render this scene with --backend wgsl or glsl",
            file=material.origin.file,
            line=material.origin.line,
        )
    slots = BUILTIN_PROVIDERS[material.shader]
    return Variant(
        shader=material.shader,
        backend=backend,
        providers=tuple(provider_kinds(scene, material, slots)),
        flags=material_flags(material),
        target_format=target_format,
        sample_count=sample_count,
    )


def derive_variant(
    scene: Scene,
    material: MaterialDecl,
    backend: str,
    scan_source: Callable[[str, Path | None, frozenset[str]], str],
    *,
    target_format: str = "rgba8unorm",
    sample_count: int = 1,
) -> Variant:
    """The variant of ``material``: ``scan_source(shader, shader_file, flags)`` gives the
    backend's shader text, whose provider calls decide which providers exist."""
    flags = material_flags(material)
    source = scan_source(material.shader, material.shader_file, flags)
    if _TANGENT.search(strip_comments(source)):
        # A (user) shader that reads the tangent attribute gets it; a comment naming it does not.
        flags = flags | {"TANGENTS"}
    body = strip_comments(source)
    providers = provider_kinds(scene, material, called_providers(source))
    kinds = {kind for _, kind in providers}
    material_uniform = True
    if backend == "wgsl" and material.shader_file is None:
        # The built-in WGSL shaders: stream, pass and bind only what their stages read (the GLSL
        # path keeps what its shaders declare; a user's WGSL reads what it likes).
        if material.shader in NORMAL_FREE:
            flags = flags | {"NO_NORMAL"}
        if material.shader in UV_THROUGH_PROVIDERS and "texture" not in kinds:
            flags = flags | {"NO_UV"}
        material_uniform = "constant" in kinds or bool(_MATERIAL.search(body))
    return Variant(
        shader=material.shader,
        backend=backend,
        providers=tuple(providers),
        flags=flags,
        target_format=target_format,
        sample_count=sample_count,
        shader_file=material.shader_file,
        # A shader that loops over the lights gets their count as a constant; one that does not
        # (Ambient, Environment, ReflectionMap) shares its pipeline across counts.
        lights=len(scene.lights) if _LIGHT_LOOP.search(body) else None,
        material_uniform=material_uniform,
    )
