"""a4wgpu: the CS 4620 shader assignment's scenes rendered through WebGPU (wgpu-py, lavapipe).

>>> import a4wgpu
>>> scene = a4wgpu.load_scene("scenes/TestScenePhong.xml")
>>> image = a4wgpu.render(scene, size=(400, 300))          # (300, 400, 4) uint8
"""

from __future__ import annotations

from .api import render
from .errors import A4Error
from .scene.model import Scene
from .scene.parser import load_scene

__all__ = ["A4Error", "Scene", "load_scene", "render"]
__version__ = "0.1.0"
