"""A student's shaders under the built-in names: ``--shader-dir DIR`` holding CookTorrance.vert +
.frag runs that pair for materials of type CookTorrance on the glsl backend (as the course
framework loads materials by type name), and ``compare --backends glsl:DIR,wgsl`` measures it
against the package's own."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from a4wgpu.api import render
from a4wgpu.cli import main
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
STUDENT = ROOT / "tests" / "students" / "ambient_per_light"  # adds the ambient term per light
SCENE = SCENES / "TestSceneCookTorrance.xml"
SIZE = (80, 60)


def test_shader_dir_replaces_only_the_builtin_it_holds():
    scene = load_scene(SCENE, shader_dir=STUDENT)
    shaders = {m.name: (m.shader, m.shader_file) for m in scene.materials.values()}
    assert shaders["CookTorranceMaterial"] == ("CookTorrance", STUDENT / "CookTorrance.vert")
    assert shaders["PhongMaterial"] == ("Phong", None)  # no Phong.vert there: the built-in
    # without --shader-dir a scene's own folder never replaces a built-in
    assert load_scene(SCENE).materials["CookTorranceMaterial"].shader_file is None


def test_student_cook_torrance_runs_without_renaming(gpu):
    """The student's shader renders in place of the built-in; its one slip (the ambient term
    added once per light, here 2 lights) shows as exactly one extra exposure·Ia·kd on the
    Cook-Torrance sphere and nothing on the Phong sphere."""
    student = render(load_scene(SCENE, shader_dir=STUDENT), SIZE, backend="glsl",
                     target_format="rgba32float")  # fmt: skip
    ours = render(load_scene(SCENE), SIZE, backend="wgsl", target_format="rgba32float")
    d = student[..., :3].astype(np.float64) - ours[..., :3]
    changed = np.abs(d).max(axis=-1) > 0
    width = SIZE[0]
    assert not changed[:, width // 2 :].any()  # the right (Phong) sphere is the built-in
    assert changed[:, : width // 2].sum() > 100  # the left sphere, ~112 pixels at 80x60
    exposure, ambient, kd = 2.0, 0.05, np.array([255, 0, 20]) / 255.0  # the course scene
    assert np.abs(d[changed] - exposure * ambient * kd).max() < 1e-5


def test_compare_glsl_dir_against_wgsl(gpu, capsys, tmp_path):
    code = main(["compare", str(SCENE), "--backends", f"glsl:{STUDENT},wgsl", "--size", "80x60",
                 "--diff", str(tmp_path)])  # fmt: skip
    out, _ = capsys.readouterr()
    assert code == 1  # over tolerance: the student's shader differs
    row = next(line for line in out.splitlines() if line.startswith("TestSceneCookTorrance"))
    assert f"glsl:{STUDENT} vs wgsl" in row and "FAIL: max abs 26/255 over 1/255" in row
    # the red channel's extra ambient: exposure 2 · 0.05 · 1.0 = 0.1 (float32 column)
    assert "1.000e-01" in row
    (diff,) = tmp_path.glob("TestSceneCookTorrance_glsl-*_vs_wgsl.png")
    img = np.asarray(Image.open(diff))
    assert img[:, : SIZE[0] // 2, :3].max() > 0 and img[:, SIZE[0] // 2 :, :3].max() == 0


def test_compare_correct_copy_is_identical(gpu, capsys, tmp_path):
    for ext in ("vert", "frag"):
        shutil.copy(ROOT / "glsl_ref" / f"CookTorrance.{ext}", tmp_path)
    code = main(["compare", str(SCENE), "--backends", f"glsl:{tmp_path},wgsl", "--size", "40x30"])
    out, _ = capsys.readouterr()
    assert code == 0
    assert "    0/255" in next(ln for ln in out.splitlines() if ln.startswith("TestScene"))


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("wgsl:{dir},glsl", "only the glsl backend takes a shader folder (glsl:DIR)"),
        ("glsl:{dir}/nothing,wgsl", "nothing is not a folder; give glsl:DIR"),
    ],
)
def test_compare_bad_backend_spec(capsys, spec, message):
    with pytest.raises(SystemExit) as exc:
        main(["compare", str(SCENE), "--backends", spec.format(dir=STUDENT)])
    assert exc.value.code == 2
    assert message in capsys.readouterr().err


def test_wgsl_backend_refuses_a_glsl_override(gpu):
    with pytest.raises(A4Error, match=r"is GLSL 1\.20 .* which the wgsl backend cannot run"):
        render(load_scene(SCENE, shader_dir=STUDENT), (8, 8), backend="wgsl")


def test_wgsl_twin_replaces_the_builtin_on_the_wgsl_backend(gpu, tmp_path):
    shutil.copy(ROOT / "wgsl" / "CookTorrance.wgsl", tmp_path)  # its chunks still resolve
    scene = load_scene(SCENE, shader_dir=tmp_path)
    assert scene.materials["CookTorranceMaterial"].shader_file == tmp_path / "CookTorrance.wgsl"
    ours = render(load_scene(SCENE), (40, 30), backend="wgsl")
    assert np.array_equal(render(scene, (40, 30), backend="wgsl"), ours)
