"""The uniform blocks of the shader interface (SPEC §3), packed as WGSL/std140 bytes.

The numbers are computed in float64 by ``frame_values`` & co. — the numpy backend uses those —
and packed to float32 here for the GPU backends, which share these buffers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..scene.model import MAX_POINT_LIGHTS, MaterialDecl, Scene, SceneObject
from ..scene.transforms import normal_matrix

FRAME_SIZE = 3 * 64 + 2 * 16 + 2 * MAX_POINT_LIGHTS * 16  # 736 bytes
OBJECT_SIZE = 64 + 48
MATERIAL_SIZE = 80  # 3 vec4, 3 floats, then normalTextureSize (vec2, 8-aligned) at 64


@dataclass(frozen=True, eq=False)
class FrameValues:
    """Per-frame uniforms in float64 (row-major matrices, column vectors)."""

    view: np.ndarray
    proj: np.ndarray
    view_projection: np.ndarray
    camera_position: np.ndarray
    exposure: float
    ambient: np.ndarray
    light_positions: np.ndarray  # (numLights, 3)
    light_intensities: np.ndarray  # (numLights, 3)
    background: np.ndarray


def frame_values(scene: Scene, width: int, height: int) -> FrameValues:
    camera = scene.camera
    view = camera.view_matrix()
    proj = camera.projection_matrix(width, height)
    lights = scene.lights
    return FrameValues(
        view=view,
        proj=proj,
        view_projection=proj @ view,
        camera_position=camera.position,
        exposure=camera.exposure,
        ambient=np.array(scene.ambient, dtype=np.float64),
        light_positions=np.array([light.position for light in lights]).reshape(-1, 3),
        light_intensities=np.array([light.intensity for light in lights]).reshape(-1, 3),
        background=np.array(scene.background, dtype=np.float64),
    )


def object_normal_matrix(obj: SceneObject) -> np.ndarray:
    """mWorldIT; a singular mWorld (a zero scale) gives zeros, so normals have no direction."""
    it = normal_matrix(obj.world)
    return np.zeros((3, 3)) if it is None else it


def pack_frame(values: FrameValues) -> bytes:
    buf = np.zeros(FRAME_SIZE // 4, dtype=np.float32)
    # WGSL/std140 matrices are column-major: the transpose of numpy's row-major layout.
    buf[0:16] = values.view.T.ravel()
    buf[16:32] = values.proj.T.ravel()
    buf[32:48] = values.view_projection.T.ravel()
    buf[48:51] = values.camera_position
    buf[51] = values.exposure
    buf[52:55] = values.ambient
    buf[55:56] = np.array([len(values.light_positions)], dtype=np.int32).view(np.float32)
    lights = np.zeros((2, MAX_POINT_LIGHTS, 4), dtype=np.float32)
    lights[0, : len(values.light_positions), :3] = values.light_positions
    lights[1, : len(values.light_intensities), :3] = values.light_intensities
    buf[56:] = lights.ravel()
    return buf.tobytes()


def pack_object(obj: SceneObject) -> bytes:
    buf = np.zeros(OBJECT_SIZE // 4, dtype=np.float32)
    buf[0:16] = obj.world.T.ravel()
    it = np.zeros((3, 4))
    it[:, :3] = object_normal_matrix(obj).T  # three columns, each padded to 16 bytes
    buf[16:28] = it.ravel()
    return buf.tobytes()


def material_colors(material: MaterialDecl) -> dict[str, np.ndarray]:
    """Constant colours /255 for each input slot (a textured slot's constant is unused)."""
    colors = {}
    for slot, inp in material.inputs().items():
        rgba = inp.color if inp.color is not None else (0, 0, 0, 0)
        colors[slot] = np.array(rgba, dtype=np.float64) / 255.0
    return colors


def pack_material(material: MaterialDecl, normal_size: tuple[int, int] = (0, 0)) -> bytes:
    """The Material block; ``normal_size`` = (width, height) of the normal-slot texture."""
    buf = np.zeros(MATERIAL_SIZE // 4, dtype=np.float32)
    colors = material_colors(material)
    buf[0:4], buf[4:8], buf[8:12] = colors["diffuse"], colors["specular"], colors["normal"]
    buf[12:15] = (material.shininess, material.roughness, material.disp_magnitude)
    buf[16:18] = normal_size
    return buf.tobytes()
