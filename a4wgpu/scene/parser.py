"""Scene XML → validated ``Scene`` (docs/design.md §2).  Parsed once; every error names file and
line.

The format is the course framework's: ``<scene>`` holding ``<texture>``, ``<cubemap>``, ``<mesh>``,
``<material>``, ``<object>`` and ``<background>`` elements, each resource being
``<kind><name>NAME</name><data>…</data></kind>``.  XML is read through defusedxml, so DTDs,
entity expansion and external entities are refused.

Here: the builder that reads the elements in order and checks them against each other.
``elements.py`` reads the XML and the values in it, ``declarations.py`` the resources and
materials, ``objects.py`` the objects, the camera and the lights.
"""

from __future__ import annotations

import os
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ..errors import A4Error, A4Warning
from ..resources.loader import register_all
from .declarations import ASSET_PATH_ENV, MissingFile, ResourceReader
from .elements import exists, read_xml, text_of
from .model import (
    CubeMapDecl,
    GeneratorRef,
    MaterialDecl,
    MeshDecl,
    Origin,
    Scene,
    TextureDecl,
)
from .objects import ObjectReader

# Resources every scene may reference without declaring them (docs/design.md §2, plus the sky
# box and the teapot).
BUILTIN_MESHES = {
    "Sphere": "MeshGenSphere",
    "Cube": "MeshGenCube",
    "Plane": "MeshGenPlane",
    "Cylinder": "MeshGenCylinder",
    "SkyBox": "MeshGenSkyBox",
    "Teapot": "MeshGenTeapot",
}
BUILTIN_TEXTURES = {
    "Checker Board": "TexGenCheckerBoard",
    "UV": "TexGenUVGrid",
    "NormalMapped": "TexGenSphereNormalMap",
}
BUILTIN_ORIGIN = Origin("<built-in>")
SHADER_SUFFIXES = (".vert", ".frag", ".wgsl")


def load_scene(
    path: str | Path,
    *,
    asset_path: Sequence[str | Path] = (),
    shader_dir: str | Path | None = None,
) -> Scene:
    """Parse and validate a scene file.

    Relative file paths resolve against the scene's folder, then ``asset_path`` and the
    ``A4WGPU_ASSET_PATH`` environment variable (``os.pathsep``-separated), then the working
    directory.  A material type that is not a built-in shader is looked up as ``NAME.wgsl`` or
    ``NAME.vert``/``NAME.frag`` in ``shader_dir`` (default: the scene's folder).  A built-in
    type is replaced by the same files in an explicitly given ``shader_dir``, as the course
    framework loads every material by type name from its shader folder.
    Raises ``A4Error`` (file, line, what is wrong, how to fix it) on any bad input.
    """
    register_all()
    path = Path(path)
    folders = [("--shader-dir", shader_dir)] if shader_dir is not None else []
    folders += [("--asset-path", p) for p in asset_path]
    for option, folder in folders:
        if not exists(Path(folder), directory=True):
            raise A4Error(f"{option} {folder} is not a folder; give an existing folder (or "
                          "leave the option out)")  # fmt: skip
    root = read_xml(path)
    search = [path.parent.resolve(), *map(Path, asset_path)]
    search += [Path(p) for p in os.environ.get(ASSET_PATH_ENV, "").split(os.pathsep) if p]
    search.append(Path.cwd())
    # One folder once (the scene's folder is often the current one): the message lists each.
    search = list(dict.fromkeys(p.resolve() for p in search))
    builder = _SceneBuilder(path, search, Path(shader_dir or path.parent).resolve())
    # only a folder the user names replaces built-ins: a scene's own folder never silently does
    builder.override_builtins = shader_dir is not None
    scene = builder.build(root)
    for warning in scene.warnings:  # API users see them too, not only in scene.warnings
        warnings.warn(A4Warning(f"{path}: {warning}"), stacklevel=2)
    return scene


class _SceneBuilder(ResourceReader, ObjectReader):
    """One scene file's elements, read in order, then checked against each other."""

    def __init__(self, path: Path, search: list[Path], shader_dir: Path):
        super().__init__(path)
        self.search = search
        self.shader_dir = shader_dir
        self.override_builtins = False
        self.textures: dict[str, TextureDecl] = {}
        self.cubemaps: dict[str, CubeMapDecl] = {}
        self.meshes: dict[str, MeshDecl] = {}
        self.materials: dict[str, MaterialDecl] = {}
        self.raw_objects: list[tuple[ET.Element, dict[str, Any]]] = []
        self.background = (0.0, 0.0, 0.0)
        self.render_origin: tuple[str, ET.Element | None] = ("eye", None)
        self.warnings: list[str] = []
        self.missing_textures: dict[str, MissingFile] = {}

    def build(self, root: ET.Element) -> Scene:
        handlers: dict[str, Callable[[ET.Element], None]] = {
            "texture": self.texture,
            "cubemap": self.cubemap,
            "mesh": self.mesh,
            "material": self.material,
            "object": self.object,
            "background": self.background_color,
            "renderOrigin": self.render_origin_choice,
        }
        for child in root:
            handler = handlers.get(child.tag)
            if handler is None:
                hint = self.suggest_tag(child.tag, handlers)
                raise self.error(
                    f"unknown element <{child.tag}> in <scene>{hint}; expected one of "
                    + ", ".join(f"<{t}>" for t in handlers),
                    child,
                )
            handler(child)
        self.add_builtins()
        for material in self.materials.values():
            self.check_material_refs(material)
        objects, camera, lights, ambient = self.resolve_objects()
        origin, origin_el = self.render_origin
        if origin == "world" and origin_el is not None:
            self.check_world_origin(camera, origin_el)
        self.check_missing_textures(objects)
        return Scene(
            path=self.path,
            textures=self.textures,
            cubemaps=self.cubemaps,
            meshes=self.meshes,
            materials=self.materials,
            objects=tuple(objects),
            camera=camera,
            lights=tuple(lights),
            dropped_lights=tuple(self.dropped_lights),
            ambient=ambient,
            background=self.background,
            render_origin=origin,
            warnings=tuple(self.warnings),
        )

    def add_builtins(self) -> None:
        for name, gen in BUILTIN_MESHES.items():
            decl = MeshDecl(name, BUILTIN_ORIGIN, generator=GeneratorRef(gen))
            self.meshes.setdefault(name, decl)
        for name, gen in BUILTIN_TEXTURES.items():
            self.textures.setdefault(
                name, TextureDecl(name, BUILTIN_ORIGIN, generator=GeneratorRef(gen))
            )
        self.materials.setdefault("Generic", MaterialDecl("Generic", BUILTIN_ORIGIN))

    def render_origin_choice(self, el: ET.Element) -> None:
        """``<renderOrigin>eye|world</renderOrigin>``: what positions reach the shaders
        relative to (``interface.render_origin``)."""
        text = text_of(el)
        if text not in ("eye", "world"):
            raise self.error(
                f"<renderOrigin> must be eye (positions relative to the camera's eye, the "
                f"default) or world (world coordinates, as the course's framework passes "
                f"them), got {text!r}",
                el,
            )
        self.render_origin = (text, el)

    def background_color(self, el: ET.Element) -> None:
        values = self.floats(el, 3)
        if min(values) < 0:
            raise self.error(f"<background> components must be ≥ 0, got {text_of(el)!r}", el)
        self.background = (values[0], values[1], values[2])
