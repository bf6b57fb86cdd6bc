"""The resource elements of a scene file: ``<texture>``, ``<cubemap>``, ``<mesh>``, ``<material>``.

Each names a file (found on the search path), a registered generator with checked parameters,
or both — the generator standing in for a missing file.  A material's inputs must name declared
textures; its type a built-in shader or a user shader in the shader directory.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from .. import limits
from ..errors import A4Error, did_you_mean
from ..resources.registry import CUBEMAPS, MESHES, TEXTURES, Registry, short_type_name
from .elements import FLOAT32_MAX, ElementReader, exists, line_of, text_of
from .model import (
    SHADERS,
    CubeMapDecl,
    GeneratorRef,
    Input,
    MaterialDecl,
    MeshDecl,
    SceneObject,
    TextureDecl,
)
from .shader_files import expected_files, find_shader_file

ASSET_PATH_ENV = "A4WGPU_ASSET_PATH"
MESH_OPTION_WRAPPERS = ("genOptions", "generator")
# A material's elements after <type>: XML tag → MaterialDecl field.
MATERIAL_TAGS = {
    "diffuse": "diffuse", "normal": "normal", "specular": "specular",
    "shininess": "shininess", "roughness": "roughness", "dispMagnitude": "disp_magnitude",
    "normalSpace": "normal_space", "displacedNormals": "displaced_normals",
}  # fmt: skip
NORMAL_SPACES = ("object", "tangent")


def material_value_problem(material: str, tag: str, value: Any) -> str | None:
    """What is wrong with ``value`` as the ``<tag>`` of ``material`` (shininess, roughness,
    dispMagnitude: a finite float32 number, the first two ≥ 0; normalSpace: object or
    tangent), or None.  The one rule of the parser and of ``Scene.with_material``."""
    if tag == "normalSpace":
        if value not in NORMAL_SPACES:
            return f"<normalSpace> must be 'object' or 'tangent', got {value!r}"
        return None
    if isinstance(value, bool) or not isinstance(value, int | float):
        return f"<{tag}> of material {material!r} must be a number, got {value!r}"
    if not math.isfinite(value) or abs(value) > FLOAT32_MAX:
        return (f"<{tag}> of material {material!r} must be a finite number within float32's "
                f"range (±3.4e38), got {value!r}")  # fmt: skip
    if tag != "dispMagnitude" and value < 0:
        return f"<{tag}> of material {material!r} must be ≥ 0, got {value:g}"
    return None


def color_problem(values: Sequence[Any], where: str, shown: str | None = None) -> str | None:
    """What is wrong with a ``<color>``'s components (3 or 4 integers 0..255), or None;
    ``shown`` is how the message writes them (the XML's text; default: their repr)."""
    ok = len(values) in (3, 4) and all(
        not isinstance(v, bool) and isinstance(v, int | float) and v == int(v) and 0 <= v <= 255
        for v in values
    )
    got = shown if shown is not None else repr(tuple(values))
    return None if ok else f"<color> components are integers 0..255, got {got} (in {where})"


def color_input(values: Sequence[float]) -> Input:
    """A constant input from 3 or 4 checked components (alpha 255 when not given)."""
    rgba = [int(v) for v in values] + [255] * (4 - len(values))
    return Input(color=tuple(rgba))  # type: ignore[arg-type]


def changed_material(
    material: MaterialDecl, textures: Iterable[str], changes: dict[str, Any]
) -> MaterialDecl:
    """``material`` with ``changes`` (MaterialDecl field → value) applied, each value checked by
    the rule its XML element obeys; ``textures`` are the names an input may use.  Raises
    ``A4Error`` naming the material, the field and the fix (``Scene.with_material``)."""
    fields = {field: tag for tag, field in MATERIAL_TAGS.items()} | {"shader": "type"}
    where = f"with_material({material.name!r})"
    new: dict[str, Any] = {}
    for field, value in changes.items():
        tag = fields.get(field)
        if tag is None:
            close = did_you_mean(field, fields)
            raise A4Error(
                f"{where}: materials have no field {field!r}"
                f"{f' (did you mean {close!r}?)' if close else ''}; they have " + ", ".join(fields)
            )
        problem = None
        if field in ("diffuse", "normal", "specular"):
            if isinstance(value, str):
                known = sorted(textures)
                if value not in known:
                    close = did_you_mean(value, known)
                    problem = (f"no texture {value!r} is declared"
                               f"{f' (did you mean {close!r}?)' if close else ''}; declared: "
                               f"{', '.join(known)}")  # fmt: skip
                value = Input(texture=value)
            elif isinstance(value, Sequence):
                problem = color_problem(value, f"{field} of material {material.name!r}")
                value = value if problem else color_input(value)
            elif not isinstance(value, Input):
                problem = (f"{field} takes a colour (r, g, b[, a]) of integers 0..255 or a "
                           f"declared texture's name, got {value!r}")  # fmt: skip
        elif field == "shader":
            if value not in SHADERS:
                close = did_you_mean(str(value), SHADERS)
                problem = (f"unknown shader type {value!r}"
                           f"{f' (did you mean {close!r}?)' if close else ''}; built-in shaders: "
                           f"{', '.join(SHADERS)} (user shaders: in the scene file)")  # fmt: skip
            new["shader_file"] = None
        elif field == "displaced_normals":
            if not isinstance(value, bool):
                problem = f"<displacedNormals> must be True or False, got {value!r}"
        else:
            problem = material_value_problem(material.name, tag, value)
            value = value if problem or tag == "normalSpace" else float(value)
        if problem:
            raise A4Error(f"{where}: {problem}")
        new[field] = value
    return replace(material, **new)


class MissingFile(A4Error):
    """A <file> that is not there (kept until it is known whether anything draws with it)."""


class ResourceReader(ElementReader):
    """Reads the resource and material elements into the declarations of a ``Scene``."""

    search: list[Path]
    shader_dir: Path
    override_builtins: bool
    textures: dict[str, TextureDecl]
    cubemaps: dict[str, CubeMapDecl]
    meshes: dict[str, MeshDecl]
    materials: dict[str, MaterialDecl]
    missing_textures: dict[str, MissingFile]
    warnings: list[str]

    def texture(self, el: ET.Element) -> None:
        name, data = self.resource(el, self.textures)
        try:
            file, gen, stand_in = self.file_or_generator(
                data, TEXTURES, f"texture {name!r}", must_be_dir=False
            )
        except MissingFile as exc:  # an error only if a drawn material uses it (build())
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
                path = self.resolve_path(text_of(file_el), file_el, must_be_dir=must_be_dir)
                return path, None, None
            found = self.find_path(text_of(file_el), must_be_dir=must_be_dir)
            if found is not None:
                return found, None, None
            stand_in = text_of(file_el) or self.empty(file_el)
        type_name = gen_el.get("type", "").strip()
        if not type_name:
            raise self.error(f'the <generator> of {what} has no type="…" attribute', gen_el)
        gen = registry.lookup(type_name, file=self.file, line=line_of(gen_el))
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
                params[param.name] = param.parse(text_of(p_el))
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
            if exists(full, directory=must_be_dir):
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
        raise MissingFile(
            f"{kind} {text!r} not found (looked in: {looked}); fix the path or add its folder "
            f"to the asset path (--asset-path or {ASSET_PATH_ENV})",
            file=self.file,
            line=line_of(el),
        )

    def material(self, el: ET.Element) -> None:
        name, data = self.resource(el, self.materials)
        fields: dict[str, Any] = {}
        for child in data:
            tag = child.tag
            if tag == "type":
                fields["shader"], fields["shader_file"] = self.shader_type(text_of(child), child)
            elif tag in ("diffuse", "normal", "specular"):
                fields[tag] = self.material_input(child, name)
            elif tag in ("shininess", "roughness", "dispMagnitude", "normalSpace"):
                value = text_of(child) if tag == "normalSpace" else self.floats(child, 1)[0]
                problem = material_value_problem(name, tag, value)
                if problem:
                    raise self.error(problem, child)
                fields[MATERIAL_TAGS[tag]] = value
            elif tag == "displacedNormals":
                fields["displaced_normals"] = self.boolean(child)
            else:
                close = did_you_mean(tag, ["type", *MATERIAL_TAGS])
                raise self.error(
                    f"unknown element <{tag}> in material {name!r}"
                    + (f" (did you mean <{close}>?)" if close else "")
                    + "; expected <type>, "
                    + ", ".join(f"<{t}>" for t in MATERIAL_TAGS),
                    child,
                )
        self.materials[name] = MaterialDecl(name, self.origin(el), **fields)

    def shader_type(self, text: str, el: ET.Element) -> tuple[str, Path | None]:
        name = short_type_name(text)
        if name in SHADERS and not self.override_builtins:
            return name, None
        if name and name.isidentifier():
            wgsl = find_shader_file(self.shader_dir, name, ".wgsl")
            if wgsl is not None:
                return name, wgsl.resolve()
            vert = find_shader_file(self.shader_dir, name, ".vert")
            frag = find_shader_file(self.shader_dir, name, ".frag")
            if vert is not None or frag is not None:
                if vert is None or frag is None:
                    found, lack = (vert, f"{name}.frag") if frag is None else (frag, f"{name}.vert")
                    raise self.error(
                        f"user shader {name!r}: found {found} but no {lack} in "
                        f"{self.shader_dir}; a GLSL shader needs both",
                        el,
                    )
                return name, vert.resolve()
        if name in SHADERS:  # --shader-dir has no replacement for this built-in
            return name, None
        close = did_you_mean(name, SHADERS)
        raise self.error(
            f"unknown shader type {text!r}{f' (did you mean {close!r}?)' if close else ''}; "
            f"built-in shaders: {', '.join(SHADERS)}; "
            f"or put {expected_files(name)} in the shader directory "
            f"({self.shader_dir}, set with --shader-dir; names compare case-insensitively)",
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
            return Input(texture=text_of(child) or self.empty(child))
        values = self.floats(child, (3, 4))
        problem = color_problem(
            values, f"<{el.tag}> of material {material!r}", repr(text_of(child))
        )
        if problem:
            raise self.error(problem, child)
        return color_input(values)

    def check_material_refs(self, material: MaterialDecl) -> None:
        for slot, inp in material.inputs().items():
            known = self.textures.keys() | self.missing_textures.keys()
            if inp.texture is not None and inp.texture not in known:
                close = did_you_mean(inp.texture, known)
                raise A4Error(
                    f"material {material.name!r} uses texture {inp.texture!r} as its {slot} "
                    f"input, but no texture of that name is declared"
                    f"{f' (did you mean {close!r}?)' if close else ''}; declared: "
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
