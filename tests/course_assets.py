"""Stand-ins for the course's texture files, at the course's sizes and formats.

The bundled scenes name the assignment's files (``data/textures/…``); where they are missing
the loader draws a generator instead.  ``make_course_assets(folder)`` writes files of the same
names, sizes and formats under ``folder`` (pass it as ``--asset-path``): deterministic images
with photograph-like detail — smooth structure plus per-pixel grain — so that page sizes,
decode times and the browser bound meet textures like the real ones.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

# name → (width, height); JPEG unless the name ends in .png.
TEXTURES = {
    "data/textures/Earth.png": (2048, 1024),
    "data/textures/heightmaps/earthmap1k.jpg": (1024, 512),
    "data/textures/heightmaps/earthbump1k.jpg": (1024, 512),
    "data/textures/heightmaps/terrain-heightmap.jpg": (1024, 1024),
    "data/textures/heightmaps/terrain-texture.jpg": (1024, 1024),
    "data/textures/normalmaps/earthNormalMap_1k.png": (1024, 512),
}
CUBE_FOLDER = "data/textures/Envir/LancellottiChapel"
CUBE_SIZE = 2048
FACES = ("posx", "negx", "posy", "negy", "posz", "negz")


def _image(
    width: int, height: int, seed: int, normal_map: bool = False, grain: int = 12
) -> np.ndarray:
    """(H, W, 3) uint8: random waves drawn at 1/8 size, enlarged, and ±``grain`` levels of
    per-pixel grain (photographs; a height map is smooth, as terrain is)."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0 : height // 8, 0 : width // 8].astype(np.float32)
    low = np.zeros((height // 8, width // 8, 3), np.float32)
    for _ in range(24):
        k = rng.normal(0, 0.16, 2).astype(np.float32)
        phase, weight = rng.uniform(0, 6.3), rng.uniform(0.2, 1.0, 3).astype(np.float32)
        low += np.sin(x * k[0] + y * k[1] + phase)[..., None] * weight
    low = np.clip(128 + 40 * low / np.abs(low).max(), 0, 255).astype(np.uint8)
    smooth = np.asarray(Image.fromarray(low).resize((width, height), Image.BICUBIC), np.int16)
    out = smooth + rng.integers(-grain, grain + 1, smooth.shape, dtype=np.int16)
    if normal_map:  # mostly +Z: a plausible tangent-space normal map
        out[..., 2] = 230 + rng.integers(-6, 7, out.shape[:2], dtype=np.int16)
    return np.clip(out, 0, 255).astype(np.uint8)


def make_course_assets(folder: Path) -> Path:
    """Write the course-size stand-ins under ``folder`` (once) and return ``folder``."""
    folder = Path(folder)
    done = folder / ".complete"
    if done.exists():
        return folder
    for seed, (name, (w, h)) in enumerate(TEXTURES.items()):
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        grain = 2 if "heightmap" in name or "bump" in name else 12
        pixels = _image(w, h, seed, normal_map="normalmaps" in name, grain=grain)
        if path.suffix == ".png":
            Image.fromarray(pixels).save(path)
        else:
            Image.fromarray(pixels).save(path, quality=90)
    cube = folder / CUBE_FOLDER
    cube.mkdir(parents=True, exist_ok=True)
    for seed, face in enumerate(FACES, start=len(TEXTURES)):
        pixels = _image(CUBE_SIZE, CUBE_SIZE, seed)
        Image.fromarray(pixels).save(cube / f"{face}.jpg", quality=90)
    done.write_text("")
    return folder
