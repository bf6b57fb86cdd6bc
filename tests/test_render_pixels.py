"""Rendered pixels against an independent computation: rays through pixel centres hit the
analytic spheres (or ray-march the displaced one), and docs/design.md §4 is evaluated there in
float64, with no code shared with a4wgpu.  A texture enters as the interval of the texels
around the analytic uv (the texels themselves are input data, read through the resource
cache); the sphere's uv comes from inverting its parameterisation here."""

from __future__ import annotations

import numpy as np
import pytest

from a4wgpu.scene.parser import load_scene

W, H = 320, 240
# The bound is set by the tessellation (120×80 quads): a facet lies up to 1 − cos(1.5°) ≈
# 3.4e-4 inside the unit sphere, so the ray meets it at a point shifted tangentially by about
# 3.4e-4/(N·V) from the analytic hit, and linear interpolation of the vertex normals adds up to
# h²/8 ≈ 3.4e-4 rad.  With δ = 1e-3/(N·V) rad as the normal error, a pixel may differ by
# δ · (exposure·Σ I/r² · max kd  +  50 · specular part) — the Lambert slope and a lobe of
# exponent 50 (Beckmann with m = 0.3 is gentler) — plus 1e-4 for float32 and interpolation.
# Measured (on the large spheres of TwoSpheres*): the worst pixel uses 53 % of this bound.
NORMAL_ERROR = 1e-3
LOBE_SLOPE = 50.0
ABS_BOUND = 1e-4


def camera_rays(scene):
    cam = scene.camera
    p = cam.projection_matrix(W, H)
    xs = (np.arange(W) + 0.5) / W * 2 - 1
    ys = 1 - (np.arange(H) + 0.5) / H * 2
    x, y = np.meshgrid(xs, ys)
    # Camera-space direction through the pixel centre (perspective: x_ndc = P00·x/−z).
    d_cam = np.stack([x / p[0, 0], y / p[1, 1], -np.ones_like(x)], -1)
    d = d_cam @ cam.world[:3, :3].T
    return cam.position, d / np.linalg.norm(d, axis=-1, keepdims=True)


def hit_spheres(scene, origin, dirs):
    """Nearest hit with each unit-sphere object: (t, object index) per pixel, inf where none."""
    best_t = np.full(dirs.shape[:2], np.inf)
    best_i = np.full(dirs.shape[:2], -1)
    for i, obj in enumerate(scene.drawables()):
        centre = obj.world[:3, 3]
        radius = obj.world[0, 0]
        oc = origin - centre
        b = dirs @ oc
        c = oc @ oc - radius * radius
        disc = b * b - c
        t = np.where(disc > 0, -b - np.sqrt(np.maximum(disc, 0)), np.inf)
        closer = (t > 0) & (t < best_t)
        best_t[closer], best_i[closer] = t[closer], i
    return best_t, best_i


def shade(scene, material, P, N, V, kd=None):
    """docs/design.md §4 for Phong (and DispMapped) and CookTorrance, in float64; ``kd`` per
    pixel (n, 3) or the material's constant colour; returns (colour, specular)."""
    if kd is None:
        kd = np.array(material.diffuse.color[:3]) / 255
    ks = np.array(material.specular.color[:3]) / 255
    total = np.zeros(P.shape)
    spec_total = np.zeros(P.shape)
    for light in scene.lights:
        d = light.position - P
        r2 = (d * d).sum(-1, keepdims=True)
        L = d / np.sqrt(r2)
        H_ = L + V
        H_ /= np.linalg.norm(H_, axis=-1, keepdims=True)
        nl = (N * L).sum(-1, keepdims=True)
        nh = (N * H_).sum(-1, keepdims=True)
        I = np.array(light.intensity) / r2
        if material.shader in ("Phong", "DispMapped"):  # DispMapped shades with Blinn-Phong
            spec = ks * np.maximum(nh, 0) ** material.shininess
            total += I * (kd * np.maximum(nl, 0) + spec)
            spec_total += I * spec
        else:
            nv = (N * V).sum(-1, keepdims=True)
            vh = (V * H_).sum(-1, keepdims=True)
            m = material.roughness
            F = 0.04 + 0.96 * (1 - vh) ** 5
            tan2 = (1 - nh**2) / nh**2
            D = np.exp(-tan2 / m**2) / (m**2 * nh**4)
            G = np.minimum(1, np.minimum(2 * nh * nv / vh, 2 * nh * nl / vh))
            lit = nl > 0
            spec = np.where(lit, ks * F * D * G / (np.pi * nv * nl), 0)
            total += I * np.maximum(nl, 0) * (kd + spec)
            spec_total += I * np.maximum(nl, 0) * spec
    ambient = np.array(scene.ambient) * kd
    e = scene.camera.exposure
    return e * (total + ambient), e * spec_total


def sphere_uv(n: np.ndarray) -> np.ndarray:
    """(u, v) of unit object-space directions, inverting MeshGenSphere's parameterisation
    P = (−sinθ·sinφ, cosφ, −cosθ·sinφ), u = θ/2π, v = 1 − φ/π."""
    theta = np.arctan2(-n[:, 0], -n[:, 2]) % (2 * np.pi)
    phi = np.arccos(np.clip(n[:, 1], -1, 1))
    return np.stack([theta / (2 * np.pi), 1 - phi / np.pi], -1)


def texel_range(texels: np.ndarray, uv: np.ndarray, reach: int = 1):
    """Per-channel min and max (in [0, 1]) of the texels a clamp-to-edge linear lookup at uv
    could read, widened by ``reach`` texels each way for the uv error of the tessellation.
    Any filtered value there — exact or rounded to 8 bits, as lavapipe's — lies inside."""
    h, w = texels.shape[:2]
    x0 = np.floor(uv[:, 0] * w - 0.5).astype(int)
    y0 = np.floor(uv[:, 1] * h - 0.5).astype(int)
    lo = np.full((len(uv), 3), np.inf)
    hi = np.full((len(uv), 3), -np.inf)
    for dy in range(-reach, 2 + reach):
        for dx in range(-reach, 2 + reach):
            t = texels[np.clip(y0 + dy, 0, h - 1), np.clip(x0 + dx, 0, w - 1), :3] / 255
            lo, hi = np.minimum(lo, t), np.maximum(hi, t)
    return lo, hi


@pytest.mark.parametrize("name", ["TestScenePhong", "TestSceneCookTorrance", "TwoSpheresPhong"])
def test_pixels_match_analytic_spheres(gpu, scenes_dir, name):
    """Constant-colour spheres against the analytic shading; textured ones (the Earth of
    TestScenePhong) against the interval the texels around the analytic uv allow."""
    from a4wgpu.resources.loader import ResourceCache

    scene = load_scene(scenes_dir / f"{name}.xml")
    image = gpu.prepare(scene, W, H, target_format="rgba32float").render()
    origin, dirs = camera_rays(scene)
    t, idx = hit_spheres(scene, origin, dirs)
    drawables = scene.drawables()

    # Background pixels (no sphere within a pixel's reach) are exactly the clear colour.
    far = ~np.isfinite(t)
    far &= np.roll(far, 1, 0) & np.roll(far, -1, 0) & np.roll(far, 1, 1) & np.roll(far, -1, 1)
    assert far.sum() > 0.5 * W * H
    np.testing.assert_array_equal(image[far], [[*scene.background, 1.0]] * int(far.sum()))

    checked = {"constant": 0, "textured": 0}
    for i, obj in enumerate(drawables):
        material = scene.material_of(obj)
        rows, cols = np.nonzero(idx == i)
        P = origin + dirs[rows, cols] * t[rows, cols, None]
        N = (P - obj.world[:3, 3]) / obj.world[0, 0]
        V = -dirs[rows, cols]
        # Stay away from silhouettes, where a pixel may see the facet edge instead.
        keep = (N * V).sum(-1) > 0.3
        rows, cols, P, N, V = rows[keep], cols[keep], P[keep], N[keep], V[keep]
        got = image[rows, cols, :3]
        if material.shader == "Ambient":
            kd = np.array(material.diffuse.color[:3]) / 255
            np.testing.assert_array_equal(got, np.broadcast_to(kd.astype(np.float32), got.shape))
            checked["constant"] += len(rows)
            continue
        if material.diffuse.is_texture:
            texels = ResourceCache().texture(scene.textures[material.diffuse.texture])
            n_obj = N @ np.linalg.inv(obj.world[:3, :3] / obj.world[0, 0]).T  # object space
            uv = sphere_uv(n_obj)
            # Near the poles u is ill-defined and the seam's clamped footprint is one-sided.
            keep = (np.abs(n_obj[:, 1]) < 0.95) & (uv[:, 0] > 0.01) & (uv[:, 0] < 0.99)
            rows, cols, P, N, V, uv, got = (a[keep] for a in (rows, cols, P, N, V, uv, got))
            kd_lo, kd_hi = texel_range(texels, uv)
            checked["textured"] += len(rows)
        else:
            kd_lo = kd_hi = np.broadcast_to(np.array(material.diffuse.color[:3]) / 255, P.shape)
            checked["constant"] += len(rows)
        # Shading is increasing in kd (every coefficient of kd is ≥ 0): the colour lies between
        # the shading of the lowest and of the highest texel values.
        low, spec = shade(scene, material, P, N, V, kd_lo)
        high, _ = shade(scene, material, P, N, V, kd_hi)
        irradiance = sum(
            light.intensity[0] / ((light.position - P) ** 2).sum(-1) for light in scene.lights
        )
        slope = scene.camera.exposure * irradiance * kd_hi.max(-1) + LOBE_SLOPE * spec.max(-1)
        bound = (ABS_BOUND + NORMAL_ERROR / (N * V).sum(-1) * slope)[:, None]
        worst = np.maximum(low - bound - got, got - high - bound)
        assert worst.max() <= 0, (
            f"{obj.name}: rendered − analytic exceeds the bound by {worst.max():.2e} at "
            f"pixel {rows[worst.max(-1).argmax()]}, {cols[worst.max(-1).argmax()]}"
        )
        if material.diffuse.is_texture:  # the texture is really there: the interval is tight
            assert np.median((high - low).max(-1)) < 0.25 * np.median(high.max(-1))
    assert checked["constant"] + checked["textured"] > 1000, checked
    textured = any(scene.material_of(o).diffuse.is_texture for o in drawables)
    assert (checked["textured"] > 1000) == textured, checked


def test_rgba8_png_is_clamped_rounded_float(gpu, scenes_dir):
    scene = load_scene(scenes_dir / "TestSceneCookTorrance.xml")
    floats = gpu.prepare(scene, 64, 48, target_format="rgba32float").render()
    bytes8 = gpu.prepare(scene, 64, 48).render()
    assert bytes8.dtype == np.uint8
    expected = np.clip(floats, 0, 1) * 255
    # unorm conversion rounds to nearest; allow 1 step for float rounding at .5 boundaries.
    assert np.abs(bytes8.astype(float) - expected).max() <= 0.5 + 1e-3


# --- DispMapped (normals not recomputed) against a float64 ray-march of the displaced sphere ---

DISP_K = 0.3  # dispMagnitude
DISP_SCALE = 0.8  # the ball's <scale>: the displacement is in object space, so it scales too


def disp_height(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """A smooth height field in [0.1, 0.9], asymmetric in u and in v, constant at each pole."""
    return 0.5 + 0.25 * np.sin(2 * np.pi * u) * np.sin(np.pi * v) + 0.15 * np.cos(np.pi * v)


def disp_scene(tmp_path):
    from PIL import Image

    w, h = 512, 256
    u = (np.arange(w) + 0.5) / w
    v = 1 - (np.arange(h) + 0.5) / h  # image row 0 is the top, v = 1 (files are flipped)
    grey = np.round(255 * disp_height(u[None, :], v[:, None])).astype(np.uint8)
    Image.fromarray(np.stack([grey] * 3, -1)).save(tmp_path / "height.png")
    path = tmp_path / "disp.xml"
    path.write_text(f"""<scene>
      <texture><name>Height</name><data><file>height.png</file></data></texture>
      <material><name>Bumpy</name><data><type>DispMapped</type>
        <diffuse><color>200 120 40 255</color></diffuse><normal><texture>Height</texture></normal>
        <dispMagnitude>{DISP_K}</dispMagnitude></data></material>
      <object><name>Ball</name><data><mesh>Sphere</mesh><material>Bumpy</material>
        <scale>{DISP_SCALE} {DISP_SCALE} {DISP_SCALE}</scale></data></object>
      <object><name>L1</name><data type="SceneLight"><translation>2 3 4</translation>
        <intensity>8 8 8</intensity></data></object>
      <object><name>L2</name><data type="SceneLight"><translation>-3 -1 3</translation>
        <intensity>4 4 4</intensity></data></object>
      <object><name>A</name><data type="SceneLight"><intensity>0.05 0.05 0.05</intensity>
        <isAmbient>true</isAmbient></data></object>
      <object><name>Camera</name><data type="SceneCamera"><translation>0 0 10</translation>
        <zPlanes>0.02 1000</zPlanes><perspective>0.01 0.01</perspective></data></object>
    </scene>""")
    return load_scene(path)


def radius_excess(points: np.ndarray, grow: float = 0.0) -> np.ndarray:
    """|p| − (1 + k·h(u, v) + grow) of the displaced unit sphere: negative inside."""
    r = np.linalg.norm(points, axis=-1)
    uv = sphere_uv((points / r[..., None]).reshape(-1, 3)).reshape(*points.shape[:-1], 2)
    return r - (1 + DISP_K * disp_height(uv[..., 0], uv[..., 1]) + grow)


def ray_march(
    origin: np.ndarray, dirs: np.ndarray, grow: float = 0.0, steps: int = 200
) -> np.ndarray:
    """First hit of each ray with the displaced sphere (radius ≤ 1 + k): t, inf for a miss.
    Fixed steps through the bounding sphere (a step is ~0.012 units, far below the bumps'
    scale of ~1), then 40 bisections of the first sign change."""
    shape = dirs.shape[:-1]
    dirs = dirs.reshape(-1, 3)
    b = dirs @ origin
    disc = b * b - (origin @ origin - (1 + DISP_K + grow) ** 2)
    rays = np.nonzero(disc > 0)[0]
    d = dirs[rays]
    t0 = -b[rays] - np.sqrt(disc[rays])
    t1 = -b[rays] + np.sqrt(disc[rays])
    lo, hi = t0.copy(), np.full(len(rays), np.inf)
    for k in range(1, steps + 1):
        t = t0 + (t1 - t0) * k / steps
        open_ = ~np.isfinite(hi)
        inside = np.zeros(len(rays), bool)
        inside[open_] = radius_excess(origin + d[open_] * t[open_, None], grow) < 0
        hi[inside] = t[inside]
        lo[~inside & open_] = t[~inside & open_]
    found = np.isfinite(hi)
    lo, hi, d = lo[found], hi[found], d[found]
    for _ in range(40):
        mid = (lo + hi) / 2
        inside = radius_excess(origin + d * mid[:, None], grow) < 0
        hi, lo = np.where(inside, mid, hi), np.where(inside, lo, mid)
    out = np.full(len(dirs), np.inf)
    out[rays[found]] = hi
    return out.reshape(shape)


def test_displaced_sphere_silhouette_and_shading_match_a_ray_march(gpu, tmp_path):
    """DispMapped without recomputed normals: the surface P·(1 + k·h(uv)) — the height read at
    the vertices and interpolated across the 120×80 facets — against a float64 ray-march of the
    continuous displaced sphere; the shading normal is the undisplaced sphere's at the hit uv.
    Silhouette: every pixel whose centre ray hits (misses) the analytic surface by more than a
    pixel's footprint is covered (background).  Shading: Blinn-Phong at the hit, within the
    bound of the spheres above (the facets' normal error), which holds unchanged."""
    scene = disp_scene(tmp_path)
    image = gpu.prepare(scene, W, H, target_format="rgba32float").render()
    origin, dirs = camera_rays(scene)
    S = DISP_SCALE  # march in object space (the ball is at the origin)
    t = ray_march(origin / S, dirs) * S
    hit = np.isfinite(t)
    covered = np.any(image[..., :3] != 0, axis=-1)  # background is black, the ball never is
    # A pixel is 2·10·0.005/0.02/240 ≈ 0.021 world units at the ball: rays that hit the
    # surface shrunk by two pixels are covered, rays that miss it grown by two pixels are not.
    pixel = 2 * 10 * 0.005 / 0.02 / H
    inner = np.isfinite(ray_march(origin / S, dirs, grow=-2 * pixel / S))
    outer = np.isfinite(ray_march(origin / S, dirs, grow=2 * pixel / S))
    assert covered[inner].all() and not covered[~outer].any()
    assert (outer & ~inner).sum() < 0.2 * inner.sum()  # a band ~4 px wide along the outline
    # The silhouette moves with the height: the bulge at u = 1/4 (left, x < 0) reaches further
    # than the dent at u = 3/4 (right).
    row = H // 2
    xs = np.nonzero(covered[row])[0]
    centre = W / 2
    assert centre - xs.min() > xs.max() - centre + 4, (xs.min(), xs.max())  # 0.8·0.15 ≈ 6 px
    cols_hit = np.nonzero(hit[row])[0]
    assert abs(xs.min() - cols_hit.min()) <= 1 and abs(xs.max() - cols_hit.max()) <= 1

    # Shading away from the silhouette.
    material = scene.materials["Bumpy"]
    rows, cols = np.nonzero(hit)
    P = origin + dirs[rows, cols] * t[rows, cols, None]
    N = P / np.linalg.norm(P, axis=-1, keepdims=True)  # the mesh normal: not recomputed
    V = -dirs[rows, cols]
    keep = (N * V).sum(-1) > 0.3
    rows, cols, P, N, V = rows[keep], cols[keep], P[keep], N[keep], V[keep]
    expected, spec = shade(scene, material, P, N, V)
    got = image[rows, cols, :3]
    kd = np.array(material.diffuse.color[:3]) / 255
    irradiance = sum(
        light.intensity[0] / ((light.position - P) ** 2).sum(-1) for light in scene.lights
    )
    slope = scene.camera.exposure * irradiance * kd.max() + LOBE_SLOPE * spec.max(-1)
    bound = (ABS_BOUND + NORMAL_ERROR / (N * V).sum(-1) * slope)[:, None]
    worst = np.abs(got - expected) - bound
    assert len(rows) > 5000
    assert worst.max() <= 0, f"exceeds the bound by {worst.max():.2e}"
