"""The library API by name, a validated material change, "did you mean" for misspelt names, and
folders where one scene is expected.  Each test is a user's report that failed before the fix;
the wheel installed outside the repository is tests/test_packaging.py."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import run_cli

import a4wgpu
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene as parse_file

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
CT = "CookTorranceMaterial"


# --- item 1: the API takes bundled names; materials change through a validated call ----------


def test_load_scene_and_render_take_a_bundled_name_from_any_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no scenes/ here: the name must resolve to the bundled file
    scene = a4wgpu.load_scene("TestSceneCookTorrance")
    assert scene.path == SCENES / "TestSceneCookTorrance.xml"
    assert a4wgpu.load_scene("scenes/TestScenePhong.xml").path == SCENES / "TestScenePhong.xml"
    by_name = a4wgpu.render("TestScenePhong", (16, 12), backend="numpy")
    by_path = a4wgpu.render(parse_file(SCENES / "TestScenePhong.xml"), (16, 12), backend="numpy")
    np.testing.assert_array_equal(by_name, by_path)


def test_a_file_of_the_same_name_in_the_current_folder_wins(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text = (SCENES / "TestScenePhong.xml").read_text().replace("0.05 0.05 0.05", "0.5 0.5 0.5")
    (tmp_path / "TestScenePhong.xml").write_text(text)
    assert a4wgpu.load_scene("TestScenePhong.xml").ambient == (0.5, 0.5, 0.5)


def test_with_material_changes_a_copy_and_renders_it(gpu, tmp_path):
    scene = a4wgpu.load_scene("TestSceneCookTorrance")
    smooth = scene.with_material(CT, roughness=0.05)
    assert (scene.materials[CT].roughness, smooth.materials[CT].roughness) == (0.2, 0.05)
    assert smooth.materials["PhongMaterial"] is scene.materials["PhongMaterial"]
    # The pixels are those of the scene file with <roughness>0.05</roughness>, not the original's.
    edited = tmp_path / "TestSceneCookTorrance.xml"
    text = (SCENES / edited.name).read_text()
    edited.write_text(text.replace("<roughness>0.2</roughness>", "<roughness>0.05</roughness>"))
    got = a4wgpu.render(smooth, (64, 48), target_format="rgba32float")
    np.testing.assert_array_equal(got, a4wgpu.render(edited, (64, 48), target_format="rgba32float"))
    assert not np.array_equal(got, a4wgpu.render(scene, (64, 48), target_format="rgba32float"))
    recoloured = scene.with_material("PhongMaterial", diffuse=(0, 255, 0), shininess=7)
    m = recoloured.materials["PhongMaterial"]
    assert (m.diffuse.color, m.shininess) == ((0, 255, 0, 255), 7.0)
    assert scene.with_material(CT, diffuse="EarthTexture").materials[CT].diffuse.texture == (
        "EarthTexture"
    )


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"roughness": -1}, "<roughness> of material 'CookTorranceMaterial' must be ≥ 0, got -1"),
        ({"shininess": -5.0}, "<shininess> of material 'CookTorranceMaterial' must be ≥ 0, got -5"),
        ({"roughness": float("inf")}, "<roughness> of material 'CookTorranceMaterial' must be a "
         "finite number within float32's range (±3.4e38), got inf"),
        ({"roughness": "0.1"}, "<roughness> of material 'CookTorranceMaterial' must be a number, "
         "got '0.1'"),
        ({"normal_space": "world"}, "<normalSpace> must be 'object' or 'tangent', got 'world'"),
        ({"diffuse": (1, 2, 300)}, "<color> components are integers 0..255, got (1, 2, 300) (in "
         "diffuse of material 'CookTorranceMaterial')"),
        ({"diffuse": "EarthTexure"}, "no texture 'EarthTexure' is declared (did you mean "
         "'EarthTexture'?); declared: Checker Board, EarthTexture, NormalMapped, UV"),
        ({"roughnes": 0.1}, "materials have no field 'roughnes' (did you mean 'roughness'?); they "
         "have diffuse, normal, specular, shininess, roughness, disp_magnitude, normal_space, "
         "displaced_normals, shader"),
        ({"shader": "Phnog"}, "unknown shader type 'Phnog' (did you mean 'Phong'?); built-in "
         "shaders: Ambient, Phong, CookTorrance, ReflectionMap, Environment, NormalMapped, "
         "DispMapped (user shaders: in the scene file)"),
    ],
)  # fmt: skip
def test_with_material_refuses_what_the_parser_refuses(changes, message):
    scene = a4wgpu.load_scene("TestSceneCookTorrance")
    with pytest.raises(A4Error) as info:
        scene.with_material(CT, **changes)
    assert str(info.value) == f"with_material('CookTorranceMaterial'): {message}"


def test_with_material_and_the_parser_give_one_message_for_one_value(tmp_path):
    """The same rule in both places: the scene file's <roughness>-1</roughness> and
    with_material(roughness=-1) are refused with the same sentence."""
    text = (SCENES / "TestSceneCookTorrance.xml").read_text()
    bad = tmp_path / "bad.xml"
    bad.write_text(text.replace("<roughness>0.2</roughness>", "<roughness>-1</roughness>"))
    with pytest.raises(A4Error) as from_file:
        parse_file(bad)
    with pytest.raises(A4Error) as from_api:
        a4wgpu.load_scene("TestSceneCookTorrance").with_material(CT, roughness=-1)
    assert from_file.value.detail == from_api.value.detail.split(": ", 1)[1]


def test_with_material_names_the_material_it_does_not_have():
    scene = a4wgpu.load_scene("TestSceneCookTorrance")
    with pytest.raises(A4Error) as info:
        scene.with_material("CookTorranceMaterail", roughness=0.1)
    assert str(info.value) == (
        "with_material: the scene has no material 'CookTorranceMaterail' (did you mean "
        "'CookTorranceMaterial'?); its materials: Ambient, CookTorranceMaterial, PhongMaterial, "
        "Generic"
    )


# --- item 2: did you mean ---------------------------------------------------------------------


def test_one_suggestion_helper():
    from a4wgpu.errors import did_you_mean

    assert did_you_mean("Shpere", ["Sphere", "Cube"]) == "Sphere"
    assert did_you_mean("Teapot", ["Sphere", "Cube"]) is None
    assert did_you_mean("Sphere", ["Sphere"]) is None  # the word itself is no suggestion
    # A prefix shared by all tells nothing apart: Torus is not close to Teapot.
    assert did_you_mean("MeshGenTorus", ["MeshGenTeapot", "MeshGenSphere"]) is None
    assert did_you_mean("MeshGenShpere", ["MeshGenTeapot", "MeshGenSphere"]) == "MeshGenSphere"


def test_a_misspelt_bundled_scene_name(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = run_cli(capsys, "plan", "TestScenePong")
    assert code == 2
    assert err == (
        "a4wgpu: error: TestScenePong: scene file not found, and no bundled scene is named "
        "'TestScenePong'; did you mean TestScenePhong? (`a4wgpu scenes` lists the bundled "
        "scenes)\n"
    )
    with pytest.raises(A4Error, match="did you mean TestSceneCookTorrance"):
        a4wgpu.load_scene("TestSceneCookTorance")
    with pytest.raises(A4Error) as info:  # nothing close: the parser's own message
        a4wgpu.load_scene("Nothing")
    assert str(info.value) == "Nothing: scene file not found; check the path"


def _phong_with(tmp_path: Path, old: str, new: str) -> Path:
    text = (SCENES / "TestScenePhong.xml").read_text()
    assert old in text
    path = tmp_path / "s.xml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("<shininess>50</shininess>", "<shinyness>50</shinyness>",
         "unknown element <shinyness> in material 'EarthMaterial' (did you mean <shininess>?); "
         "expected <type>, <diffuse>, <normal>, <specular>, <shininess>, <roughness>, "
         "<dispMagnitude>, <normalSpace>, <displacedNormals>"),
        ("<type>Phong</type>", "<type>Phnog</type>",
         "unknown shader type 'Phnog' (did you mean 'Phong'?); built-in shaders: Ambient, Phong, "
         "CookTorrance, ReflectionMap, Environment, NormalMapped, DispMapped; or put Phnog.wgsl "
         "or Phnog.vert + Phnog.frag in the shader directory (DIR, set with --shader-dir; names "
         "compare case-insensitively)"),
        ("<mesh>Sphere</mesh>", "<mesh>Shpere</mesh>",
         "object 'Earth' uses mesh 'Shpere', but no mesh of that name is declared (did you mean "
         "'Sphere'?); declared: Cube, Cylinder, Plane, SkyBox, Sphere, Teapot"),
        ("<scale>0.5 0.5 0.5</scale>", "<scael>0.5 0.5 0.5</scael>",
         "unknown element <scael> in object 'Earth' (did you mean <scale>?); expected one of "
         "<material>, <matrix>, <mesh>, <parent>, <rotation>, <scale>, <translation>"),
        ("<material>\n", "<materail>\n",
         "unknown element <materail> in <scene> (did you mean <material>?); expected one of "
         "<texture>, <cubemap>, <mesh>, <material>, <object>, <background>, <renderOrigin>"),
        ("<texture>EarthTexture</texture>", "<texture>EarthTexure</texture>",
         "material 'EarthMaterial' uses texture 'EarthTexure' as its diffuse input, but no "
         "texture of that name is declared (did you mean 'EarthTexture'?)"),
        ('<generator type="TexGenPlanetColor"/>', '<generator type="TexGenPlanetColour"/>',
         "unknown texture generator type 'TexGenPlanetColour' (did you mean 'TexGenPlanetColor'?)"),
    ],
)  # fmt: skip
def test_misspelt_names_in_a_scene_file_get_a_suggestion(tmp_path, old, new, message):
    path = _phong_with(tmp_path, old, new)
    if old == "<material>\n":  # the closing tag follows the opening one
        path.write_text(path.read_text().replace("</material>", "</materail>", 1))
    with pytest.raises(A4Error) as info:
        parse_file(path)
    got = info.value.detail.replace(str(tmp_path), "DIR")
    assert got.startswith(message), got


# --- item 3: a folder where one scene is expected ---------------------------------------------


@pytest.fixture()
def folders(tmp_path):
    """(a folder of one scene, a folder of two)."""
    one, two = tmp_path / "one", tmp_path / "two"
    for folder, names in ((one, ["TestScenePhong"]), (two, ["TestScenePhong", "TwoSpheresPhong"])):
        folder.mkdir()
        for name in names:
            shutil.copy(SCENES / f"{name}.xml", folder)
    return one, two


@pytest.mark.usefixtures("commands_share_the_browser")
def test_plan_and_export_take_a_folder_of_one_scene(capsys, folders, tmp_path):
    one, _ = folders
    code, out, err = run_cli(capsys, "plan", str(one))
    assert code == 0, err
    assert out.startswith(f"scene {one / 'TestScenePhong.xml'}")
    code, _, err = run_cli(capsys, "export", str(one), "-o", str(tmp_path / "page"),
                           "--size", "32x24")  # fmt: skip
    assert code == 0, err
    assert (tmp_path / "page" / "index.html").is_file()
    assert a4wgpu.load_scene(one).path == one / "TestScenePhong.xml"


@pytest.mark.parametrize("argv", [("plan",), ("export", "-o", "page"), ("view",)])
def test_a_folder_of_two_scenes_is_refused_by_name(capsys, folders, monkeypatch, argv):
    _, two = folders
    monkeypatch.chdir(two.parent)
    code, _, err = run_cli(capsys, argv[0], str(two), *argv[1:])
    assert code == 2
    assert err == (
        f"a4wgpu: error: this command takes one scene; {two} holds 2: TestScenePhong.xml, "
        "TwoSpheresPhong.xml; name one of them\n"
    )
    assert not (two.parent / "page").exists()


def test_the_api_says_which_call_takes_one_scene(folders):
    _, two = folders
    with pytest.raises(A4Error) as info:
        a4wgpu.load_scene(two)
    assert str(info.value).startswith("load_scene() takes one scene; ")
