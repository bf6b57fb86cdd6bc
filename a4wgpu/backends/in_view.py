"""Which of a prepared frame's objects are drawn: those inside the view frustum
(``resources/culling.py``), each built the first time it comes into view, and with ``--lod
auto`` each generated mesh re-chosen for a moved camera."""

from __future__ import annotations

import dataclasses
from typing import Any

from ..resources import culling
from ..resources.lod import scene_meshes
from ..scene.model import MeshDecl, SceneObject


class InView:
    """The draws of a ``PreparedFrame`` (which provides ``renderer``, ``scene``, the size,
    ``lod``, ``backend``, the target format, sample count and ``origin``): one slot per
    drawable, in draw order, None while the object was never in view."""

    renderer: Any
    scene: Any
    width: int
    height: int
    lod: str
    backend: str
    target_format: str
    sample_count: int
    origin: Any
    _slots: list[Any]
    _pending: list[tuple[SceneObject, MeshDecl]]

    def build(self, objects: list[SceneObject], meshes: list[MeshDecl], shown: list[bool]) -> None:
        """Build the draws of the ``shown`` objects; the others wait for ``update_lod``."""
        self._pending = list(zip(objects, meshes, strict=True))
        self._slots = [None] * len(objects)
        self._build_shown(shown)

    def _build_shown(self, shown: list[bool]) -> None:
        todo = [i for i, s in enumerate(shown) if s and self._slots[i] is None]
        if todo:
            objs = [self._pending[i][0] for i in todo]
            meshes = [self._pending[i][1] for i in todo]
            built = self.renderer.build_draws(
                self.scene, objs, meshes, self.backend, self.target_format, self.sample_count,
                self.origin,
            )  # fmt: skip
            for i, draw in zip(todo, built, strict=True):
                self._slots[i] = draw
        for slot, s in zip(self._slots, shown, strict=True):
            if slot is not None:
                slot.visible = s

    @property
    def draws(self) -> list[Any]:
        """The draws of the objects in view, in draw order."""
        return [d for d in self._slots if d is not None and d.visible]

    def update_lod(self, camera: Any) -> int:
        """For ``camera`` (a viewer's moved camera): draw the objects now in its view (building
        those never seen before) and, with ``lod="auto"``, re-choose each generated mesh's
        tessellation; the meshes come from the renderer's caches.  Returns how many draws
        changed mesh."""
        scene = dataclasses.replace(self.scene, camera=camera)
        shown = culling.visible(scene, self.width, self.height, self.renderer.resources)
        if self.lod != "auto":
            self._build_shown(shown)
            return 0
        meshes = scene_meshes(scene, self.width, self.height)
        fresh = [i for i, d in enumerate(self._slots) if d is None]
        for i in fresh:  # objects first seen now are built with this camera's meshes
            self._pending[i] = (self._pending[i][0], meshes[i])
        self._build_shown(shown)
        changed = 0
        for i, mesh in enumerate(meshes):
            draw = self._slots[i]
            if i not in fresh and draw is not None and mesh != draw.mesh:
                buffers, index, count = self.renderer.mesh_buffers(mesh, draw.attributes)
                draw.buffers, draw.index_buffer, draw.index_count = buffers, index, count
                draw.mesh = mesh
                changed += 1
        return changed
