"""A loaded scene cannot be changed in place (a4wgpu/scene/model.py): frozen dataclasses,
tuples, read-only mappings and read-only arrays; ``dataclasses.replace`` makes a changed copy."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from a4wgpu.scene.parser import load_scene


@pytest.fixture
def scene(scenes_dir):
    return load_scene(scenes_dir / "TestSceneCookTorrance.xml")


def test_no_field_of_a_scene_can_be_changed_in_place(scene):
    obj, light, camera = scene.objects[0], scene.lights[0], scene.camera
    attempts = [
        lambda: setattr(scene, "background", (1, 1, 1)),
        lambda: setattr(scene.materials["PhongMaterial"], "shininess", 1.0),
        lambda: scene.materials.__setitem__("Extra", scene.materials["PhongMaterial"]),
        lambda: scene.textures.pop("EarthTexture"),
        lambda: scene.meshes.clear(),
        lambda: scene.cubemaps.update({}),
        lambda: scene.objects.append(obj),
        lambda: scene.lights.__setitem__(0, light),
        lambda: obj.world.__setitem__((0, 3), 5.0),
        lambda: camera.world.__iadd__(1.0),
        lambda: light.position.fill(0.0),
        lambda: camera.world.sort(),
    ]
    for attempt in attempts:
        with pytest.raises((dataclasses.FrozenInstanceError, TypeError, AttributeError,
                            ValueError)):  # fmt: skip
            attempt()
    again = load_scene(scene.path)
    np.testing.assert_array_equal(obj.world, again.objects[0].world)
    np.testing.assert_array_equal(light.position, again.lights[0].position)
    assert set(scene.materials) == set(again.materials) and scene.background == (0, 0, 0)


def test_arrays_are_private_copies_and_replace_makes_a_new_scene(scene):
    world = np.eye(4)
    obj = dataclasses.replace(scene.objects[0], world=world)
    world[0, 3] = 9.0  # the caller's array stays theirs
    assert obj.world[0, 3] == 0.0 and not obj.world.flags.writeable
    changed = dataclasses.replace(scene, background=(0.5, 0.5, 0.5))
    assert changed.background == (0.5, 0.5, 0.5) and scene.background == (0, 0, 0)
    assert changed.materials == scene.materials
    # Values derived from a scene are the caller's to change.
    position = scene.camera.position
    position[0] = 3.0
    assert scene.camera.position[0] == 0.0
