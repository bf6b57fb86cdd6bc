"""The assembled WGSL under review (naga's practice): each built-in shader's text, constant and
textured, is committed under tests/snapshots/wgsl/ and a change must update it on purpose.
Set ``A4WGPU_UPDATE_SNAPSHOTS=1`` to rewrite them.  Also: errors point at the file a person
wrote, not at the assembled module."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from a4wgpu.errors import ShaderError
from a4wgpu.scene.model import SHADERS
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.providers import called_providers
from a4wgpu.shaders.variants import NORMAL_FREE, UV_THROUGH_PROVIDERS, Variant
from a4wgpu.shaders.wgsl import assemble_wgsl, scan_wgsl

SNAPSHOTS = Path(__file__).parent / "snapshots" / "wgsl"
CASES = [(s, "constant", frozenset()) for s in SHADERS] + [
    (s, "texture", frozenset()) for s in SHADERS if s not in ("Environment", "ReflectionMap")
]
CASES += [
    ("NormalMapped", "texture", frozenset({"TANGENTS"})),
    ("DispMapped", "texture", frozenset({"DISPLACED_NORMALS"})),
]


def variant(shader: str, inputs: str, flags: frozenset[str]) -> Variant:
    text = scan_wgsl(shader, None, flags)
    slots = called_providers(text)
    kinds = {"environment": "cube"}
    lights = 2 if "i < num_lights()" in text else None  # the lit shaders: two lights, a const
    providers = tuple((s, kinds.get(s, inputs)) for s in slots)
    if shader in NORMAL_FREE:  # as derive_variant streams them
        flags = flags | {"NO_NORMAL"}
    if shader in UV_THROUGH_PROVIDERS and "texture" not in dict(providers).values():
        flags = flags | {"NO_UV"}
    return Variant(shader, "wgsl", providers, flags, lights=lights)


@pytest.mark.parametrize(("shader", "inputs", "flags"), CASES)
def test_assembled_wgsl_snapshot(shader, inputs, flags):
    name = ".".join([shader, inputs, *sorted(flags), "wgsl"])
    text = assemble_wgsl(variant(shader, inputs, flags))
    path = SNAPSHOTS / name
    if os.environ.get("A4WGPU_UPDATE_SNAPSHOTS") == "1":
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    assert path.is_file(), f"missing snapshot {path}; run with A4WGPU_UPDATE_SNAPSHOTS=1"
    assert text == path.read_text(encoding="utf-8"), (
        f"the assembled WGSL of {name} changed; review the diff and rerun with "
        "A4WGPU_UPDATE_SNAPSHOTS=1 to accept it"
    )


def test_wgsl_error_reported_at_the_users_line(gpu, tmp_path, scenes_dir):
    source = (scenes_dir.parent / "wgsl" / "CookTorrance.wgsl").read_text()
    lines = source.splitlines()
    row = next(i for i, line in enumerate(lines) if "let kd = getDiffuseColor" in line)
    lines[row] = lines[row].replace(".rgb;", ".rgbx;")
    (tmp_path / "MyPhong.wgsl").write_text("\n".join(lines) + "\n")
    xml = (scenes_dir / "TestSceneCookTorrance.xml").read_text()
    scene_path = tmp_path / "s.xml"
    scene_path.write_text(xml.replace("<type>Phong</type>", "<type>MyPhong</type>"))
    scene = load_scene(scene_path)
    with pytest.raises(ShaderError) as info:
        gpu.prepare(scene, 16, 12)
    column = lines[row].index(".rgbx") + 2  # naga points at the accessor, 1-based
    assert (info.value.file, info.value.line, info.value.column) == (
        str(tmp_path / "MyPhong.wgsl"),
        row + 1,
        column,
    )
    assert str(info.value).startswith(
        f"{tmp_path / 'MyPhong.wgsl'}:{row + 1}:{column}: WGSL error in the MyPhong shader: "
        "invalid field accessor `rgbx`"
    )


# --- the one template syntax: #include with parameters ------------------------------------------


def _template_tree(tmp_path: Path) -> Path:
    """A chunks/ folder beside a providers/ one holding a two-parameter template."""
    (tmp_path / "chunks").mkdir()
    (tmp_path / "providers").mkdir()
    (tmp_path / "providers" / "pick.wgsl").write_text(
        "fn GETTER() -> f32 { return VALUE; }  // GETTERS and XVALUE stay: whole words only\n"
    )
    return tmp_path / "chunks"


def test_an_include_with_parameters_pastes_the_template_once_per_set_of_values(tmp_path):
    from a4wgpu.shaders.preprocess import preprocess_mapped

    chunks = _template_tree(tmp_path)
    shader = tmp_path / "s.wgsl"
    shader.write_text(
        "#include <providers/pick> GETTER=getA VALUE=1.0\n"
        "#include <providers/pick> GETTER=getB VALUE=2.0\n"
        "#include <providers/pick> GETTER=getA VALUE=1.0\n"
    )
    text, origins = preprocess_mapped(shader, chunks, frozenset())
    assert text == (
        "fn getA() -> f32 { return 1.0; }  // GETTERS and XVALUE stay: whole words only\n\n"
        "fn getB() -> f32 { return 2.0; }  // GETTERS and XVALUE stay: whole words only\n\n"
    )
    assert origins[0] == (str(tmp_path / "providers" / "pick.wgsl"), 1)  # errors: the template


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("#include <providers/pick> GETTER=getA VALUE=1.0 COLOUR=red",
         "#include <providers/pick>: {pick} has no COLOUR to replace"),
        ("#include <providers/pick> GETTER getA",
         "#include needs <name> and optional KEY=value words, got '<providers/pick> GETTER getA'"),
        ("#include <providers/missing>", "#include <providers/missing>: no chunk"),
    ],
)  # fmt: skip
def test_a_wrong_include_is_an_error_at_its_line(tmp_path, line, message):
    from a4wgpu.shaders.preprocess import preprocess

    chunks = _template_tree(tmp_path)
    shader = tmp_path / "s.wgsl"
    shader.write_text("// a shader\n" + line + "\n")
    with pytest.raises(ShaderError) as info:
        preprocess(shader, chunks, frozenset())
    assert message.format(pick=tmp_path / "providers" / "pick.wgsl") in str(info.value)
    assert (info.value.file, info.value.line) == (str(shader), 2)


def test_provider_templates_use_no_other_placeholder_syntax():
    """wgsl/ speaks one template language: the preprocessor's (no ``$name`` of string.Template)."""
    from a4wgpu.shaders.sources import source_dir

    sources = sorted(source_dir("wgsl").rglob("*.wgsl"))
    assert sources and not [p.name for p in sources if "$" in p.read_text()]
