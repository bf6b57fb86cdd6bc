"""Camera rays through pixel centres, in float64 world space.

Pixel (column i, row j) of a W×H image, row 0 at the top, has its centre at normalised device
coordinates x = 2(i + ½)/W − 1, y = 1 − 2(j + ½)/H (WebGPU: +y is up in NDC, down in the
framebuffer).  The image plane is the camera's ``image_size`` widened to the viewport aspect
(``transforms.widen_to_aspect``) and sits at the near plane, so a perspective ray runs from
the eye through (x·w/2, y·h/2, −near) in camera space; an orthographic ray starts at
(x·w/2, y·h/2, 0) and runs along −Z.  Camera space maps to the world by the camera's world
matrix, so a scaled or sheared camera needs no special case.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...scene import transforms
from ...scene.model import Camera


@dataclass(frozen=True)
class Rays:
    """One ray per pixel, row-major: point ``origin + t·direction`` (world space)."""

    origin: np.ndarray  # (P, 3)
    direction: np.ndarray  # (P, 3), not normalised
    view: np.ndarray  # (4, 4) world → camera, to measure depth as −z in camera space


def pixel_rays(camera: Camera, width: int, height: int) -> Rays:
    """The rays through the centres of every pixel of a ``width``×``height`` image."""
    w, h = transforms.widen_to_aspect(*camera.image_size, width / height)
    x = 2.0 * (np.arange(width) + 0.5) / width - 1.0
    y = 1.0 - 2.0 * (np.arange(height) + 0.5) / height
    gx, gy = np.meshgrid(x * (w / 2.0), y * (h / 2.0), indexing="xy")
    count = width * height
    plane = np.stack([gx.ravel(), gy.ravel()], axis=1)
    if camera.orthographic:
        origin_cam = np.column_stack([plane, np.zeros(count)])
        direction_cam = np.broadcast_to([0.0, 0.0, -1.0], (count, 3))
    else:
        origin_cam = np.zeros((count, 3))
        direction_cam = np.column_stack([plane, np.full(count, -camera.near)])
    world = np.asarray(camera.world, dtype=np.float64)
    origin = origin_cam @ world[:3, :3].T + world[:3, 3]
    direction = direction_cam @ world[:3, :3].T
    return Rays(origin, direction, np.linalg.inv(world))


def camera_depth(rays: Rays, points: np.ndarray) -> np.ndarray:
    """Distance in front of the camera (−z in camera space) of world ``points`` (P, 3)."""
    return -(points @ rays.view[2, :3] + rays.view[2, 3])
