"""What rendering a scene would build, without building any GPU object (``a4wgpu plan``): the
pipelines with what each streams and binds, the objects with their meshes and triangle counts
(declared and with ``--lod``) or why they are left out, the lights kept and dropped, the
textures decoded and the stand-ins used."""

from __future__ import annotations

from dataclasses import dataclass, field

from .backends.frame import FrameDescription, bindings, describe_frame, vertex_layout
from .resources.loader import ResourceCache
from .resources.registry import MESHES
from .scene.model import MeshDecl, Scene
from .shaders.interface import FRAME, MATERIAL, OBJECT
from .shaders.providers import TEXTURE_BINDINGS
from .shaders.variants import Variant


@dataclass
class MaterialPlan:
    name: str
    variant: Variant
    objects: list[str] = field(default_factory=list)

    def bindings(self) -> list[str]:
        """The material group's bindings, e.g. ``@group(2) @binding(2) texture_2d diffuse``."""
        names = {"uniform": f"uniform {MATERIAL.struct}", "sampler": "sampler (linear, clamp)"}
        rows = []
        for b in bindings(self.variant):
            if b.group == 2:
                what = names.get(b.kind) or f"texture_{b.kind} {b.slot}"
                rows.append(f"@group(2) @binding({b.binding}) {what}")
        return rows


@dataclass(frozen=True)
class ObjectPlan:
    """One drawable: its mesh as declared and as drawn, or that it is left out."""

    name: str
    material: str
    mesh: MeshDecl  # as declared
    drawn: MeshDecl  # with --lod
    triangles: int  # declared
    drawn_triangles: int
    culled: str | None  # why it is left out (the frame description's reason); None: drawn


def streams(variant: Variant) -> list[str]:
    """The vertex attributes a pipeline streams, with their formats and locations."""
    return [f"{a.name} ({a.format} @location({a.location}))" for a in vertex_layout(variant)]


def varyings(variant: Variant) -> list[str] | None:
    """The varyings a built-in WGSL shader passes (None: the shader's own, not known here)."""
    if variant.backend != "wgsl" or variant.shader_file is not None:
        return None
    out = ["worldPos"]
    if "NO_NORMAL" not in variant.flags:
        out.append("worldNormal")
    if "NO_UV" not in variant.flags:
        out.append("uv")
    if "TANGENTS" in variant.flags:
        out.append("worldTangent")
    return out


def _generator_text(decl: MeshDecl) -> str:
    gen = decl.generator
    if gen is None:
        return str(decl.file.name if decl.file else decl.name)
    from .resources import meshes  # noqa: F401  (registers the generators)

    params = MESHES.lookup(gen.type).defaults() | gen.kwargs()
    if "divLongitude" in params:
        return f"{gen.type} {params['divLongitude']}×{params.get('divLatitude', '')}".rstrip("×")
    return gen.type


@dataclass
class Plan:
    scene: Scene
    backend: str
    materials: list[MaterialPlan]
    objects: list[ObjectPlan] = field(default_factory=list)
    size: tuple[int, int] = (800, 600)
    lod: str = "declared"
    frame: FrameDescription | None = None  # what the plan reads

    @property
    def pipelines(self) -> dict[Variant, list[str]]:
        """Distinct variants → the materials that share each pipeline."""
        out: dict[Variant, list[str]] = {}
        for m in self.materials:
            out.setdefault(m.variant, []).append(m.name)
        return out

    def variants_for(self, backend: str) -> list[Variant]:
        """The distinct variants the drawn materials would have on ``backend`` (the GLSL twin of
        a WGSL plan streams what the GLSL shaders declare, so it is derived, not copied)."""
        if backend == self.backend or self.frame is None:
            return list(self.pipelines)
        f = self.frame
        twin = describe_frame(
            self.scene, f.width, f.height, backend=backend, lod=f.lod, resources=f.resources
        )
        return list(dict.fromkeys(d.variant for d in twin.drawn))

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

    def stand_ins(self) -> tuple[list[str], list[str]]:
        """(used, unused): stand-in generators of files not found, as ``name: file → type``;
        used are those of a texture decoded, the cube map sampled or a drawable's mesh."""
        scene = self.scene
        used_names = set(self.textures()) | {self.cubemap()}
        used_meshes = {o.mesh.name for o in self.objects}
        used, unused = [], []
        for decls, names in (
            (scene.textures, used_names),
            (scene.cubemaps, used_names),
            (scene.meshes, used_meshes),
        ):
            for d in decls.values():
                if d.stand_in_for is None or d.generator is None:
                    continue
                row = f"{d.name}: {d.stand_in_for} → {d.generator.type}"
                (used if d.name in names else unused).append(row)
        return used, unused

    def describe(self) -> str:
        scene = self.scene
        w, h = self.size
        lines = [f"scene {scene.path} (backend {self.backend}, {w}x{h}, --lod {self.lod})"]
        lines.append(f"pipelines ({len(self.pipelines)}):")
        for variant, materials in self.pipelines.items():
            lines.append(f"  {variant.key}")
            lines.append(f"      materials: {', '.join(materials)}")
            lines.append(f"      streams: {', '.join(streams(variant))}")
            passed = varyings(variant)
            if passed is not None:
                lines.append(f"      varyings: {', '.join(passed)}")
            groups = [f"@group(0) {FRAME.struct}", f"@group(1) {OBJECT.struct}"]
            material = next(m for m in self.materials if m.variant == variant)
            groups += material.bindings()
            lines.append(f"      binds: {'; '.join(groups)}")
        drawn = [o for o in self.objects if not o.culled]
        culled = [o for o in self.objects if o.culled]
        total = sum(o.triangles for o in drawn)
        total_drawn = sum(o.drawn_triangles for o in drawn)
        lines.append(
            f"objects ({len(drawn)} drawn, {len(culled)} outside the view frustum): "
            f"{total:,} triangles declared, {total_drawn:,} drawn with --lod {self.lod}"
        )
        for o in self.objects:
            if o.culled:
                lines.append(f"  {o.name}: not drawn ({o.culled})")
                continue
            row = f"  {o.name}: mesh {o.mesh.name} ({_generator_text(o.mesh)}), {o.triangles:,}"
            row += " triangles"
            if o.drawn is not o.mesh:
                row += f", drawn as {_generator_text(o.drawn)}: {o.drawn_triangles:,}"
            lines.append(f"{row}; material {o.material}")
        kept = ", ".join(light.name for light in scene.lights) or "none"
        lines.append(f"lights: {len(scene.lights)} reach the shaders ({kept})")
        if scene.dropped_lights:
            dropped = []
            for light in scene.dropped_lights:
                zero = max(abs(c) for c in light.intensity) == 0
                dropped.append(f"{light.name} ({'zero intensity' if zero else 'beyond 16'})")
            lines.append(f"lights dropped: {', '.join(dropped)}")
        decoded = self.textures()
        lines.append(f"textures decoded: {', '.join(decoded) or 'none'}")
        unused = [n for n in scene.textures if n not in decoded and scene.textures[n].origin.line]
        if unused:
            lines.append(f"textures declared but unused (never decoded): {', '.join(unused)}")
        lines.append(f"cube map: {self.cubemap() or 'none (no environment binding, no sky pass)'}")
        used_stand_ins, unused_stand_ins = self.stand_ins()
        if used_stand_ins:
            lines.append("stand-ins (file not found, its generator used):")
            lines += [f"  {row}" for row in used_stand_ins]
        if unused_stand_ins:
            lines.append("stand-ins declared but not used (file not found, nothing generated):")
            lines += [f"  {row}" for row in unused_stand_ins]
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
        return "\n".join(lines)


def make_plan(
    scene: Scene,
    backend: str = "wgsl",
    size: tuple[int, int] = (800, 600),
    lod: str = "declared",
    resources: ResourceCache | None = None,
) -> Plan:
    """The plan of ``scene`` for a ``size`` frame, read from its frame description: one entry
    per material used by a drawn object, one per drawable (meshes are built, on the CPU, to
    count their triangles)."""
    resources = resources or ResourceCache()
    frame = describe_frame(scene, *size, backend=backend, lod=lod, resources=resources)
    materials: dict[str, MaterialPlan] = {}
    objects = []
    for d in frame.draws:
        visible = d.culled is None
        if visible:
            materials.setdefault(d.material.name, MaterialPlan(d.material.name, d.variant))
            materials[d.material.name].objects.append(d.name)
        triangles = resources.mesh(d.declared).triangle_count
        drawn_triangles = resources.mesh(d.mesh).triangle_count if visible else 0
        objects.append(
            ObjectPlan(d.name, d.material.name, d.declared, d.mesh, triangles, drawn_triangles,
                       d.culled)
        )  # fmt: skip
    return Plan(scene, backend, list(materials.values()), objects, size, lod, frame)
