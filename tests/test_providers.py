"""Providers and variants: only what a shader calls, only bindings for textures used."""

from __future__ import annotations

import re

from a4wgpu.plan import make_plan
from a4wgpu.resources.loader import ResourceCache
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.variants import Variant
from a4wgpu.shaders.wgsl import assemble_wgsl


def bindings(wgsl: str) -> list[str]:
    return re.findall(r"@group\(2\) @binding\((\d)\) var(?:<uniform>)? (\w+)", wgsl)


def test_constant_and_texture_providers():
    const = assemble_wgsl(
        Variant("Phong", "wgsl", (("diffuse", "constant"), ("specular", "constant")))
    )
    assert "return material.diffuseColor;" in const
    assert "texture_2d" not in const and "sampler" not in const
    assert bindings(const) == [("0", "material")]

    tex = assemble_wgsl(
        Variant("Phong", "wgsl", (("diffuse", "texture"), ("specular", "constant")))
    )
    assert "return textureSampleLevel(tDiffuse, sLinear, uv, 0.0);" in tex
    assert "return material.specularColor;" in tex
    assert bindings(tex) == [("0", "material"), ("1", "sLinear"), ("2", "tDiffuse")]


def test_uncalled_providers_are_absent(scenes_dir):
    scene = load_scene(scenes_dir / "TwoSpheresPhong.xml")
    plan = make_plan(scene)
    marker = next(m for m in plan.materials if m.name == "LightMarker")
    assert marker.variant.providers == (("diffuse", "constant"),)
    wgsl = assemble_wgsl(marker.variant)
    for absent in ("getSpecularColor", "getNormalColor", "getEnvironmentColor", "sLinear"):
        assert absent not in wgsl
    phong = next(m for m in plan.materials if m.name == "EarthPhong")
    assert phong.variant.providers == (("diffuse", "texture"), ("specular", "constant"))
    assert "getNormalColor" not in assemble_wgsl(phong.variant)


def test_pipelines_cached_by_variant_key(gpu, scenes_dir):
    scene = load_scene(scenes_dir / "TwoSpheresPhong.xml")
    gpu.prepare(scene, 32, 24)
    count = len(gpu.pipelines)
    gpu.prepare(scene, 32, 24)
    assert len(gpu.pipelines) == count
    # Two light markers share one material → one pipeline; the plan lists 3 distinct variants.
    assert len(make_plan(scene).pipelines) == 3


def test_unused_texture_never_decoded_and_no_cube_binding(gpu, scenes_dir):
    from a4wgpu.backends.gpu import GpuRenderer

    scene = load_scene(scenes_dir / "TestSceneCookTorrance.xml")
    assert "EarthTexture" in scene.textures  # declared, as in the course scene …
    fresh = GpuRenderer(gpu.device, ResourceCache())
    fresh.prepare(scene, 32, 24).render()
    assert fresh.resources.log == ["mesh Sphere"]  # … but never decoded
    plan = make_plan(scene)
    assert plan.textures() == [] and plan.cubemap() is None
    for variant in plan.pipelines:
        wgsl = assemble_wgsl(variant)
        assert "texture_cube" not in wgsl and "getEnvironmentColor" not in wgsl
        assert all(kind == "constant" for _, kind in variant.providers)
    assert "textures declared but unused (never decoded): EarthTexture" in plan.describe()
