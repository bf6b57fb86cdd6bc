"""The ``<object>`` elements of a scene file: meshes drawn, the camera, the lights.

Each object's local transform is composed from its elements in order; world transforms follow
the ``<parent>`` chains (cycles refused), must stay within float32, and a camera's must invert.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Any

from ..errors import did_you_mean
from ..resources.registry import short_type_name
from . import transforms
from .elements import FLOAT32_MAX, ElementReader, text_of
from .lights import select_lights
from .model import Camera, Light, MaterialDecl, MeshDecl, SceneObject

OBJECT_TYPES = ("SceneObject", "SceneCamera", "SceneLight")
# Exposure × Σ I / (near² + |light − eye|²): a light lights a point only beyond 1e-5 of their
# distances from the eye (r² > 1e-10·(|P|² + |light|²), and |P| ≥ near), so with the
# Cook-Torrance factor ≤ 1.2e11 16 lights stay below float32's 3.4e38 with a margin of 28
# (docs/stability.md).  A ratio of intensity to squared length: the same for the scene in any
# unit.
MAX_EXPOSED_IRRADIANCE = 1e16
MAX_EXPOSED_AMBIENT = 1e36  # exposure × ambient intensity (× kd ≤ 1): within float32
# The projection's 2·near/width (2·near/height): at most 1e7, a field of view of 2e-7 rad, where
# float32's relative rounding of eye-relative positions (6e-8) still places a vertex.
MAX_PROJECTION_SCALE = 1e7
# The camera's distance from the world origin over its near distance: float64 subtracts the eye
# from every position (the render origin) with an error of |eye|·1.1e-16, which must stay a
# ten-thousandth of near; beyond, the scene must be moved nearer the origin.
MAX_EYE_OVER_NEAR = 1e12
# The same bound for <renderOrigin>world: float32 then holds world positions, whose rounding
# (|eye|·6e-8 near the eye) must stay a ten-thousandth of near: 1e-4 / 6e-8 ≈ 1.7e3.
MAX_WORLD_EYE_OVER_NEAR = 1e3


class ObjectReader(ElementReader):
    """Reads the object elements; ``resolve_objects`` then places them in the world."""

    meshes: dict[str, MeshDecl]
    materials: dict[str, MaterialDecl]
    raw_objects: list[tuple[ET.Element, dict[str, Any]]]
    warnings: list[str]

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
                hint = hint or self.suggest_tag(tag, allowed)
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
                fields[tag] = text_of(child) or self.empty(child)
                fields[tag + "_el"] = child
            elif tag == "zPlanes":
                near, far = self.floats(child, 2)
                if not 0 < near < far:
                    raise self.error(
                        f"<zPlanes> needs 0 < near < far, got {text_of(child)!r}", child
                    )
                fields["near"], fields["far"] = near, far
            elif tag in ("perspective", "orthographic"):
                w, h = self.floats(child, 2)
                if w <= 0 or h <= 0:
                    raise self.error(
                        f"<{tag}> image size must be positive, got {text_of(child)!r}", child
                    )
                fields["image_size"], fields["orthographic"] = (w, h), tag == "orthographic"
            elif tag == "exposure":
                (exposure,) = self.floats(child, 1)
                if exposure < 0:
                    raise self.error(f"<exposure> must be ≥ 0, got {text_of(child)}", child)
                fields["exposure"] = exposure
            elif tag == "intensity":
                intensity = self.floats(child, 3)
                if min(intensity) < 0:
                    raise self.error(f"<intensity> must be ≥ 0, got {text_of(child)!r}", child)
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
                    close = did_you_mean(f[ref], table)
                    raise self.error(
                        f"object {f['name']!r} uses {ref} {f[ref]!r}, but no {ref} of that name "
                        f"is declared{f' (did you mean {close!r}?)' if close else ''}; declared: "
                        f"{', '.join(sorted(table))}",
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
        lights, self.dropped_lights, notes = select_lights(lights, objects)
        self.warnings += notes
        camera_el = by_name[cameras[0].name]["el"]
        self.check_camera_range(cameras[0], camera_el)
        self.check_light_range(cameras[0], lights, ambient, camera_el)
        return objects, cameras[0], lights, (ambient[0], ambient[1], ambient[2])

    def check_light_range(
        self, camera: Camera, lights: list[Light], ambient: list[float], el: ET.Element
    ) -> None:
        """Exposure × Σ I/(near² + |light − eye|²) ≤ MAX_EXPOSED_IRRADIANCE and exposure ×
        ambient ≤ MAX_EXPOSED_AMBIENT, so float32 shading stays finite (docs/stability.md):
        bounds of the scene's own scale, not of its units."""
        eye = camera.position
        per_channel = [0.0, 0.0, 0.0]
        for light in lights:
            d = light.position - eye
            reach = camera.near**2 + float(d @ d)
            per_channel = [t + c / reach for t, c in zip(per_channel, light.intensity)]
        worst = camera.exposure * max(per_channel)
        if worst > MAX_EXPOSED_IRRADIANCE:
            raise self.error(
                f"the camera's exposure ({camera.exposure:g}) × the lights' intensity over their "
                f"squared distance from the eye (Σ I/(near² + |light − eye|²) = "
                f"{max(per_channel):g}) is {worst:g}, above the supported "
                f"{MAX_EXPOSED_IRRADIANCE:g}: float32 shading could overflow to Inf (a light "
                "1e-5 of its distance from a surface multiplies its intensity by up to 1e10, a "
                "sharp Cook-Torrance highlight by up to 1e11); lower <exposure> or the "
                "<intensity> values",
                el,
            )
        if camera.exposure * max(ambient) > MAX_EXPOSED_AMBIENT:
            raise self.error(
                f"the camera's exposure ({camera.exposure:g}) × the ambient intensity "
                f"({max(ambient):g}) is {camera.exposure * max(ambient):g}, above the supported "
                f"{MAX_EXPOSED_AMBIENT:g} (float32's range); lower <exposure> or the ambient "
                "<intensity>",
                el,
            )

    def check_camera_range(self, camera: Camera, el: ET.Element) -> None:
        """The projection and the render origin within what float32/float64 resolve."""
        if not camera.orthographic:
            w, h = camera.image_size
            scale = 2 * camera.near / min(w, h)
            if scale > MAX_PROJECTION_SCALE:
                raise self.error(
                    f"the camera's <perspective> {w:g} {h:g} at near {camera.near:g} gives a "
                    f"projection scale 2·near/size of {scale:g}, above the supported "
                    f"{MAX_PROJECTION_SCALE:g} (a field of view under 2e-7 rad, which float32 "
                    "positions cannot resolve); give a larger image-plane size or a smaller "
                    "near distance",
                    el,
                )
        else:
            proj = camera.projection_matrix(1, 1)
            if not (abs(proj) <= FLOAT32_MAX).all():
                raise self.error(
                    f"the camera's <orthographic> size {camera.image_size[0]:g} "
                    f"{camera.image_size[1]:g} gives a projection beyond float32's range "
                    "(±3.4e38); give a larger size",
                    el,
                )
        distance = float(abs(camera.position).max())
        if distance > MAX_EYE_OVER_NEAR * camera.near:
            raise self.error(
                f"the camera is {distance:g} from the world origin, {distance / camera.near:g} "
                f"times its near distance ({camera.near:g}); the supported ratio is at most "
                f"{MAX_EYE_OVER_NEAR:g}, beyond which float64 cannot place positions relative to "
                "the eye to a ten-thousandth of near; move the whole scene nearer the origin",
                el,
            )

    def check_world_origin(self, camera: Camera, el: ET.Element) -> None:
        """``<renderOrigin>world``: float32 world positions must still resolve a
        ten-thousandth of near around the eye (``MAX_WORLD_EYE_OVER_NEAR``)."""
        distance = float(abs(camera.position).max())
        if distance > MAX_WORLD_EYE_OVER_NEAR * camera.near:
            raise self.error(
                f"<renderOrigin>world: the camera is {distance:g} from the world origin, "
                f"{distance / camera.near:g} times its near distance ({camera.near:g}); in "
                f"world coordinates the supported ratio is at most {MAX_WORLD_EYE_OVER_NEAR:g}, "
                "beyond which float32 cannot place positions near the eye to a "
                "ten-thousandth of near; use <renderOrigin>eye (the default) or move the scene "
                "nearer the origin",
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
