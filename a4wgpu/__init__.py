"""a4wgpu: the CS 4620 shader assignment's scenes rendered through WebGPU (wgpu-py, lavapipe).

>>> import a4wgpu
>>> scene = a4wgpu.load_scene("TestScenePhong")           # a bundled scene, or a file's path
>>> image = a4wgpu.render(scene, size=(400, 300))          # (300, 400, 4) uint8
>>> shiny = scene.with_material("EarthMaterial", shininess=200)  # validated as the XML is
"""

from __future__ import annotations

from .api import load_scene, render
from .errors import A4Error
from .scene.model import Scene

__all__ = ["A4Error", "Scene", "load_scene", "render"]
__version__ = "0.1.0"
