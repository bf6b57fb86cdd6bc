"""Which point lights reach the shaders (a4wgpu/scene/lights.py): zero-intensity lights are
left out, and beyond 16 the weakest at the scene's objects, named in a warning."""

from __future__ import annotations

import numpy as np
import pytest

from a4wgpu.errors import A4Warning
from a4wgpu.scene.lights import strength
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders import interface

CAMERA = (
    '<object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation>'
    "</data></object>"
)
BALL = (
    "<material><name>M</name><data><type>Phong</type><shininess>20</shininess></data></material>"
    "<object><name>Ball</name><data><mesh>Sphere</mesh><material>M</material></data></object>"
)


def _light(name: str, pos: tuple[float, float, float], intensity: float = 1.0) -> str:
    return (
        f'<object><name>{name}</name><data type="SceneLight"><translation>{pos[0]} {pos[1]} '
        f"{pos[2]}</translation><intensity>{intensity} {intensity} {intensity}</intensity>"
        "</data></object>"
    )


def _load(tmp_path, body: str, name: str = "l"):
    path = tmp_path / f"{name}.xml"
    path.write_text(f"<scene>{BALL}{body}{CAMERA}</scene>")
    return load_scene(path)


def test_the_strongest_at_the_scene_are_kept_and_the_others_named(tmp_path):
    # 16 faint lights far away in file order first, then two bright ones beside the ball, and
    # a bright one far away: the faint far ones lose, whatever their place in the file.
    far = "".join(_light(f"Far{i}", (40 + i, 0, 0), 0.5) for i in range(16))
    near = _light("NearA", (2, 0, 0)) + _light("NearB", (0, 2, 0))
    with pytest.warns(A4Warning, match="19 point lights"):
        scene = _load(tmp_path, far + near + _light("Bright", (0, 0, 40), 100.0))
    names = [light.name for light in scene.lights]
    assert len(names) == 16 and "NearA" in names and "NearB" in names and "Bright" in names
    assert [light.name for light in scene.dropped_lights] == ["Far13", "Far14", "Far15"]
    assert scene.warnings == (
        "19 point lights, but at most 16 reach a shader; keeping the strongest at the scene's "
        "objects, ignoring Far13, Far14, Far15",
    )
    assert names == [f"Far{i}" for i in range(13)] + ["NearA", "NearB", "Bright"]  # file order
    # the measure: intensity over (gap² + r²) to the unit ball, against a hand computation
    bright = next(light for light in scene.lights if light.name == "Bright")
    assert strength(bright, list(scene.drawables())) == pytest.approx(100 / (39**2 + 1))


def test_zero_intensity_lights_are_left_out_with_the_same_picture(gpu, tmp_path):
    lit = _load(tmp_path, _light("Key", (2, 2, 3)), "one")
    with_dark = _load(tmp_path, _light("Off", (1, 0, 2), 0.0) + _light("Key", (2, 2, 3)), "two")
    assert [light.name for light in with_dark.lights] == ["Key"]
    assert [light.name for light in with_dark.dropped_lights] == ["Off"]
    assert with_dark.warnings == ()  # it adds nothing: no warning
    assert len(interface.frame_values(with_dark, 8, 8).light_positions) == 1
    a, b = gpu.prepare(lit, 32, 24).render(), gpu.prepare(with_dark, 32, 24).render()
    assert np.array_equal(a, b) and a[..., :3].max() > 50
