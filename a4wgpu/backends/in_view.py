"""Which of a prepared frame's objects are drawn: those its frame description does not cull
(``frame.py``), each built the first time it comes into view, and for a moved camera the
description's ``for_camera`` (culling and, with ``--lod auto``, each generated mesh
re-chosen)."""

from __future__ import annotations

from typing import Any

from .frame import FrameDescription


class InView:
    """The draws of a ``PreparedFrame`` (which provides ``renderer``, ``scene`` and
    ``description``): one slot per drawable, in draw order, None while the object was never in
    view."""

    renderer: Any
    scene: Any
    description: FrameDescription
    _slots: list[Any]

    def build(self) -> None:
        """Build the draws the description does not cull; the others wait for ``update_lod``."""
        self._slots = [None] * len(self.description.draws)
        self._follow(self.description)

    def _follow(self, description: FrameDescription) -> int:
        """Build the draws now in view never built, give built ones whose mesh changed their
        new buffers, mark which are drawn; returns how many built draws changed mesh."""
        changed = 0
        for i, draw in enumerate(description.draws):
            slot = self._slots[i]
            if slot is None and draw.culled is None:
                slot = self._slots[i] = self.renderer.gpu_draw(self.scene, draw)
            elif slot is not None and draw.mesh != slot.mesh:
                buffers, index, count = self.renderer.mesh_buffers(draw.mesh, slot.attributes)
                slot.buffers, slot.index_buffer, slot.index_count = buffers, index, count
                slot.mesh = draw.mesh
                changed += 1
            if slot is not None:
                slot.visible = draw.culled is None
        self.description = description
        return changed

    @property
    def draws(self) -> list[Any]:
        """The draws of the objects in view, in draw order."""
        return [d for d in self._slots if d is not None and d.visible]

    def update_lod(self, camera: Any) -> int:
        """For ``camera`` (a viewer's moved camera): draw the objects now in its view (building
        those never seen before) and, with ``lod="auto"``, re-choose each generated mesh's
        tessellation; the meshes come from the renderer's caches.  Returns how many draws
        changed mesh."""
        return self._follow(self.description.for_camera(camera))
