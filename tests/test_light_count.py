"""The light count as a constant of the variant (``const NUM_LIGHTS``): the same picture, bit
for bit, as the loop over the uniform ``frame.numLights``; one pipeline per count, cached."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from a4wgpu.backends.gpu import GpuRenderer
from a4wgpu.backends.wgsl import WgslBackend
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.wgsl import assemble_wgsl


class UniformCount(WgslBackend):
    """The WGSL backend with the light count read from the uniform, as before."""

    def source_text(self, variant):
        return super().source_text(dataclasses.replace(variant, lights=None))

    def create_modules(self, device, variant):
        return super().create_modules(device, dataclasses.replace(variant, lights=None))


@pytest.mark.parametrize(
    "name",
    ["TestScenePhong", "TestSceneCookTorrance", "TestSceneNormalMapped", "TestSceneDispMapped"],
)
def test_the_constant_count_renders_the_uniform_counts_picture(gpu, scenes_dir, name):
    scene = load_scene(scenes_dir / f"{name}.xml")
    assert len(scene.lights) >= 1
    variants = [d.variant for d in gpu.describe(scene, 8, 8, target_format="rgba32float").draws]
    lit = [v for v in variants if v.shader not in ("Ambient", "Environment", "ReflectionMap")]
    assert lit and all(v.lights == len(scene.lights) for v in lit)
    assert all(v.lights is None for v in variants if v not in lit)
    code = assemble_wgsl(lit[0])
    assert f"const NUM_LIGHTS: i32 = {len(scene.lights)};" in code
    assert "frame.numLights" not in code
    uniform = GpuRenderer(gpu.device, gpu.resources, shader_backends={"wgsl": UniformCount()})
    assert "frame.numLights" in uniform.shader_backend("wgsl").source_text(lit[0])
    a = gpu.prepare(scene, 40, 30, target_format="rgba32float").render()
    b = uniform.prepare(scene, 40, 30, target_format="rgba32float").render()
    assert np.array_equal(a, b) and np.isfinite(a).all() and a[..., :3].max() > 0.1


def test_one_pipeline_per_count_cached(gpu, scenes_dir):
    scene = load_scene(scenes_dir / "TestScenePhong.xml")
    fewer = dataclasses.replace(scene, lights=scene.lights[:1])
    first = gpu.prepare(scene, 8, 8).draws[0].pipeline
    other = gpu.prepare(fewer, 8, 8).draws[0].pipeline
    assert other is not first  # another count, another pipeline
    assert gpu.prepare(scene, 8, 8).draws[0].pipeline is first  # back: the cached one
    assert gpu.prepare(fewer, 8, 8).draws[0].pipeline is other
