"""Textures and cube maps: file loading, generators, face selection (fast, no GPU)."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
from PIL import Image

from a4wgpu.errors import A4Error
from a4wgpu.resources import cubemaps, noise, textures
from a4wgpu.resources.cubemaps import (
    VALIDATION_COLORS,
    cube_face_coords,
    cube_texel_directions,
    load_cubemap_dir,
    sample_cube_nearest,
)
from a4wgpu.resources.images import load_image
from a4wgpu.resources.registry import CUBEMAPS, TEXTURES
from a4wgpu.resources.textures import decode_normals

RED, GREEN, BLUE, WHITE = (255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255,) * 4


def _png(path, rgb_rows) -> None:
    Image.fromarray(np.array(rgb_rows, np.uint8)).save(path)


# --------------------------------------------------------------------------------------------
# Image files
# --------------------------------------------------------------------------------------------


def test_load_image_flips_row_0_to_the_bottom(tmp_path):
    path = tmp_path / "four.png"
    _png(path, [[RED, GREEN], [BLUE, WHITE]])  # file order: top row red green
    img = load_image(path)
    assert img.shape == (2, 2, 4) and img.dtype == np.uint8
    assert img[0].tolist() == [list(BLUE), list(WHITE)]  # row 0 = v = 0 = bottom of the picture
    assert img[1].tolist() == [list(RED), list(GREEN)]
    assert img.flags["C_CONTIGUOUS"]


def test_load_image_converts_grey_palette_and_16_bit(tmp_path):
    Image.fromarray(np.array([[0, 200]], np.uint8), "L").save(tmp_path / "g.png")
    assert load_image(tmp_path / "g.png")[0].tolist() == [[0, 0, 0, 255], [200, 200, 200, 255]]

    pal = Image.new("P", (2, 1))
    pal.putpalette([10, 20, 30, 40, 50, 60] + [0] * 762)
    pal.putpixel((0, 0), 0)
    pal.putpixel((1, 0), 1)
    pal.save(tmp_path / "p.png")
    assert load_image(tmp_path / "p.png")[0].tolist() == [[10, 20, 30, 255], [40, 50, 60, 255]]

    Image.fromarray(np.array([[0, 32896, 65535]], np.uint16)).save(tmp_path / "g16.png")
    g16 = load_image(tmp_path / "g16.png")
    assert g16[0, :, 0].tolist() == [0, 128, 255]  # scaled, not clipped at 255
    assert g16[0, :, 3].tolist() == [255, 255, 255]


def test_image_load_errors(tmp_path):
    missing = tmp_path / "nope.png"
    with pytest.raises(A4Error) as e:
        load_image(missing)
    assert str(e.value) == f"{missing}: image file not found; check the file name and folder"

    junk = tmp_path / "junk.png"
    junk.write_bytes(b"this is not an image, just text\n" * 4)
    with pytest.raises(A4Error) as e:
        load_image(junk)
    assert str(e.value) == (
        f"{junk}: not an image Pillow can read (expected PNG or JPEG); re-export it as .png or .jpg"
    )

    buf = io.BytesIO()
    noise = np.random.default_rng(1).integers(0, 256, (64, 64, 3), dtype=np.uint8)
    Image.fromarray(noise).save(buf, "PNG")
    cut = tmp_path / "cut.png"
    cut.write_bytes(buf.getvalue()[: len(buf.getvalue()) // 2])
    with pytest.raises(A4Error) as e:
        load_image(cut)
    assert str(e.value) == (
        f"{cut}: image data is truncated or corrupt; re-export or re-download the file"
    )

    with pytest.raises(A4Error) as e:
        load_image(tmp_path)
    assert str(e.value) == (
        f"{tmp_path}: expected an image file but this is a folder; name a .png or .jpg file"
    )


def test_decompression_bomb_is_refused(tmp_path, monkeypatch):
    path = tmp_path / "big.png"
    _png(path, np.zeros((40, 40, 3), np.uint8))
    monkeypatch.setattr(Image, "MAX_IMAGE_PIXELS", 1000)  # 1600 px: Pillow only warns
    with pytest.raises(A4Error) as e:
        load_image(path)
    msg = str(e.value)
    assert msg.startswith(f"{path}: image is too large to decode safely (")
    assert msg.endswith("raise PIL.Image.MAX_IMAGE_PIXELS (now 1000) if you trust the file")


# --------------------------------------------------------------------------------------------
# TexGenSphereNormalMap against an independent, plain-Python evaluation
# --------------------------------------------------------------------------------------------


def _expected_normal_texel(i: int, j: int, size: int, res: int, radius: float):
    """The assignment's rule, written out: nearest of all res² centres, disc test, sphere normal."""
    u, v = (i + 0.5) / size, (j + 0.5) / size
    best, best_d, within = None, math.inf, 0
    for k in range(res):
        for l in range(res):
            cu, cv = (k + 0.5) / res, (l + 0.5) / res
            d = math.hypot((u - cu) * res, (v - cv) * res)
            within += d < radius
            if d < best_d:
                best, best_d = (cu, cv), d
    inside = best_d < radius
    uu, vv = best if inside else (u, v)
    theta, phi = 2.0 * math.pi * uu, math.pi * (1.0 - vv)
    n = (-math.sin(theta) * math.sin(phi), math.cos(phi), -math.cos(theta) * math.sin(phi))
    kind = "overlap" if within >= 2 else "inside" if inside else "outside"
    return [(c + 1.0) / 2.0 * 255.0 for c in n], kind


@pytest.mark.parametrize("res", [1, 4, 10])
@pytest.mark.parametrize("radius", [0.25, 0.5, 1.0])
def test_sphere_normal_map_matches_independent_evaluation(res, radius):
    size = 256
    gen = TEXTURES.get("TexGenSphereNormalMap")
    img = gen(resolution=res, bumpRadius=radius, size=size)
    assert img.shape == (size, size, 4) and img.dtype == np.uint8
    assert (img[..., 3] == 255).all()
    kinds = set()
    for j in range(3, size, 7):
        for i in range(2, size, 7):
            exact, kind = _expected_normal_texel(i, j, size, res, radius)
            kinds.add(kind)
            for c in range(3):
                x = exact[c]
                ok = {math.floor(x + 0.5)}
                if abs(x - math.floor(x) - 0.5) < 1e-9:  # a component of exactly 0: either side
                    ok |= {math.floor(x), math.ceil(x)}
                assert int(img[j, i, c]) in ok, (i, j, c, kind, x)
    assert "inside" in kinds or "overlap" in kinds
    if radius < 0.7:  # the discs leave gaps
        assert "outside" in kinds
    if radius > 0.5 and res > 1:  # neighbouring discs intersect: the nearest centre wins
        assert "overlap" in kinds


def test_sphere_normal_map_defaults_and_unit_normals():
    gen = TEXTURES.get("TexGenSphereNormalMap")
    assert gen.defaults() == {"resolution": 10, "bumpRadius": 0.5, "size": 256}
    img = gen()
    n = decode_normals(img)
    length = np.linalg.norm(n, axis=-1)
    assert np.abs(length - 1.0).max() < 0.01  # 8-bit quantisation only
    # bumpRadius 0: no discs, the plain sphere normals.
    plain = gen(bumpRadius=0.0)
    u, v = textures.texel_centres(256, 256)
    assert np.array_equal(plain, textures.encode_normals(textures.sphere_normals(u, v)))
    # Inside a disc the normal is constant: the 3×3 texels around a disc centre agree.
    i = int(0.35 * 256)  # disc column k = 3, centre u = 0.35
    j = int(0.55 * 256)
    block = img[j - 1 : j + 2, i - 1 : i + 2, :3].reshape(-1, 3)
    assert (block == block[0]).all()


# --------------------------------------------------------------------------------------------
# Simple generators
# --------------------------------------------------------------------------------------------


def test_checker_board_tiles():
    img = TEXTURES.get("TexGenCheckerBoard")()
    assert img.shape == (256, 256, 4)
    assert set(np.unique(img[..., :3])) == {0, 255}
    assert (img[..., 3] == 255).all()
    assert img[0, 0, 0] == 0  # (u, v) = (0, 0) tile is black
    assert img[0, 32, 0] == 255 and img[32, 0, 0] == 255 and img[32, 32, 0] == 0
    assert img[255, 255, 0] == 0  # tile (7, 7)
    tiles = img[16::32, 16::32, 0]
    assert tiles.tolist() == [[255 * ((a + b) % 2) for a in range(8)] for b in range(8)]
    assert (img[:32, :32] == img[0, 0]).all()  # a tile is uniform


def test_uv_grid_channels():
    img = TEXTURES.get("TexGenUVGrid")(size=64)
    i, j = 10, 50
    assert img[j, i, 0] == math.floor((i + 0.5) / 64 * 255 + 0.5)
    assert img[j, i, 1] == math.floor((j + 0.5) / 64 * 255 + 0.5)
    assert img[j, i, 2] in (0, 255)
    assert img[1, 1, 2] == 0 and img[0, 5, 2] == 255 and img[5, 8, 2] == 255  # lines every 1/8


# --------------------------------------------------------------------------------------------
# Planet and terrain stand-ins
# --------------------------------------------------------------------------------------------


def _clear_caches():
    textures._planet_fields.cache_clear()
    textures._terrain_raw.cache_clear()
    noise._noise_tables.cache_clear()


@pytest.mark.parametrize("seed", [4620, 7])
def test_planet_color_and_height_share_the_land_mask(seed):
    size = 128
    color = TEXTURES.get("TexGenPlanetColor")(size=size, seed=seed)
    _clear_caches()  # the height must agree when computed afresh, not only through the cache
    height = TEXTURES.get("TexGenPlanetHeight")(size=size, seed=seed)
    assert color.shape == height.shape == (64, 128, 4)
    land = textures.planet_land_mask(size, seed)
    assert 0.15 < land.mean() < 0.6
    assert np.array_equal(height[..., 0] > 0, land)  # ocean exactly 0, land ≥ 1
    assert (height[..., 0] == height[..., 1]).all() and (height[..., 1] == height[..., 2]).all()
    # Away from the ice caps (|latitude| < 45°), ocean is blue and land is not.
    rows = slice(16, 48)
    c = color[rows].astype(int)
    blue = (c[..., 2] > c[..., 0] + 40) & (c[..., 2] >= c[..., 1])
    assert np.array_equal(blue, ~land[rows])


def test_planet_is_seamless_in_u():
    height = TEXTURES.get("TexGenPlanetHeight")(size=256, seed=4620)[..., 0].astype(int)
    seam = np.abs(height[:, 0] - height[:, -1]).mean()
    inner = np.abs(np.diff(height, axis=1)).mean()
    assert seam < 3 * inner + 1


def test_generators_are_deterministic_and_seeded():
    for name, kw in [
        ("TexGenPlanetColor", {"size": 64}),
        ("TexGenPlanetHeight", {"size": 64}),
        ("TexGenTerrainHeight", {"size": 64}),
        ("TexGenTerrainColor", {"size": 64}),
        ("TexGenNormalFromHeight", {"size": 64}),
    ]:
        gen = TEXTURES.get(name)
        _clear_caches()
        a = gen(**kw)
        _clear_caches()
        b = gen(**kw)
        assert a.tobytes() == b.tobytes(), name
        assert gen(**kw, seed=1).tobytes() != a.tobytes(), name
    _clear_caches()
    a = CUBEMAPS.get("CubeGenSky")(size=16)
    noise._noise_tables.cache_clear()
    assert CUBEMAPS.get("CubeGenSky")(size=16).tobytes() == a.tobytes()
    assert CUBEMAPS.get("CubeGenSky")(size=16, seed=1).tobytes() != a.tobytes()


def test_terrain_color_matches_height():
    height = TEXTURES.get("TexGenTerrainHeight")(size=128, seed=3)
    color = TEXTURES.get("TexGenTerrainColor")(size=128, seed=3)
    assert height.shape == color.shape == (128, 128, 4)
    water_level = math.floor(0.30 * 255 + 0.5)
    h = height[..., 0]
    assert h.min() == water_level  # the water is flat
    c = color.astype(int)
    water = (c[..., 2] > c[..., 0] + 40) & (c[..., 2] > c[..., 1])
    assert water.any() and (~water).any()
    assert (h[water] == water_level).all()  # blue only where the height is the water surface
    assert not water[h > water_level].any()


# --------------------------------------------------------------------------------------------
# TexGenNormalFromHeight
# --------------------------------------------------------------------------------------------


def test_normal_from_height_validates_its_params():
    gen = TEXTURES.get("TexGenNormalFromHeight")
    with pytest.raises(A4Error) as e:
        gen(space="object", size=16)
    assert str(e.value) == (
        "TexGenNormalFromHeight: unknown space 'object'; choose one of sphere, tangent"
    )
    with pytest.raises(A4Error) as e:
        gen(height="TexGenNope", size=16)
    assert str(e.value).startswith(
        "TexGenNormalFromHeight: height must name a registered texture generator, got "
        "'TexGenNope'; choose one of "
    )
    assert "TexGenPlanetHeight" in str(e.value) and "TexGenTerrainHeight" in str(e.value)


def test_normal_from_height_flat_cases():
    gen = TEXTURES.get("TexGenNormalFromHeight")
    flat = gen(height="TexGenTerrainHeight", space="tangent", strength=0.0, size=32)
    assert (flat[..., :3] == (128, 128, 255)).all()
    sphere = gen(strength=0.0, size=64)  # planet height, sphere space, no relief
    u, v = textures.texel_centres(64, 32)
    assert np.array_equal(sphere, textures.encode_normals(textures.sphere_normals(u, v)))
    # With relief, open ocean (height 0 all around) keeps the plain sphere normal.
    bumped = gen(size=64)
    ocean = TEXTURES.get("TexGenPlanetHeight")(size=64)[..., 0] == 0
    calm = ocean & np.roll(ocean, 1, 1) & np.roll(ocean, -1, 1)
    calm[1:-1] &= ocean[:-2] & ocean[2:]
    calm[[0, -1]] = False
    assert calm.any()
    assert np.array_equal(bumped[calm], sphere[calm])
    assert not np.array_equal(bumped, sphere)
    n = decode_normals(gen(height="TexGenTerrainHeight", space="tangent", size=64))
    assert np.abs(np.linalg.norm(n, axis=-1) - 1).max() < 0.01
    assert (n[..., 2] > 0).all()


def test_sphere_relief_is_the_normal_of_the_displaced_surface():
    """The planet's normal map against the surface itself: r = 1 + a·h along MeshGenSphere's
    normal, its normal the cross product of central differences of the displaced points (no
    gradient formula); they agree to the 8-bit encoding where the relief tilts it by degrees."""
    got = decode_normals(TEXTURES.get("TexGenNormalFromHeight")(size=64))[1:-1]
    h = TEXTURES.get("TexGenPlanetHeight")(size=64)[..., :3].astype(np.float64).mean(-1) / 255
    u, v = textures.texel_centres(64, 32)
    plain = textures.sphere_normals(u, v)
    p = (1.0 + textures.SPHERE_RELIEF * h)[..., None] * plain
    n = np.cross((np.roll(p, -1, 1) - np.roll(p, 1, 1))[1:-1], p[2:] - p[:-2])  # ∂u × ∂v
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    n *= np.sign((n * plain[1:-1]).sum(-1))[..., None]  # outward
    got /= np.linalg.norm(got, axis=-1, keepdims=True)
    degrees = lambda a, b: np.degrees(np.arccos(np.clip((a * b).sum(-1), -1, 1)))  # noqa: E731
    assert (degrees(n, plain[1:-1]) > 5).sum() > 20  # the relief tilts normals by degrees
    assert degrees(n, got).max() < 1.0  # measured 0.35°; inverted relief: 19°


# --------------------------------------------------------------------------------------------
# Cube maps: face selection
# --------------------------------------------------------------------------------------------

# (direction, face, s, t), computed by hand from the Vulkan table in cubemaps' docstring.
FACE_CASES = [
    ((1, 0, 0), 0, 0.5, 0.5),
    ((1, 0.8, -0.8), 0, 0.9, 0.1),  # +X: sc = −rz, tc = −ry
    ((-1, 0, 0), 1, 0.5, 0.5),
    ((-1, 0.8, 0.8), 1, 0.9, 0.1),  # −X: sc = +rz, tc = −ry
    ((0, 1, 0), 2, 0.5, 0.5),
    ((0.8, 1, 0.8), 2, 0.9, 0.9),  # +Y: sc = +rx, tc = +rz
    ((0, -1, 0), 3, 0.5, 0.5),
    ((-0.8, -1, 0.8), 3, 0.1, 0.1),  # −Y: sc = +rx, tc = −rz
    ((0, 0, 1), 4, 0.5, 0.5),
    ((-0.8, -0.8, 1), 4, 0.1, 0.9),  # +Z: sc = +rx, tc = −ry
    ((0, 0, -1), 5, 0.5, 0.5),
    ((0.8, 0.8, -1), 5, 0.1, 0.1),  # −Z: sc = −rx, tc = −ry
]


@pytest.mark.parametrize(("d", "face", "s", "t"), FACE_CASES)
def test_cube_face_selection(d, face, s, t):
    for scale in (1.0, 2.5):  # only the direction matters
        f, ss, tt = cube_face_coords(np.array(d, float) * scale)
        assert int(f) == face
        assert float(ss) == pytest.approx(s, abs=1e-12)
        assert float(tt) == pytest.approx(t, abs=1e-12)


def test_cube_face_selection_batches_ties_and_zero():
    dirs = np.array([c[0] for c in FACE_CASES], float).reshape(3, 4, 3)
    f, s, t = cube_face_coords(dirs)
    assert f.shape == s.shape == t.shape == (3, 4)
    assert f.reshape(-1).tolist() == [c[1] for c in FACE_CASES]
    # Ties: x before y before z (llvmpipe's order), on the shared edge.
    ties = np.array([(1, 1, 0), (0, 1, 1), (1, 1, 1), (-1, 1, 0), (0, -1, -1)], float)
    f, s, t = cube_face_coords(ties)
    assert f.tolist() == [0, 2, 0, 1, 3]
    assert s.tolist() == [0.5, 0.5, 0.0, 0.5, 0.5] and t.tolist() == [0.0, 1.0, 0.0, 0.0, 1.0]
    f, s, t = cube_face_coords(np.zeros(3))
    assert (int(f), float(s), float(t)) == (0, 0.5, 0.5)


def test_texel_directions_invert_face_selection():
    size = 8
    d = cube_texel_directions(size)
    assert d.shape == (6, size, size, 3)
    f, s, t = cube_face_coords(d)
    layer, row, col = np.meshgrid(np.arange(6), np.arange(size), np.arange(size), indexing="ij")
    assert np.array_equal(f, layer)
    assert np.array_equal(np.floor(t * size), row)
    assert np.array_equal(np.floor(s * size), col)
    assert np.allclose(s * size, col + 0.5) and np.allclose(t * size, row + 0.5)


# --------------------------------------------------------------------------------------------
# Cube generators
# --------------------------------------------------------------------------------------------


def test_validation_cube_colours_and_marker():
    size = 64
    cube = CUBEMAPS.get("CubeGenValidation")(size=size)
    assert cube.shape == (6, size, size, 4) and cube.dtype == np.uint8
    m = size // 8
    for f, color in enumerate(VALIDATION_COLORS):
        assert cube[f, size - 1 - size // 16, size // 2, :3].tolist() == list(color)
        assert cube[f, size // 2, size - 2, :3].tolist() == list(color)
        assert (cube[f, :m, :m, :3] == 255).all()  # white marker at row 0, column 0
        assert (cube[f, :m, size - m :, :3] != 255).any(axis=-1).all()  # not at the others
        assert (cube[f, size - m :, :m, :3] != 255).any(axis=-1).all()
        label = cube[f, int(0.3 * size) : int(0.7 * size), :, :3]
        assert (label != color).any(axis=-1).sum() > size  # a label is drawn
    assert (cube[..., 3] == 255).all()
    # Looked up by direction: the +Z face centre is blue, and +X's marker is at s, t ≈ 0,
    # i.e. towards +Y (tc = −ry) and +Z (sc = −rz).
    assert sample_cube_nearest(cube, np.array([0.0, -0.6, 1.0]))[:3].tolist() == [0, 0, 255]
    assert sample_cube_nearest(cube, np.array([1.0, 0.97, 0.97]))[:3].tolist() == [255] * 3
    # Labels differ between faces (asymmetric: flips and swaps are visible).
    masks = [(cube[f, ..., :3] != VALIDATION_COLORS[f]).any(-1) for f in range(6)]
    assert not np.array_equal(masks[0], masks[2])  # "+X" vs "+Y"
    assert not np.array_equal(masks[0], masks[1])  # "+X" vs "-X"


def test_sky_cube_is_seamless_and_plausible():
    size = 64
    sky = CUBEMAPS.get("CubeGenSky")(size=size).astype(int)
    assert sky.shape == (6, size, size, 4)
    # +X's column 0 (s = 0: rz = +|rx|) meets +Z's last column (s = 1: rx = +|rz|), same rows.
    assert np.abs(sky[0, :, 0, :3] - sky[4, :, -1, :3]).max() <= 12
    # −X's last column meets +Z's column 0; +Y's bottom row (t = 1: rz = +) meets +Z's top row.
    assert np.abs(sky[1, :, -1, :3] - sky[4, :, 0, :3]).max() <= 12
    assert np.abs(sky[2, -1, :, :3] - sky[4, 0, :, :3]).max() <= 12
    zenith, nadir = sky[2, size // 2, size // 2], sky[3, size // 2, size // 2]
    assert zenith[2] > zenith[0] + 60  # blue sky overhead
    assert nadir[1] >= nadir[2] and nadir[0] >= nadir[2]  # green-brown ground below
    sun = sample_cube_nearest(sky, np.array(cubemaps.SUN_DIRECTION))
    assert min(sun[:3]) >= 220  # the sun's disc is bright


# --------------------------------------------------------------------------------------------
# Cube map folders
# --------------------------------------------------------------------------------------------


def _write_faces(folder, sizes=None, skip=(), ext=".png"):
    folder.mkdir(exist_ok=True)
    for i, stem in enumerate(cubemaps.FACE_FILES):
        if stem in skip:
            continue
        w, h = (sizes or {}).get(stem, (4, 4))
        img = np.zeros((h, w, 3), np.uint8)
        img[..., 0] = 40 * i
        img[0, 0] = (255, 255, 255)  # top-left marker in file order
        Image.fromarray(img).save(folder / f"{stem}{ext}")


def test_load_cubemap_dir_reads_faces_unflipped(tmp_path):
    _write_faces(tmp_path / "cube")
    faces = load_cubemap_dir(tmp_path / "cube")
    assert faces.shape == (6, 4, 4, 4) and faces.dtype == np.uint8
    assert faces[:, 1, 1, 0].tolist() == [0, 40, 80, 120, 160, 200]  # layer order
    assert (faces[:, 0, 0, :3] == 255).all()  # row 0 stays the top: not flipped


def test_load_cubemap_dir_errors(tmp_path):
    d = tmp_path / "missing"
    _write_faces(d, skip=("negz",))
    with pytest.raises(A4Error) as e:
        load_cubemap_dir(d)
    assert str(e.value) == (
        f"{d}: missing cube map face -Z (negz with .jpg, .jpeg or .png); found: negx.png, "
        "negy.png, posx.png, posy.png, posz.png; a cube map folder needs posx negx posy negy "
        "posz negz"
    )

    d = tmp_path / "unequal"
    _write_faces(d, sizes={"negx": (2, 2)})
    with pytest.raises(A4Error) as e:
        load_cubemap_dir(d)
    assert str(e.value) == (
        f"{d}: cube map faces differ in size: +X (posx.png) is 4x4 but -X (negx.png) is 2x2 "
        "pixels; all six faces must be the same size"
    )

    d = tmp_path / "oblong"
    _write_faces(d, sizes={"posy": (4, 3)})
    with pytest.raises(A4Error) as e:
        load_cubemap_dir(d)
    assert str(e.value) == (
        f"{d / 'posy.png'}: cube map face +Y is not square (4x3 pixels); all six faces must be "
        "square and the same size"
    )

    d = tmp_path / "broken"
    _write_faces(d)
    (d / "negx.png").write_bytes(b"not a png")
    with pytest.raises(A4Error) as e:
        load_cubemap_dir(d)
    assert str(e.value) == (
        f"{d / 'negx.png'}: cube map face -X: not an image Pillow can read (expected PNG or "
        "JPEG); re-export it as .png or .jpg"
    )

    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(A4Error) as e:
        load_cubemap_dir(empty)
    assert str(e.value).startswith(
        f"{empty}: missing cube map faces +X, -X, +Y, -Y, +Z, -Z (posx, negx, posy, negy, "
        "posz, negz with .jpg, .jpeg or .png); found: no files;"
    )

    with pytest.raises(A4Error) as e:
        load_cubemap_dir(tmp_path / "nowhere")
    assert "cube map folder not found" in str(e.value)


def test_registered_names():
    for name in [
        "TexGenCheckerBoard",
        "TexGenUVGrid",
        "TexGenSphereNormalMap",
        "TexGenPlanetColor",
        "TexGenPlanetHeight",
        "TexGenTerrainHeight",
        "TexGenTerrainColor",
        "TexGenNormalFromHeight",
    ]:
        assert TEXTURES.get(name) is not None, name
    assert TEXTURES.get("cs4620.textures.TexGenSphereNormalMap") is not None
    assert CUBEMAPS.get("CubeGenValidation") is not None
    assert CUBEMAPS.get("CubeGenSky") is not None
    # Default output shapes: square maps size × size, planet maps 2:1.
    assert TEXTURES.get("TexGenPlanetColor").defaults() == {"size": 512, "seed": 4620}
    assert TEXTURES.get("TexGenTerrainHeight").defaults() == {"size": 256, "seed": 4620}
