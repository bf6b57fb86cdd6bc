"""``a4wgpu compare`` as a user runs it: the default run on the bundled scenes passes, FLIP is a
column and a --diff map, and progress shows on a terminal only."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from a4wgpu.cli import main
from a4wgpu.diagnostics.compare import flip_map

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
BUNDLED = sorted(p.stem for p in SCENES.glob("*.xml"))


def test_default_run_on_the_bundled_scenes_passes(gpu, capsys):
    """numpy emulates lavapipe's 8-bit texture filter against the GPU backends by default, so
    the textured scenes (DispMapped 68/255, NormalMapped 12/255 off with the exact filter)
    agree within the default 1/255 like the others."""
    code = main(["compare", "--backends", "wgsl,glsl,numpy", "--size", "160x120"])
    out, err = capsys.readouterr()
    assert code == 0, out + err
    assert "numpy samples textures with lavapipe's 8-bit filter emulated" in out
    rows = [line for line in out.splitlines() if line.split()[:1] and line.split()[0] in BUNDLED]
    assert len(rows) == 3 * len(BUNDLED)
    assert all(line.endswith(" ok") for line in rows), out


def test_exact_filter_is_still_there_and_differs(gpu, capsys):
    code = main(["compare", "TestSceneDispMapped", "--backends", "wgsl,numpy", "--numpy-filter",
                 "exact", "--size", "160x120"])  # fmt: skip
    out, err = capsys.readouterr()
    assert code == 1
    assert "a4wgpu: compare failed: TestSceneDispMapped (wgsl vs numpy): max abs " in err
    assert "with the exact float64 bilinear filter" in out


def test_flip_mean_and_map():
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, (48, 64, 4), dtype=np.uint8)
    error, mean = flip_map(image, image)
    assert mean == 0.0 and not error.any()
    other = image.copy()
    other[10:20, 10:20, :3] = 255 - other[10:20, 10:20, :3]  # a visible square
    error, mean = flip_map(image, other)
    assert error.shape == (48, 64) and 0 < mean < 1
    inside, outside = error[12:18, 12:18].mean(), error[30:, 30:].mean()
    assert inside > 0.3 and outside < 0.01  # the error sits where the images differ


def test_flip_column_and_diff_map(gpu, capsys, tmp_path):
    code = main(["compare", "TestScenePhong", "--backends", "wgsl,numpy", "--size", "64x48",
                 "--diff", str(tmp_path)])  # fmt: skip
    out, _ = capsys.readouterr()
    assert code == 0
    header = next(line for line in out.splitlines() if line.startswith("scene"))
    assert header.split()[-3:] == ["FLIP", "pixels", "result"]
    row = next(line for line in out.splitlines() if line.startswith("TestScenePhong"))
    assert 0 <= float(row.split()[-3]) < 0.01  # the FLIP mean of the pair
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "TestScenePhong_wgsl_vs_numpy.flip.png", "TestScenePhong_wgsl_vs_numpy.png"
    ]  # fmt: skip
    flip = np.asarray(Image.open(tmp_path / "TestScenePhong_wgsl_vs_numpy.flip.png"))
    assert flip.shape == (48, 64, 4)
    # magma's black (0, 0, 4) where the backends agree, the background among it.
    assert (flip[0, 0, :3] <= 4).all()


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.mark.parametrize("tty", [True, False])
def test_progress_on_a_terminal_only(gpu, capsys, monkeypatch, tty):
    stream = Terminal() if tty else io.StringIO()
    monkeypatch.setattr("sys.stderr", stream)
    code = main(["compare", "TestScenePhong", "TestSceneCookTorrance", "--size", "32x24"])
    assert code == 0
    text = stream.getvalue()
    if tty:
        assert "compare:   0%" in text and "| 0/2 [" in text  # the tqdm bar as it starts
    else:
        assert text == ""
