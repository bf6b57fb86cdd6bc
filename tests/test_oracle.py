"""The oracle backend (a4wgpu.backends.oracle): a float64 ray-caster of the analytic shapes,
checked against a hand computation, agreeing with numpy within its stated per-term bounds on
every bundled scene it draws, refusing the others by name, and catching a guard changed in the
numpy and WGSL shading alike (which numpy-vs-wgsl cannot see)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from a4wgpu.api import render
from a4wgpu.backends.oracle import trace
from a4wgpu.diagnostics.compare import compare_pair, render_backend
from a4wgpu.diagnostics.oracle_terms import BOUNDS, LEVEL, term_metrics, term_of
from a4wgpu.errors import A4Error
from a4wgpu.scene.parser import load_scene
from tests.cli_helpers import run_cli

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
SHAPES = ROOT / "tests" / "oracle" / "shapes.xml"
SIZE = (64, 48)
SUPPORTED = ["TestSceneCookTorrance", "TestSceneNormalMapped", "TestScenePhong",
             "TwoSpheresCookTorrance", "TwoSpheresNormalMapped", "TwoSpheresPhong"]  # fmt: skip


# --- a hand computation -------------------------------------------------------------------


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def unit(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def hand_pixel(col: int, row: int, shader: str) -> list[float]:
    """TwoSpheres{Phong,CookTorrance} at 64×48, pixel (col, row), by hand with ``math``: the
    camera at (0, 0, 10) looking down −Z, image 0.01 × 0.01 at near 0.02 widened to 4:3, the
    right sphere (radius 1 at x = 1.2) red Blinn-Phong s = 50, the left one Cook-Torrance
    m = 0.3 kd = (30, 130, 255)/255, lights (0.75, 1.5, 0) and (−0.75, −1.5, 2) of intensity 1,
    ambient 0.05, exposure 2."""
    w, h = 0.01 * 64 / 48, 0.01
    x = (2 * (col + 0.5) / 64 - 1) * w / 2
    y = (1 - 2 * (row + 0.5) / 48) * h / 2
    eye, d = [0.0, 0.0, 10.0], [x, y, -0.02]
    centre = [1.2, 0.0, 0.0] if shader == "Phong" else [-1.2, 0.0, 0.0]
    oc = sub(eye, centre)
    a, b, c = dot(d, d), dot(oc, d), dot(oc, oc) - 1.0
    t = (-b - math.sqrt(b * b - a * c)) / a
    p = [e + t * k for e, k in zip(eye, d)]
    n = unit(sub(p, centre))
    v = unit(sub(eye, p))
    if shader == "Phong":
        kd, ks = [1.0, 0.0, 20 / 255], [1.0, 1.0, 1.0]
    else:
        kd, ks = [30 / 255, 130 / 255, 1.0], [1.0, 1.0, 1.0]
    out = [0.05 * k for k in kd]
    for light in ([0.75, 1.5, 0.0], [-0.75, -1.5, 2.0]):
        dl = sub(light, p)
        r2 = dot(dl, dl)
        el = unit(dl)
        hv = unit([p + q for p, q in zip(el, v)])
        nl, nh, nv, vh = dot(n, el), dot(n, hv), dot(n, v), dot(v, hv)
        if shader == "Phong":
            term = [kd[i] * max(nl, 0) + ks[i] * max(nh, 0) ** 50 for i in range(3)]
        elif nl > 0:
            m = 0.3
            fresnel = 0.04 + 0.96 * (1 - vh) ** 5
            theta = math.acos(nh)
            beckmann = math.exp(-(math.tan(theta) ** 2) / m**2) / (m**2 * math.cos(theta) ** 4)
            g = min(1.0, 2 * nh * nv / vh, 2 * nh * nl / vh)
            spec = fresnel * beckmann * g / (math.pi * nv * nl)
            term = [nl * (kd[i] + ks[i] * spec) for i in range(3)]
        else:
            term = [0.0, 0.0, 0.0]
        out = [o + q / r2 for o, q in zip(out, term)]
    return [2.0 * o for o in out]


@pytest.mark.parametrize(("scene", "shader", "col"), [("TwoSpheresPhong", "Phong", 44),
                                                      ("TwoSpheresCookTorrance",
                                                       "CookTorrance", 20)])  # fmt: skip
def test_oracle_matches_a_hand_computation(scene, shader, col):
    frame = trace(load_scene(SCENES / f"{scene}.xml"), *SIZE)
    for row in (14, 20, 27):
        got = frame.color[row, col, :3]
        assert got.max() > 0.05  # a lit pixel of the sphere, not the background
        np.testing.assert_allclose(got, hand_pixel(col, row, shader), rtol=1e-12, atol=1e-15)


def test_ellipsoid_normals_come_from_the_inverse_transpose():
    """A sphere scaled (1, 0.5, 0.8) and turned: the oracle's world normal at its hit is the
    gradient of the ellipsoid's implicit function there, and the hit lies on the ellipsoid."""
    scene = load_scene(SHAPES)
    frame = trace(scene, *SIZE)
    index = next(i for i, o in enumerate(scene.drawables()) if o.name == "EggShape")
    assert (frame.drawable == index).sum() > 20
    obj = scene.drawables()[index]
    inverse = np.linalg.inv(obj.world)
    from a4wgpu.backends.oracle.rays import pixel_rays
    from a4wgpu.backends.oracle.shapes import intersect

    rays = pixel_rays(scene.camera, *SIZE)
    where = np.flatnonzero(frame.drawable.ravel() == index)
    o = rays.origin[where] @ inverse[:3, :3].T + inverse[:3, 3]
    d = rays.direction[where] @ inverse[:3, :3].T
    hit = intersect("MeshGenSphere", o, d, np.zeros(len(where)))
    world = hit.point @ obj.world[:3, :3].T + obj.world[:3, 3]
    local = world @ inverse[:3, :3].T + inverse[:3, 3]
    np.testing.assert_allclose(np.linalg.norm(local, axis=1), 1.0, atol=1e-12)
    gradient = local @ inverse[:3, :3]  # ∇(|M⁻¹x|²)/2 = M⁻ᵀ M⁻¹ x
    normal = hit.normal @ np.linalg.inv(obj.world[:3, :3])  # (M⁻ᵀ n)ᵀ
    cos = np.sum(gradient * normal, 1) / np.linalg.norm(gradient, axis=1)
    np.testing.assert_allclose(cos / np.linalg.norm(normal, axis=1), 1.0, atol=1e-12)


# --- against numpy, per term ------------------------------------------------------------------


def test_compare_numpy_oracle_on_the_bundled_scenes(gpu, capsys):
    """Every bundled scene the oracle draws agrees with numpy within the stated bounds; the
    two it cannot draw are skipped with their reason."""
    code, out, err = run_cli(capsys, "compare", "--backends", "numpy,oracle", "--size", "64x48")
    assert code == 0, out + err
    rows = [ln for ln in out.splitlines() if ln.split(" ")[0] in SUPPORTED]
    assert len(rows) == len(SUPPORTED) and all(ln.endswith("ok") or " ok (" in ln for ln in rows)
    assert "note: TestSceneReflection skipped: object 'Teapot': its mesh 'Teapot.obj' is a " \
           "MeshGenTeapot, which has no analytic form here" in err  # fmt: skip
    assert "note: TestSceneDispMapped skipped: object 'Ground'" in err


def test_every_term_of_the_shapes_scene_within_its_bound(gpu):
    """The sky box, a mirror ball, a textured cube, a scaled plane, an ellipsoid and a normal-
    mapped sphere, against numpy and wgsl: each term inside its bound, a textured cube (whose
    faces the mesh draws exactly) within one level everywhere."""
    scene = load_scene(SHAPES)
    oracle = render_backend(scene, SIZE, "oracle")
    for backend in ("numpy", "wgsl"):
        m = compare_pair(render_backend(scene, SIZE, backend), oracle)
        assert m.failures(1 / 255) == [], (backend, m.failures(1 / 255))
        terms = {t.term: t for t in m.terms}
        assert set(terms) == {"CookTorrance", "Environment textured", "NormalMapped textured",
                              "Phong", "Phong textured", "ReflectionMap textured"}  # fmt: skip
        assert terms["Phong textured"].interior_max <= LEVEL  # the cube: flat faces, exact uv


def test_refusals_name_the_object(capsys):
    code, _, err = run_cli(capsys, "compare", "TestSceneReflection", "--backends",
                           "numpy,oracle", "--size", "16x12")  # fmt: skip
    assert code == 2
    assert ("TestSceneReflection.xml:39: object 'Teapot': its mesh 'Teapot.obj' is a "
            "MeshGenTeapot, which has no analytic form here; the oracle backend ray-casts only "
            "generated spheres, planes, cubes and sky boxes") in err  # fmt: skip
    with pytest.raises(A4Error, match="object 'CT': its world matrix is singular"):
        render(load_scene(SCENES / "stress" / "zero_scale.xml"), SIZE, backend="oracle")
    with pytest.raises(A4Error, match="is DispMapped, whose displaced surface is defined by"):
        render(load_scene(SCENES / "TestSceneDispMapped.xml"), SIZE, backend="oracle")


# --- a guard shared by every backend, mutated ---------------------------------------------------


def test_a_shared_guard_mutated_in_numpy_is_caught(gpu, capsys, monkeypatch):
    """MIN_ROUGHNESS raised from 1e-3 to 0.5 (above the scene's roughness 0.3): numpy now
    shades a rougher sphere; the oracle, which has no guards, says so."""
    from a4wgpu.backends.numpy import shading

    monkeypatch.setattr(shading, "MIN_ROUGHNESS", 0.5)
    code, _, err = run_cli(capsys, "compare", "TwoSpheresCookTorrance", "--backends",
                             "numpy,oracle", "--size", "64x48")  # fmt: skip
    assert code == 1
    assert "a4wgpu: compare failed: TwoSpheresCookTorrance (numpy vs oracle): CookTorrance: " in err
    interior = float(err.split("CookTorrance: ")[1].split("/255 interior")[0])
    assert interior > 2 * BOUNDS["CookTorrance"][0] * 255


def test_a_shared_guard_mutated_in_the_wgsl_chunk_is_caught(gpu):
    """The same change in wgsl/chunks/lighting.wgsl, rendered on the GPU: wgsl and numpy (both
    guarded alike) would agree; against the oracle the Cook-Torrance term is over its bound."""
    from a4wgpu.diagnostics.stability import render_with_lighting
    from a4wgpu.shaders.sources import source_dir

    chunk = (source_dir("wgsl") / "chunks" / "lighting.wgsl").read_text(encoding="utf-8")
    line = "const MIN_ROUGHNESS: f32 = 1e-3;"
    assert line in chunk
    mutated = chunk.replace(line, "const MIN_ROUGHNESS: f32 = 0.5;")
    scene = load_scene(SCENES / "TwoSpheresCookTorrance.xml")
    frame = trace(scene, *SIZE)
    labels = tuple(term_of(scene, i) for i in range(len(scene.drawables())))
    wgsl8 = np.floor(np.clip(render_with_lighting(scene, SIZE, mutated), 0, 1) * 255 + 0.5)
    oracle8 = render(scene, SIZE, backend="oracle")
    covered = frame.drawable >= 0
    terms = {t.term: t for t in term_metrics(labels, frame.drawable, oracle8, wgsl8, covered)}
    assert terms["CookTorrance"].exceeds() and not terms["Phong"].exceeds()


def test_a_mirrored_object_is_not_turned_inside_out(tmp_path):
    """Scale (−1, 1, 1) flips a mesh's winding; the oracle's front surface is the side the
    normals point to, so a mirrored constant-colour sphere renders as the sphere itself."""
    text = (SCENES / "TwoSpheresCookTorrance.xml").read_text(encoding="utf-8")
    mirrored = text.replace(
        "<translation>-1.2 0 0</translation>",
        "<scale>-1 1 1</scale><translation>-1.2 0 0</translation>",
    )
    assert mirrored != text
    (tmp_path / "mirrored.xml").write_text(mirrored, encoding="utf-8")
    plain = trace(load_scene(SCENES / "TwoSpheresCookTorrance.xml"), *SIZE)
    flipped = trace(load_scene(tmp_path / "mirrored.xml"), *SIZE)
    assert (flipped.drawable == plain.drawable).all() and (plain.drawable == 0).sum() > 100
    np.testing.assert_allclose(flipped.color, plain.color, rtol=1e-12, atol=1e-14)
