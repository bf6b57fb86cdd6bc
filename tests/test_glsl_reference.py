"""The GLSL 1.20 reference shaders (``glsl_ref/``) as the course framework would compile them,
and the claim that WGSL and the translated GLSL render bit for bit the same.

- Every file passes the Khronos reference compiler, glslangValidator, as ``#version 120`` with
  the framework's prelude on one line after the version line (``#line 1`` keeps the file's
  line numbers: in GLSL 1.20 the line after ``#line 1`` is line 2), once with every material
  input a texture and once with every input a colour, and with each ``#ifdef`` flag the file
  uses switched on.
- WGSL and GLSL give *identical* rgba32float and rgba8 renders (float32 max difference exactly
  0, the same covered pixels) on every bundled scene, every stress scene and the flag variants.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.diagnostics.compare import NOISE_FLOOR, coverage, float_difference, render_backend
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene

ROOT = Path(__file__).resolve().parents[1]
GLSL_REF = ROOT / "glsl_ref"
FILES = sorted(GLSL_REF.glob("*.vert")) + sorted(GLSL_REF.glob("*.frag"))
SLOTS = ("Diffuse", "Normal", "Specular")
SIZE = (96, 72)


def prelude(textured: bool) -> str:
    """The course framework's prelude, on one line: the cube map and one provider per slot."""
    parts = [
        "uniform samplerCube cubeMap; "
        "vec4 getEnvironmentColor(vec3 v) { return textureCube(cubeMap, v); }"
    ]
    for slot in SLOTS:
        if textured:
            parts.append(
                f"uniform sampler2D tex{slot}; "
                f"vec4 get{slot}Color(vec2 uv) {{ return texture2D(tex{slot}, uv); }}"
            )
        else:
            parts.append(
                f"uniform vec4 col{slot}; vec4 get{slot}Color(vec2 uv) {{ return col{slot}; }}"
            )
    return " ".join(parts)


def with_prelude(text: str, textured: bool, flags: tuple[str, ...]) -> str:
    version, _, rest = text.partition("\n")
    assert version.strip() == "#version 120"
    defines = "".join(f"\n#define {f}" for f in flags)
    return f"{version}\n{prelude(textured)}{defines}\n#line 1\n{rest}"


def flag_sets(text: str) -> list[tuple[str, ...]]:
    flags = sorted(set(re.findall(r"^#ifdef (\w+)", text, re.M)))
    return [(), *((f,) for f in flags)]


def test_glslang_validator_accepts_every_reference_file_as_glsl_120(tmp_path, glslang):
    runs = []
    for path in FILES:
        text = path.read_text(encoding="utf-8")
        for textured in (True, False):
            for flags in flag_sets(text):
                name = f"{path.stem}_{'tex' if textured else 'col'}_{'_'.join(flags)}{path.suffix}"
                (tmp_path / name).write_text(with_prelude(text, textured, flags), encoding="utf-8")
                runs.append(name)
    assert len(runs) == 2 * len(FILES) + 2 * 3  # TANGENTS (vert, frag), DISPLACED_NORMALS
    for name in runs:
        proc = subprocess.run(
            [glslang, name], cwd=tmp_path, capture_output=True, text=True, check=False
        )
        out = proc.stdout + proc.stderr
        assert proc.returncode == 0 and "WARNING" not in out, f"{name}:\n{out}"


def test_glslang_reports_a_wrong_file_at_its_own_line(tmp_path, glslang):
    """The harness above can fail: a GLSL 1.30 built-in at line 3 is refused there."""
    text = (
        "#version 120\nvarying vec2 uv;\n"
        "void main() { gl_FragColor = texelFetch(texDiffuse, ivec2(0), 0); }\n"
    )
    (tmp_path / "bad.frag").write_text(with_prelude(text, True, ()), encoding="utf-8")
    proc = subprocess.run([glslang, "bad.frag"], cwd=tmp_path, capture_output=True, text=True,
                          check=False)  # fmt: skip
    assert proc.returncode != 0 and "0:3:" in proc.stdout, proc.stdout


def test_reference_files_use_no_later_glsl_and_no_unused_constants():
    for path in FILES:
        text = path.read_text(encoding="utf-8")
        code = re.sub(r"//[^\n]*", "", text)
        for later in ("texelFetch", "textureSize", "textureLod", "texture(", " in ", " out "):
            assert later not in code, f"{path.name}: {later.strip()} is not GLSL 1.20"
        for name in re.findall(r"const float (\w+)", code):
            uses = len(re.findall(rf"\b{name}\b", code))
            assert uses > 1, f"{path.name}: const {name} is declared but never used"


# --- WGSL against GLSL: bit for bit ---------------------------------------------------------------

STRESS = sorted((ROOT / "scenes" / "stress").glob("*.xml"))
RENDERABLE = sorted((ROOT / "scenes").glob("*.xml")) + [
    p for p in STRESS if not p.stem.startswith("reject_")
]
EMPTY = {"near_far"}  # nothing lies between near and far (docs/stability.md): background only


def assert_identical(scene) -> None:
    wgsl = render_backend(scene, SIZE, "wgsl")
    glsl = render_backend(scene, SIZE, "glsl")
    assert wgsl.covered.any() != (scene.name in EMPTY), "drawn where nothing should be, or not"
    mismatch = int((wgsl.covered != glsl.covered).sum())
    assert mismatch == 0, f"{mismatch} pixels covered by one backend only"
    diff = float_difference(wgsl.rgba32, glsl.rgba32)  # the same bits above NOISE_FLOOR
    assert np.isfinite(diff).all() and diff.max() == 0.0, (
        f"float32 max |GLSL − WGSL| = {diff.max()}"
    )
    np.testing.assert_array_equal(wgsl.rgba8, glsl.rgba8)


def test_only_values_under_the_noise_floor_count_as_equal():
    """The two values one lavapipe pixel took in two renders of one scene count as the same;
    the smallest difference a background change or any output format shows does not."""
    twice = np.array([[[9.30639935e-32, 0.1, 1.2e-38]]], np.float32)
    again = np.array([[[9.30639994e-32, 0.1, 0.0]]], np.float32)
    assert coverage(twice, again).all() and float_difference(twice, again).max() == 0.0
    visible = again + np.float32(2.0**-24)  # under one rgba16float step, far over the floor
    assert not coverage(twice, visible).any() and float_difference(twice, visible).max() > 0
    assert float(np.finfo(np.float16).smallest_subnormal) > NOISE_FLOOR * 1e20  # invisible


@pytest.mark.parametrize("path", RENDERABLE, ids=[p.stem for p in RENDERABLE])
def test_glsl_and_wgsl_render_bit_for_bit_the_same(gpu, path):
    assert_identical(load_scene(path))


def test_glsl_and_wgsl_bit_for_bit_with_flags(gpu, flag_scene):
    flag, scene = flag_scene
    keys = {gpu.variant(scene, scene.material_of(o), "glsl").key for o in scene.drawables()}
    assert any(f"+{flag}" in key for key in keys), keys
    assert_identical(scene)


def test_every_stress_scene_is_either_rendered_or_rejected():
    for path in STRESS:
        if path.stem.startswith("reject_"):
            with pytest.raises(A4Error):
                load_scene(path)
        else:
            load_scene(path)
