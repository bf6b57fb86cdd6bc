"""Bad scene input: each case gets one clear message naming file, line, problem and fix."""

from __future__ import annotations

import pytest

from a4wgpu.cli import main
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene

CAMERA = '<object><name>Cam</name><data type="SceneCamera"/></object>'


def load_text(tmp_path, text: str):
    path = tmp_path / "bad.xml"
    path.write_text(text)
    return path, load_scene(path)


def message(tmp_path, text: str) -> str:
    path = tmp_path / "bad.xml"
    path.write_text(text)
    with pytest.raises(A4Error) as info:
        load_scene(path)
    return str(info.value).replace(str(path), "FILE").replace(str(tmp_path), "DIR")


def scene(*lines: str) -> str:
    """A scene whose body lines start at line 2 (the camera goes last)."""
    return "<scene>\n" + "\n".join(lines) + f"\n{CAMERA}\n</scene>\n"


def test_malformed_xml(tmp_path):
    text = "<scene>\n<material><name>M</name>\n</scene>\n"
    assert message(tmp_path, text) == "FILE:3: malformed XML (mismatched tag); fix the markup there"


def test_wrong_root(tmp_path):
    assert message(tmp_path, "<world/>") == "FILE:1: the root element is <world>, expected <scene>"


def test_unknown_element(tmp_path):
    assert message(tmp_path, scene("<light/>")) == (
        "FILE:2: unknown element <light> in <scene>; expected one of <texture>, <cubemap>, "
        "<mesh>, <material>, <object>, <background>, <renderOrigin>"
    )


def test_unknown_object_element_hints_at_camera(tmp_path):
    text = scene("<object><name>O</name><data>", "<exposure>2</exposure></data></object>")
    assert message(tmp_path, text) == (
        "FILE:3: unknown element <exposure> in object 'O' (it belongs to a camera: "
        '<data type="SceneCamera">); expected one of <material>, <matrix>, <mesh>, <parent>, '
        "<rotation>, <scale>, <translation>"
    )


def test_unknown_generator_type(tmp_path):
    text = scene('<mesh><name>X</name><data><generator type="MeshGenTorus"/></data></mesh>')
    assert message(tmp_path, text) == (
        "FILE:2: unknown mesh generator type 'MeshGenTorus'; known types: MeshGenCube, "
        "MeshGenCylinder, MeshGenPlane, MeshGenSkyBox, MeshGenSphere, MeshGenTeapot "
        "(short names, or prefixed with cs4620.…)"
    )


def test_unknown_shader_type(tmp_path):
    text = scene("<material><name>M</name><data>", "<type>Glass</type></data></material>")
    assert message(tmp_path, text) == (
        "FILE:3: unknown shader type 'Glass'; built-in shaders: Ambient, Phong, CookTorrance, "
        "ReflectionMap, Environment, NormalMapped, DispMapped; or put Glass.wgsl or Glass.vert "
        "+ Glass.frag in the shader directory (DIR, set with --shader-dir; names compare "
        "case-insensitively)"
    )


def test_missing_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("A4WGPU_ASSET_PATH", raising=False)
    text = scene("<texture><name>T</name>", "<data><file>earth.png</file></data></texture>",
                 "<material><name>M</name><data><diffuse><texture>T</texture></diffuse></data>"
                 "</material><object><name>O</name><data><mesh>Sphere</mesh>"
                 "<material>M</material></data></object>")  # fmt: skip
    assert message(tmp_path, text) == (  # the scene's folder is the current one: listed once
        "FILE:3: file 'earth.png' not found (looked in: DIR); fix the path or add its "
        "folder to the asset path (--asset-path or A4WGPU_ASSET_PATH)"
    )


def test_undeclared_material(tmp_path):
    text = scene("<object><name>O</name><data><mesh>Sphere</mesh>",
                 "<material>Shiny</material></data></object>")  # fmt: skip
    assert message(tmp_path, text) == (
        "FILE:3: object 'O' uses material 'Shiny', but no material of that name is declared; "
        "declared: Generic"
    )


def test_undeclared_texture(tmp_path):
    text = scene("<material><name>M</name><data>",
                 "<diffuse><texture>Earth</texture></diffuse></data></material>")  # fmt: skip
    assert message(tmp_path, text) == (
        "FILE:2: material 'M' uses texture 'Earth' as its diffuse input, but no texture of that "
        "name is declared; declared: Checker Board, NormalMapped, UV"
    )


@pytest.mark.parametrize(
    ("element", "fix"),
    [
        ("<mesh></mesh>", "<mesh> is empty; name a declared or built-in mesh (e.g. Sphere)"),
        ("<mesh>Sphere</mesh><material/>", "<material> is empty; name a declared material"),
        ("<mesh>Sphere</mesh><parent> </parent>",
         "<parent> is empty; name the object this one hangs from"),
    ],
)  # fmt: skip
def test_empty_naming_element_says_what_it_should_name(tmp_path, element, fix):
    text = scene(f"<object><name>O</name><data>{element}</data></object>")
    assert message(tmp_path, text) == f"FILE:2: {fix}"


def test_non_numeric_value(tmp_path):
    text = scene("<object><name>O</name><data>", "<translation>1 x 3</translation></data></object>")
    assert message(tmp_path, text) == "FILE:3: <translation>: 'x' is not a number"


def test_wrong_component_count(tmp_path):
    text = scene("<object><name>O</name><data>", "<translation>1 2</translation></data></object>")
    assert message(tmp_path, text) == "FILE:3: <translation> needs 3 numbers, got 2 ('1 2')"


def test_negative_roughness(tmp_path):
    text = scene("<material><name>M</name><data><type>CookTorrance</type>",
                 "<roughness>-0.1</roughness></data></material>")  # fmt: skip
    assert message(tmp_path, text) == "FILE:3: <roughness> of material 'M' must be ≥ 0, got -0.1"


@pytest.mark.parametrize("value", ["nan", "inf", "-Infinity"])
def test_nan_and_inf_rejected(tmp_path, value):
    text = scene(
        "<material><name>M</name><data>", f"<shininess>{value}</shininess></data></material>"
    )
    assert message(tmp_path, text) == f"FILE:3: <shininess>: '{value}' is not a finite number"


def test_color_out_of_range(tmp_path):
    text = scene("<material><name>M</name><data>",
                 "<diffuse><color>300 0 0 255</color></diffuse></data></material>")  # fmt: skip
    assert message(tmp_path, text) == (
        "FILE:3: <color> components are integers 0..255, got '300 0 0 255' (in <diffuse> of "
        "material 'M')"
    )


def test_generator_parameter_checked(tmp_path):
    text = scene('<mesh><name>S</name><data><generator type="MeshGenSphere">',
                 "<divLatitude>zero</divLatitude></generator></data></mesh>")  # fmt: skip
    assert message(tmp_path, text) == (
        "FILE:3: <divLatitude> of MeshGenSphere in mesh 'S': expected an integer, got 'zero'"
    )


def test_duplicate_names_and_parent_cycle(tmp_path):
    dup = scene("<material><name>M</name><data/></material>",
                "<material><name>M</name><data/></material>")  # fmt: skip
    assert message(tmp_path, dup) == (
        "FILE:3: duplicate material name 'M' (first declared at line 2); give each material its "
        "own name"
    )
    cycle = scene("<object><name>A</name><data><parent>B</parent></data></object>",
                  "<object><name>B</name><data><parent>A</parent></data></object>")  # fmt: skip
    assert message(tmp_path, cycle) == (
        "FILE:3: <parent> chain forms a cycle (A → B → A); an object cannot be its own ancestor"
    )


def test_entities_refused(tmp_path):
    bomb = '<?xml version="1.0"?>\n<!DOCTYPE scene [<!ENTITY a "aaaaaaaa">]>\n<scene>&a;</scene>'
    assert message(tmp_path, bomb) == (
        "FILE:2: refused: the file has a DTD (<!DOCTYPE …>); scene files must not declare "
        "entities or DTDs — remove the <!DOCTYPE> block"
    )


def test_no_camera(tmp_path):
    assert message(tmp_path, "<scene/>") == (
        'FILE: the scene has no camera; add <object><name>Camera</name><data type="SceneCamera">'
        "<translation>0 0 10</translation></data></object>"
    )


def test_cli_exit_code_2_no_traceback(tmp_path, capsys):
    path = tmp_path / "bad.xml"
    path.write_text("<scene><oops></scene>")
    assert main(["render", str(path), "-o", f"{tmp_path / 'out'}/"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert err.startswith(f"a4wgpu: error: {path}:1: malformed XML (mismatched tag)")
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())
