"""Scene loading (docs/design.md §2): transform order, parents, defaults, projection, lights."""

from __future__ import annotations

import numpy as np
import pytest

from a4wgpu.errors import A4Warning
from a4wgpu.scene import transforms
from a4wgpu.scene.parser import load_scene

CAMERA = '<object><name>Cam</name><data type="SceneCamera"><translation>0 0 10</translation>' \
    "<zPlanes>0.02 1000</zPlanes><perspective>0.01 0.01</perspective></data></object>"  # fmt: skip


def scene_file(tmp_path, body: str, camera: str = CAMERA):
    path = tmp_path / "s.xml"
    path.write_text(f"<scene>{body}{camera}</scene>")
    return path


def test_transforms_left_multiply_in_xml_order(tmp_path):
    s = load_scene(scene_file(tmp_path, """
        <object><name>A</name><data>
          <scale>2 2 2</scale><translation>1 0 0</translation><rotation>0 0 90</rotation>
        </data></object>"""))  # fmt: skip
    world = s.objects[0].world
    # M = Rz(90)·T(1,0,0)·S(2): the origin goes to Rz(90)·(1,0,0) = (0,1,0).
    np.testing.assert_allclose(world @ [0, 0, 0, 1], [0, 1, 0, 1], atol=1e-12)
    # A unit x vector is scaled by 2 then rotated to +y.
    np.testing.assert_allclose(world[:3, :3] @ [1, 0, 0], [0, 2, 0], atol=1e-12)


def test_rotation_order_is_x_then_y_then_z():
    r = transforms.rotation_xyz(90, 90, 0)
    # Rx(90) maps +y to +z; then Ry(90) maps +z to +x.
    np.testing.assert_allclose(r[:3, :3] @ [0, 1, 0], [1, 0, 0], atol=1e-12)


def test_matrix_is_column_major_and_replaces(tmp_path):
    s = load_scene(scene_file(tmp_path, """
        <object><name>A</name><data><translation>5 5 5</translation>
          <matrix>1 0 0 0  0 1 0 0  0 0 1 0  7 8 9 1</matrix></data></object>"""))  # fmt: skip
    np.testing.assert_allclose(s.objects[0].world[:3, 3], [7, 8, 9])


def test_parent_chain_multiplies_parent_world_first(tmp_path):
    s = load_scene(scene_file(tmp_path, """
        <object><name>C</name><data><parent>B</parent>
          <translation>0 0 1</translation></data></object>
        <object><name>B</name><data><parent>A</parent>
          <rotation>0 90 0</rotation></data></object>
        <object><name>A</name><data>
          <translation>1 0 0</translation></data></object>"""))  # fmt: skip
    c = next(o for o in s.objects if o.name == "C")
    # C's (0,0,1) rotated by B's Ry(90) is (1,0,0), then A adds (1,0,0).
    np.testing.assert_allclose(c.world[:3, 3], [2, 0, 0], atol=1e-12)


def test_defaults(tmp_path):
    s = load_scene(scene_file(tmp_path, """
        <material><name>M</name><data/></material>
        <object><name>O</name><data><mesh>Sphere</mesh><material>M</material></data></object>""",
        camera='<object><name>Cam</name><data type="SceneCamera"/></object>'))  # fmt: skip
    m = s.materials["M"]
    assert m.shader == "Ambient"
    assert m.diffuse.color == (211, 211, 211, 255)
    assert m.normal.color == (128, 128, 255, 255)
    assert m.specular.color == (255, 255, 255, 255)
    assert (m.shininess, m.roughness, m.disp_magnitude) == (50.0, 0.3, 0.3)
    cam = s.camera
    assert (cam.near, cam.far, cam.image_size, cam.exposure) == (0.01, 1000.0, (0.02, 0.02), 2.0)
    assert not cam.orthographic
    assert s.background == (0.0, 0.0, 0.0)
    # Built-ins are there without declaring them.
    assert {"Sphere", "Cube", "Plane", "Cylinder"} <= set(s.meshes)
    assert {"Checker Board", "UV", "NormalMapped"} <= set(s.textures)
    assert s.materials["Generic"].shader == "Ambient"


def test_course_projection_at_800x600(scenes_dir):
    s = load_scene(scenes_dir / "TestScenePhong.xml")
    p = s.camera.projection_matrix(800, 600)
    # Image 0.01×0.01 at near 0.02 widened to 4:3 → w = 0.01333…, h = 0.01.
    assert p[0, 0] == pytest.approx(3.0)
    assert p[1, 1] == pytest.approx(4.0)
    n, f = 0.02, 1000.0
    # Depth maps near → 0 and far → 1 (WebGPU).
    for z, depth in ((-n, 0.0), (-f, 1.0)):
        clip = p @ [0, 0, z, 1]
        assert clip[2] / clip[3] == pytest.approx(depth, abs=1e-9)
    # Vertical field of view 28.07°.
    assert np.degrees(2 * np.arctan(1 / p[1, 1] * 1)) == pytest.approx(28.07, abs=0.01)


def test_aspect_widening_tall_viewport():
    w, h = transforms.widen_to_aspect(0.01, 0.01, 0.5)
    assert (w, h) == (0.01, 0.02)


def test_lights_ambient_sum_and_cap(tmp_path):
    lights = "".join(
        f'<object><name>L{i}</name><data type="SceneLight"><translation>{i} 0 0</translation>'
        "</data></object>"
        for i in range(18)
    )
    ambient = "".join(
        f'<object><name>A{i}</name><data type="cs4620.scene.SceneLight"><intensity>0.1 0.2 0.3'
        "</intensity><isAmbient>true</isAmbient></data></object>"
        for i in range(2)
    )
    with pytest.warns(A4Warning, match="18 point lights, but at most 16 reach a shader"):
        s = load_scene(scene_file(tmp_path, lights + ambient))
    assert len(s.lights) == 16
    assert [light.position[0] for light in s.lights] == list(range(16))
    assert s.ambient == pytest.approx((0.2, 0.4, 0.6))
    assert s.warnings == (
        (
            "18 point lights, but at most 16 reach a shader; keeping the strongest at the scene's "
            "objects, ignoring L16, L17"
        ),
    )


def test_qualified_type_names(tmp_path):
    s = load_scene(scene_file(tmp_path, """
        <mesh><name>S</name><data><generator type="cs4620.mesh.gen.MeshGenSphere">
          <divLatitude>8</divLatitude></generator><divLongitude>16</divLongitude></data></mesh>
        <material><name>M</name><data><type>cs4620.Phong</type></data></material>"""))  # fmt: skip
    assert s.meshes["S"].generator.type == "MeshGenSphere"
    assert s.meshes["S"].generator.kwargs() == {"divLatitude": 8, "divLongitude": 16}
    assert s.materials["M"].shader == "Phong"


def test_paths_resolve_scene_folder_then_asset_path(tmp_path, monkeypatch):
    from PIL import Image

    assets = tmp_path / "assets"
    assets.mkdir()
    Image.new("RGBA", (2, 2)).save(assets / "t.png")
    body = "<texture><name>T</name><data><file>t.png</file></data></texture>"
    path = scene_file(tmp_path, body)
    s = load_scene(path, asset_path=[assets])
    assert s.textures["T"].file == (assets / "t.png").resolve()
    monkeypatch.setenv("A4WGPU_ASSET_PATH", str(assets))
    assert load_scene(path).textures["T"].file == (assets / "t.png").resolve()
    # The scene's own folder wins over the asset path.
    Image.new("RGBA", (2, 2)).save(tmp_path / "t.png")
    assert load_scene(path).textures["T"].file == (tmp_path / "t.png").resolve()


def test_scene_is_plain_immutable_data(scenes_dir):
    import dataclasses

    s = load_scene(scenes_dir / "TestScenePhong.xml")
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.camera.exposure = 3.0  # type: ignore[misc]
