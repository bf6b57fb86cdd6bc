"""Make the binary and the large files of the bad-input corpus.

    python tests/corpus/make_corpus.py --small     rewrite the small committed images and cube
                                                   folders under tests/corpus/
    python tests/corpus/make_corpus.py DIR         write the large files into DIR (not committed)

The large files are made at test time (tests/test_corpus.py calls ``make_large`` once per
session, into a temporary folder) and never committed:

* ``faces_1e6.obj``       10⁶ triangles on a 1001×501 grid, valid (about 20 MB);
* ``faces_1e6_bad.obj``   the same and one more face, pointing past the last vertex;
* ``bomb.png``            a 30000×30000 1-bit PNG of zeros (900 M pixels, ~100 KB on disk),
                          over twice Pillow's ``MAX_IMAGE_PIXELS``: a decompression bomb;
* ``bomb_warning.png``    10000×10000 (100 M pixels), between one and two times the limit,
                          where Pillow only warns;
* ``wide.png``            16400×2 pixels: more per side than lavapipe's 16384.
"""

from __future__ import annotations

import struct
import sys
import zlib
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


# --- small files (committed) -------------------------------------------------------------------


def _png(path: Path, width: int, height: int, mode: str = "RGBA", value: int = 200) -> None:
    from PIL import Image

    channels = {"L": 1, "LA": 2, "RGB": 3, "RGBA": 4}[mode]
    data = np.full((height, width, channels), value, np.uint8)
    img = Image.fromarray(data[..., 0] if channels == 1 else data, mode=mode)
    img.save(path)


def make_small(root: Path = HERE) -> None:
    from PIL import Image

    images = root / "images"
    images.mkdir(exist_ok=True)
    _png(images / "one_pixel.png", 1, 1)
    _png(images / "good.png", 8, 8)
    data = (images / "good.png").read_bytes()
    (images / "truncated.png").write_bytes(data[: len(data) // 2])
    (images / "header_only.png").write_bytes(data[:16])
    rng = np.random.default_rng(8)
    noise = rng.integers(0, 256, (64, 64, 3), dtype=np.uint8)
    Image.fromarray(noise, mode="RGB").save(images / "good.jpg", quality=90)
    jpg = (images / "good.jpg").read_bytes()
    (images / "truncated.jpg").write_bytes(jpg[: len(jpg) // 3])
    (images / "not_an_image.png").write_text("This is a text file with a .png name.\n")
    (images / "empty.png").write_bytes(b"")

    faces = ("posx", "negx", "posy", "negy", "posz", "negz")
    cubes = root / "cubes"
    for name, sizes, modes in (
        ("mixed_sizes", [8, 8, 8, 8, 8, 4], ["RGB"] * 6),
        ("mixed_channels", [4] * 6, ["RGB", "RGBA", "L", "LA", "RGB", "RGBA"]),
        ("not_square", [8, 8, 8, 8, 8, 8], ["RGB"] * 6),
        ("missing_face", [4] * 5, ["RGB"] * 5),
        ("truncated_face", [8] * 6, ["RGB"] * 6),
    ):
        folder = cubes / name
        folder.mkdir(parents=True, exist_ok=True)
        for p in folder.iterdir():
            p.unlink()
        for face, size, mode in zip(faces, sizes, modes):
            height = 6 if name == "not_square" and face == "negy" else size
            _png(folder / f"{face}.png", size, height, mode)
    truncated = cubes / "truncated_face" / "posz.png"
    truncated.write_bytes(truncated.read_bytes()[:40])


# --- large files (made at test time) ------------------------------------------------------------


def _grid_obj(path: Path) -> None:
    """A 1001×501 vertex grid, two triangles per cell: 1000·500·2 = 10⁶ faces."""
    nx, ny = 1001, 501
    i = (np.arange(ny - 1)[:, None] * nx + np.arange(nx - 1)[None, :]).ravel() + 1
    tris = np.concatenate(
        [np.stack([i, i + 1, i + nx + 1], 1), np.stack([i, i + nx + 1, i + nx], 1)]
    )
    lines = [f"# {len(tris)} faces\n"]
    lines += [f"v {x / 500 - 1:g} {y / 500 - 0.5:g} 0\n" for y in range(ny) for x in range(nx)]
    lines += ["f %d %d %d\n" % tuple(t) for t in tris.tolist()]
    path.write_text("".join(lines))


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def _bomb_png(path: Path, width: int, height: int) -> None:
    """A 1-bit greyscale PNG of zeros, streamed through zlib (tiny on disk, huge decoded)."""
    row = b"\x00" * (1 + (width + 7) // 8)  # filter byte + packed bits
    comp = zlib.compressobj(9)
    parts = [comp.compress(row * 1000) for _ in range(height // 1000)]
    parts.append(comp.compress(row * (height % 1000)))
    parts.append(comp.flush())
    ihdr = struct.pack(">IIBBBBB", width, height, 1, 0, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr) + _chunk(b"IDAT", b"".join(parts))
    path.write_bytes(png + _chunk(b"IEND", b""))


def make_large(dest: Path) -> Path:
    """Write the large corpus files into ``dest`` (made if missing); returns ``dest``."""
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    _grid_obj(dest / "faces_1e6.obj")
    bad = (dest / "faces_1e6.obj").read_bytes() + b"f 1 2 501502\n"  # one past the last 'v'
    (dest / "faces_1e6_bad.obj").write_bytes(bad)
    _bomb_png(dest / "bomb.png", 30000, 30000)
    _bomb_png(dest / "bomb_warning.png", 10000, 10000)
    _png(dest / "wide.png", 16400, 2, "RGB")
    return dest


if __name__ == "__main__":
    if sys.argv[1:] == ["--small"]:
        make_small()
    elif len(sys.argv) == 2:
        print(make_large(Path(sys.argv[1])))
    else:
        sys.exit(__doc__)
