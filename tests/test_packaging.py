"""docs/design.md §1: the built wheel carries wgsl/, glsl_ref/ and scenes/, and an installed (not
editable) package renders its bundled scenes from outside the repository."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_ships_shaders_and_scenes_and_works_elsewhere(tmp_path):
    # The test extra has the build backend: no isolated build env to install it into each run
    # (make setup's editable install builds in one, so a wrong build-system table fails there).
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w",
         str(tmp_path), str(ROOT)],
        check=True, capture_output=True,
    )  # fmt: skip
    (wheel,) = tmp_path.glob("a4wgpu-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for shader in ("Phong", "CookTorrance", "DispMapped"):
        assert f"a4wgpu/wgsl/{shader}.wgsl" in names
        assert f"a4wgpu/glsl_ref/{shader}.vert" in names
    assert "a4wgpu/wgsl/chunks/lighting.wgsl" in names
    assert "a4wgpu/scenes/TestScenePhong.xml" in names
    assert {"a4wgpu/web/page/a4wgpu.js", "a4wgpu/web/page/index.html"} <= names  # export's page

    site = tmp_path / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(site),
         str(wheel)],
        check=True, capture_output=True,
    )  # fmt: skip
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site)}
    out = subprocess.run(
        [sys.executable, "-m", "a4wgpu", "render", "-o", "out/", "--size", "64x48"],
        cwd=elsewhere, env=env, capture_output=True, text=True,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    rendered = sorted(p.name for p in (elsewhere / "out").glob("*.png"))
    bundled = sorted(f"{p.stem}.png" for p in (ROOT / "scenes").glob("*.xml"))
    assert rendered == bundled
    # The library API takes the bundled names there too, and a material changes validated.
    api = subprocess.run(
        [sys.executable, "-c", API_SCRIPT], cwd=elsewhere, env=env, capture_output=True, text=True
    )
    assert api.returncode == 0, api.stderr
    installed, *lines = api.stdout.splitlines()
    assert installed.startswith(str(site))  # it ran the installed copy, not the checkout
    assert lines == [
        f"{site / 'a4wgpu' / 'scenes' / 'TestSceneCookTorrance.xml'} 0.2",
        "(48, 64, 4) uint8 True",
        "0.05",
        "with_material('CookTorranceMaterial'): <roughness> of material 'CookTorranceMaterial' "
        "must be ≥ 0, got -1",
    ]


API_SCRIPT = """
import a4wgpu
print(a4wgpu.__file__)
scene = a4wgpu.load_scene("TestSceneCookTorrance")
print(scene.path, scene.materials["CookTorranceMaterial"].roughness)
image = a4wgpu.render("TestScenePhong", (64, 48))
print(image.shape, image.dtype, bool(image[..., :3].any()))
print(scene.with_material("CookTorranceMaterial", roughness=0.05).materials[
    "CookTorranceMaterial"].roughness)
try:
    scene.with_material("CookTorranceMaterial", roughness=-1)
except a4wgpu.A4Error as exc:
    print(exc)
"""
