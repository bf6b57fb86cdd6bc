"""Render docs/mapping_comparison.png: one height field, three ways (the assignment's comparison).

    .venv/bin/python scripts/mapping_comparison.py [-o docs/mapping_comparison.png]

Columns: normal mapping (NormalMapped with a normal map derived from the height map),
displacement (DispMapped), displacement with recomputed normals (DispMapped +
displacedNormals).  Rows: the planet (object-space normal map, relief 0.15 radii) and a terrain
patch seen at a grazing angle (tangent-space normal map, relief 0.3 object units).  The normal
maps' strength is chosen so that they describe exactly the displaced surface:
TexGenNormalFromHeight's relief is 0.02·strength sphere radii, or 0.1·strength texture widths
(the Plane is 2 units wide), so strength = k/0.02 and k/(2·0.1) for dispMagnitude k.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from a4wgpu.api import render  # noqa: E402
from a4wgpu.scene.parser import load_scene  # noqa: E402

SIZE = (400, 300)
METHODS = ("normal mapping", "displacement", "displacement + recomputed normals")

PLANET_K = 0.15
TERRAIN_K = 0.3

COMMON = """
<object><name>Ambient</name><data type="SceneLight"><intensity>{amb} {amb} {amb}</intensity>
  <isAmbient>true</isAmbient></data></object>
<object><name>Light</name><data type="SceneLight"><translation>{light}</translation>
  <intensity>{power} {power} {power}</intensity></data></object>
<object><name>Camera</name><data type="SceneCamera">{camera}
  <zPlanes>0.02 1000</zPlanes><perspective>0.01 0.01</perspective><exposure>1</exposure>
</data></object>
<background>0.55 0.62 0.70</background>
"""


def material(method: int, height: str, color: str, k: float, space: str, strength: float) -> str:
    textures = (
        f'<texture><name>Color</name><data><generator type="{color}"/></data></texture>'
        f'<texture><name>Height</name><data><generator type="{height}"/></data></texture>'
    )
    if method == 0:
        textures += (
            '<texture><name>Normals</name><data><generator type="TexGenNormalFromHeight">'
            f"<height>{height}</height><space>{space}</space><strength>{strength}</strength>"
            f"<size>{256 if space == 'tangent' else 512}</size>"
            "</generator></data></texture>"
        )
        tangent = "<normalSpace>tangent</normalSpace>" if space == "tangent" else ""
        body = f"<type>NormalMapped</type><normal><texture>Normals</texture></normal>{tangent}"
    else:
        flag = "true" if method == 2 else "false"
        body = (
            "<type>DispMapped</type><normal><texture>Height</texture></normal>"
            f"<dispMagnitude>{k}</dispMagnitude><displacedNormals>{flag}</displacedNormals>"
        )
    return (
        textures + f"<material><name>M</name><data>{body}"
        "<diffuse><texture>Color</texture></diffuse>"
        "<specular><color>40 40 40 255</color></specular><shininess>30</shininess>"
        "</data></material>"
    )


def planet_scene(method: int) -> str:
    mat = material(
        method, "TexGenPlanetHeight", "TexGenPlanetColor", PLANET_K, "sphere", PLANET_K / 0.02
    )
    obj = (
        "<mesh><name>Fine</name><data><generator type='MeshGenSphere'>"
        "<divLatitude>256</divLatitude><divLongitude>512</divLongitude></generator></data></mesh>"
        "<object><name>Planet</name><data><mesh>Fine</mesh><material>M</material>"
        "<rotation>0 200 0</rotation></data></object>"
    )
    camera = "<translation>0 0 5.2</translation>"
    common = COMMON.format(amb=0.04, light="-5 3 3", power=40, camera=camera)
    return f"<scene>{mat}{obj}{common}</scene>"


def terrain_scene(method: int) -> str:
    mat = material(
        method,
        "TexGenTerrainHeight",
        "TexGenTerrainColor",
        TERRAIN_K,
        "tangent",
        TERRAIN_K / (2 * 0.1),
    )
    obj = (
        "<mesh><name>Fine</name><data><generator type='MeshGenPlane'>"
        "<divLatitude>256</divLatitude><divLongitude>256</divLongitude></generator></data></mesh>"
        "<object><name>Terrain</name><data><mesh>Fine</mesh><material>M</material>"
        "</data></object>"
    )
    camera = "<rotation>-14 0 0</rotation><translation>0 0.62 2.55</translation>"
    common = COMMON.format(amb=0.05, light="-3 1.0 -0.6", power=9, camera=camera)
    return f"<scene>{mat}{obj}{common}</scene>"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("-o", "--output", default=str(ROOT / "docs" / "mapping_comparison.png"))
    args = parser.parse_args()
    w, h = SIZE
    label_h = 26
    sheet = Image.new("RGB", (3 * w, label_h + 2 * h), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    with tempfile.TemporaryDirectory() as tmp:
        for row, make in enumerate((planet_scene, terrain_scene)):
            for col in range(3):
                path = Path(tmp) / f"r{row}c{col}.xml"
                path.write_text(make(col))
                image = render(load_scene(path), SIZE)
                tile = Image.fromarray(np.ascontiguousarray(image[..., :3]))
                sheet.paste(tile, (col * w, label_h + row * h))
    for col, name in enumerate(METHODS):
        draw.text((col * w + 8, 6), name, fill=(0, 0, 0))
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(out)
    print(out)


if __name__ == "__main__":
    main()
