"""The package's own wiring: names that say what they are, one place for each number."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import a4wgpu
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.providers import SAMPLER_BINDING
from a4wgpu.shaders.sources import source_dir
from a4wgpu.shaders.variants import Variant, derive_variant
from a4wgpu.shaders.wgsl import assemble_wgsl

ROOT = Path(__file__).resolve().parents[1]


def test_render_is_the_function_and_the_module_has_another_name():
    from a4wgpu import api

    assert a4wgpu.render is api.render and callable(a4wgpu.render)
    assert "a4wgpu.render" not in sys.modules  # nothing to shadow: no module by that name
    assert not (ROOT / "a4wgpu" / "render.py").exists()


def _phong():
    scene = load_scene(ROOT / "scenes" / "TestScenePhong.xml")
    material = next(m for m in scene.materials.values() if m.shader == "Phong")
    return scene, material


def test_tangents_flag_follows_code_not_comments():
    scene, material = _phong()

    def flags_of(source: str) -> frozenset[str]:
        return derive_variant(scene, material, "wgsl", lambda *_: source).flags

    body = "fn f(uv: vec2<f32>) -> vec4<f32> { return getDiffuseColor(uv); }\n"
    assert "TANGENTS" not in flags_of("// vTangent is not read here\n" + body)
    assert "TANGENTS" not in flags_of("/* a block comment:\n vTangent */\n" + body)
    assert "TANGENTS" not in flags_of(body.replace("uv)", "uv + vTangentish)"))
    assert "TANGENTS" in flags_of(body.replace("uv)", "uv + in.vTangent.xy)"))


def test_sampler_binding_is_written_in_one_place():
    text = (source_dir("wgsl") / "providers" / "sampler.wgsl").read_text()
    assert re.search(r"@binding\(\d", text) is None  # the number comes from Python
    variant = Variant("Phong", "wgsl", (("diffuse", "texture"), ("specular", "constant")))
    assembled = assemble_wgsl(variant)
    assert f"@group(2) @binding({SAMPLER_BINDING}) var sLinear: sampler;" in assembled


def test_a_renderer_of_its_own_takes_other_chunks_and_leaves_the_shared_one_alone(gpu):
    import numpy as np

    from a4wgpu.backends import gpu as gpu_module
    from a4wgpu.backends import shader_backend
    from a4wgpu.diagnostics.stability import render_with_lighting

    scene = load_scene(ROOT / "scenes" / "TestSceneCookTorrance.xml")
    chunks = source_dir("wgsl") / "chunks"
    lighting = (chunks / "lighting.wgsl").read_text()
    same = render_with_lighting(scene, (48, 36), lighting)
    assert gpu_module.shader_backend is shader_backend  # no module global was swapped
    assert gpu.shader_backend("wgsl") is shader_backend("wgsl")
    reference = a4wgpu.render(scene, (48, 36), target_format="rgba32float")
    assert np.array_equal(same, reference)
    dark = render_with_lighting(
        scene, (48, 36), lighting.replace("return sum +", "return 0.0 * sum +")
    )
    assert not np.array_equal(dark, reference)  # the replacement chunk is what was drawn


GUARD = re.compile(r"\bMIN_\w+|\bclamp\(|\bselect\(")
TARGET = re.compile(r"\s*(let \w+|return)")


def _chunk_lines(name: str, flags: frozenset[str]) -> list[str]:
    from a4wgpu.shaders.preprocess import preprocess

    chunks = source_dir("wgsl") / "chunks"
    text = preprocess(chunks / f"{name}.wgsl", chunks, flags)
    return [line for line in text.splitlines() if not line.lstrip().startswith("//")]


def test_unguarded_chunks_differ_from_the_real_ones_only_in_the_guards():
    import difflib

    for name in ("lighting", "math"):
        guarded = _chunk_lines(name, frozenset())
        bare = _chunk_lines(name, frozenset({"UNGUARDED"}))
        ops = difflib.SequenceMatcher(a=guarded, b=bare, autojunk=False).get_opcodes()
        changed = [op for op in ops if op[0] != "equal"]
        assert changed, name
        for tag, a0, a1, b0, b1 in changed:
            assert tag == "replace" and a1 - a0 == b1 - b0, (name, guarded[a0:a1], bare[b0:b1])
            for g, u in zip(guarded[a0:a1], bare[b0:b1]):
                assert GUARD.search(g) and not GUARD.search(u), (g, u)
                assert TARGET.match(g)[0] == TARGET.match(u)[0], (g, u)  # the same value
        # nothing guarded is left: the floors are declared but no longer used
        code = [line for line in bare if not line.startswith("const ")]
        assert not any(GUARD.search(line) for line in code), name


def test_unguarded_variants_compile(gpu):
    from a4wgpu.scene.model import SHADERS
    from a4wgpu.shaders.providers import called_providers
    from a4wgpu.shaders.wgsl import scan_wgsl

    flags = frozenset({"UNGUARDED"})
    for shader in SHADERS:
        slots = called_providers(scan_wgsl(shader, None, flags))
        kinds = tuple((s, "cube" if s == "environment" else "constant") for s in slots)
        code = assemble_wgsl(Variant(shader, "wgsl", kinds, flags))
        gpu.device.create_shader_module(label=f"{shader} unguarded", code=code)  # naga validates
