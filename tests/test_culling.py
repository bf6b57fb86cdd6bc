"""Frustum culling (a4wgpu/resources/culling.py): objects the camera cannot see are left out of
every backend with the picture unchanged; objects partly in view, or reaching into it by their
displacement, are drawn."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from a4wgpu.backends.numpy import render_numpy
from a4wgpu.resources import culling
from a4wgpu.resources.loader import ResourceCache
from a4wgpu.scene import transforms
from a4wgpu.scene.parser import load_scene

W, H = 48, 36

HEAD = """<scene>
  <mesh><name>Fine</name><data><generator type="MeshGenSphere">
    <divLongitude>60</divLongitude><divLatitude>40</divLatitude></generator></data></mesh>
  <material><name>Lit</name><data><type>Phong</type>
    <diffuse><color>255 0 20 255</color></diffuse>
    <specular><color>255 255 255 255</color></specular><shininess>50</shininess></data></material>
  <material><name>Bumpy</name><data><type>DispMapped</type>
    <diffuse><color>20 200 20 255</color></diffuse>
    <normal><color>255 255 255 255</color></normal><dispMagnitude>{disp}</dispMagnitude>
    </data></material>
  <object><name>Front</name><data><mesh>Fine</mesh><material>Lit</material></data></object>
  <object><name>Light</name><data type="SceneLight"><translation>1 2 3</translation></data></object>
  <object><name>Camera</name><data type="SceneCamera"><translation>0 0 6</translation></data>
  </object>
"""
# Behind the camera, beside it (outside the left plane) and beyond the far plane.
HIDDEN = """
  <object><name>Behind</name><data><mesh>Fine</mesh><material>Lit</material>
    <translation>0 0 12</translation></data></object>
  <object><name>Beside</name><data><mesh>Fine</mesh><material>Lit</material>
    <translation>-9 0 5</translation></data></object>
"""
# Its centre outside the right plane, its surface inside: drawn, and seen at the edge.
STRADDLING = """
  <object><name>Edge</name><data><mesh>Fine</mesh><material>Lit</material>
    <translation>8.5 0 0</translation></data></object>
"""


def culled(scene, gpu) -> list[str]:
    """The drawables the frame description leaves out (as ``a4wgpu plan`` lists them)."""
    return [d.name for d in gpu.describe(scene, W, H).draws if d.culled]


def _scene(tmp_path, body: str, name: str, disp: float = 0.0):
    path = tmp_path / f"{name}.xml"
    path.write_text(HEAD.format(disp=disp) + body + "</scene>")
    return load_scene(path)


def test_hidden_objects_are_left_out_with_the_same_pixels(gpu, tmp_path):
    bare = _scene(tmp_path, STRADDLING, "bare")
    full = _scene(tmp_path, STRADDLING + HIDDEN, "full")
    assert culled(full, gpu) == ["Behind", "Beside"]
    frame, ref = gpu.prepare(full, W, H), gpu.prepare(bare, W, H)
    assert [d.index_count for d in frame.draws] == [d.index_count for d in ref.draws]
    assert len(frame.draws) == 2  # Front and Edge
    image = frame.render()
    assert np.array_equal(image, ref.render())
    assert image[:, -1, 0].max() > 0  # the straddling sphere shows at the right edge
    assert np.array_equal(render_numpy(full, W, H), render_numpy(bare, W, H))
    # lod="auto" draws the same objects
    assert len(gpu.prepare(full, W, H, lod="auto").draws) == 2


def test_a_camera_turned_to_a_hidden_object_builds_and_draws_it(gpu, tmp_path):
    full = _scene(tmp_path, HIDDEN, "turn")
    frame = gpu.prepare(full, W, H, lod="auto")
    assert len(frame.draws) == 1
    # Turn round to look at "Behind" (at z = 12) from z = 6: it alone is in view now.
    turned = dataclasses.replace(
        full.camera, world=transforms.translation(0, 0, 6) @ transforms.rotation_xyz(0, 180, 0)
    )
    frame.update_lod(turned)
    assert len(frame.draws) == 1
    assert frame.draws[0].mesh is not None
    frame.update_lod(full.camera)
    assert len(frame.draws) == 1
    assert frame.draws[0].visible


def test_the_displacement_grows_the_bound(gpu, tmp_path):
    edge = """
  <object><name>Out</name><data><mesh>Fine</mesh><material>Bumpy</material>
    <translation>10.5 0 0</translation></data></object>
"""
    scene = _scene(tmp_path, edge, "disp", disp=1.0)
    # The right plane through the camera (z = 6): x = t·(6 − z), t = 1/proj[0, 0].
    t = 1 / scene.camera.projection_matrix(W, H)[0, 0]
    distance = (10.5 - t * 6) / np.hypot(1, t)  # of the sphere's centre, outside the plane
    assert 1.0 < distance < 2.0  # out undisplaced (radius 1), in displaced (radius 2)
    assert culled(scene, gpu) == []
    image = gpu.prepare(scene, W, H).render()
    assert image[:, -1, 1].max() > 0  # the displaced surface reaches the image
    flat = _scene(tmp_path, edge, "flat", disp=0.0)
    assert culled(flat, gpu) == ["Out"]


@pytest.mark.parametrize("seed", range(3))
def test_a_culled_sphere_has_no_point_in_the_clip_volume(seed):
    """Against the clip-space test itself: sample each culled sphere's surface and volume."""
    rng = np.random.default_rng(seed)
    camera_world = transforms.translation(*rng.normal(size=3)) @ transforms.rotation_xyz(
        *rng.uniform(-180, 180, size=3)
    )
    view = np.linalg.inv(camera_world)
    proj = transforms.perspective(0.02, 0.015, 0.05, 30.0)
    planes = culling.frustum_planes(proj @ view)
    culled = kept = 0
    for _ in range(200):
        centre, radius = rng.normal(scale=8, size=3), float(rng.uniform(0.1, 3))
        d = rng.normal(size=(400, 3))
        points = centre + radius * d / np.linalg.norm(d, axis=1, keepdims=True)
        clip = (proj @ view @ np.c_[points, np.ones(len(points))].T).T
        x, y, z, w = clip.T
        inside = (np.abs(x) <= w) & (np.abs(y) <= w) & (z >= 0) & (z <= w)
        if culling.sphere_outside(planes, centre, radius):
            culled += 1
            assert not inside.any()
        elif inside.any():
            kept += 1
    assert culled > 50 and kept > 5


def test_bounds_hold_the_mesh_and_the_displacement(tmp_path):
    resources = ResourceCache()
    scene = _scene(tmp_path, "", "bounds", disp=-0.5)
    decl = scene.meshes["Fine"]
    centre, radius = culling.mesh_bound(decl, resources)
    positions = resources.mesh(decl).positions
    assert np.linalg.norm(positions - centre, axis=1).max() <= radius + 1e-6
    assert culling.displacement_reach(scene.materials["Bumpy"]) == 0.5  # |k| × height 1
    assert culling.displacement_reach(scene.materials["Lit"]) == 0.0
