"""``a4wgpu texgen``: generator output as PNG (image order), cube crosses, exact errors.

The images are checked against computations written here from the definitions (docs/design.md
§5 for the disc normal map, the Vulkan cube-face table for the cross), not against the
generators' own output."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from a4wgpu.cli import main


def read_png(path) -> np.ndarray:
    with Image.open(path) as img:
        return np.array(img.convert("RGBA"))


def disc_normal_map(resolution: int, radius: float, size: int) -> np.ndarray:
    """The assignment's Problem 3 from its definition, in float64, as (size, size, 3) uint8 with
    row 0 = v 0: at each texel centre, the sphere's normal at the nearest disc centre (cell
    centres of a resolution² grid) if that centre is within ``radius`` grid spacings, else the
    sphere's normal at the texel's own (u, v); stored as round((n + 1)/2 · 255)."""

    def sphere_normal(u, v):
        theta, phi = 2 * np.pi * u, np.pi * (1 - v)
        return np.stack(
            [-np.sin(theta) * np.sin(phi), np.cos(phi), -np.cos(theta) * np.sin(phi)], -1
        )

    c = (np.arange(size) + 0.5) / size
    v, u = np.meshgrid(c, c, indexing="ij")
    best = np.full(u.shape, np.inf)
    centre_u, centre_v = np.zeros(u.shape), np.zeros(u.shape)
    for i in range(resolution):
        for j in range(resolution):
            cu, cv = (i + 0.5) / resolution, (j + 0.5) / resolution
            d2 = ((u - cu) ** 2 + (v - cv) ** 2) * resolution**2  # in grid spacings
            closer = d2 < best
            best[closer], centre_u[closer], centre_v[closer] = d2[closer], cu, cv
    inside = best < radius**2
    n = np.where(inside[..., None], sphere_normal(centre_u, centre_v), sphere_normal(u, v))
    return np.floor((n + 1) / 2 * 255 + 0.5).astype(np.uint8)


@pytest.mark.parametrize(("radius", "res"), [(0.5, 10), (0.25, 4)])  # the assignment's Figures 7, 8
def test_seed_figures_7_and_8(tmp_path, capsys, radius, res):
    out = tmp_path / "fig.png"
    argv = ["texgen", "TexGenSphereNormalMap", "--set", f"bumpRadius={radius}",
            "--set", f"resolution={res}", "-o", str(out)]  # fmt: skip
    assert main(argv) == 0
    assert capsys.readouterr().out == f"{out}  (256x256, TexGenSphereNormalMap)\n"
    image = read_png(out)
    assert image.shape == (256, 256, 4) and (image[..., 3] == 255).all()
    # The PNG is in image order: its top row is the texture's last row (v = 1, the north pole,
    # where the normal is +Y: green).
    want = disc_normal_map(res, radius, 256)[::-1]
    diff = np.abs(image[..., :3].astype(int) - want)
    # float32 vs float64 rounding moves a channel by one level where (n + 1)/2·255 is within
    # rounding of .5; a texel on a disc's rim (distance = radius to rounding) may flip.
    assert diff.max() <= 1 or np.mean(diff.max(-1) > 1) < 1e-3, diff.max()
    assert np.mean(diff.max(-1) > 1) < 1e-3 and np.mean(diff > 0) < 0.01
    assert image[0, 128, 1] > 250 and image[-1, 128, 1] < 5


def test_size_option_and_other_generators(tmp_path):
    out = tmp_path / "planet.png"
    assert main(["texgen", "TexGenPlanetHeight", "--size", "64", "-o", str(out)]) == 0
    image = read_png(out)
    assert image.shape == (32, 64, 4)
    assert (image[..., 0] == image[..., 1]).all() and (image[..., 1] == image[..., 2]).all()


# Vulkan's cube faces: layer → direction of texel (s, t) in [−1, 1] (t down the image).
FACE_DIRECTION = {
    "+X": lambda s, t: (1, -t, -s), "-X": lambda s, t: (-1, -t, s),
    "+Y": lambda s, t: (s, 1, t), "-Y": lambda s, t: (s, -1, -t),
    "+Z": lambda s, t: (s, -t, 1), "-Z": lambda s, t: (-s, -t, -1),
}  # fmt: skip
# The horizontal cross: +Y above, −X +Z +X −Z across, −Y below (row, column).
CROSS = {"+Y": (0, 1), "-X": (1, 0), "+Z": (1, 1), "+X": (1, 2), "-Z": (1, 3), "-Y": (2, 1)}


def test_cube_generator_writes_a_cross(tmp_path):
    """Every one of the cube's 12 edges, found from Vulkan's face table, joins in the cross:
    the sky is a continuous function of direction, so texels on either side of an edge differ
    by one texel step (measured: ≤ 2.1 levels on average, ≤ 11 on the noisy ground), while a
    face turned the wrong way differs by 4 to 93 levels on average on 11 of the 12 edges."""
    size = 32
    out = tmp_path / "cube.png"
    assert main(["texgen", "CubeGenSky", "--size", str(size), "-o", str(out)]) == 0
    image = read_png(out).astype(int)
    assert image.shape == (3 * size, 4 * size, 4)
    cells = {
        f: image[r * size : (r + 1) * size, c * size : (c + 1) * size]
        for f, (r, c) in CROSS.items()
    }
    for row, col in [(0, 0), (0, 2), (0, 3), (2, 0), (2, 2), (2, 3)]:  # empty cells
        assert (image[row * size : (row + 1) * size, col * size : (col + 1) * size] == 0).all()
    # The direction at each border texel of each face, and the texels with the same edge
    # direction on the other face: pairs found by matching directions, not assumed.
    c = (np.arange(size) + 0.5) / size * 2 - 1
    border = {"top": (c, -np.ones(size)), "bottom": (c, np.ones(size)),
              "left": (-np.ones(size), c), "right": (np.ones(size), c)}  # fmt: skip
    index = {"top": lambda k: (0, k), "bottom": lambda k: (size - 1, k),
             "left": lambda k: (k, 0), "right": lambda k: (k, size - 1)}  # fmt: skip
    edges = {}
    for face, fn in FACE_DIRECTION.items():
        for side, (s, t) in border.items():
            d = np.stack(np.broadcast_arrays(*fn(s, t)), -1).astype(float)  # (size, 3)
            edges[(face, side)] = (np.round(d, 9), [index[side](k) for k in range(size)])
    joined = 0
    for (f1, s1), (d1, i1) in edges.items():
        for (f2, s2), (d2, i2) in edges.items():
            if f1 >= f2 or {tuple(x) for x in d1} != {tuple(x) for x in d2}:
                continue
            order = [next(k for k in range(size) if (d2[k] == d).all()) for d in d1]
            a = np.array([cells[f1][i1[k]][:3] for k in range(size)])
            b = np.array([cells[f2][i2[order[k]]][:3] for k in range(size)])
            step = np.abs(a - b)
            assert step.mean() <= 3 and step.max() <= 16, f"{f1} {s1} / {f2} {s2}: {step.mean()}"
            joined += 1
    assert joined == 12


def _error(capsys, *argv: str) -> str:
    assert main(["texgen", *argv]) == 2
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return captured.err.strip()


def test_texgen_errors(tmp_path, capsys):
    out = str(tmp_path / "x.png")
    assert _error(capsys, "TexGenSphereNormalMap", "--set", "radius=2", "-o", out) == (
        "a4wgpu: error: --set radius=2: TexGenSphereNormalMap has no parameter 'radius'; its "
        "parameters are: resolution (integer, default 10, 1..4096): discs per row and per "
        "column; bumpRadius (number, default 0.5, 0..): disc radius in units of the grid "
        "spacing; size (integer, default 256, 1..8192): width = height in texels"
    )
    assert _error(capsys, "TexGenSphereNormalMap", "--set", "resolution=0", "-o", out) == (
        "a4wgpu: error: --set resolution=0: resolution of TexGenSphereNormalMap must be at "
        "least 1, got 0"
    )
    assert _error(capsys, "TexGenSphereNormalMap", "--set", "bumpRadius=-1", "-o", out) == (
        "a4wgpu: error: --set bumpRadius=-1: bumpRadius of TexGenSphereNormalMap must be at "
        "least 0, got -1"
    )
    assert _error(capsys, "TexGenSphereNormalMap", "--set", "resolution", "-o", out) == (
        "a4wgpu: error: --set 'resolution': expected NAME=VALUE, e.g. --set resolution=10"
    )
    assert _error(capsys, "TexGenUVGrid", "--size", "8", "--set", "size=4", "-o", out) == (
        "a4wgpu: error: --size 8: size is given twice; give it once"
    )
    assert _error(capsys, "CubeGenSky", "--size", "0", "-o", out) == (
        "a4wgpu: error: --size 0: size of CubeGenSky must be at least 1, got 0"
    )
    assert _error(capsys, "TexGenFoo", "-o", out).startswith(
        "a4wgpu: error: unknown generator type 'TexGenFoo'; texture generators: "
        "TexGenCheckerBoard, "
    )
    assert _error(capsys, "TexGenUVGrid", "-o", str(tmp_path / "x.jpg")) == (
        f"a4wgpu: error: -o {tmp_path / 'x.jpg'} is neither a .png file name nor a folder; name "
        "a .png file, or a folder (an existing one, or a name ending in '/' to create it)"
    )
    assert _error(capsys, "TexGenUVGrid") == "a4wgpu: error: give the output file with -o OUT.png"
    assert not (tmp_path / "x.png").exists()


def test_list(capsys):
    assert main(["texgen", "--list"]) == 0
    text = capsys.readouterr().out
    assert "  TexGenSphereNormalMap — " in text
    assert "      bumpRadius (number, default 0.5, 0..): disc radius" in text
    assert "cube-map generators:\n  CubeGenSky — " in text
