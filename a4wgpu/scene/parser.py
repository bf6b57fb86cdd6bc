"""Scene XML → validated ``Scene`` (docs/design.md §2).  Parsed once; every error names file and
line.

The format is the course framework's: ``<scene>`` holding ``<texture>``, ``<cubemap>``, ``<mesh>``,
``<material>``, ``<object>`` and ``<background>`` elements, each resource being
``<kind><name>NAME</name><data>…</data></kind>``.  XML is read through defusedxml, so DTDs,
entity expansion and external entities are refused.
"""

from __future__ import annotations

import math
import os
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import defusedxml
import defusedxml.ElementTree as DET

from .. import limits
from ..errors import A4Error, A4Warning
from ..resources.loader import register_all
from ..resources.registry import CUBEMAPS, MESHES, TEXTURES, Registry, short_type_name
from . import transforms
from .model import (
    MAX_POINT_LIGHTS,
    SHADERS,
    Camera,
    CubeMapDecl,
    GeneratorRef,
    Input,
    Light,
    MaterialDecl,
    MeshDecl,
    Origin,
    Scene,
    SceneObject,
    TextureDecl,
)

ASSET_PATH_ENV = "A4WGPU_ASSET_PATH"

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

OBJECT_TYPES = ("SceneObject", "SceneCamera", "SceneLight")
# Numbers reach the shaders as float32; beyond this they would be ±Inf (docs/stability.md).
FLOAT32_MAX = 3.4028234663852886e38
# Exposure × total light intensity: with r² ≥ 1e-12 and the Cook-Torrance factor ≤ 1.2e11, 16
# lights stay below float32's 3.4e38 with a margin of 28 (docs/stability.md).
MAX_EXPOSED_INTENSITY = 1e14
MESH_OPTION_WRAPPERS = ("genOptions", "generator")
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
    root = _read_xml(path)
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


# --- XML reading -------------------------------------------------------------------------------


class _Element(ET.Element):
    """An element that can carry its ``sourceline`` (the C Element type takes no attributes)."""


class _LineTreeBuilder(ET.TreeBuilder):
    """Records each element's start line as ``element.sourceline``."""

    def __init__(self) -> None:
        super().__init__(element_factory=_Element)
        self.expat: Any = None

    def start(self, tag: str, attrs: dict[str, str]) -> ET.Element:
        element = super().start(tag, attrs)
        element.sourceline = self.expat.CurrentLineNumber
        return element


# What the commonest expat messages mean, for someone who has not met them before.
_XML_HINTS = {
    "no element found": ": the file ends before its elements are closed — is it cut short?",
    "not well-formed (invalid token)": ": a stray '<' or '&' (write &lt; and &amp;), or not a "
    "text file",
}


def _read_xml(path: Path) -> ET.Element:
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise A4Error("scene file not found; check the path", file=path) from None
    except OSError as exc:
        raise A4Error(
            f"cannot read the scene file ({exc.strerror}); check that it is a file you may read",
            file=path,
        ) from None
    if not data.strip():
        raise A4Error("the scene file is empty; it must hold a <scene> element", file=path)
    builder = _LineTreeBuilder()
    parser = DET.DefusedXMLParser(target=builder, forbid_dtd=True)
    builder.expat = parser.parser
    try:
        parser.feed(data)
        root = parser.close()
    except LookupError as exc:  # <?xml … encoding="…"?> that Python does not know
        raise A4Error(
            f"the XML declaration names an encoding Python does not know ({exc}); save the "
            'file as UTF-8 with <?xml version="1.0" encoding="UTF-8"?>',
            file=path,
            line=1,
        ) from None
    except ET.ParseError as exc:
        line = exc.position[0] if exc.position else None
        msg = str(exc).split(":")[0]
        msg += _XML_HINTS.get(msg, "")
        where = {"file": path, "line": line}
        raise A4Error(f"malformed XML ({msg}); fix the markup there", **where) from None
    except defusedxml.DTDForbidden:
        raise A4Error(
            "refused: the file has a DTD (<!DOCTYPE …>); scene files must not declare entities "
            "or DTDs — remove the <!DOCTYPE> block",
            file=path,
            line=parser.parser.CurrentLineNumber,
        ) from None
    except (defusedxml.EntitiesForbidden, defusedxml.ExternalReferenceForbidden):
        raise A4Error(
            "refused: the file declares or references XML entities; remove them",
            file=path,
            line=parser.parser.CurrentLineNumber,
        ) from None
    if root.tag != "scene":
        raise A4Error(
            f"the root element is <{root.tag}>, expected <scene>", file=path, line=_line(root)
        )
    return root


def _exists(path: Path, *, directory: bool = False) -> bool:
    """``is_dir``/``is_file`` answering False, not OSError, for a name the OS refuses (too long)."""
    try:
        return path.is_dir() if directory else path.is_file()
    except (OSError, ValueError):
        return False


def _line(el: ET.Element) -> int | None:
    return getattr(el, "sourceline", None)


def _text(el: ET.Element) -> str:
    return (el.text or "").strip()


# --- building the scene ------------------------------------------------------------------------


class _MissingFile(A4Error):
    """A <file> that is not there (kept until it is known whether anything draws with it)."""


class _SceneBuilder:
    def __init__(self, path: Path, search: list[Path], shader_dir: Path):
        self.path = path
        self.file = str(path)
        self.search = search
        self.shader_dir = shader_dir
        self.override_builtins = False
        self.textures: dict[str, TextureDecl] = {}
        self.cubemaps: dict[str, CubeMapDecl] = {}
        self.meshes: dict[str, MeshDecl] = {}
        self.materials: dict[str, MaterialDecl] = {}
        self.raw_objects: list[tuple[ET.Element, dict[str, Any]]] = []
        self.background = (0.0, 0.0, 0.0)
        self.warnings: list[str] = []
        self.missing_textures: dict[str, _MissingFile] = {}

    def error(self, message: str, el: ET.Element | None = None) -> A4Error:
        return A4Error(message, file=self.file, line=_line(el) if el is not None else None)

    def origin(self, el: ET.Element) -> Origin:
        return Origin(self.file, _line(el))

    # -- top level

    def build(self, root: ET.Element) -> Scene:
        handlers: dict[str, Callable[[ET.Element], None]] = {
            "texture": self.texture,
            "cubemap": self.cubemap,
            "mesh": self.mesh,
            "material": self.material,
            "object": self.object,
            "background": self.background_color,
        }
        for child in root:
            handler = handlers.get(child.tag)
            if handler is None:
                raise self.error(
                    f"unknown element <{child.tag}> in <scene>; expected one of "
                    + ", ".join(f"<{t}>" for t in handlers),
                    child,
                )
            handler(child)
        self.add_builtins()
        for material in self.materials.values():
            self.check_material_refs(material)
        objects, camera, lights, ambient = self.resolve_objects()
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
            ambient=ambient,
            background=self.background,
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

    def resource(self, el: ET.Element, registry: dict[str, Any]) -> tuple[str, ET.Element]:
        """The (name, <data>) of a ``<kind><name/><data/></kind>`` element, name unique."""
        allowed = {"name", "data"}
        for child in el:
            if child.tag not in allowed:
                raise self.error(
                    f"unknown element <{child.tag}> in <{el.tag}>; expected <name> and <data>",
                    child,
                )
        name_el = el.find("name")
        if name_el is None or not _text(name_el):
            raise self.error(f"<{el.tag}> has no <name>; add <name>SomeName</name>", el)
        name = _text(name_el)
        if name in registry:
            raise self.error(
                f"duplicate {el.tag} name {name!r} (first declared at line "
                f"{registry[name].origin.line}); give each {el.tag} its own name",
                name_el,
            )
        data = el.find("data")
        if data is None:
            raise self.error(f"<{el.tag}> {name!r} has no <data> element", el)
        return name, data

    # -- resources

    def texture(self, el: ET.Element) -> None:
        name, data = self.resource(el, self.textures)
        try:
            file, gen, stand_in = self.file_or_generator(
                data, TEXTURES, f"texture {name!r}", must_be_dir=False
            )
        except _MissingFile as exc:  # an error only if a drawn material uses it (build())
            self.missing_textures[name] = exc
            return
        self.textures[name] = TextureDecl(
            name, self.origin(el), file=file, generator=gen, stand_in_for=stand_in
        )

    def cubemap(self, el: ET.Element) -> None:
        name, data = self.resource(el, self.cubemaps)
        file, gen, stand_in = self.file_or_generator(
            data, CUBEMAPS, f"cubemap {name!r}", must_be_dir=True
        )
        self.cubemaps[name] = CubeMapDecl(
            name, self.origin(el), directory=file, generator=gen, stand_in_for=stand_in
        )

    def mesh(self, el: ET.Element) -> None:
        name, data = self.resource(el, self.meshes)
        # Course files put mesh options in <data>, in <genOptions> or in <generator>.
        options = [c for c in data if c.tag not in ("file", "generator", *MESH_OPTION_WRAPPERS)]
        for wrapper in data:
            if wrapper.tag == "genOptions":
                options += list(wrapper)
        file, gen, stand_in = self.file_or_generator(
            data, MESHES, f"mesh {name!r}", must_be_dir=False, extra_params=options
        )
        self.meshes[name] = MeshDecl(
            name, self.origin(el), file=file, generator=gen, stand_in_for=stand_in
        )

    def file_or_generator(
        self,
        data: ET.Element,
        registry: Registry,
        what: str,
        *,
        must_be_dir: bool,
        extra_params: Iterable[ET.Element] = (),
    ) -> tuple[Path | None, GeneratorRef | None, str | None]:
        """(file, None, None) for a <file>, (None, generator, None) for a <generator>.

        Both together name a file and its stand-in: the file when it is found on the search
        path, else the generator, returned as (None, generator, the file's text) so that
        ``plan`` can say what stands in for what.  This is how the bundled course scenes name
        the course's image and mesh files, which cannot ship with the package.
        """
        file_el, gen_el = data.find("file"), data.find("generator")
        extra = list(extra_params)
        if registry is not MESHES:
            for child in data:
                if child.tag not in ("file", "generator"):
                    raise self.error(
                        f"unknown element <{child.tag}> in the <data> of {what}; expected "
                        "<file> or <generator type=…>",
                        child,
                    )
        if file_el is None and gen_el is None:
            raise self.error(
                f"the <data> of {what} needs a <file>path</file> or a "
                '<generator type="…"/> (or both: the generator stands in for a missing file)',
                data,
            )
        stand_in = None
        if file_el is not None:
            if gen_el is None:
                if extra:
                    raise self.error(
                        f"<{extra[0].tag}> is a generator option, but {what} is loaded from a file",
                        extra[0],
                    )
                path = self.resolve_path(_text(file_el), file_el, must_be_dir=must_be_dir)
                return path, None, None
            found = self.find_path(_text(file_el), must_be_dir=must_be_dir)
            if found is not None:
                return found, None, None
            stand_in = _text(file_el) or self._empty(file_el)
        type_name = gen_el.get("type", "").strip()
        if not type_name:
            raise self.error(f'the <generator> of {what} has no type="…" attribute', gen_el)
        gen = registry.lookup(type_name, file=self.file, line=_line(gen_el))
        params: dict[str, Any] = {}
        for p_el in [*gen_el, *extra]:
            param = gen.param(p_el.tag)
            if param is None:
                known = ", ".join(f"<{p.name}>" for p in gen.params) or "none"
                raise self.error(
                    f"unknown parameter <{p_el.tag}> for {gen.name} in {what}; "
                    f"its parameters are: {known}",
                    p_el,
                )
            try:
                params[param.name] = param.parse(_text(p_el))
            except ValueError as exc:
                raise self.error(f"<{p_el.tag}> of {gen.name} in {what}: {exc}", p_el) from None
        try:  # sizes from the parameters alone, before anything is generated (limits.py)
            if registry is MESHES:
                limits.check_generated_mesh(gen.name, {**gen.defaults(), **params}, what)
            elif registry is CUBEMAPS:
                limits.check_generated_cube(gen.name, {**gen.defaults(), **params}, what)
        except A4Error as exc:
            raise self.error(exc.detail, gen_el) from None
        return None, GeneratorRef(gen.name, tuple(sorted(params.items()))), stand_in

    def find_path(self, text: str, *, must_be_dir: bool) -> Path | None:
        """The first existing ``text`` on the search path (absolute: as is), or None."""
        candidate = Path(text)
        bases = [Path()] if candidate.is_absolute() else self.search
        for base in bases:
            full = base / candidate
            if _exists(full, directory=must_be_dir):
                return full.resolve()
        return None

    def resolve_path(self, text: str, el: ET.Element, *, must_be_dir: bool) -> Path:
        if not text:
            raise self.error("<file> is empty; give a path relative to the scene file", el)
        found = self.find_path(text, must_be_dir=must_be_dir)
        if found is not None:
            return found
        candidate = Path(text)
        bases = [Path()] if candidate.is_absolute() else self.search
        kind = "directory" if must_be_dir else "file"
        looked = ", ".join(str(b) for b in bases)
        raise _MissingFile(
            f"{kind} {text!r} not found (looked in: {looked}); fix the path or add its folder "
            f"to the asset path (--asset-path or {ASSET_PATH_ENV})",
            file=self.file,
            line=_line(el),
        )

    # -- materials

    def material(self, el: ET.Element) -> None:
        name, data = self.resource(el, self.materials)
        fields: dict[str, Any] = {}
        for child in data:
            tag = child.tag
            if tag == "type":
                fields["shader"], fields["shader_file"] = self.shader_type(_text(child), child)
            elif tag in ("diffuse", "normal", "specular"):
                fields[tag] = self.material_input(child, name)
            elif tag in ("shininess", "roughness", "dispMagnitude"):
                value = self.floats(child, 1)[0]
                if tag != "dispMagnitude" and value < 0:
                    raise self.error(
                        f"<{tag}> of material {name!r} must be ≥ 0, got {_text(child)}", child
                    )
                fields["disp_magnitude" if tag == "dispMagnitude" else tag] = value
            elif tag == "normalSpace":
                space = _text(child)
                if space not in ("object", "tangent"):
                    raise self.error(
                        f"<normalSpace> must be 'object' or 'tangent', got {space!r}", child
                    )
                fields["normal_space"] = space
            elif tag == "displacedNormals":
                fields["displaced_normals"] = self.boolean(child)
            else:
                raise self.error(
                    f"unknown element <{tag}> in material {name!r}; expected <type>, <diffuse>, "
                    "<normal>, <specular>, <shininess>, <roughness>, <dispMagnitude>, "
                    "<normalSpace>, <displacedNormals>",
                    child,
                )
        self.materials[name] = MaterialDecl(name, self.origin(el), **fields)

    def shader_type(self, text: str, el: ET.Element) -> tuple[str, Path | None]:
        name = short_type_name(text)
        if name in SHADERS and not self.override_builtins:
            return name, None
        if name and name.isidentifier():
            for suffix in (".wgsl", ".vert"):
                candidate = self.shader_dir / f"{name}{suffix}"
                if _exists(candidate):
                    if suffix == ".vert" and not _exists(candidate.with_suffix(".frag")):
                        raise self.error(
                            f"user shader {name!r}: found {candidate} but not "
                            f"{candidate.with_suffix('.frag')}; a GLSL shader needs both",
                            el,
                        )
                    return name, candidate.resolve()
        if name in SHADERS:  # --shader-dir has no replacement for this built-in
            return name, None
        raise self.error(
            f"unknown shader type {text!r}; built-in shaders: {', '.join(SHADERS)}; "
            f"or put {name}.wgsl or {name}.vert + {name}.frag in the shader directory "
            f"({self.shader_dir}, set with --shader-dir)",
            el,
        )

    def material_input(self, el: ET.Element, material: str) -> Input:
        children = list(el)
        if len(children) != 1 or children[0].tag not in ("color", "texture"):
            raise self.error(
                f"<{el.tag}> of material {material!r} must hold exactly one <color>r g b a</color> "
                "or <texture>TextureName</texture>",
                el,
            )
        child = children[0]
        if child.tag == "texture":
            return Input(texture=_text(child) or self._empty(child))
        values = self.floats(child, (3, 4))
        if any(v != int(v) or not 0 <= v <= 255 for v in values):
            raise self.error(
                f"<color> components are integers 0..255, got {_text(child)!r} "
                f"(in <{el.tag}> of material {material!r})",
                child,
            )
        rgba = [int(v) for v in values] + [255] * (4 - len(values))
        return Input(color=tuple(rgba))  # type: ignore[arg-type]

    def _empty(self, el: ET.Element) -> str:
        raise self.error(f"<{el.tag}> is empty; name a declared texture", el)

    def check_material_refs(self, material: MaterialDecl) -> None:
        for slot, inp in material.inputs().items():
            known = self.textures.keys() | self.missing_textures.keys()
            if inp.texture is not None and inp.texture not in known:
                raise A4Error(
                    f"material {material.name!r} uses texture {inp.texture!r} as its {slot} "
                    f"input, but no texture of that name is declared; declared: "
                    f"{', '.join(sorted(self.textures))}",
                    file=material.origin.file,
                    line=material.origin.line,
                )

    def check_missing_textures(self, objects: Sequence[SceneObject]) -> None:
        """A missing texture file fails the scene when a drawn material uses it; one that
        nothing draws with is never decoded, so it is only a warning."""
        drawn = {o.material or "Generic" for o in objects if o.mesh is not None}
        for name, error in self.missing_textures.items():
            for material in (self.materials[m] for m in drawn if m in self.materials):
                if any(inp.texture == name for inp in material.inputs().values()):
                    raise error
            self.warnings.append(f"texture {name!r} is not used by any drawn material and "
                                 f"{error.detail.split(' (looked in')[0]}; ignored")  # fmt: skip

    # -- objects

    def object(self, el: ET.Element) -> None:
        name, data = self.resource(el, {})
        type_name = short_type_name(data.get("type", "SceneObject"))
        if type_name not in OBJECT_TYPES:
            raise self.error(
                f"unknown object type {data.get('type')!r} for object {name!r}; expected "
                + ", ".join(OBJECT_TYPES),
                data,
            )
        if any(n == name for _, fields in self.raw_objects for n in [fields["name"]]):
            raise self.error(f"duplicate object name {name!r}; give each object its own name", el)
        fields: dict[str, Any] = {"name": name, "type": type_name, "el": el, "local": None}
        local = transforms.translation(0, 0, 0)
        allowed = {"mesh", "material", "parent", "translation", "scale", "rotation", "matrix"}
        if type_name == "SceneCamera":
            allowed |= {"zPlanes", "perspective", "orthographic", "exposure"}
        if type_name == "SceneLight":
            allowed |= {"intensity", "isAmbient"}
        for child in data:
            tag = child.tag
            if tag not in allowed:
                hint = ""
                if tag in ("zPlanes", "perspective", "orthographic", "exposure"):
                    hint = ' (it belongs to a camera: <data type="SceneCamera">)'
                elif tag in ("intensity", "isAmbient"):
                    hint = ' (it belongs to a light: <data type="SceneLight">)'
                raise self.error(
                    f"unknown element <{tag}> in object {name!r}{hint}; expected one of "
                    + ", ".join(f"<{t}>" for t in sorted(allowed)),
                    child,
                )
            if tag == "translation":
                local = transforms.translation(*self.floats(child, 3)) @ local
            elif tag == "scale":
                local = transforms.scaling(*self.floats(child, 3)) @ local
            elif tag == "rotation":
                local = transforms.rotation_xyz(*self.floats(child, 3)) @ local
            elif tag == "matrix":
                local = transforms.np.array(self.floats(child, 16)).reshape(4, 4).T
            elif tag in ("mesh", "material", "parent"):
                fields[tag] = _text(child) or self._empty(child)
                fields[tag + "_el"] = child
            elif tag == "zPlanes":
                near, far = self.floats(child, 2)
                if not 0 < near < far:
                    raise self.error(f"<zPlanes> needs 0 < near < far, got {_text(child)!r}", child)
                fields["near"], fields["far"] = near, far
            elif tag in ("perspective", "orthographic"):
                w, h = self.floats(child, 2)
                if w <= 0 or h <= 0:
                    raise self.error(
                        f"<{tag}> image size must be positive, got {_text(child)!r}", child
                    )
                fields["image_size"], fields["orthographic"] = (w, h), tag == "orthographic"
            elif tag == "exposure":
                (exposure,) = self.floats(child, 1)
                if exposure < 0:
                    raise self.error(f"<exposure> must be ≥ 0, got {_text(child)}", child)
                fields["exposure"] = exposure
            elif tag == "intensity":
                intensity = self.floats(child, 3)
                if min(intensity) < 0:
                    raise self.error(f"<intensity> must be ≥ 0, got {_text(child)!r}", child)
                fields["intensity"] = tuple(intensity)
            elif tag == "isAmbient":
                fields["ambient"] = self.boolean(child)
        fields["local"] = local
        self.raw_objects.append((el, fields))

    def resolve_objects(
        self,
    ) -> tuple[list[SceneObject], Camera, list[Light], tuple[float, float, float]]:
        by_name = {f["name"]: f for _, f in self.raw_objects}
        worlds: dict[str, Any] = {}

        def world_of(name: str, chain: tuple[str, ...]) -> Any:
            if name in worlds:
                return worlds[name]
            fields = by_name[name]
            parent = fields.get("parent")
            if parent is None:
                world = fields["local"]
            else:
                if parent not in by_name:
                    raise self.error(
                        f"object {name!r} names parent {parent!r}, but no object has that name",
                        fields["parent_el"],
                    )
                if parent in chain:
                    cycle = " → ".join([*chain[chain.index(parent) :], parent])
                    raise self.error(
                        f"<parent> chain forms a cycle ({cycle}); an object cannot be its own "
                        "ancestor",
                        fields["parent_el"],
                    )
                world = world_of(parent, (*chain, parent)) @ fields["local"]
            worlds[name] = world
            return world

        objects, lights, cameras = [], [], []
        ambient = [0.0, 0.0, 0.0]
        for el, f in self.raw_objects:
            world = world_of(f["name"], (f["name"],))
            if not (abs(world) <= FLOAT32_MAX).all():
                raise self.error(
                    f"the world transform of object {f['name']!r} (its own times its parents') "
                    "has entries beyond the float32 range (±3.4e38) the shaders compute in; "
                    "use smaller <scale>/<translation>/<matrix> values along its <parent> chain",
                    el,
                )
            for ref, table in (("mesh", self.meshes), ("material", self.materials)):
                if f.get(ref) is not None and f[ref] not in table:
                    raise self.error(
                        f"object {f['name']!r} uses {ref} {f[ref]!r}, but no {ref} of that name "
                        f"is declared; declared: {', '.join(sorted(table))}",
                        f[ref + "_el"],
                    )
            objects.append(
                SceneObject(
                    f["name"],
                    self.origin(el),
                    world,
                    f.get("mesh"),
                    f.get("material"),
                    f.get("parent"),
                )
            )
            if f["type"] == "SceneCamera":
                self.check_invertible(f["name"], world, el)
                keys = ("near", "far", "image_size", "orthographic", "exposure")
                cameras.append(Camera(f["name"], world, **{k: f[k] for k in keys if k in f}))
            elif f["type"] == "SceneLight":
                intensity = f.get("intensity", (1.0, 1.0, 1.0))
                if f.get("ambient"):
                    ambient = [a + b for a, b in zip(ambient, intensity)]
                else:
                    lights.append(Light(f["name"], world[:3, 3].copy(), intensity))
        if not cameras:
            raise self.error(
                'the scene has no camera; add <object><name>Camera</name><data type="SceneCamera">'
                "<translation>0 0 10</translation></data></object>"
            )
        if len(cameras) > 1:
            self.warnings.append(f"{len(cameras)} cameras; using the first, {cameras[0].name!r}")
        if len(lights) > MAX_POINT_LIGHTS:
            dropped = ", ".join(light.name for light in lights[MAX_POINT_LIGHTS:])
            self.warnings.append(
                f"{len(lights)} point lights, but at most {MAX_POINT_LIGHTS} reach a shader; "
                f"ignoring {dropped}"
            )
            lights = lights[:MAX_POINT_LIGHTS]
        self.check_light_range(cameras[0], lights, ambient, by_name[cameras[0].name]["el"])
        return objects, cameras[0], lights, (ambient[0], ambient[1], ambient[2])

    def check_light_range(
        self, camera: Camera, lights: list[Light], ambient: list[float], el: ET.Element
    ) -> None:
        """Exposure × total intensity ≤ MAX_EXPOSED_INTENSITY, so float32 shading stays finite
        (docs/stability.md: per light, I/r² ≤ I·1e12 and the Cook-Torrance factor ≤ 1.2e11)."""
        channels = zip(ambient, *(light.intensity for light in lights))
        total = max(sum(channel) for channel in channels)
        if camera.exposure * total > MAX_EXPOSED_INTENSITY:
            raise self.error(
                f"the camera's exposure ({camera.exposure:g}) × the total light intensity "
                f"({total:g}) is {camera.exposure * total:g}, above {MAX_EXPOSED_INTENSITY:g}: "
                "float32 shading could overflow to Inf (a light touching a surface multiplies its "
                "intensity by up to 1e12, a sharp Cook-Torrance highlight by up to 1e11); lower "
                "<exposure> or the <intensity> values",
                el,
            )

    def check_invertible(self, name: str, world: Any, el: ET.Element) -> None:
        """The view matrix is the camera's world matrix inverted: it must exist in float32."""
        try:
            view = transforms.np.linalg.inv(world)
            ok = bool((abs(view) <= FLOAT32_MAX).all())
        except transforms.np.linalg.LinAlgError:
            ok = False
        if not ok:
            raise self.error(
                f"the transform of camera {name!r} (its own times its parents') cannot be "
                "inverted into a view matrix: a zero or near-zero <scale> or a degenerate "
                "<matrix>; give the camera and its parents a non-zero scale",
                el,
            )

    # -- values

    def background_color(self, el: ET.Element) -> None:
        values = self.floats(el, 3)
        if min(values) < 0:
            raise self.error(f"<background> components must be ≥ 0, got {_text(el)!r}", el)
        self.background = (values[0], values[1], values[2])

    def floats(self, el: ET.Element, count: int | tuple[int, ...]) -> list[float]:
        """The whitespace-separated numbers of an element, exactly ``count`` of them, finite."""
        parts = _text(el).replace(",", " ").split()
        counts = (count,) if isinstance(count, int) else count
        if len(parts) not in counts:
            want = " or ".join(map(str, counts))
            raise self.error(
                f"<{el.tag}> needs {want} number{'s' if counts != (1,) else ''}, got "
                f"{len(parts)} ({_text(el)!r})",
                el,
            )
        values = []
        for part in parts:
            try:
                value = float(part)
            except ValueError:
                raise self.error(f"<{el.tag}>: {part!r} is not a number", el) from None
            if not math.isfinite(value):
                raise self.error(f"<{el.tag}>: {part!r} is not a finite number", el)
            if abs(value) > FLOAT32_MAX:
                raise self.error(
                    f"<{el.tag}>: {part!r} is beyond the float32 range (±3.4e38) the shaders "
                    "compute in",
                    el,
                )
            values.append(value)
        return values

    def boolean(self, el: ET.Element) -> bool:
        text = _text(el).lower()
        if text not in ("true", "false"):
            raise self.error(f"<{el.tag}> must be true or false, got {_text(el)!r}", el)
        return text == "true"
