"""The parsed scene: plain, immutable dataclasses.  Renderers read them and cannot mutate them:
the dataclasses are frozen, their collections are tuples or read-only mappings
(``types.MappingProxyType``) and their numpy arrays are copies marked read-only, so an attempt
raises (``FrozenInstanceError``, ``TypeError``, ``ValueError: assignment destination is
read-only``).  ``dataclasses.replace`` makes a changed copy.

Coordinates: right-handed world, +Y up; the camera looks down its local −Z.  Matrices are 4×4
float64 numpy arrays acting on column vectors.  Colours given as ints 0..255 in the XML are kept
as ints here; providers divide by 255.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np

from ..errors import A4Error, did_you_mean
from . import transforms

SHADERS = (
    "Ambient",
    "Phong",
    "CookTorrance",
    "ReflectionMap",
    "Environment",
    "NormalMapped",
    "DispMapped",
)
MAX_POINT_LIGHTS = 16
RGBA = tuple[int, int, int, int]


def _read_only(array: Any) -> np.ndarray:
    """A read-only float64 copy (the caller's array stays writable and unshared)."""
    out = np.array(array, dtype=np.float64)
    out.setflags(write=False)
    return out


def _freeze_arrays(obj: Any, *names: str) -> None:
    for name in names:
        object.__setattr__(obj, name, _read_only(getattr(obj, name)))


@dataclass(frozen=True)
class Origin:
    """Where a declaration came from, for error messages."""

    file: str
    line: int | None = None

    def __str__(self) -> str:
        return f"{self.file}:{self.line}" if self.line is not None else self.file


@dataclass(frozen=True)
class GeneratorRef:
    """A registered generator type (short name) with its validated parameters."""

    type: str
    params: tuple[tuple[str, Any], ...] = ()

    def kwargs(self) -> dict[str, Any]:
        return dict(self.params)


@dataclass(frozen=True)
class TextureDecl:
    """A 2D texture: an image file (flipped at load, row 0 = v 0) or a generator."""

    name: str
    origin: Origin
    file: Path | None = None
    generator: GeneratorRef | None = None
    stand_in_for: str | None = None  # the <file> that was not found; generator used


@dataclass(frozen=True)
class CubeMapDecl:
    """A cube map: a directory of posx…negz images, or a generator."""

    name: str
    origin: Origin
    directory: Path | None = None
    generator: GeneratorRef | None = None
    stand_in_for: str | None = None  # the <file> that was not found; generator used


@dataclass(frozen=True)
class MeshDecl:
    """A mesh: an OBJ file or a generator."""

    name: str
    origin: Origin
    file: Path | None = None
    generator: GeneratorRef | None = None
    stand_in_for: str | None = None  # the <file> that was not found; generator used


@dataclass(frozen=True)
class Input:
    """A material input: a constant RGBA colour (0..255) or the name of a texture."""

    color: RGBA | None = None
    texture: str | None = None

    @property
    def is_texture(self) -> bool:
        return self.texture is not None


@dataclass(frozen=True)
class MaterialDecl:
    """A material: the shader it runs, its three inputs and its scalar parameters."""

    name: str
    origin: Origin
    shader: str = "Ambient"
    diffuse: Input = Input(color=(211, 211, 211, 255))
    normal: Input = Input(color=(128, 128, 255, 255))
    specular: Input = Input(color=(255, 255, 255, 255))
    shininess: float = 50.0
    roughness: float = 0.3
    disp_magnitude: float = 0.3
    normal_space: str = "object"  # NormalMapped: "object" (the assignment) or "tangent"
    displaced_normals: bool = False  # DispMapped: recompute normals from the height gradient
    shader_file: Path | None = None  # a user shader (not built in), resolved at load

    def inputs(self) -> dict[str, Input]:
        return {"diffuse": self.diffuse, "normal": self.normal, "specular": self.specular}


@dataclass(frozen=True, eq=False)
class SceneObject:
    """Anything in the scene graph; drawn when it has a mesh."""

    name: str
    origin: Origin
    world: np.ndarray
    mesh: str | None = None
    material: str | None = None
    parent: str | None = None

    def __post_init__(self) -> None:
        _freeze_arrays(self, "world")


@dataclass(frozen=True, eq=False)
class Camera:
    """The scene's camera; ``image_size`` is the image-plane size at the near plane."""

    name: str
    world: np.ndarray
    near: float = 0.01
    far: float = 1000.0
    image_size: tuple[float, float] = (0.02, 0.02)
    orthographic: bool = False
    exposure: float = 2.0

    def __post_init__(self) -> None:
        _freeze_arrays(self, "world")

    @property
    def position(self) -> np.ndarray:
        return self.world[:3, 3].copy()

    def view_matrix(self) -> np.ndarray:
        """World → camera: inverse of the camera's world matrix."""
        return np.linalg.inv(self.world)

    def projection_matrix(self, width: int, height: int) -> np.ndarray:
        """Projection for a viewport of width×height pixels, the image widened to its aspect."""
        w, h = transforms.widen_to_aspect(*self.image_size, width / height)
        make = transforms.orthographic if self.orthographic else transforms.perspective
        return make(w, h, self.near, self.far)


@dataclass(frozen=True, eq=False)
class Light:
    """A point light (position = translation of its world matrix) or an ambient light."""

    name: str
    position: np.ndarray
    intensity: tuple[float, float, float] = (1.0, 1.0, 1.0)
    ambient: bool = False

    def __post_init__(self) -> None:
        _freeze_arrays(self, "position")


@dataclass(frozen=True, eq=False)
class Scene:
    """A loaded, validated scene."""

    path: Path
    textures: Mapping[str, TextureDecl]  # read-only views of private copies
    cubemaps: Mapping[str, CubeMapDecl]
    meshes: Mapping[str, MeshDecl]
    materials: Mapping[str, MaterialDecl]
    objects: tuple[SceneObject, ...]
    camera: Camera
    lights: tuple[Light, ...]  # point lights that reach the shaders (at most 16)
    ambient: tuple[float, float, float] = (0.0, 0.0, 0.0)
    background: tuple[float, float, float] = (0.0, 0.0, 0.0)
    warnings: tuple[str, ...] = field(default=())
    dropped_lights: tuple[Light, ...] = ()  # of zero intensity, or beyond 16 (scene/lights.py)
    # What positions reach the shaders relative to (<renderOrigin>): "eye" (the camera's eye,
    # worldCam = 0: float32 keeps the detail of a scene far from the origin) or "world" (world
    # coordinates, as the course's framework passes them: what grading scenes need).
    render_origin: str = "eye"

    def __post_init__(self) -> None:
        for name in ("textures", "cubemaps", "meshes", "materials"):
            object.__setattr__(self, name, MappingProxyType(dict(getattr(self, name))))
        for name in ("objects", "lights", "ambient", "background", "warnings", "dropped_lights"):
            object.__setattr__(self, name, tuple(getattr(self, name)))

    @property
    def name(self) -> str:
        return self.path.stem

    def drawables(self) -> list[SceneObject]:
        """Objects that have a mesh, in scene order (drawn in this order)."""
        return [o for o in self.objects if o.mesh is not None]

    def material_of(self, obj: SceneObject) -> MaterialDecl:
        return self.materials[obj.material or "Generic"]

    def with_material(self, name: str, **changes: Any) -> Scene:
        """A copy of this scene with material ``name`` changed, e.g.
        ``scene.with_material("CookTorranceMaterial", roughness=0.1)``.  Fields: ``shininess``,
        ``roughness``, ``disp_magnitude``, ``normal_space``, ``displaced_normals``, ``shader``
        (a built-in type), ``diffuse``/``normal``/``specular`` (a colour (r, g, b[, a]) of
        integers 0..255 or a declared texture's name).  Each value is checked by the rule of
        its element in the scene file (a negative roughness is refused); raises ``A4Error``."""
        from .declarations import changed_material  # declarations builds on this module

        if name not in self.materials:
            close = did_you_mean(name, self.materials)
            raise A4Error(
                f"with_material: the scene has no material {name!r}"
                f"{f' (did you mean {close!r}?)' if close else ''}; its materials: "
                + ", ".join(self.materials)
            )
        material = changed_material(self.materials[name], self.textures, changes)
        return replace(self, materials={**self.materials, name: material})

    @property
    def environment(self) -> CubeMapDecl | None:
        """The scene's cube map (the first declared), sampled by getEnvironmentColor."""
        return next(iter(self.cubemaps.values()), None)
