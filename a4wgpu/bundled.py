"""The scenes shipped with the package, and the one rule that turns a scene argument — a path, a
folder or a bundled scene's bare name — into a scene file, for the command line and the API."""

from __future__ import annotations

from pathlib import Path

from .errors import A4Error, did_you_mean
from .shaders.sources import source_dir


def bundled_scenes() -> list[Path]:
    """The test scenes shipped with the package, by name."""
    return sorted(source_dir("scenes").glob("*.xml"))


def _bare_name(name: str | Path) -> Path | None:
    """``TestScenePhong``, ``TestScenePhong.xml`` or ``scenes/TestScenePhong.xml`` (as the README
    writes it) as a Path; None for anything else (a path elsewhere, another suffix)."""
    path = Path(name)
    if path.parent not in (Path("."), Path("scenes")) or path.suffix not in ("", ".xml"):
        return None
    return path


def bundled_scene(name: str | Path) -> Path | None:
    """The bundled scene a bare name means, or None."""
    path = _bare_name(name)
    if path is None:
        return None
    candidate = source_dir("scenes") / f"{path.stem}.xml"
    return candidate if candidate.is_file() else None


def resolve_scene(name: str | Path) -> Path:
    """A scene argument as a path: the path itself when it exists, else the bundled scene of
    that name.  A bare name close to a bundled one is refused with the suggestion; any other
    missing file is left for the parser to report (it says where it looked)."""
    path = Path(name)
    if path.exists():
        return path
    found = bundled_scene(name)
    if found is not None:
        return found
    bare = _bare_name(name)
    close = did_you_mean(bare.stem, [p.stem for p in bundled_scenes()]) if bare else None
    if close:
        raise A4Error(
            f"scene file not found, and no bundled scene is named {bare.stem!r}; did you mean "
            f"{close}? (`a4wgpu scenes` lists the bundled scenes)",
            file=path,
        )
    return path


def one_scene(name: str | Path, who: str = "this command") -> Path:
    """The one scene file ``name`` stands for: a scene file, a bundled scene's name, or a folder
    that holds exactly one ``*.xml``.  ``who`` names the caller in the error of a folder that
    holds none or several."""
    path = resolve_scene(name)
    if not path.is_dir():
        return path
    scenes = sorted(path.glob("*.xml"))
    if len(scenes) == 1:
        return scenes[0]
    if not scenes:
        raise A4Error("a folder with no scene files (*.xml) in it; name scene files or a "
                      "folder that holds some", file=path)  # fmt: skip
    listed = ", ".join(p.name for p in scenes[:5]) + (", …" if len(scenes) > 5 else "")
    raise A4Error(f"{who} takes one scene; {path} holds {len(scenes)}: {listed}; name one of them")


def scene_paths(names: list[str]) -> list[Path]:
    """The scenes named on the command line (a folder stands for its ``*.xml``), or the
    bundled ones when none are."""
    if not names:
        scenes = bundled_scenes()
        if not scenes:
            raise A4Error("no bundled scenes found; reinstall a4wgpu or name a scene file")
        return scenes
    paths: list[Path] = []
    for name in names:
        path = resolve_scene(name)
        if path.is_dir():
            paths.extend(sorted(path.glob("*.xml")) or [path])  # an empty one fails at load
        else:
            paths.append(path)
    return paths
