"""Invariance checks (docs/stability.md, "Invariance checks"): transformations of a whole scene
that must not change its picture — on every bundled scene, through the GPU (and numpy on one),
within each check's stated bound; a guard that depends on the scene's units is caught; the CLI
exits 1 when a check is over its bound."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from cli_helpers import run_cli

from a4wgpu.api import render
from a4wgpu.commands import bundled_scenes
from a4wgpu.diagnostics import invariance
from a4wgpu.scene.parser import load_scene

SIZE = (48, 36)
# Cheap: the extremes only (the CLI runs scales 1e-9 … 1e9 and translations 1e3 … 1e9).
CHECKS = invariance.checks(scales=(1e-9, 1e9), translations=(1e7,))


def gpu_render(scene, size):
    return render(scene, size)


def failures(outcomes):
    return [invariance.format_outcome(o) for o in outcomes if not o.ok]


@pytest.mark.parametrize("path", bundled_scenes(), ids=lambda p: p.stem)
def test_bundled_scene_is_invariant_on_the_gpu(gpu, path):
    outcomes = invariance.run_checks(load_scene(path), SIZE, gpu_render, CHECKS)
    assert not failures(outcomes)
    assert sum(o.skipped is None for o in outcomes) >= 5  # most checks apply to every scene


def test_numpy_backend_is_invariant():
    scene = load_scene(bundled_scenes()[0].parent / "TwoSpheresCookTorrance.xml")
    checks = [c for c in CHECKS if c.name.split()[0] in ("scale", "translate", "mirror")]
    outcomes = invariance.run_checks(
        scene, SIZE, lambda s, size: render(s, size, backend="numpy"), checks
    )
    assert not failures(outcomes) and len(outcomes) == 4


def test_transformations_copy_the_scene_and_keep_it(scenes_dir):
    scene = load_scene(scenes_dir / "TwoSpheresPhong.xml")
    before = [o.world.copy() for o in scene.objects]
    big = invariance.scaled(scene, 1e6)
    assert big is not scene
    assert [np.array_equal(o.world, w) for o, w in zip(scene.objects, before)] == [True] * len(
        before
    )
    # Everything scaled: positions, near/far, image size; intensity × s² (I/r² unchanged).
    light, big_light = scene.lights[0], big.lights[0]
    np.testing.assert_allclose(big_light.position, light.position * 1e6)
    np.testing.assert_allclose(big_light.intensity, np.array(light.intensity) * 1e12)
    assert big.camera.near == pytest.approx(scene.camera.near * 1e6)
    np.testing.assert_allclose(big.camera.position, scene.camera.position * 1e6)
    np.testing.assert_allclose(big.camera.world[:3, :3], scene.camera.world[:3, :3])
    moved = invariance.translated(scene, 1e7)
    np.testing.assert_allclose(moved.camera.position - scene.camera.position, (1e7, -5e6, 1e7 / 3))


def _absolute_guard_backend():
    """The wgsl backend with safe_normalize's guard as it was: zero where |v|² ≤ 1e-12, a
    floor in the scene's units."""
    from a4wgpu.backends.wgsl import WgslBackend

    scale_free = (
        "    let u = v / select(1.0, m, m > 0.0);\n"
        "    return select(vec3<f32>(0.0), u * inverseSqrt(dot(u, u)), m > 0.0);"
    )
    absolute = (
        "    let u = v;\n    return select(vec3<f32>(0.0), u * inverseSqrt(dot(u, u)), "
        "dot(u, u) > 1e-12);"
    )

    class AbsoluteGuard(WgslBackend):
        def source_text(self, variant):
            text = super().source_text(variant)
            assert variant.shader == "Ambient" or scale_free in text, "math.wgsl changed"
            return text.replace(scale_free, absolute)

        def create_modules(self, device, variant):
            module = device.create_shader_module(
                label="absolute guard", code=self.source_text(variant)
            )
            return module, "vs_main", module, "fs_main"

    return AbsoluteGuard()


def test_a_guard_in_the_scenes_units_is_caught(gpu, scenes_dir):
    from a4wgpu.backends.gpu import GpuRenderer

    broken = GpuRenderer(shader_backends={"wgsl": _absolute_guard_backend()})

    def broken_render(scene, size):
        return broken.prepare(scene, *size).render()

    scene = load_scene(scenes_dir / "TwoSpheresCookTorrance.xml")
    small = [c for c in CHECKS if c.name == "scale 1e-09"]
    assert not failures(invariance.run_checks(scene, SIZE, gpu_render, small))
    (outcome,) = invariance.run_checks(scene, SIZE, broken_render, small)
    assert not outcome.ok and outcome.delta > 100, invariance.format_outcome(outcome)


def plane(name: str, material: str) -> str:
    return (f"<object><name>{name}</name><data><mesh>Plane</mesh><material>{material}</material>"
            "<rotation>90 0 0</rotation></data></object>")  # fmt: skip


def ambient(name: str, color: str) -> str:
    return (f"<material><name>{name}</name><data><type>Ambient</type><diffuse><color>{color}"
            "</color></diffuse></data></material>")  # fmt: skip


COPLANAR = (
    "<scene>" + ambient("Red", "255 0 0 255") + ambient("Blue", "0 0 255 255")
    + plane("A", "Red") + plane("B", "Blue")
    + '<object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>'
    "</data></object></scene>"
)  # fmt: skip


def test_cli_reports_each_check_and_exits_1_when_one_is_over(capsys, tmp_path, scenes_dir):
    phong = str(scenes_dir / "TwoSpheresPhong.xml")
    code, out, err = run_cli(capsys, "stress", "--invariance", "--backends", "wgsl",
                             "--size", "48x36", phong)  # fmt: skip
    assert code == 0, err
    assert "TwoSpheresPhong" in out and "scale 1e-09" in out and "translate 1e+09" in out
    assert "every check within its bound" in out
    # Two coplanar planes: the one drawn last wins the depth test (less-equal), so reversing
    # the objects changes the picture — the reorder check must fail, and the command exit 1.
    path = tmp_path / "coplanar.xml"
    path.write_text(COPLANAR)
    code, out, err = run_cli(capsys, "stress", "--invariance", "--backends", "wgsl",
                             "--size", "48x36", str(path))  # fmt: skip
    assert code == 1
    line = next(x for x in out.splitlines() if "reorder" in x)
    assert "OVER" in line and "Δ 255/255" in line
    assert "over their bound" in out and "must not change" in err


def test_bound_counts_pixels():
    bound = invariance.Bound(1, pixels=2, worst=255)
    diff = np.zeros((4, 4), dtype=np.int16)
    diff[0, :2] = 200
    assert bound.holds(diff)
    diff[0, 2] = 2
    assert not bound.holds(diff)
    assert str(dataclasses.replace(bound)) == "Δ ≤ 1 (≤ 255 at 2 px)"
