"""Live reload's change detection: the viewer polls it between frames (no inotify: the same
code works on every platform and in containers whose file systems send no events)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from ..scene.parser import SHADER_SUFFIXES


class FileWatcher:
    """Change detection by (mtime, size) of files under some folders and some single files."""

    def __init__(self, trees: Iterable[Path], folders: Iterable[Path], files: Iterable[Path]):
        # Every file below, recursively (a folder deleted later has none: its files read as
        # deleted).
        self.trees = list(trees)
        self.folders = list(folders)  # shader files directly inside
        self.files = list(files)
        self.state = self._scan()

    def _paths(self) -> set[Path]:
        paths = set(self.files)
        for tree in self.trees:
            paths.update(p for p in tree.rglob("*") if p.is_file())
        for folder in self.folders:
            if folder.is_dir():
                paths.update(
                    p for p in folder.iterdir() if p.suffix in SHADER_SUFFIXES and p.is_file()
                )
        return paths

    def _scan(self) -> dict[Path, tuple[int, int] | None]:
        state: dict[Path, tuple[int, int] | None] = {}
        for path in self._paths():
            try:
                st = path.stat()
                state[path] = (st.st_mtime_ns, st.st_size)
            except OSError:  # deleted between listing and stat: treat as missing
                state[path] = None
        return state

    def poll(self) -> set[Path]:
        """Paths created, changed or deleted since the last poll."""
        new = self._scan()
        changed = {p for p in new.keys() | self.state.keys() if new.get(p) != self.state.get(p)}
        self.state = new
        return changed
