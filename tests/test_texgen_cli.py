"""``a4wgpu texgen``: generator output as PNG (image order), cube crosses, exact errors."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from a4wgpu.cli import main
from a4wgpu.commands.texgen import CROSS_CELLS
from a4wgpu.resources.cubemaps import validation_cube
from a4wgpu.resources.textures import sphere_normal_map


def read_png(path) -> np.ndarray:
    with Image.open(path) as img:
        return np.array(img.convert("RGBA"))


@pytest.mark.parametrize(("radius", "res"), [(0.5, 10), (0.25, 4)])  # the seed's Figures 7, 8
def test_seed_figures_7_and_8(tmp_path, capsys, radius, res):
    out = tmp_path / "fig.png"
    argv = ["texgen", "TexGenSphereNormalMap", "--set", f"bumpRadius={radius}",
            "--set", f"resolution={res}", "-o", str(out)]  # fmt: skip
    assert main(argv) == 0
    assert capsys.readouterr().out == f"{out}  (256x256, TexGenSphereNormalMap)\n"
    image = read_png(out)
    texture = sphere_normal_map(resolution=res, bumpRadius=radius, size=256)
    # The PNG is in image order: its top row is the texture's last row (v = 1, the north pole,
    # where the normal is +Y: green).
    assert np.array_equal(image, texture[::-1])
    assert image[0, 128, 1] > 250 and image[-1, 128, 1] < 5


def test_size_option_and_other_generators(tmp_path):
    out = tmp_path / "planet.png"
    assert main(["texgen", "TexGenPlanetHeight", "--size", "64", "-o", str(out)]) == 0
    assert read_png(out).shape == (32, 64, 4)


def test_cube_generator_writes_a_cross(tmp_path):
    out = tmp_path / "cube.png"
    assert main(["texgen", "CubeGenValidation", "--size", "16", "-o", str(out)]) == 0
    image = read_png(out)
    assert image.shape == (48, 64, 4)
    faces = validation_cube(16)
    for layer, (row, col) in enumerate(CROSS_CELLS):
        cell = image[row * 16 : (row + 1) * 16, col * 16 : (col + 1) * 16]
        assert np.array_equal(cell, faces[layer])
    assert (image[:16, :16] == 0).all() and (image[32:, 32:] == 0).all()  # empty cells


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
