"""Frustum culling: whole objects the camera cannot see are not drawn (every backend).

An object is left out when its bounding sphere lies entirely outside one of the six planes of
the view frustum (WebGPU clip space: −w ≤ x, y ≤ w, 0 ≤ z ≤ w).  Such an object cannot cover a
sample: every sample position (pixel centre, MSAA sample or supersampling jitter) lies inside
the image rectangle, and the rasteriser clips to the near and far planes, so the picture is
the same with and without it, bit for bit.

The sphere holds the object as drawn: generated meshes have their analytic bound about the
origin (the unit sphere, the cylinder and plane of half-size 1, the cube, the sky box); a file
mesh (OBJ) and the teapot the sphere about their vertices' bounding box.  DispMapped moves each
vertex along its unit object-space normal by ``height·dispMagnitude`` with the height the mean of
the normal slot's RGB in [0, 1], so its sphere grows by ``|dispMagnitude|`` times the largest
height: the constant's, or 1 for a texture (not decoded to find out).
"""

from __future__ import annotations

import math

import numpy as np

from ..scene.model import MaterialDecl, MeshDecl, Scene, SceneObject
from .loader import ResourceCache

#: Object-space bounding radius (about the origin) of the generators whose extent is fixed.
GENERATOR_RADII = {
    "MeshGenSphere": 1.0,
    "MeshGenCylinder": math.sqrt(2.0),  # radius 1, y in [−1, 1]
    "MeshGenPlane": math.sqrt(2.0),  # [−1, 1]² in the xz plane
    "MeshGenCube": math.sqrt(3.0),
    "MeshGenSkyBox": 100.0 * math.sqrt(3.0),
}


def mesh_bound(decl: MeshDecl, resources: ResourceCache) -> tuple[np.ndarray, float]:
    """(centre, radius) of a sphere about ``decl``'s mesh in object space; a mesh without a
    fixed extent is built (through ``resources``, so once) to measure its vertices."""
    gen = decl.generator
    if decl.file is None and gen is not None and gen.type in GENERATOR_RADII:
        return np.zeros(3), GENERATOR_RADII[gen.type]
    positions = np.asarray(resources.mesh(decl).positions, dtype=np.float64)
    if len(positions) == 0:
        return np.zeros(3), 0.0
    centre = 0.5 * (positions.min(axis=0) + positions.max(axis=0))
    return centre, float(np.linalg.norm(positions - centre, axis=1).max())


def displacement_reach(material: MaterialDecl) -> float:
    """How far (object units) the material's vertex stage may move a vertex off its mesh."""
    if material.shader != "DispMapped" or material.shader_file is not None:
        return 0.0
    height = 1.0
    if not material.normal.is_texture and material.normal.color is not None:
        height = sum(material.normal.color[:3]) / (3 * 255.0)
    return abs(material.disp_magnitude) * height


def world_sphere(obj: SceneObject, centre: np.ndarray, radius: float) -> tuple[np.ndarray, float]:
    """The object-space sphere (``centre``, ``radius``) carried into world space by ``obj``'s
    world matrix (the radius times the matrix's largest stretch)."""
    world = obj.world
    stretch = float(np.linalg.norm(world[:3, :3], 2))
    return world[:3, :3] @ centre + world[:3, 3], stretch * radius


def frustum_planes(view_projection: np.ndarray) -> np.ndarray:
    """The six planes (6, 4) of the clip volume in world space, ``n·x + d ≥ 0`` inside, with
    unit ``n`` (Gribb–Hartmann, for WebGPU's depth range [0, 1])."""
    m = np.asarray(view_projection, dtype=np.float64)
    planes = np.array([m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[2], m[3] - m[2]])
    norms = np.linalg.norm(planes[:, :3], axis=1)
    return planes / np.where(norms > 0, norms, 1.0)[:, None]


def sphere_outside(planes: np.ndarray, centre: np.ndarray, radius: float) -> bool:
    """Whether the sphere lies entirely outside one of ``planes``."""
    distances = planes[:, :3] @ centre + planes[:, 3]
    return bool((distances < -radius).any())


def object_sphere(
    scene: Scene, obj: SceneObject, decl: MeshDecl, resources: ResourceCache
) -> tuple[np.ndarray, float]:
    """World-space bounding sphere of ``obj`` drawn with ``decl`` and its material."""
    centre, radius = mesh_bound(decl, resources)
    return world_sphere(obj, centre, radius + displacement_reach(scene.material_of(obj)))


def visible(
    scene: Scene,
    width: int,
    height: int,
    resources: ResourceCache,
    camera: object | None = None,
) -> list[bool]:
    """For each drawable of ``scene`` (draw order), whether it may cover a sample of a
    ``width``×``height`` image seen from ``camera`` (default: the scene's)."""
    cam = camera or scene.camera
    planes = frustum_planes(cam.projection_matrix(width, height) @ cam.view_matrix())  # type: ignore[attr-defined]
    out = []
    for obj in scene.drawables():
        assert obj.mesh is not None
        centre, radius = object_sphere(scene, obj, scene.meshes[obj.mesh], resources)
        out.append(not sphere_outside(planes, centre, radius))
    return out
