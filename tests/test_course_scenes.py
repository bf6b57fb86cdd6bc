"""Every value of every bundled scene, transcribed here from the course's five scene files (the
TestScene* ones) and from the package's own (TwoSpheres*), so the bundled scenes cannot drift.

The expected world matrices are rebuilt here from the transcribed transforms with plain numpy
(no a4wgpu code), each transform left-multiplying in XML order, rotations Rz·Ry·Rx in degrees.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.scene.parser import load_scene

SCENES = Path(__file__).resolve().parents[1] / "scenes"
WHITE, RED = (255, 255, 255, 255), (255, 0, 20, 255)
DEFAULT_DIFFUSE, DEFAULT_NORMAL = (211, 211, 211, 255), (128, 128, 255, 255)


def mat(shader, diffuse=DEFAULT_DIFFUSE, normal=DEFAULT_NORMAL, specular=WHITE, *,
        shininess=50.0, roughness=0.3, disp=0.3):  # fmt: skip
    """(shader, diffuse, normal, specular, shininess, roughness, dispMagnitude); an input is a
    colour tuple or a texture name."""
    return (shader, diffuse, normal, specular, shininess, roughness, disp)


def obj(name, mesh=None, material=None, parent=None, *transforms):
    return (name, mesh, material, parent, transforms)


AMBIENT_MATERIAL = {"Ambient": mat("Ambient", WHITE)}
GENERIC = {"Generic": mat("Ambient")}  # built in, in every scene
# The course's light markers: objects LightObj0, LightObj1 carrying the transforms, lights Light0,
# Light1 parented to them (the course numbers them from 0).
COURSE_LIGHTS = (
    obj("LightObj0", "Sphere", "Ambient", None, ("scale", 0.1, 0.1, 0.1),
        ("translation", 0.75, 1.5, 0)),
    obj("Light0", None, None, "LightObj0"),
    obj("LightObj1", "Sphere", "Ambient", None, ("scale", 0.1, 0.1, 0.1),
        ("translation", -0.75, -1.5, 2)),
    obj("Light1", None, None, "LightObj1"),
)  # fmt: skip
COURSE_POINT_LIGHTS = (((0.75, 1.5, 0), (1, 1, 1)), ((-0.75, -1.5, 2), (1, 1, 1)))
AMBIENT_LIGHT = obj("AmbientLight")
CAMERA = obj("Camera", None, None, None, ("translation", 0, 0, 10))
COURSE_CAMERA = {"near": 0.02, "far": 1000.0, "image": (0.01, 0.01), "exposure": 2.0}
# The package's own two-sphere scenes: light markers are the lights themselves.
OWN_LIGHTS = (
    obj("Light1", "Sphere", "LightMarker", None, ("scale", 0.05, 0.05, 0.05),
        ("translation", 0.75, 1.5, 0)),
    obj("Light2", "Sphere", "LightMarker", None, ("scale", 0.05, 0.05, 0.05),
        ("translation", -0.75, -1.5, 2)),
    obj("Ambient"),
)  # fmt: skip
OWN_MARKER = {"LightMarker": mat("Ambient", WHITE)}

# textures: name -> (course file or None, generator type, generator parameters)
TABLE = {
    "TestScenePhong": {
        "textures": {"EarthTexture": ("data/textures/Earth.png", "TexGenPlanetColor", ())},
        "materials": {**AMBIENT_MATERIAL, "EarthMaterial": mat("Phong", "EarthTexture")},
        "objects": (
            obj("Earth", "Sphere", "EarthMaterial", None, ("scale", 0.5, 0.5, 0.5)),
            *COURSE_LIGHTS,
            AMBIENT_LIGHT,
            CAMERA,
        ),
        "lights": COURSE_POINT_LIGHTS,
        "ambient": (0.05, 0.05, 0.05),
        "camera": COURSE_CAMERA,
        "background": (0, 0, 0),
    },
    "TestSceneCookTorrance": {
        "textures": {"EarthTexture": ("data/textures/Earth.png", "TexGenPlanetColor", ())},
        "materials": {
            **AMBIENT_MATERIAL,
            "CookTorranceMaterial": mat("CookTorrance", RED, roughness=0.2),
            "PhongMaterial": mat("Phong", RED),
        },
        "objects": (
            obj(
                "Earth",
                "Sphere",
                "CookTorranceMaterial",
                None,
                ("scale", 0.5, 0.5, 0.5),
                ("translation", -0.5, 0, 0),
            ),
            obj(
                "Earth2",
                "Sphere",
                "PhongMaterial",
                None,
                ("scale", 0.5, 0.5, 0.5),
                ("translation", 0.5, 0, 0),
            ),
            *COURSE_LIGHTS,
            AMBIENT_LIGHT,
            CAMERA,
        ),
        "lights": COURSE_POINT_LIGHTS,
        "ambient": (0.05, 0.05, 0.05),
        "camera": COURSE_CAMERA,
        "background": (0, 0, 0),
    },
    "TestSceneNormalMapped": {
        "textures": {
            "EarthTexture": ("data/textures/heightmaps/earthmap1k.jpg", "TexGenPlanetColor", ()),
            "SphereNormalMapTexture": (
                "data/textures/normalmaps/earthNormalMap_1k.png",
                "TexGenNormalFromHeight",
                (),
            ),
        },
        "materials": {
            **AMBIENT_MATERIAL,
            "NormalMappedMaterial": mat("NormalMapped", RED, "NormalMapped"),
            "EarthNormalMappedMaterial": mat(
                "NormalMapped", "EarthTexture", "SphereNormalMapTexture"
            ),
        },
        "objects": (
            obj(
                "Sphere",
                "Sphere",
                "NormalMappedMaterial",
                None,
                ("scale", 0.5, 0.5, 0.5),
                ("translation", -0.5, 0, 0),
            ),
            obj(
                "Earth",
                "Sphere",
                "EarthNormalMappedMaterial",
                None,
                ("scale", 0.5, 0.5, 0.5),
                ("translation", 0.5, 0, 0),
            ),
            *COURSE_LIGHTS,
            AMBIENT_LIGHT,
            CAMERA,
        ),
        "lights": COURSE_POINT_LIGHTS,
        "ambient": (0.05, 0.05, 0.05),
        "camera": COURSE_CAMERA,
        "background": (0.6, 0.8, 0.9),
    },
    "TestSceneDispMapped": {
        "textures": {
            "EarthTexture": ("data/textures/heightmaps/earthmap1k.jpg", "TexGenPlanetColor", ()),
            "SphereHeightMapTexture": (
                "data/textures/heightmaps/earthbump1k.jpg",
                "TexGenPlanetHeight",
                (),
            ),
            "TerrainHeightMapTexture": (
                "data/textures/heightmaps/terrain-heightmap.jpg",
                "TexGenTerrainHeight",
                (),
            ),
            "TerrainTexture": (
                "data/textures/heightmaps/terrain-texture.jpg",
                "TexGenTerrainColor",
                (),
            ),
        },
        "materials": {
            **AMBIENT_MATERIAL,
            "DispMappedSphereMaterial": mat(
                "DispMapped", "EarthTexture", "SphereHeightMapTexture", disp=0.1
            ),
            "DispMappedTerrainMaterial": mat(
                "DispMapped", "TerrainTexture", "TerrainHeightMapTexture", disp=0.5
            ),
        },
        "objects": (
            obj(
                "Ground",
                "Plane",
                "DispMappedTerrainMaterial",
                None,
                ("scale", 20, 20, 20),
                ("translation", 0, -2, 0),
            ),
            obj(
                "Earth",
                "Sphere",
                "DispMappedSphereMaterial",
                None,
                ("scale", 2, 2, 2),
                ("translation", 0, 6, 0),
            ),
            obj(
                "LightObj0",
                "Sphere",
                "Ambient",
                None,
                ("scale", 0.1, 0.1, 0.1),
                ("translation", 3, 10, -5),
            ),
            obj("Light0", None, None, "LightObj0"),
            obj(
                "LightObj1",
                "Sphere",
                "Ambient",
                None,
                ("scale", 0.1, 0.1, 0.1),
                ("translation", -3, 10, 2),
            ),
            obj("Light1", None, None, "LightObj1"),
            AMBIENT_LIGHT,
            obj("Camera", None, None, None, ("rotation", -30, 10, 0), ("translation", 0, 20, 20)),
        ),
        "lights": (((3, 10, -5), (10, 10, 10)), ((-3, 10, 2), (6, 6, 6))),
        "ambient": (0.05, 0.05, 0.05),
        "camera": COURSE_CAMERA,
        "background": (0, 0, 0),
    },
    "TestSceneReflection": {
        "textures": {},
        "cubemaps": {"EnvMap": ("data/textures/Envir/LancellottiChapel/", "CubeGenSky", ())},
        "meshes": {
            "Teapot.obj": ("data/meshes/teapot.obj", "MeshGenTeapot", ()),
            "SkyBox.obj": ("data/meshes/skybox.obj", "MeshGenSkyBox", ()),
        },
        "materials": {"Mirror": mat("ReflectionMap"), "EnvironmentLight": mat("Environment")},
        "objects": (
            obj("Teapot", "Teapot.obj", "Mirror"),
            obj("SkyBox", "SkyBox.obj", "EnvironmentLight"),
            obj("Camera", None, None, None, ("rotation", -30, 0, 0), ("translation", 0, 7, 10)),
        ),
        "lights": (),
        "ambient": (0, 0, 0),
        "camera": {**COURSE_CAMERA, "exposure": 1.0},
        "background": (0, 0, 0),
    },
    "TwoSpheresPhong": {
        "textures": {"EarthTexture": (None, "TexGenPlanetColor", ())},
        "materials": {
            **OWN_MARKER,
            "EarthPhong": mat("Phong", "EarthTexture", specular=(128, 128, 128, 255)),
            "RedPhong": mat("Phong", RED),
        },
        "objects": (
            obj("Earth", "Sphere", "EarthPhong", None, ("translation", -1.2, 0, 0)),
            obj("RedSphere", "Sphere", "RedPhong", None, ("translation", 1.2, 0, 0)),
            *OWN_LIGHTS,
            CAMERA,
        ),
        "lights": COURSE_POINT_LIGHTS,
        "ambient": (0.05, 0.05, 0.05),
        "camera": COURSE_CAMERA,
        "background": (0, 0, 0),
    },
    "TwoSpheresCookTorrance": {
        "textures": {"EarthTexture": (None, "TexGenPlanetColor", ())},
        "materials": {
            **OWN_MARKER,
            "CookTorranceMaterial": mat("CookTorrance", (30, 130, 255, 255), roughness=0.3),
            "RedPhong": mat("Phong", RED),
        },
        "objects": (
            obj(
                "CookTorranceSphere",
                "Sphere",
                "CookTorranceMaterial",
                None,
                ("translation", -1.2, 0, 0),
            ),
            obj("RedSphere", "Sphere", "RedPhong", None, ("translation", 1.2, 0, 0)),
            *OWN_LIGHTS,
            CAMERA,
        ),
        "lights": COURSE_POINT_LIGHTS,
        "ambient": (0.05, 0.05, 0.05),
        "camera": COURSE_CAMERA,
        "background": (0, 0, 0),
    },
    "TwoSpheresNormalMapped": {
        "textures": {
            "DiscNormals": (None, "TexGenSphereNormalMap", ()),
            "EarthTexture": (None, "TexGenPlanetColor", ()),
            "EarthNormals": (
                None,
                "TexGenNormalFromHeight",
                (("height", "TexGenPlanetHeight"), ("space", "sphere")),
            ),
        },
        "materials": {
            **OWN_MARKER,
            "RedBumps": mat("NormalMapped", RED, "DiscNormals"),
            "EarthBumps": mat(
                "NormalMapped", "EarthTexture", "EarthNormals", specular=(128, 128, 128, 255)
            ),
        },
        "objects": (
            obj("RedSphere", "Sphere", "RedBumps", None, ("translation", -1.2, 0, 0)),
            obj("Earth", "Sphere", "EarthBumps", None, ("translation", 1.2, 0, 0)),
            *OWN_LIGHTS,
            CAMERA,
        ),
        "lights": COURSE_POINT_LIGHTS,
        "ambient": (0.05, 0.05, 0.05),
        "camera": COURSE_CAMERA,
        "background": (0.6, 0.8, 0.9),
    },
}
BUILTIN_TEXTURES = {
    "Checker Board": "TexGenCheckerBoard",
    "UV": "TexGenUVGrid",
    "NormalMapped": "TexGenSphereNormalMap",
}
BUILTIN_MESHES = {"Sphere": "MeshGenSphere", "Cube": "MeshGenCube", "Plane": "MeshGenPlane",
                  "Cylinder": "MeshGenCylinder", "SkyBox": "MeshGenSkyBox",
                  "Teapot": "MeshGenTeapot"}  # fmt: skip


def local_matrix(transforms) -> np.ndarray:
    m = np.eye(4)
    for kind, x, y, z in transforms:
        t = np.eye(4)
        if kind == "translation":
            t[:3, 3] = (x, y, z)
        elif kind == "scale":
            t = np.diag([x, y, z, 1.0])
        else:
            t = np.eye(4)
            for axis, deg in ((0, x), (1, y), (2, z)):  # Rx first, then Ry, then Rz
                c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
                i, j = [(1, 2), (2, 0), (0, 1)][axis]
                r = np.eye(4)
                r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
                t = r @ t
        m = t @ m
    return m


def test_table_covers_every_bundled_scene():
    assert sorted(TABLE) == sorted(p.stem for p in SCENES.glob("*.xml"))


@pytest.mark.parametrize("name", sorted(TABLE))
def test_bundled_scene_matches_the_table(name):
    want = TABLE[name]
    scene = load_scene(SCENES / f"{name}.xml")

    # Resources: declared ones with the course's file (absent here, so the generator stands in).
    for kind, decls, builtins in (
        ("textures", scene.textures, BUILTIN_TEXTURES),
        ("cubemaps", scene.cubemaps, {}),
        ("meshes", scene.meshes, BUILTIN_MESHES),
    ):
        expected = {n: tuple(v) for n, v in want.get(kind, {}).items()}
        for n, gen in builtins.items():
            expected.setdefault(n, (None, gen, ()))
        got = {
            n: (d.stand_in_for, d.generator.type, d.generator.params)
            for n, d in decls.items()
            if d.generator is not None
        }
        assert not [n for n, d in decls.items() if d.generator is None], "a file was found"
        assert got == expected, kind

    # Materials: every field.
    expected_materials = {**want["materials"], **GENERIC}
    got_materials = {}
    for n, m in scene.materials.items():
        inputs = [i.texture if i.is_texture else i.color for i in (m.diffuse, m.normal, m.specular)]
        got_materials[n] = (m.shader, *inputs, m.shininess, m.roughness, m.disp_magnitude)
        assert (m.normal_space, m.displaced_normals, m.shader_file) == ("object", False, None)
    assert got_materials == expected_materials

    # Objects in order: name, mesh, material, parent, and the world matrix of the transforms.
    by_name = {o[0]: o for o in want["objects"]}
    assert [o.name for o in scene.objects] == [o[0] for o in want["objects"]]
    for o in scene.objects:
        _, mesh, material, parent, transforms = by_name[o.name]
        assert (o.mesh, o.material, o.parent) == (mesh, material, parent), o.name
        world, p = local_matrix(transforms), parent
        while p is not None:
            world = local_matrix(by_name[p][4]) @ world
            p = by_name[p][3]
        np.testing.assert_allclose(o.world, world, atol=1e-12, err_msg=o.name)

    # Lights, ambient, background, camera.
    got_lights = [(tuple(light.position), light.intensity) for light in scene.lights]
    np.testing.assert_allclose(
        np.reshape([(*p, *i) for p, i in got_lights], (-1, 6)),
        np.reshape([(*p, *i) for p, i in want["lights"]], (-1, 6)),
        atol=1e-12,
    )
    assert scene.ambient == pytest.approx(want["ambient"], abs=1e-12)
    assert scene.background == want["background"]
    cam = scene.camera
    assert cam.name == "Camera"
    np.testing.assert_allclose(cam.world, local_matrix(by_name["Camera"][4]), atol=1e-12)
    got_cam = {"near": cam.near, "far": cam.far, "image": cam.image_size,
               "exposure": cam.exposure}  # fmt: skip
    assert got_cam == want["camera"] and not cam.orthographic
    assert scene.warnings == ()


def test_a_course_file_that_exists_is_used_instead_of_its_stand_in(tmp_path):
    """The course's file, where the user has it, replaces the generator (no code change)."""
    from PIL import Image

    text = (SCENES / "TestScenePhong.xml").read_text()
    (tmp_path / "TestScenePhong.xml").write_text(text)
    scene = load_scene(tmp_path / "TestScenePhong.xml")
    assert scene.textures["EarthTexture"].stand_in_for == "data/textures/Earth.png"
    (tmp_path / "data" / "textures").mkdir(parents=True)
    Image.new("RGB", (4, 2), (10, 20, 30)).save(tmp_path / "data" / "textures" / "Earth.png")
    decl = load_scene(tmp_path / "TestScenePhong.xml").textures["EarthTexture"]
    assert decl.file == (tmp_path / "data" / "textures" / "Earth.png").resolve()
    assert (decl.generator, decl.stand_in_for) == (None, None)


def test_plan_names_the_stand_ins(scenes_dir, capsys):
    from a4wgpu.cli import main

    assert main(["plan", str(scenes_dir / "TestSceneReflection.xml")]) == 0
    out = capsys.readouterr().out
    assert (
        "stand-ins (file not found, its generator used):\n"
        "  EnvMap: data/textures/Envir/LancellottiChapel/ → CubeGenSky\n"
        "  Teapot.obj: data/meshes/teapot.obj → MeshGenTeapot\n"
        "  SkyBox.obj: data/meshes/skybox.obj → MeshGenSkyBox\n"
    ) in out
    assert main(["plan", str(scenes_dir / "TwoSpheresPhong.xml")]) == 0
    assert "stand-ins" not in capsys.readouterr().out
