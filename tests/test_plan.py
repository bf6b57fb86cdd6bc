"""``a4wgpu plan`` shows what a frame streams, binds, draws and leaves out; each variant streams
only the attributes its shaders read and binds only what they use, with the same picture."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from a4wgpu.backends import frame
from a4wgpu.backends.gpu import GpuRenderer
from a4wgpu.cli import main
from a4wgpu.commands import bundled_scenes
from a4wgpu.plan import make_plan
from a4wgpu.scene.parser import load_scene

PRUNING = frozenset({"NO_NORMAL", "NO_UV"})


def unpruned(derive):
    """``derive_variant`` with every variant streaming position, normal and uv and binding the
    Material block."""

    def variant(*args, **kwargs):
        v = derive(*args, **kwargs)
        return dataclasses.replace(v, flags=v.flags - PRUNING, material_uniform=True)

    return variant


def test_ambient_streams_no_normal_and_no_uv(scenes_dir):
    plan = make_plan(load_scene(scenes_dir / "TestScenePhong.xml"))
    ambient = next(m for m in plan.materials if m.name == "Ambient")
    assert ambient.variant.attributes == ("vPosition",)
    text = plan.describe()
    block = text[text.index("  Ambient/wgsl") :].split("\n")
    assert block[2] == "      streams: vPosition (float32x3 @location(0))"
    assert block[3] == "      varyings: worldPos"
    assert block[4] == (
        "      binds: @group(0) Frame; @group(1) Object; @group(2) @binding(0) uniform Material"
    )
    # A textured Ambient reads its uv: that one streams it (at location 1, after the position).
    textured = dataclasses.replace(
        plan.scene.materials["Ambient"], diffuse=plan.scene.materials["EarthMaterial"].diffuse
    )
    scene = dataclasses.replace(plan.scene, materials={**plan.scene.materials, "Ambient": textured})
    again = next(m for m in make_plan(scene).materials if m.name == "Ambient")
    assert again.variant.attributes == ("vPosition", "vUV")


def test_the_sky_and_the_mirror_bind_no_material_block(scenes_dir):
    plan = make_plan(load_scene(scenes_dir / "TestSceneReflection.xml"))
    for m in plan.materials:
        assert not m.variant.material_uniform
        assert all("uniform Material" not in row for row in m.bindings())
    mirror = next(m.variant for m in plan.materials if m.variant.shader == "ReflectionMap")
    sky = next(m.variant for m in plan.materials if m.variant.shader == "Environment")
    assert mirror.attributes == ("vPosition", "vNormal") and sky.attributes == ("vPosition",)


@pytest.mark.parametrize("path", bundled_scenes(), ids=lambda p: p.stem)
def test_pruned_variants_render_the_unpruned_picture(gpu, path, monkeypatch):
    scene = load_scene(path)
    pruned = gpu.prepare(scene, 40, 30, target_format="rgba32float")
    monkeypatch.setattr(frame, "derive_variant", unpruned(frame.derive_variant))
    unpruned_gpu = GpuRenderer(gpu.device, gpu.resources)
    full = unpruned_gpu.prepare(scene, 40, 30, target_format="rgba32float")
    assert any(len(a.attributes) < len(b.attributes) for a, b in zip(pruned.draws, full.draws))
    image = pruned.render()
    assert np.array_equal(image, full.render()) and image[..., :3].max() > 0.05


def test_plan_of_every_bundled_scene_lists_streams_and_binds(capsys):
    for path in bundled_scenes():
        assert main(["plan", str(path)]) == 0
        out = capsys.readouterr().out
        pipelines = out.count("\n  ") and out.split("pipelines (")[1].split(")")[0]
        assert out.count("      streams: vPosition (float32x3 @location(0))") == int(pipelines)
        assert out.count("      binds: @group(0) Frame; @group(1) Object") == int(pipelines)


def test_plan_lod_culling_lights_and_stand_ins(tmp_path, scenes_dir, capsys):
    lights = "".join(
        f'<object><name>L{i}</name><data type="SceneLight"><translation>{i} 2 2</translation>'
        "</data></object>"
        for i in range(17)
    )
    dark = '<object><name>Off</name><data type="SceneLight"><intensity>0 0 0</intensity></data>'
    path = tmp_path / "p.xml"
    path.write_text(
        "<scene><mesh><name>Fine</name><data><generator type='MeshGenSphere'><divLongitude>200"
        "</divLongitude><divLatitude>150</divLatitude></generator></data></mesh>"
        "<material><name>Flat</name><data><type>Ambient</type></data></material>"
        "<object><name>Ball</name><data><mesh>Fine</mesh><material>Flat</material>"
        "<scale>0.1 0.1 0.1</scale></data></object>"
        "<object><name>Behind</name><data><mesh>Fine</mesh><translation>0 0 20</translation>"
        f"</data></object>{lights}{dark}</object>"
        '<object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>'
        "</data></object></scene>"
    )
    assert main(["plan", str(path), "--size", "64x48", "--lod", "auto"]) == 0
    out, err = capsys.readouterr()
    assert "ignoring L16" in err
    assert "(backend wgsl, 64x48, --lod auto)" in out
    assert "objects (1 drawn, 1 outside the view frustum): 59,600 triangles declared" in out
    assert (
        "  Ball: mesh Fine (MeshGenSphere 200×150), 59,600 triangles, drawn as MeshGenSphere" in out
    )
    assert "  Behind: not drawn (outside the view frustum)" in out
    assert "lights: 16 reach the shaders" in out
    assert "lights dropped: Off (zero intensity), L16 (beyond 16)" in out
    # A stand-in for a texture no drawn material reads is not "used".
    assert main(["plan", str(scenes_dir / "TestSceneCookTorrance.xml")]) == 0
    out = capsys.readouterr().out
    assert "stand-ins (file not found, its generator used)" not in out
    assert (
        "stand-ins declared but not used (file not found, nothing generated):\n  EarthTexture"
        in out
    )
