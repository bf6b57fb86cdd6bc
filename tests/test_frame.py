"""One description of a frame (``backends/frame.py``): the GPU renderer, the numpy reference,
the web page and ``a4wgpu plan`` read the same draw list, and the vertex attributes have one
table (``shaders/attributes.py``) that the WGSL, the GPU layout and the page all follow."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import pytest

from a4wgpu.api import render
from a4wgpu.backends import frame
from a4wgpu.backends.glsl import GLSL
from a4wgpu.backends.gpu import GpuRenderer
from a4wgpu.plan import make_plan
from a4wgpu.scene.model import SHADERS
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders import attributes
from a4wgpu.shaders.providers import BUILTIN_PROVIDERS, called_providers
from a4wgpu.shaders.variants import Variant
from a4wgpu.shaders.wgsl import assemble_wgsl, scan_wgsl
from a4wgpu.web.bundle import build_bundle, camel_case

FLAGS = ["TANGENTS", "DISPLACED_NORMALS", "NO_NORMAL", "NO_UV"]


def test_every_consumer_reads_the_same_draw_list(gpu, scenes_dir):
    """The GPU frame's draws, the numpy draws, the page's draws and the plan's objects are the
    description's, in its order, with its meshes, variants' layouts and draw state."""
    scene = load_scene(scenes_dir / "TestSceneReflection.xml")
    described = gpu.describe(scene, 40, 30)
    prepared = gpu.prepare(scene, 40, 30)
    assert [d.mesh for d in prepared.draws] == [d.mesh for d in described.drawn]
    assert [d.attributes for d in prepared.draws] == [d.variant.attributes for d in described.drawn]
    from a4wgpu.backends import numpy as numpy_backend

    cpu = numpy_backend.prepare(scene, 40, 30)
    assert cpu.states == [d.state for d in described.drawn]
    assert [d.obj.name for d, _ in cpu.draws] == [d.name for d in described.drawn]
    plan = make_plan(scene, size=(40, 30))
    assert [o.name for o in plan.objects] == [d.name for d in described.draws]
    page = build_bundle(scene, 40, 30).description
    assert [d["name"] for d in page["draws"]] == [d.name for d in described.draws]
    for d in page["draws"]:
        ours = next(x for x in described.draws if x.name == d["name"])
        shipped = page["pipelines"][d["pipeline"]]["state"]
        assert shipped == camel_case(frame.pipeline_state(ours.state, ours.layout))
    assert page["sampler"] == {
        "magFilter": "linear", "minFilter": "linear", "mipmapFilter": "nearest",
        "addressModeU": "clamp-to-edge", "addressModeV": "clamp-to-edge",
        "addressModeW": "clamp-to-edge",
    }  # fmt: skip


def test_the_mirrored_twin_is_the_clockwise_state(tmp_path, scenes_dir):
    scene = load_scene(scenes_dir / "TestScenePhong.xml")
    obj = scene.drawables()[0]
    mirrored = with_world(scene, obj.name, np.diag([-1.0, 1, 1, 1]) @ obj.world)
    faces = {d.name: d.state.front_face for d in frame.describe_frame(mirrored, 40, 30).draws}
    assert faces[obj.name] == "cw"
    assert {f for n, f in faces.items() if n != obj.name} == {"ccw"}


def with_world(scene, name, world):
    """``scene`` with object ``name``'s world matrix replaced."""
    objects = tuple(
        dataclasses.replace(o, world=world) if o.name == name else o for o in scene.objects
    )
    return dataclasses.replace(scene, objects=objects)


def test_culled_objects_are_listed_with_the_reason(scenes_dir):
    scene = load_scene(scenes_dir / "TestScenePhong.xml")
    away = np.eye(4)
    away[:3, 3] = (0.0, 0.0, 1e4)  # far behind the camera
    obj = scene.drawables()[0]
    moved = with_world(scene, obj.name, away @ obj.world)
    described = frame.describe_frame(moved, 40, 30)
    culled = {d.name: d.culled for d in described.draws if d.culled}
    assert culled == {obj.name: frame.OUTSIDE_VIEW}
    assert described.draws[0].material_bytes is None and not described.draws[0].built
    # From a camera that sees it, the same description draws it, its uniforms now packed.
    camera = dataclasses.replace(scene.camera, world=away @ scene.camera.world)
    seen = described.for_camera(camera)
    assert seen.draws[0].culled is None and seen.draws[0].built


@pytest.mark.parametrize("shader", SHADERS)
def test_the_declared_providers_are_what_both_shader_texts_call(shader):
    """numpy's variants come from BUILTIN_PROVIDERS, not from a shader's text: the WGSL and the
    GLSL of every built-in shader, under every flag, call exactly those providers."""
    for n in range(len(FLAGS) + 1):
        for flags in itertools.combinations(FLAGS, n):
            f = frozenset(flags)
            assert tuple(called_providers(scan_wgsl(shader, None, f))) == BUILTIN_PROVIDERS[shader]
            assert (
                tuple(called_providers(GLSL.scan_source(shader, None, f)))
                == (BUILTIN_PROVIDERS[shader])
            )


def test_numpy_reads_no_shader_text(scenes_dir, monkeypatch):
    from a4wgpu.backends import wgsl as wgsl_backend

    def refuse(*_):
        raise AssertionError("the float64 reference read the WGSL")

    scene = load_scene(scenes_dir / "TestSceneNormalMapped.xml")
    before = render(scene, (32, 24), backend="numpy")
    monkeypatch.setattr(wgsl_backend, "scan_wgsl", refuse)
    assert np.array_equal(render(scene, (32, 24), backend="numpy"), before)


def test_a_new_attribute_is_one_row_of_the_table(gpu, scenes_dir, monkeypatch):
    """One row added to ``ATTRIBUTES`` (an attribute no shader reads, streamed always): the
    WGSL's VertexInput, the GPU pipeline's vertex buffers, the page's and the plan's streams
    all carry it at the next location, and the picture is unchanged."""
    scene = load_scene(scenes_dir / "TestScenePhong.xml")
    before = render(scene, (32, 24))
    row = attributes.Attribute("vExtra", "vec3<f32>", "float32x3", 12, source="normals")
    monkeypatch.setitem(attributes.ATTRIBUTES, "vExtra", row)
    variant = Variant("Phong", "wgsl", (("diffuse", "constant"), ("specular", "constant")))
    assert variant.attributes[-1] == "vExtra"
    location = len(variant.attributes) - 1
    assert f"@location({location}) vExtra: vec3<f32>," in assemble_wgsl(variant)
    fresh = GpuRenderer(gpu.device)  # its pipelines are built with the new layout
    described = fresh.describe(scene, 32, 24)
    layout = described.draws[0].layout
    assert layout[-1] == frame.VertexAttribute("vExtra", "float32x3", 12, location)
    prepared = fresh.prepare(scene, 32, 24)
    assert all(len(d.buffers) == len(d.attributes) for d in prepared.draws)
    assert np.array_equal(prepared.render(), before)
    page = build_bundle(scene, 32, 24).description
    shipped = page["pipelines"][0]["state"]["buffers"][-1]
    assert shipped["attributes"] == [
        {"format": "float32x3", "offset": 0, "shaderLocation": location}
    ]
    assert len(page["draws"][0]["vertex"]) == len(layout)
    assert f"vExtra (float32x3 @location({location}))" in make_plan(scene).describe()


def test_the_numpy_draw_state_is_the_gpus(gpu, scenes_dir):
    """The float64 reference rasterises with the very draw state the GPU pipelines are built
    with: culling, winding, depth test, target and sample count."""
    scene = load_scene(scenes_dir / "TestScenePhong.xml")
    from a4wgpu.backends import numpy as numpy_backend

    for fmt, samples in (("rgba8unorm", 1), ("rgba16float", 4)):
        gpu_states = [d.state for d in gpu.describe(scene, 16, 12, target_format=fmt,
                                                    sample_count=samples).drawn]  # fmt: skip
        cpu = numpy_backend.prepare(scene, 16, 12, target_format=fmt, sample_count=samples)
        assert cpu.states == gpu_states
        assert {(s.target_format, s.sample_count) for s in cpu.states} == {(fmt, samples)}
