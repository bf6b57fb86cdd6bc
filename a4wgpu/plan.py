"""What rendering a scene would build, without building it (``a4wgpu plan``)."""

from __future__ import annotations

from dataclasses import dataclass, field

from .backends import shader_backend
from .scene.model import Scene
from .shaders.providers import MATERIAL_UNIFORM_BINDING, SAMPLER_BINDING, TEXTURE_BINDINGS
from .shaders.variants import Variant, derive_variant


@dataclass
class MaterialPlan:
    name: str
    variant: Variant
    objects: list[str] = field(default_factory=list)

    def bindings(self) -> list[str]:
        """The material group's bindings, e.g. ``2: texture_2d diffuse ← EarthTexture``."""
        rows = [f"@group(2) @binding({MATERIAL_UNIFORM_BINDING}) uniform Material"]
        if self.variant.texture_slots:
            rows.append(f"@group(2) @binding({SAMPLER_BINDING}) sampler (linear, clamp)")
        return rows


@dataclass
class Plan:
    scene: Scene
    backend: str
    materials: list[MaterialPlan]

    @property
    def pipelines(self) -> dict[Variant, list[str]]:
        """Distinct variants → the materials that share each pipeline."""
        out: dict[Variant, list[str]] = {}
        for m in self.materials:
            out.setdefault(m.variant, []).append(m.name)
        return out

    def textures(self) -> list[str]:
        """Names of the 2D textures that will be decoded (used by a drawn material)."""
        names = []
        for m in self.materials:
            for slot, kind in m.variant.providers:
                tex = self.scene.materials[m.name].inputs().get(slot)
                if kind == "texture" and tex is not None and tex.texture not in names:
                    names.append(tex.texture)
        return names

    def cubemap(self) -> str | None:
        uses = any(kind == "cube" for m in self.materials for _, kind in m.variant.providers)
        env = self.scene.environment
        return env.name if uses and env is not None else None

    def describe(self) -> str:
        scene = self.scene
        lines = [f"scene {scene.path} (backend {self.backend})"]
        lines.append(f"pipelines ({len(self.pipelines)}):")
        for variant, materials in self.pipelines.items():
            lines.append(f"  {variant.key}")
            lines.append(f"      materials: {', '.join(materials)}")
        decoded = self.textures()
        lines.append(f"textures decoded: {', '.join(decoded) or 'none'}")
        unused = [n for n in scene.textures if n not in decoded and scene.textures[n].origin.line]
        if unused:
            lines.append(f"textures declared but unused (never decoded): {', '.join(unused)}")
        lines.append(f"cube map: {self.cubemap() or 'none (no environment binding, no sky pass)'}")
        stand_ins = [
            f"{d.name}: {d.stand_in_for} → {d.generator.type}"
            for decls in (scene.textures, scene.cubemaps, scene.meshes)
            for d in decls.values()
            if d.stand_in_for is not None and d.generator is not None
        ]
        if stand_ins:
            lines.append("stand-ins (file not found, its generator used):")
            lines += [f"  {row}" for row in stand_ins]
        lines.append("materials:")
        for m in self.materials:
            decl = scene.materials[m.name]
            lines.append(f"  {m.name} ({decl.shader}) — objects: {', '.join(m.objects)}")
            for slot, kind in m.variant.providers:
                inp = decl.inputs().get(slot)
                if kind == "constant" and inp is not None:
                    source = f"constant {inp.color}"
                elif kind == "texture" and inp is not None:
                    source = f"texture {inp.texture} @binding({TEXTURE_BINDINGS[slot]})"
                else:
                    source = f"cube map {self.cubemap()} @binding({TEXTURE_BINDINGS[slot]})"
                lines.append(f"      get{slot.capitalize()}Color: {source}")
            for row in m.bindings():
                lines.append(f"      {row}")
        return "\n".join(lines)


def make_plan(scene: Scene, backend: str = "wgsl") -> Plan:
    """The plan of ``scene``: one entry per material used by a drawn object."""
    scan = shader_backend(backend).scan_source
    materials: dict[str, MaterialPlan] = {}
    for obj in scene.drawables():
        material = scene.material_of(obj)
        if material.name not in materials:
            materials[material.name] = MaterialPlan(
                material.name, derive_variant(scene, material, backend, scan)
            )
        materials[material.name].objects.append(obj.name)
    return Plan(scene, backend, list(materials.values()))
