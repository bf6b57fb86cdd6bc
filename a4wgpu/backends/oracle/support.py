"""Which scenes the oracle can render, and a clear refusal for the others."""

from __future__ import annotations

import numpy as np

from ...errors import A4Error
from ...scene.model import Scene, SceneObject
from .shapes import SHAPES

#: The shaders the oracle evaluates (NormalMapped with object-space maps only).
SHADERS = ("Ambient", "Phong", "CookTorrance", "ReflectionMap", "Environment", "NormalMapped")


def shape_of(scene: Scene, obj: SceneObject) -> str:
    """The generator type of ``obj``'s mesh (one of ``shapes.SHAPES``), or an ``A4Error`` that
    names the object and says why the oracle cannot draw it."""
    assert obj.mesh is not None
    decl = scene.meshes[obj.mesh]
    material = scene.material_of(obj)
    where = {"file": obj.origin.file, "line": obj.origin.line}

    def refuse(why: str) -> A4Error:
        return A4Error(
            f"object {obj.name!r}: {why}; the oracle backend ray-casts only generated spheres, "
            f"planes, cubes and sky boxes ({', '.join(SHAPES)}) shaded by "
            f"{', '.join(SHADERS)} (object-space normal maps), so this scene cannot be checked "
            "against it — compare it with --backends wgsl,glsl,numpy instead",
            **where,
        )

    if decl.generator is None or decl.file is not None:
        raise refuse(f"its mesh {obj.mesh!r} is the file {decl.file}, not an analytic shape")
    if decl.generator.type not in SHAPES:
        raise refuse(f"its mesh {obj.mesh!r} is a {decl.generator.type}, which has no analytic "
                     "form here")  # fmt: skip
    if material.shader_file is not None:
        raise refuse(f"its material {material.name!r} runs the user shader "
                     f"{material.shader_file}")  # fmt: skip
    if material.shader not in SHADERS:
        raise refuse(f"its material {material.name!r} is {material.shader}, whose displaced "
                     "surface is defined by its tessellation")  # fmt: skip
    if material.shader == "NormalMapped" and material.normal_space != "object":
        raise refuse(f"its material {material.name!r} reads a tangent-space normal map, whose "
                     "tangent frame comes from the mesh")  # fmt: skip
    upper = np.asarray(obj.world, dtype=np.float64)[:3, :3]
    det = np.linalg.det(upper)
    if not np.isfinite(det) or abs(det) <= 1e-300:
        raise refuse("its world matrix is singular (a zero scale), so it has no object space "
                     "to intersect in")  # fmt: skip
    return decl.generator.type


def check_supported(scene: Scene) -> None:
    """Raise the ``A4Error`` of the first drawable the oracle cannot render."""
    for obj in scene.drawables():
        shape_of(scene, obj)
