"""Cube maps: folders of six images, face selection, and the procedural cube generators.

Conventions (docs/design.md §3): a cube map is a numpy ``uint8`` array ``(6, S, S, 4)`` RGBA, layers
+X −X +Y −Y +Z −Z.  Faces are **not** flipped: row 0 of each face is its top, t = 0, exactly
as the Vulkan spec's cube map face selection defines (t grows downwards, s to the right).
Lookups use the direction as is, for the sky box and the reflection alike.

Face selection (Vulkan spec, "Cube Map Face Selection"; the same table as GL)::

    face  major axis   sc    tc        s = ½·(sc/|ma| + 1)
    +X    +rx          −rz   −ry       t = ½·(tc/|ma| + 1)
    −X    −rx          +rz   −ry
    +Y    +ry          +rx   +rz
    −Y    −ry          +rx   −rz
    +Z    +rz          +rx   −ry
    −Z    −rz          −rx   −ry

The table does not say which face wins when two components tie in magnitude; this module
breaks ties as Mesa's llvmpipe/lavapipe sampler (the adapter this package renders on) does:
x before y before z.  Ties only happen on face edges, where both faces meet.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import A4Error
from ..limits import MAX_CUBE_FACE
from .images import read_rgba
from .noise import fractal_noise3
from .registry import CUBEMAPS, Param
from .textures import SEED_MAX

__all__ = [
    "FACE_FILES",
    "FACE_LABELS",
    "SUN_DIRECTION",
    "VALIDATION_COLORS",
    "cube_face_coords",
    "cube_texel_directions",
    "load_cubemap_dir",
    "sample_cube_nearest",
    "sky_cube",
    "validation_cube",
]

FACE_FILES = ("posx", "negx", "posy", "negy", "posz", "negz")
FACE_LABELS = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")
# One limit for a generated face: the scenes' (limits.MAX_CUBE_FACE), so texgen never writes a cube
# that a scene would refuse.
FACE_SIZE_DOC = f"face width, at most {MAX_CUBE_FACE} (the cube map limit of scenes)"
IMAGE_EXTENSIONS = (".jpg", ".jpeg", ".png")


# ---------------------------------------------------------------------------------------------
# Face selection and its inverse
# ---------------------------------------------------------------------------------------------


def cube_face_coords(dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vulkan cube face selection for directions ``(..., 3)`` (need not be unit length).

    Returns ``(face, s, t)``: face index ``(...)`` int64 in 0..5 (+X −X +Y −Y +Z −Z) and the
    face coordinates s, t ``(...)`` float64 in [0, 1] (s = column, t = row from the top).
    Ties in magnitude go to x, then y, then z (llvmpipe's order); a positive or zero major
    component selects the positive face.  The zero vector maps to +X at s = t = 0.5.
    """
    d = np.asarray(dirs, dtype=np.float64)
    rx, ry, rz = d[..., 0], d[..., 1], d[..., 2]
    ax, ay, az = np.abs(rx), np.abs(ry), np.abs(rz)
    use_x = (ax >= ay) & (ax >= az)
    use_y = ~use_x & (ay >= az)
    use_z = ~use_x & ~use_y
    px, py, pz = rx >= 0, ry >= 0, rz >= 0

    face = np.where(use_x, np.where(px, 0, 1), np.where(use_y, np.where(py, 2, 3), 0))
    face = np.where(use_z, np.where(pz, 4, 5), face).astype(np.int64)
    sc = np.select(
        [use_x & px, use_x, use_y, use_z & pz],
        [-rz, rz, rx, rx],
        default=-rx,
    )
    tc = np.select(
        [use_x, use_y & py, use_y],
        [-ry, rz, -rz],
        default=-ry,
    )
    ma = np.select([use_x, use_y], [ax, ay], default=az)
    safe = np.where(ma > 0, ma, 1.0)  # zero vector: sc = tc = 0 → centre of the face
    s = 0.5 * (sc / safe + 1.0)
    t = 0.5 * (tc / safe + 1.0)
    return face, s, t


def cube_texel_directions(size: int) -> np.ndarray:
    """World directions of every texel centre, ``(6, S, S, 3)`` float64, NOT normalised.

    The inverse of :func:`cube_face_coords`: texel (row r, column c) of face f has
    s = (c + 0.5)/S, t = (r + 0.5)/S, sc = 2s − 1, tc = 2t − 1, and the direction has ±1 on
    the face's major axis.  Normalise before evaluating anything angular.
    """
    c = (np.arange(size, dtype=np.float64) + 0.5) / size * 2.0 - 1.0
    sc = np.broadcast_to(c[None, :], (size, size))  # varies along columns
    tc = np.broadcast_to(c[:, None], (size, size))  # varies along rows (t = 0 at row 0)
    one = np.ones((size, size))
    faces = [
        (one, -tc, -sc),  # +X: sc = −rz, tc = −ry
        (-one, -tc, sc),  # −X: sc = +rz, tc = −ry
        (sc, one, tc),  # +Y: sc = +rx, tc = +rz
        (sc, -one, -tc),  # −Y: sc = +rx, tc = −rz
        (sc, -tc, one),  # +Z: sc = +rx, tc = −ry
        (-sc, -tc, -one),  # −Z: sc = −rx, tc = −ry
    ]
    return np.stack([np.stack(f, axis=-1) for f in faces])


def sample_cube_nearest(faces: np.ndarray, dirs: np.ndarray) -> np.ndarray:
    """Nearest-texel lookup of cube map ``faces (6, S, S, C)`` along ``dirs (..., 3)``.

    Returns ``(..., C)`` with the faces' dtype: texel (row floor(t·S), column floor(s·S)),
    clamped to the face, of the face :func:`cube_face_coords` selects.
    """
    face, s, t = cube_face_coords(dirs)
    size = faces.shape[1]
    col = np.clip(np.floor(s * size).astype(np.int64), 0, size - 1)
    row = np.clip(np.floor(t * size).astype(np.int64), 0, size - 1)
    return faces[face, row, col]


# ---------------------------------------------------------------------------------------------
# Folders of six images
# ---------------------------------------------------------------------------------------------


def face_files(path: Path | str) -> list[Path]:
    """The six face files of a cube map folder, in layer order +X −X +Y −Y +Z −Z (the names
    matched case-insensitively); an :class:`A4Error` for a missing folder or face or two files
    for one face."""
    folder = Path(path)
    expected = "posx negx posy negy posz negz"
    if not folder.exists():
        raise A4Error(
            f"cube map folder not found; expected a folder holding {expected} images "
            "(.jpg, .jpeg or .png)",
            file=folder,
        )
    if not folder.is_dir():
        raise A4Error(
            f"expected a cube map folder holding {expected} images, but this is a file; "
            "name the folder instead",
            file=folder,
        )
    try:
        names = sorted(p.name for p in folder.iterdir() if p.is_file())
    except OSError as exc:
        raise A4Error(f"cannot list the cube map folder ({exc})", file=folder) from None

    files: list[Path] = []
    missing: list[int] = []
    for i, stem in enumerate(FACE_FILES):
        wanted = {stem + ext for ext in IMAGE_EXTENSIONS}
        hits = [n for n in names if n.lower() in wanted]
        if not hits:
            missing.append(i)
        elif len(hits) > 1:
            raise A4Error(
                f"cube map face {FACE_LABELS[i]} has several files ({', '.join(hits)}); "
                "keep exactly one",
                file=folder,
            )
        else:
            files.append(folder / hits[0])
    if missing:
        labels = ", ".join(FACE_LABELS[i] for i in missing)
        stems = ", ".join(FACE_FILES[i] for i in missing)
        shown = names[:20] + (["…"] if len(names) > 20 else [])
        found = ", ".join(shown) if names else "no files"
        plural = "s" if len(missing) > 1 else ""
        raise A4Error(
            f"missing cube map face{plural} {labels} ({stems} with .jpg, .jpeg or .png); "
            f"found: {found}; a cube map folder needs {expected}",
            file=folder,
        )

    return files


def load_cubemap_dir(path: Path | str) -> np.ndarray:
    """Load a folder holding ``posx negx posy negy posz negz`` (.jpg, .jpeg or .png).

    Returns ``uint8 (6, S, S, 4)``, layers +X −X +Y −Y +Z −Z, faces in file order (row 0 =
    top, not flipped).  File names match case-insensitively.  Every problem is an
    :class:`A4Error` naming the folder or the face: a missing face (listing what the folder
    holds), two files for one face, a face that is not square, faces of different sizes,
    an unreadable face.
    """
    folder = Path(path)
    files = face_files(folder)
    faces: list[np.ndarray] = []
    for i, file in enumerate(files):
        try:
            img = read_rgba(file)
        except A4Error as exc:
            raise A4Error(f"cube map face {FACE_LABELS[i]}: {exc.detail}", file=file) from None
        h, w = img.shape[:2]
        if h != w:
            raise A4Error(
                f"cube map face {FACE_LABELS[i]} is not square ({w}x{h} pixels); all six "
                "faces must be square and the same size",
                file=file,
            )
        if faces and w != faces[0].shape[0]:
            s0 = faces[0].shape[0]
            raise A4Error(
                f"cube map faces differ in size: {FACE_LABELS[0]} ({files[0].name}) is "
                f"{s0}x{s0} but {FACE_LABELS[i]} ({file.name}) is {w}x{w} pixels; all six "
                "faces must be the same size",
                file=folder,
            )
        faces.append(img)
    return np.stack(faces)


# ---------------------------------------------------------------------------------------------
# CubeGenValidation
# ---------------------------------------------------------------------------------------------

VALIDATION_COLORS = (
    (255, 0, 0),  # +X red
    (0, 255, 255),  # −X cyan
    (0, 255, 0),  # +Y green
    (255, 0, 255),  # −Y magenta
    (0, 0, 255),  # +Z blue
    (255, 255, 0),  # −Z yellow
)

# A 5×7 bitmap font with just the glyphs the labels need ('#' = ink).
_GLYPHS = {
    "+": (".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."),
    "-": (".....", ".....", ".....", "#####", ".....", ".....", "....."),
    "X": ("#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"),
    "Y": ("#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."),
    "Z": ("#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"),
}


def _text_bitmap(text: str) -> np.ndarray:
    """Boolean ``(7, 6·len − 1)`` bitmap of ``text`` in the 5×7 font, one blank column apart."""
    cols: list[np.ndarray] = []
    for k, ch in enumerate(text):
        if k:
            cols.append(np.zeros((7, 1), bool))
        cols.append(np.array([[c == "#" for c in row] for row in _GLYPHS[ch]], bool))
    return np.concatenate(cols, axis=1)


@CUBEMAPS.register("CubeGenValidation", Param("size", int, 256, 1, MAX_CUBE_FACE, FACE_SIZE_DOC))
def validation_cube(size: int) -> np.ndarray:
    """An asymmetric, labelled cube map for checking face order and orientation.

    Each face is a solid colour: +X red (255,0,0), −X cyan (0,255,255), +Y green (0,255,0),
    −Y magenta (255,0,255), +Z blue (0,0,255), −Z yellow (255,255,0).  Its label ("+X" …,
    5×7 bitmap font scaled up, about 60 % of the face wide, black on the light faces and white
    on the dark ones) sits in the middle of rows 0.3–0.7; it reads normally in the face image
    (row 0 at the top), so seen from inside the cube it appears mirrored, as the Vulkan/GL
    convention implies.  Orientation marker: a white square of side max(1, S // 8) at the
    top-left corner (row 0, column 0, i.e. s ≈ 0, t ≈ 0), outlined in black on its right and
    bottom (max(1, S // 64) texels).  Faces smaller than 13 texels carry no label.
    """
    out = np.empty((6, size, size, 4), np.uint8)
    out[..., 3] = 255
    m = max(1, size // 8)
    b = max(1, size // 64)
    for f, (label, color) in enumerate(zip(FACE_LABELS, VALIDATION_COLORS, strict=True)):
        face = out[f]
        face[..., :3] = color
        luminance = 0.2126 * color[0] + 0.7152 * color[1] + 0.0722 * color[2]
        ink = (0, 0, 0) if luminance > 128 else (255, 255, 255)
        bitmap = _text_bitmap(label)
        k = (size * 5 // 8) // bitmap.shape[1]
        if k >= 1 and bitmap.shape[1] * k <= size - 2:
            big = np.repeat(np.repeat(bitmap, k, axis=0), k, axis=1)
            r0 = (size - big.shape[0]) // 2
            c0 = (size - big.shape[1]) // 2
            region = face[r0 : r0 + big.shape[0], c0 : c0 + big.shape[1], :3]
            region[big] = ink
        face[: m + b, : m + b, :3] = 0
        face[:m, :m, :3] = 255
    return out


# ---------------------------------------------------------------------------------------------
# CubeGenSky
# ---------------------------------------------------------------------------------------------

# Towards the sun: about 22° above the horizon, in front of a camera that looks down −Z.
SUN_DIRECTION: tuple[float, float, float] = tuple(
    float(c) for c in np.array([0.45, 0.38, -0.81]) / np.linalg.norm([0.45, 0.38, -0.81])
)
_SUN_RADIUS = float(np.radians(2.0))  # angular radius of the disc
_ZENITH = np.array([0.16, 0.36, 0.78], np.float32)
_HORIZON = np.array([0.70, 0.80, 0.92], np.float32)
_SUN = np.array([1.0, 0.97, 0.88], np.float32)
_GLOW = np.array([1.0, 0.82, 0.55], np.float32)
_GROUND_A = np.array([0.30, 0.36, 0.18], np.float32)  # greenish
_GROUND_B = np.array([0.40, 0.33, 0.22], np.float32)  # brownish
_HAZE = np.array([0.62, 0.66, 0.66], np.float32)


def _sky_rgb(d: np.ndarray, seed: int) -> np.ndarray:
    """Linear RGB in [0, 1] of the sky along unit directions ``d (..., 3)`` (float32 inside)."""
    d = np.asarray(d, dtype=np.float32)
    y = d[..., 1]
    # Sky: horizon → zenith, quickest near the horizon.
    up = 1.0 - np.clip(y, 0.0, 1.0)
    sky = _HORIZON + (_ZENITH - _HORIZON) * (1.0 - up * up * up)[..., None]
    # Angular distance from the sun, as the chord 2·sin(angle/2) (= the angle near the sun,
    # and cheaper than arccos where the glow has faded anyway).
    sun = np.asarray(SUN_DIRECTION, dtype=np.float32)
    angle = np.sqrt(np.maximum(2.0 - 2.0 * (d @ sun), 0.0))
    # Soft glow (two exponentials) plus a disc with a soft edge a fraction of a degree wide.
    glow = 0.55 * np.exp(-angle / 0.09) + 0.22 * np.exp(-angle / 0.45)
    disc = 1.0 - np.clip((angle - _SUN_RADIUS) / 0.006, 0.0, 1.0)
    sky += glow[..., None] * _GLOW
    sky += (_SUN - sky) * disc[..., None]
    # Ground: seeded, gentle patches of green and brown, hazy towards the horizon; blended
    # with the sky across the horizon over about a degree, so the edge does not alias.
    below = y < 0.008
    if np.any(below):
        yb = y[below]
        n = fractal_noise3(d[below] * 3.0, seed, octaves=3).astype(np.float32)
        mix = np.clip(0.5 + 1.5 * n, 0.0, 1.0)[:, None]
        g = _GROUND_A + (_GROUND_B - _GROUND_A) * mix
        g *= 0.9 + 0.2 * mix
        haze = np.exp(-np.abs(yb) * 14.0)[:, None]
        g += (_HAZE - g) * haze
        w = np.clip((yb + 0.008) / 0.016, 0.0, 1.0)
        w = (w * w * (3.0 - 2.0 * w))[:, None]
        sky[below] = g + (sky[below] - g) * w
    return np.clip(sky, 0.0, 1.0)


@CUBEMAPS.register(
    "CubeGenSky",
    Param("size", int, 256, 1, MAX_CUBE_FACE, FACE_SIZE_DOC),
    Param("seed", int, 4620, 0, SEED_MAX, "noise seed of the ground"),
)
def sky_cube(size: int, seed: int) -> np.ndarray:
    """A pleasant sky: horizon-to-zenith blue gradient, a sun with a soft glow, a ground.

    Evaluated per texel from its world direction (the inverse of the face selection), so it
    is seamless across faces.  +Y is up; the sun's disc (2° radius, warm white) lies towards
    :data:`SUN_DIRECTION` ≈ (0.449, 0.379, −0.809), about 22° above the horizon; below the
    horizon a greenish-brown ground with gentle seeded variation fades into haze at the
    horizon.  Linear 8-bit values (uploaded as unorm, not sRGB).
    """
    d = cube_texel_directions(size).astype(np.float32)
    d /= np.sqrt((d * d).sum(axis=-1, keepdims=True))
    rgb = _sky_rgb(d, seed)
    out = np.empty((6, size, size, 4), np.uint8)
    out[..., :3] = np.floor(rgb * 255.0 + 0.5)
    out[..., 3] = 255
    return out
