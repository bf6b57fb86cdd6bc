"""Live reload: the scene file and every file it reads, loaded again when one of them changes.

The watched files are the shader sources (``wgsl/``, ``glsl_ref/``, the user shader folder),
the scene XML and the image, OBJ and cube-map files it names — the resource caches key on
mtime, so a reload re-decodes an edited image.  Polled by the viewer between frames
(``watcher.FileWatcher``).
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

from ..errors import A4Warning
from ..scene.model import Scene
from ..scene.parser import load_scene
from ..shaders.sources import source_dir
from .watcher import FileWatcher


class LiveScene:
    """A scene file, loaded once at start (errors propagate: no window opens), then reloaded by
    :meth:`load` after :meth:`changed` saw an edit; :meth:`accept` makes a reload current."""

    def __init__(
        self,
        path: str | Path,
        *,
        asset_path: Sequence[str | Path] = (),
        shader_dir: str | Path | None = None,
        err: TextIO,
    ):
        self.path = Path(path)
        self.asset_path = list(asset_path)
        self.shader_dir = Path(shader_dir) if shader_dir is not None else None
        self.err = err
        self.scene = self.load()
        self.watcher = FileWatcher(*self._watch_lists(self.scene))

    def load(self) -> Scene:
        """The scene read again from its files; its warnings printed (each reload shows them)."""
        with warnings.catch_warnings():  # printed below, again after every reload
            warnings.simplefilter("ignore", A4Warning)
            scene = load_scene(self.path, asset_path=self.asset_path, shader_dir=self.shader_dir)
        for warning in scene.warnings:
            print(f"a4wgpu: warning: {self.path}: {warning}", file=self.err)
        return scene

    def accept(self, scene: Scene) -> None:
        """Make a reloaded scene current and watch its files (it may name new ones)."""
        self.scene = scene
        self.watcher = FileWatcher(*self._watch_lists(scene))

    def changed(self) -> set[Path]:
        """Watched paths created, changed or deleted since the last call."""
        return self.watcher.poll()

    def _watch_lists(self, scene: Scene) -> tuple[list[Path], list[Path], list[Path]]:
        trees = [source_dir("wgsl"), source_dir("glsl_ref")]  # both ship in the wheel
        # Resolved paths: the parser resolves user shader files, so one file has one name.
        folders = [(self.shader_dir or self.path.parent).resolve()]
        files = [self.path.resolve()]
        files += [m.shader_file for m in scene.materials.values() if m.shader_file]
        resource_files = {
            d.file.resolve()
            for d in (*scene.textures.values(), *scene.meshes.values())
            if d.file is not None
        }
        cubes = [c.directory.resolve() for c in scene.cubemaps.values() if c.directory]
        return trees + cubes, folders, files + sorted(resource_files)
