"""The renderer's caches: keyed by the assembled shader source, one slot per file, bounded."""

from __future__ import annotations

import gc
import os
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import a4wgpu
from a4wgpu.resources.loader import SlotCache

ROOT = Path(__file__).resolve().parents[1]

SCENE = """<scene>
  <texture><name>Tex</name><data><file>tex.png</file></data></texture>
  <material><name>Mine</name><data><type>Toon</type>
    <diffuse><color>51 102 153 255</color></diffuse></data></material>
  <material><name>Textured</name><data><type>Ambient</type>
    <diffuse><texture>Tex</texture></diffuse></data></material>
  <mesh><name>Ball</name><data><generator type="MeshGenSphere"/></data></mesh>
  <object><name>Left</name><data><mesh>Ball</mesh><material>Mine</material>
    <translation>-1.2 0 0</translation></data></object>
  <object><name>Right</name><data><mesh>Ball</mesh><material>Textured</material>
    <translation>1.2 0 0</translation></data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>
    <perspective>0.01 0.01</perspective></data></object>
</scene>"""

WGSL_TOON = """#include <interface>
#include <providers>
#include <surface>

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    return surface_varyings(in.vPosition.xyz, in.vNormal, in.vUV);
}

@fragment
fn fs_main(v: Varyings) -> @location(0) vec4<f32> {
    return vec4<f32>(COLOR, 1.0);
}
"""

GLSL_TOON_FRAG = """#version 120
varying vec3 worldPos;
varying vec3 worldNormal;
varying vec2 uv;

void main() {
    gl_FragColor = vec4(COLOR, 1.0);
}
"""


def _write_scene(tmp_path, texel=(255, 0, 0)):
    (tmp_path / "scene.xml").write_text(SCENE)
    _write_texture(tmp_path, texel)
    (tmp_path / "Toon.vert").write_text((ROOT / "glsl_ref" / "Ambient.vert").read_text())
    return tmp_path / "scene.xml"


def _write_texture(tmp_path, texel, stamp=None):
    path = tmp_path / "tex.png"
    Image.fromarray(np.full((4, 4, 3), texel, np.uint8)).save(path)
    if stamp is not None:  # a distinct mtime even where the clock is coarse
        os.utime(path, ns=(stamp, stamp))


def _write_toon(tmp_path, backend, color):
    if backend == "wgsl":
        (tmp_path / "Toon.wgsl").write_text(WGSL_TOON.replace("COLOR", color))
    else:
        (tmp_path / "Toon.frag").write_text(GLSL_TOON_FRAG.replace("COLOR", color))


def _centres(image):
    """(left sphere's centre pixel, right sphere's) of a 64x32 render."""
    return tuple(int(c) for c in image[16, 26, :3]), tuple(int(c) for c in image[16, 38, :3])


@pytest.mark.parametrize("backend", ["wgsl", "glsl"])
def test_editing_a_user_shader_between_renders_gives_the_new_image(tmp_path, backend, gpu):
    path = _write_scene(tmp_path)
    _write_toon(tmp_path, backend, "vec3(1.0, 0.0, 0.0)" if backend == "glsl" else
                "vec3<f32>(1.0, 0.0, 0.0)")  # fmt: skip
    first = a4wgpu.render(a4wgpu.load_scene(path), (64, 32), backend=backend)
    _write_toon(tmp_path, backend, "vec3(0.0, 1.0, 0.0)" if backend == "glsl" else
                "vec3<f32>(0.0, 1.0, 0.0)")  # fmt: skip
    second = a4wgpu.render(a4wgpu.load_scene(path), (64, 32), backend=backend)
    assert _centres(first)[0] == (255, 0, 0)
    assert _centres(second)[0] == (0, 255, 0)
    # an unchanged source reuses its pipeline: one per variant, not one per render
    again = a4wgpu.render(a4wgpu.load_scene(path), (64, 32), backend=backend)
    assert _centres(again)[0] == (0, 255, 0)
    # this test's Toon only: the session's renderer also keeps other tests' Toon shaders
    toon = [v for v in gpu.pipelines._items if v.shader == "Toon" and v.backend == backend
            and v.shader_file is not None and v.shader_file.parent == tmp_path]  # fmt: skip
    assert len(toon) == 1


def _gpu_objects() -> dict[str, int]:
    import wgpu

    gc.collect()
    counts = wgpu.diagnostics.object_counts.get_dict()
    return {k: v["count"] for k, v in counts.items() if k != "total"}


def test_a_hundred_reloads_keep_gpu_objects_and_decodes_constant(tmp_path, gpu):
    path = _write_scene(tmp_path)
    _write_toon(tmp_path, "wgsl", "vec3<f32>(1.0, 0.0, 0.0)")
    a4wgpu.render(a4wgpu.load_scene(path), (64, 32))
    _write_texture(tmp_path, (0, 0, 255), stamp=10**18)
    a4wgpu.render(a4wgpu.load_scene(path), (64, 32))
    before, decoded = _gpu_objects(), len(gpu.resources)
    for i in range(100):
        texel = (i, 255 - i, 7)
        _write_texture(tmp_path, texel, stamp=10**18 + (i + 1) * 10**9)
        _write_toon(tmp_path, "wgsl", f"vec3<f32>({i / 255:.6f}, 0.0, 0.0)")
        image = a4wgpu.render(a4wgpu.load_scene(path), (64, 32))
        left, right = _centres(image)
        assert right == texel  # the file's new version is drawn ...
        assert abs(left[0] - i) <= 1 and left[1:] == (0, 0)  # ... and the shader's
    assert _gpu_objects() == before  # ... and the old ones are gone
    assert len(gpu.resources) == decoded


def test_slot_cache_replaces_a_version_and_drops_the_least_recently_used():
    built = []

    def build(value):
        return lambda: built.append(value) or value

    cache = SlotCache(2)
    assert cache.get("a", 1, build("a1")) == "a1"
    assert cache.get("a", 1, build("again")) == "a1"  # same version: cached
    assert cache.get("a", 2, build("a2")) == "a2"  # new version replaces the old
    assert len(cache) == 1
    cache.get("b", 1, build("b1"))
    cache.get("a", 2, build("unused"))  # touch a: b is now the least recently used
    cache.get("c", 1, build("c1"))
    assert len(cache) == 2
    assert cache.get("a", 2, build("no")) == "a2"
    assert cache.get("b", 1, build("b1 rebuilt")) == "b1 rebuilt"
    assert built == ["a1", "a2", "b1", "c1", "b1 rebuilt"]


@pytest.mark.parametrize("backend", ["wgsl", "glsl"])
def test_an_unchanged_shader_is_not_assembled_again_and_an_edit_is_seen(
    tmp_path, backend, gpu, monkeypatch
):
    """The pipeline's version is the sources' content: a second render of an unchanged scene
    assembles (translates) nothing; an edit of the same size and modification time — two saves
    within one timestamp tick — still gives the new image."""
    from a4wgpu.backends import glsl, wgsl

    calls = []
    patched = ((wgsl, "assemble_wgsl"), (wgsl, "assemble_wgsl_mapped"), (glsl, "translate_variant"))
    for module, name in patched:
        real = getattr(module, name)
        monkeypatch.setattr(
            module, name, lambda *a, _real=real, **k: calls.append(1) or _real(*a, **k)
        )
    path = _write_scene(tmp_path)
    red, green = (("vec3(1.0, 0.0, 0.0)", "vec3(0.0, 1.0, 0.0)") if backend == "glsl" else
                  ("vec3<f32>(1.0, 0.0, 0.0)", "vec3<f32>(0.0, 1.0, 0.0)"))  # fmt: skip
    _write_toon(tmp_path, backend, red)
    shader = tmp_path / ("Toon.wgsl" if backend == "wgsl" else "Toon.frag")
    stamp = time.time_ns()  # a save just now: within the file system's timestamp tick
    os.utime(shader, ns=(stamp, stamp))
    first = a4wgpu.render(a4wgpu.load_scene(path), (64, 32), backend=backend)
    built = len(calls)
    again = a4wgpu.render(a4wgpu.load_scene(path), (64, 32), backend=backend)
    assert built > 0 and len(calls) == built  # nothing assembled or translated the second time
    _write_toon(tmp_path, backend, green)
    os.utime(shader, ns=(stamp, stamp))  # same size, same mtime: only the content differs
    edited = a4wgpu.render(a4wgpu.load_scene(path), (64, 32), backend=backend)
    assert _centres(first)[0] == _centres(again)[0] == (255, 0, 0)
    assert _centres(edited)[0] == (0, 255, 0)
