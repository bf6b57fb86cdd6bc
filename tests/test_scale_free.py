"""Shading that does not depend on the scene's units or its distance from the origin
(docs/stability.md): the normal matrix for flattened and mirrored objects, per-draw winding,
V·H where L ≈ −V, eye-relative positions far from the origin, a light within rounding of the
surface, huge triangles across the near plane, and the float32 limits refused at load."""

from __future__ import annotations

import numpy as np
import pytest

from a4wgpu.api import render
from a4wgpu.errors import A4Error
from a4wgpu.scene import transforms
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders import interface

SIZE = (48, 36)
BACKENDS = ("wgsl", "glsl", "numpy")


def scene_of(tmp_path, body: str, camera: str = "<translation>0 0 6</translation>",
             name: str = "s"):  # fmt: skip
    path = tmp_path / f"{name}.xml"
    path.write_text(
        f'<scene>{body}<object><name>Camera</name><data type="SceneCamera">{camera}'
        "</data></object></scene>"
    )
    return load_scene(path)


def sphere(scale: str, shader: str = "CookTorrance") -> str:
    return (
        f"<material><name>M</name><data><type>{shader}</type><roughness>0.2</roughness>"
        "</data></material><object><name>S</name><data><mesh>Sphere</mesh><material>M"
        f"</material><scale>{scale}</scale></data></object>"
        '<object><name>L</name><data type="SceneLight"><translation>3 3 5</translation>'
        "<intensity>10 10 10</intensity></data></object>"
    )


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_normal_matrix_is_a_positive_multiple_of_the_inverse_transpose():
    rng = np.random.default_rng(3)
    n = unit(rng.normal(size=(50, 3)))
    for _ in range(20):
        m = np.eye(4)
        m[:3, :3] = rng.normal(size=(3, 3)) * 10.0 ** rng.uniform(-8, 8)
        want = unit(n @ np.linalg.inv(m[:3, :3]))  # (M⁻ᵀ n)ᵀ = nᵀ M⁻¹
        got = unit(n @ transforms.normal_matrix(m).T)
        np.testing.assert_allclose(got, want, atol=1e-9)
    # A uniform scale of any size: the identity, so normals stay unit length.
    for s in (1e-20, 1e-6, 1.01e6, 6.371e6, 1e20):
        np.testing.assert_allclose(transforms.normal_matrix(transforms.scaling(s, s, s)), np.eye(3))


def test_normal_matrix_of_flattened_and_mirrored_objects():
    disc = transforms.normal_matrix(transforms.scaling(1, 1, 1e-13))
    np.testing.assert_allclose(unit(disc @ [0.0, 0.0, 1.0]), [0, 0, 1])
    np.testing.assert_allclose(unit(disc @ unit(np.array([1.0, 1.0, 1.0]))), [0, 0, 1], atol=1e-12)
    flat = transforms.normal_matrix(transforms.scaling(1, 1, 0))  # singular: still a plane
    np.testing.assert_allclose(unit(flat @ [0.2, 0.3, 0.9]), [0, 0, 1])
    line = transforms.normal_matrix(transforms.scaling(1, 0, 0))  # rank 1: no surface
    np.testing.assert_array_equal(line, np.zeros((3, 3)))
    # Mirrored in x: the outward normal at (1, 0, 0) lands at (−1, 0, 0) pointing out, −x.
    mirror = transforms.normal_matrix(transforms.scaling(-1, 1, 1))
    np.testing.assert_allclose(mirror @ [1.0, 0.0, 0.0], [-1, 0, 0])
    assert transforms.mirrors(transforms.scaling(-1, 1, 1))
    assert not transforms.mirrors(transforms.scaling(-1, -1, 1))


@pytest.mark.parametrize("backend", BACKENDS)
def test_mirrored_sphere_renders_like_the_unmirrored(gpu, tmp_path, backend):
    plain = render(scene_of(tmp_path, sphere("1 1 1"), name="a"), SIZE, backend=backend)
    mirrored = render(scene_of(tmp_path, sphere("-1 1 1"), name="b"), SIZE, backend=backend)
    assert plain[..., :3].max() > 120  # lit: the peak is 139/255
    diff = np.abs(plain.astype(int) - mirrored.astype(int))[..., :3]
    assert diff.max() <= 1, diff.max()  # peak 0.28 instead of 0.70 before (inside out)


def test_flattened_sphere_is_a_lit_disc(gpu, tmp_path):
    scene = scene_of(tmp_path, sphere("1 1 1e-13", shader="Phong"))
    images = {b: render(scene, SIZE, backend=b, target_format="rgba32float") for b in BACKENDS}
    ref = images["numpy"][..., :3]
    assert ref.max() > 0.5  # the light at (3, 3, 5) lights the face toward the camera
    for backend in ("wgsl", "glsl"):
        np.testing.assert_allclose(images[backend][..., :3], ref, atol=1e-5)


def test_grazing_light_opposite_the_view_matches_float64(gpu, tmp_path):
    """L ≈ −V, both grazing a plane from opposite sides: V·H from the dot product cancelled
    (4 % at the peak before); ½|L + V| keeps float32's precision."""
    body = (
        "<material><name>M</name><data><type>CookTorrance</type><roughness>0.2</roughness>"
        "</data></material><object><name>P</name><data><mesh>Plane</mesh><material>M"
        "</material><scale>2000 1 2000</scale></data></object>"
        '<object><name>L</name><data type="SceneLight"><translation>0 0.1 -1000</translation>'
        "<intensity>1e6 1e6 1e6</intensity></data></object>"
    )
    camera = ("<translation>0 0.2 8</translation><zPlanes>0.02 1000</zPlanes>"
              "<perspective>1e-4 1e-4</perspective>")  # fmt: skip
    scene = scene_of(tmp_path, body, camera)
    gpu_image = render(scene, SIZE, target_format="rgba32float")[..., :3].astype(float)
    ref = render(scene, SIZE, backend="numpy", target_format="rgba32float")[..., :3]
    assert ref.max() > 1e4
    assert np.abs(gpu_image - ref).max() / ref.max() < 1e-3


@pytest.mark.parametrize("t", [1e3, 1e5, 1e7])
def test_far_from_the_origin_the_gpu_matches_numpy(gpu, scenes_dir, t):
    from a4wgpu.diagnostics.invariance import channel_delta, translated

    scene = translated(load_scene(scenes_dir / "TwoSpheresCookTorrance.xml"), t)
    delta = channel_delta(render(scene, SIZE), render(scene, SIZE, backend="numpy"))
    assert delta.max() <= 2  # 255 at 1e6 and 1e7 with world coordinates in float32


def test_frame_values_are_eye_relative(scenes_dir):
    from a4wgpu.diagnostics.invariance import translated

    scene = translated(load_scene(scenes_dir / "TwoSpheresPhong.xml"), 1e7)
    frame = interface.frame_values(scene, 8, 6)
    np.testing.assert_array_equal(frame.origin, scene.camera.position)
    np.testing.assert_allclose(frame.camera_position, 0.0, atol=1e-9)
    np.testing.assert_allclose(frame.view[:3, 3], 0.0, atol=1e-9)  # no eye translation left
    np.testing.assert_allclose(
        frame.light_positions, [light.position - frame.origin for light in scene.lights]
    )
    obj = scene.drawables()[0]
    world = interface.object_world(obj, frame.origin)
    np.testing.assert_allclose(world[:3, 3], obj.world[:3, 3] - frame.origin)
    assert np.abs(world[:3, 3]).max() < 100  # small, not 1e7: float32 keeps its digits


def test_light_within_rounding_of_the_surface_lights_nothing_on_every_backend(gpu):
    """The one rule (lighting.wgsl light_sample): a light nearer the point than 1e-5 of their
    distances from the eye has no direction there and adds nothing — GPU and numpy alike."""
    from a4wgpu.backends.numpy import shading
    from a4wgpu.diagnostics.stability import Probes, frame_bytes

    P = np.array([[3.0, 1.0, -2.0]] * 3)
    offsets = np.array([1e-7, 1e-3, 1e-1])[:, None] * np.linalg.norm(P[0]) * unit(np.ones(3))
    N = np.tile(unit(np.array([1.0, 1.0, 1.0])), (3, 1))
    V = unit(-P)
    a = np.hstack([N, np.full((3, 1), 0.3)])
    b = np.hstack([V, np.full((3, 1), 50.0)])
    outs = []
    for k in range(3):
        lights = (P[k : k + 1] + offsets[k], np.ones((1, 3)))
        gpu_out = Probes(gpu.device).run("shade", a[k : k + 1], b[k : k + 1], P[k : k + 1],
                                         frame=frame_bytes(*lights))  # fmt: skip
        ref = shading.blinn_phong(N[k : k + 1], V[k : k + 1], P[k : k + 1], np.ones((1, 3)),
                                  np.ones((1, 3)), 50.0, lights, np.zeros(3))  # fmt: skip
        outs.append((float(gpu_out[0, 0]), float(ref[0, 0])))
    assert outs[0] == (0.0, 0.0)  # 1e-7 of the distance: rounding noise, no light
    for got, want in outs[1:]:
        assert want > 0 and got == pytest.approx(want, rel=1e-4)


def test_numpy_clips_a_huge_plane_under_the_eye_exactly(gpu, tmp_path):
    """A plane 0.001 under the eye: its triangles are 1e36 wide at scale 1e38; interpolating
    a near-plane vertex between their far ends in float64 lost the plane (0 px covered, the
    GPU 9910).  Clipped exactly, it covers what the same plane covers at scale 1e4."""
    covered = []
    for scale in ("1e4", "1e38"):
        body = (
            "<material><name>M</name><data><type>Ambient</type></data></material>"
            f"<object><name>P</name><data><mesh>Plane</mesh><material>M</material><scale>{scale}"
            f" 1 {scale}</scale><translation>0 -0.001 6</translation></data></object>"
        )
        scene = scene_of(tmp_path, body, "<rotation>-5 0 0</rotation><translation>0 0 6"
                         "</translation>", name=f"p{scale}")  # fmt: skip
        image = render(scene, (80, 60), backend="numpy")
        covered.append(int((image[..., :3].max(axis=-1) > 0).sum()))
    assert covered[0] > 0 and covered[1] == covered[0]
    gpu_image = render(scene_of(tmp_path, body.replace("1e38", "1e4"), name="g"), (80, 60))
    assert gpu_image.shape == (60, 80, 4)


@pytest.mark.parametrize(
    ("camera", "message"),
    [
        ("<translation>0 0 6</translation><perspective>1e-45 1e-45</perspective>",
         "the camera's <perspective> 1e-45 1e-45 at near 0.01 gives a projection scale "
         "2·near/size of 2e+43, above the supported 1e+07"),
        ("<translation>0 0 1e30</translation>",
         "the camera is 1e+30 from the world origin, 1e+32 times its near distance (0.01); the "
         "supported ratio is at most 1e+12"),
    ],
)  # fmt: skip
def test_float32_limits_are_refused_at_load(tmp_path, camera, message):
    with pytest.raises(A4Error) as info:
        scene_of(tmp_path, sphere("1 1 1"), camera)
    assert message in info.value.detail


def test_exposure_limit_is_relative_to_the_scenes_scale(tmp_path):
    """The same scene in metres and in micrometres: both load (the limit is on I/length²)."""
    for s, intensity in ((1.0, "1e13"), (1e6, "1e25")):
        body = sphere(f"{s} {s} {s}").replace("10 10 10", f"{intensity} {intensity} {intensity}")
        body = body.replace("3 3 5", f"{3 * s} {3 * s} {5 * s}")
        camera = (f"<translation>0 0 {6 * s}</translation><zPlanes>{0.02 * s} {1000 * s}"
                  f"</zPlanes><perspective>{0.01 * s} {0.01 * s}</perspective>")  # fmt: skip
        scene_of(tmp_path, body, camera)
    with pytest.raises(A4Error, match="above the supported 1e\\+16"):
        scene_of(tmp_path, sphere("1 1 1").replace("10 10 10", "1e17 1e17 1e17"))


def test_web_bundle_sends_the_render_origin_and_the_winding(tmp_path):
    from a4wgpu.web.bundle import build_bundle

    body = sphere("-1 1 1") + (
        "<object><name>T</name><data><mesh>Sphere</mesh><material>M</material>"
        "<translation>3 0 0</translation></data></object>"
    )
    scene = scene_of(tmp_path, body, "<translation>1e6 0 6</translation>")
    description = build_bundle(scene, 16, 12).description
    assert description["frame"]["origin"] == [1e6, 0.0, 6.0]
    pipelines = description["pipelines"]
    states = [pipelines[d["pipeline"]]["state"] for d in description["draws"]]
    faces = [s["primitive"]["frontFace"] for s in states]
    assert faces == ["cw", "ccw"]
