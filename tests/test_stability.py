"""Numerical stability (docs/stability.md): every catalogue case renders finite on the GPU
and agrees with numpy's guarded float64 result; rejected cases give their exact error; the
better-conditioned Beckmann form measurably reduces float32 error (measured on the GPU)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from a4wgpu.api import render
from a4wgpu.diagnostics.stress_bounds import CASES as CASE_BOUNDS
from a4wgpu.diagnostics.stress_bounds import case_bound, reference_filtering, uses_texture
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene

STRESS = Path(__file__).resolve().parents[1] / "scenes" / "stress"
SIZE = (64, 48)
CASES = sorted(p.stem for p in STRESS.glob("*.xml") if not p.stem.startswith("reject_"))

# |GPU − numpy| ≤ bound · max(1, numpy's peak), over rgb: each case's bound and its reason are
# a4wgpu.diagnostics.stress_bounds (the table ``a4wgpu stress`` checks).  Textured cases are
# also held to BOUND_TEXTURED against numpy's exact filter: lavapipe's bilinear weights are
# 8-bit fixed point, numpy's exact, so a normal or height map's filtered value differs by up to
# 1/512 of a texel step (measured ≤ 9e-3 at 64×48; at 161×121 a displaced vertex moves enough
# to turn a silhouette pixel, 1.5e-1, so the filter-independent bound is the emulated one).
BOUND_TEXTURED = 2e-2
# Rejected at load: case → (line, exact message).
REJECTED = {
    "bump_radius_negative": (
        10,
        "<bumpRadius> of TexGenSphereNormalMap in texture 'Bumps': must be at least 0, got -1",
    ),
    "exposure_negative": (34, "<exposure> must be ≥ 0, got -2"),
    "exposure_overflow": (
        28,
        "the camera's exposure (1e+12) × the lights' intensity over their squared distance from "
        "the eye (Σ I/(near² + |light − eye|²) = 444365) is 4.44365e+17, above the supported "
        "1e+16: float32 shading could overflow to Inf (a light 1e-5 of its distance from a "
        "surface multiplies its intensity by up to 1e10, a sharp Cook-Torrance highlight by up "
        "to 1e11); lower <exposure> or the <intensity> values",
    ),
    "intensity_inf": (25, "<intensity>: 'inf' is not a finite number"),
    "intensity_negative": (25, "<intensity> must be ≥ 0, got '-1 1 1'"),
    "resolution_0": (
        10,
        "<resolution> of TexGenSphereNormalMap in texture 'Bumps': must be at least 1, got 0",
    ),
    "roughness_nan": (12, "<roughness>: 'nan' is not a finite number"),
    "roughness_negative": (12, "<roughness> of material 'A' must be ≥ 0, got -1"),
    "shininess_float32": (
        12,
        "<shininess>: '1e39' is beyond the float32 range (±3.4e38) the shaders compute in",
    ),
    "shininess_negative": (12, "<shininess> of material 'A' must be ≥ 0, got -5"),
    "zplanes_equal": (32, "<zPlanes> needs 0 < near < far, got '5 5'"),
    "zplanes_order": (32, "<zPlanes> needs 0 < near < far, got '10 1'"),
    "zplanes_zero": (32, "<zPlanes> needs 0 < near < far, got '0 1000'"),
}


def rgb(image: np.ndarray) -> np.ndarray:
    return image[..., :3].astype(np.float64)


@pytest.mark.parametrize("case", CASES)
def test_case_finite_and_matches_numpy(gpu, case):
    scene = load_scene(STRESS / f"{case}.xml")
    images = {b: rgb(render(scene, SIZE, backend=b, target_format="rgba32float"))
              for b in ("wgsl", "glsl")}  # fmt: skip
    for backend, image in images.items():
        assert np.isfinite(image).all(), f"{case}/{backend}: {(~np.isfinite(image)).sum()} NaN/Inf"
    reference = rgb(render(scene, SIZE, backend="numpy", target_format="rgba32float"))
    assert np.isfinite(reference).all()
    bound = case_bound(case, scene)
    if bound.rel is None:
        return  # finite is all that is defined (stress_bounds says why)
    exact = max(BOUND_TEXTURED, bound.rel) if uses_texture(scene) else bound.rel
    references = {"exact": (reference, exact)}
    if uses_texture(scene):
        from a4wgpu.backends.numpy import render_numpy

        emulated = render_numpy(scene, *SIZE, target_format="rgba32float", filtering="unorm8")
        references["unorm8"] = (rgb(emulated), bound.rel)
    for filtering, (ref, limit) in references.items():
        scale = max(1.0, float(np.abs(ref).max()))
        for backend, image in images.items():
            rel = float(np.abs(image - ref).max()) / scale
            assert rel <= limit, (
                f"{case}/{backend} vs numpy ({filtering} filtering): |GPU − numpy| / peak = "
                f"{rel:.3g} > {limit:g}"
            )


# The cases with a bound of their own, and two of each default kind, at the odd size 161×121
# (where the 64×48 figures did not hold: docs/stability.md).
ODD_SIZE = (161, 121)
ODD_CASES = sorted({*CASE_BOUNDS} - {"normal_texel_128"} | {"roughness_1", "shininess_1e4"})


@pytest.mark.parametrize("case", ODD_CASES)
def test_case_within_its_bound_at_an_odd_size(gpu, case):
    from a4wgpu.backends.numpy import render_numpy

    scene = load_scene(STRESS / f"{case}.xml")
    image = rgb(render(scene, ODD_SIZE, target_format="rgba32float"))
    ref = rgb(render_numpy(scene, *ODD_SIZE, target_format="rgba32float",
                           filtering=reference_filtering(scene)))  # fmt: skip
    rel = float(np.abs(image - ref).max()) / max(1.0, float(np.abs(ref).max()))
    assert np.isfinite(image).all() and rel <= case_bound(case, scene).rel, (case, rel)


@pytest.mark.parametrize("case", sorted(REJECTED))
def test_rejected_at_load_with_exact_error(case):
    line, message = REJECTED[case]
    path = STRESS / f"reject_{case}.xml"
    with pytest.raises(A4Error) as info:
        load_scene(path)
    assert info.value.detail == message
    assert info.value.line == line
    assert str(info.value) == f"{path}:{line}: {message}"


def test_every_reject_scene_is_listed():
    on_disk = {p.stem.removeprefix("reject_") for p in STRESS.glob("reject_*.xml")}
    assert on_disk == set(REJECTED)


# --- the terms, on the GPU ----------------------------------------------------------------------


@pytest.fixture(scope="module")
def probes(gpu):
    from a4wgpu.diagnostics.stability import Probes

    return Probes(gpu.device)


def test_beckmann_cross_product_form_reduces_float32_error(probes):
    from a4wgpu.diagnostics.stability import beckmann_table

    rows = {r["m"]: r for r in beckmann_table(probes)}
    # Measured on lavapipe (docs/stability.md): m = 1e-3: 2.1e-1 → 2.9e-4; m = 1e-2: 2.3e-3 →
    # 3.3e-5; m = 0.3: 5.9e-6 → 3.3e-6.
    assert rows[1e-3]["before"] > 5e-2
    assert rows[1e-3]["after"] < 1e-3
    assert rows[1e-2]["after"] < 1e-4
    for m, r in rows.items():
        assert r["after"] < 2e-3 * max(1.0, 1e-3 / m)
        assert r["after"] <= r["before"], m
    assert rows[1e-3]["before"] / rows[1e-3]["after"] > 100
    assert rows[3e-3]["before"] / rows[3e-3]["after"] > 50


def test_cross_product_form_in_a_render(gpu):
    """highlight_sharp: a pixel at θh = 1.5 m on a roughness-1e-3 plane; the earlier, unguarded
    chunk misses numpy's value by 1.4 % (11 % before positions were eye-relative: the rounding
    of H moved), the current one by 1.9e-4 (measured)."""
    from a4wgpu.diagnostics.stability import legacy_lighting_chunk, render_with_lighting

    scene = load_scene(STRESS / "highlight_sharp.xml")
    ref = rgb(render(scene, SIZE, backend="numpy", target_format="rgba32float"))
    now = rgb(render(scene, SIZE, target_format="rgba32float"))
    before = rgb(render_with_lighting(scene, SIZE, legacy_lighting_chunk()))
    peak = ref.max()
    assert peak > 1e4  # the highlight is in the image
    assert np.abs(before - ref).max() / peak > 1e-2
    assert np.abs(now - ref).max() / peak < 5e-4


def test_fresnel_needs_no_other_form_and_g_over_nv_is_stable(probes):
    from a4wgpu.diagnostics.stability import fresnel_table, geometry_table

    for r in fresnel_table(probes):
        # F ≈ F0 where 1 − V·H cancels: F's error stays at float32 rounding either way, though
        # the base x itself is far better as |V − H|²/2 (the reason the form was not changed).
        assert r["before"] < 1e-6 and r["after"] < 1e-6
        if r["angle"] <= 1e-2:
            assert r["x_after"] < r["x_before"] / 100
    for r in geometry_table(probes):
        # G's error grows as 1/(N·V) (the dot product of rounded unit vectors), but the specular
        # term uses G/(N·V), where it cancels.
        assert r["g"] < 1e-6 / r["n_dot_v"]
        assert r["g_over_nv"] < 1e-5


def test_lighting_at_the_edges_is_finite_and_matches_numpy(probes):
    from a4wgpu.diagnostics.stability import shade_extremes

    x, out = shade_extremes(probes)
    assert np.isfinite(out).all()
    # Exposure × intensity at the load limit (1e14) and a light on the surface: still 50× below
    # float32's maximum.
    assert np.abs(out).max() < 3.4e38 / 50
    from a4wgpu.backends.numpy import shading

    lights = (x["light_positions"], x["light_intensities"])
    one = np.ones((len(out), 3))
    bp = shading.blinn_phong(x["N"], x["V"], x["P"], one, one, x["shininess"], lights,
                             np.zeros(3))  # fmt: skip
    ct = shading.cook_torrance(x["N"], x["V"], x["P"], one, one, x["roughness"], lights,
                               np.zeros(3))  # fmt: skip
    for got, want in ((out[:, 0], bp[:, 0]), (out[:, 1], ct[:, 0])):
        # Measured: 1.4e-3 (a cancelling N·V of 3e-8), 4.4e-6 (Cook-Torrance).
        assert np.all(np.abs(got - want) <= 1e-2 * np.abs(want) + 1e-30)


def test_stress_command(tmp_path, capsys):
    from a4wgpu.cli import main

    code = main(["stress", "zero_scale", "reject_zplanes_zero", "-o", str(tmp_path),
                 "--backends", "wgsl"])  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0
    assert "zero_scale" in out and "<zPlanes> needs 0 < near < far, got '0 1000'" in out
    assert (tmp_path / "zero_scale.64x48.wgsl.npy").is_file()  # one set per size
    assert (tmp_path / "zero_scale.161x121.wgsl.npy").is_file()
    assert (tmp_path / "stress.txt").is_file()


@pytest.mark.parametrize("backend", ["wgsl", "glsl", "numpy"])
def test_roughness_0_renders_as_the_minimum_roughness(gpu, backend):
    """docs/stability.md: roughness 0 is clamped to MIN_ROUGHNESS = 1e-3 — the same image, bit
    for bit, in every backend (and not a black image: the diffuse sphere peaks at 0.58)."""
    zero, minimum = (
        render(load_scene(STRESS / f"{case}.xml"), SIZE, backend=backend,
               target_format="rgba32float")
        for case in ("roughness_0", "roughness_1e-3")
    )  # fmt: skip
    np.testing.assert_array_equal(zero, minimum)
    assert rgb(zero).max() > 0.5
