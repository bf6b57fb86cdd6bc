"""2D textures: the procedural texture generators (docs/design.md §2, §5, §6); image files are
read by ``images.py``.

Conventions (shared by every backend):

* A texture is a numpy ``uint8`` array of shape ``(H, W, 4)``, RGBA, **row 0 is v = 0** (the
  bottom of the picture, as in GL).  The GPU samples it with the uv as is: (u, v) lies in
  texel (column ``u·W``, row ``v·H``).
* Generators evaluate at texel centres ``u = (i + 0.5)/W``, ``v = (j + 0.5)/H`` and return a
  fresh array; ``size`` is the width W in texels.  Square maps have H = W; equirectangular maps
  (the planet maps) have H = W // 2.
* Vectors are stored as ``floor((n + 1)/2 · 255 + 0.5)`` per component (round half up), alpha
  255; decode with ``n = 2·rgb/255 − 1``.
* The sphere parameterisation is MeshGenSphere's: θ = 2πu, φ = π(1 − v),
  N = (−sinθ·sinφ, cosφ, −cosθ·sinφ) (v = 0 is the south pole, u = 0 faces −Z).
* Random generators are deterministic: the same ``seed`` gives the same bytes.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..errors import A4Error
from .noise import fractal_noise3
from .registry import TEXTURES, Param

__all__ = [
    "checker_board",
    "decode_normals",
    "encode_normals",
    "normal_from_height",
    "planet_color",
    "planet_height",
    "planet_land_mask",
    "sphere_normal_map",
    "sphere_normals",
    "terrain_color",
    "terrain_height",
    "texel_centres",
    "uv_grid",
]

MAX_SIZE = 8192
SEED_MAX = 2**32 - 1


# ---------------------------------------------------------------------------------------------
# Shared helpers
# ---------------------------------------------------------------------------------------------


def texel_centres(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Texel-centre coordinates as two ``(H, W)`` float64 arrays ``(u, v)``; row j is v."""
    u = (np.arange(width, dtype=np.float64) + 0.5) / width
    v = (np.arange(height, dtype=np.float64) + 0.5) / height
    shape = (height, width)
    return np.broadcast_to(u[None, :], shape), np.broadcast_to(v[:, None], shape)


def sphere_normals(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """MeshGenSphere's normal at (u, v): θ = 2πu, φ = π(1 − v); returns ``(..., 3)``."""
    theta = 2.0 * np.pi * np.asarray(u, dtype=np.float64)
    phi = np.pi * (1.0 - np.asarray(v, dtype=np.float64))
    sp = np.sin(phi)
    return np.stack([-np.sin(theta) * sp, np.cos(phi), -np.cos(theta) * sp], axis=-1)


def encode_normals(n: np.ndarray) -> np.ndarray:
    """Vectors ``(..., 3)`` in [−1, 1] → uint8 RGBA: ``floor((n+1)/2·255 + 0.5)``, alpha 255."""
    q = np.floor((np.asarray(n, dtype=np.float64) + 1.0) * 0.5 * 255.0 + 0.5)
    out = np.empty((*q.shape[:-1], 4), np.uint8)
    out[..., :3] = np.clip(q, 0, 255)
    out[..., 3] = 255
    return out


def decode_normals(rgba: np.ndarray) -> np.ndarray:
    """Inverse of :func:`encode_normals` (no renormalisation): ``2·rgb/255 − 1``, float64."""
    return np.asarray(rgba, dtype=np.float64)[..., :3] * (2.0 / 255.0) - 1.0


def _grey(value01: np.ndarray) -> np.ndarray:
    """Float grey in [0, 1] ``(H, W)`` → uint8 RGBA, rounded half up."""
    g = np.clip(np.floor(np.asarray(value01) * 255.0 + 0.5), 0, 255).astype(np.uint8)
    out = np.empty((*g.shape, 4), np.uint8)
    out[..., :3] = g[..., None]
    out[..., 3] = 255
    return out


def _rgb(rgb01: np.ndarray) -> np.ndarray:
    """Float RGB in [0, 1] ``(H, W, 3)`` → uint8 RGBA, rounded half up."""
    q = np.clip(np.floor(np.asarray(rgb01) * 255.0 + 0.5), 0, 255).astype(np.uint8)
    out = np.empty((*q.shape[:-1], 4), np.uint8)
    out[..., :3] = q
    out[..., 3] = 255
    return out


def _smoothstep(e0: float, e1: float, x: np.ndarray) -> np.ndarray:
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _mix(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Per-texel blend of colours: a, b broadcast to (..., 3), t (...)."""
    t = np.asarray(t)[..., None]
    return np.asarray(a) * (1.0 - t) + np.asarray(b) * t


# ---------------------------------------------------------------------------------------------
# Simple generators
# ---------------------------------------------------------------------------------------------

_SIZE = Param("size", int, 256, 1, MAX_SIZE, "width = height in texels")


@TEXTURES.register("TexGenCheckerBoard", _SIZE)
def checker_board(size: int) -> np.ndarray:
    """8×8 black and white tiles, size×size texels; the tile at (u, v) = (0, 0) is black.

    Tile (a, b) = (floor(8u), floor(8v)) is white where a + b is odd.
    """
    u, v = texel_centres(size, size)
    white = (np.floor(u * 8).astype(np.int64) + np.floor(v * 8).astype(np.int64)) % 2 == 1
    return _grey(white.astype(np.float64))


@TEXTURES.register("TexGenUVGrid", _SIZE)
def uv_grid(size: int) -> np.ndarray:
    """Red = u, green = v (texel centres, ×255 rounded), blue 0; grid lines every 1/8 in blue.

    A grid line (blue = 255, red and green untouched) is the first max(1, size // 256) texel
    columns/rows of each eighth, plus the last texel column/row, so red and green always read
    the exact texel-centre uv.
    """
    u, v = texel_centres(size, size)
    width = max(1, size // 256) * 8.0 / size  # line width in units of an eighth
    line = ((u * 8.0) % 1.0 < width) | ((v * 8.0) % 1.0 < width)
    line[:, -1] = True
    line[-1, :] = True
    rgb = np.stack([u, v, line.astype(np.float64)], axis=-1)
    return _rgb(rgb)


@TEXTURES.register(
    "TexGenSphereNormalMap",
    Param("resolution", int, 10, 1, 4096, "discs per row and per column"),
    Param("bumpRadius", float, 0.5, 0.0, None, "disc radius in units of the grid spacing"),
    _SIZE,
)
def sphere_normal_map(resolution: int, bumpRadius: float, size: int) -> np.ndarray:
    """Object-space normal map of a unit sphere with flat discs (the assignment's Problem 3;
    docs/design.md §5).

    size×size texels at texel centres.  Disc centres are the cell centres
    ((k + 0.5)/resolution, (l + 0.5)/resolution) of a resolution × resolution grid in texture
    space; the distance from (u, v) to a centre is measured with du, dv scaled by resolution
    (units of the grid spacing).  A texel strictly inside a disc (distance < bumpRadius) takes
    the sphere normal at the nearest centre; elsewhere it takes the sphere normal at (u, v).
    Overlapping discs: the nearest centre wins — on a regular grid that is the centre of the
    cell holding (u, v), so bumpRadius ≥ √½ (≈ 0.707) covers everything with facets.
    Stored as floor((n + 1)/2·255 + 0.5).
    """
    u, v = texel_centres(size, size)
    su, sv = u * resolution, v * resolution
    # The grid's Voronoi cells are its cells: the nearest centre is that of the cell holding the
    # point (clip guards u·resolution rounding up to resolution at the last texel).
    cu = (np.clip(np.floor(su), 0, resolution - 1) + 0.5) / resolution
    cv = (np.clip(np.floor(sv), 0, resolution - 1) + 0.5) / resolution
    dist2 = (su - cu * resolution) ** 2 + (sv - cv * resolution) ** 2
    inside = dist2 < bumpRadius * bumpRadius
    n = sphere_normals(np.where(inside, cu, u), np.where(inside, cv, v))
    return encode_normals(n)


# ---------------------------------------------------------------------------------------------
# Planet (stand-ins for earthmap1k.jpg and earthbump1k.jpg)
# ---------------------------------------------------------------------------------------------

_PLANET_SIZE = Param("size", int, 512, 2, MAX_SIZE, "width in texels; height = size // 2")
_SEED = Param("seed", int, 4620, 0, SEED_MAX, "noise seed")

# Elevation is fBm on the unit sphere; land where it exceeds the sea level.  Fixed constants
# (not quantiles of the image) so the land mask is a function of the sphere point alone, the
# same for the colour and the height map whatever their sizes.
_PLANET_FREQ = 1.3
_PLANET_OCTAVES = 5
_SEA_LEVEL = 0.06
_PEAK = 0.42  # elevation that maps to height 1
_ICE_LATITUDE = 75.0  # degrees, perturbed by noise


def _upsample_equirect(field: np.ndarray, width: int, height: int) -> np.ndarray:
    """Bilinear resampling of a texel-centred equirectangular field to (height, width).

    Wraps in u (longitude) and clamps in v, so the result stays seamless at u = 0 ≡ 1.
    """
    rows, cols = field.shape
    u, v = texel_centres(width, height)
    x = u[0] * cols - 0.5  # source column coordinate of each target column
    y = v[:, 0] * rows - 0.5
    x0 = np.floor(x).astype(np.intp)
    fx = x - x0
    xa, xb = x0 % cols, (x0 + 1) % cols
    y = np.clip(y, 0.0, rows - 1.0)
    y0 = np.minimum(np.floor(y).astype(np.intp), rows - 1)
    fy = (y - y0)[:, None]
    y1 = np.minimum(y0 + 1, rows - 1)
    top = field[y0][:, xa] * (1.0 - fx) + field[y0][:, xb] * fx
    bot = field[y1][:, xa] * (1.0 - fx) + field[y1][:, xb] * fx
    return top * (1.0 - fy) + bot * fy


@lru_cache(maxsize=4)
def _planet_fields(size: int, seed: int) -> dict[str, np.ndarray]:
    """Per-texel fields of the planet at size × size//2: elevation, latitude, land, ice, …"""
    width, height = size, max(1, size // 2)
    u, v = texel_centres(width, height)
    p = sphere_normals(u, v)
    # Domain warp: bend the coordinates with a smooth noise first, for ragged coastlines.  The
    # warp is smooth, so it is evaluated on a 4× coarser grid and interpolated (a sixteenth of
    # the cost); its first component doubles as the moisture field.
    cw, ch = max(1, width // 4), max(1, height // 4)
    cu, cv = texel_centres(cw, ch)
    cp = sphere_normals(cu, cv)
    warp = np.stack(
        [
            _upsample_equirect(
                fractal_noise3(cp + k * 7.31, seed + 11, octaves=2, frequency=1.1), width, height
            )
            for k in range(3)
        ],
        axis=-1,
    )
    elev = fractal_noise3(p + 0.3 * warp, seed, octaves=_PLANET_OCTAVES, frequency=_PLANET_FREQ)
    moist = 1.6 * warp[..., 0]
    lat = np.degrees(np.arcsin(np.clip(p[..., 1], -1.0, 1.0)))
    land = elev > _SEA_LEVEL
    # Ice edge: ±~6° from the smooth warp, ragged by the elevation; land ice reaches further.
    ice_edge = _ICE_LATITUDE + 30.0 * warp[..., 1] - 12.0 * (elev - _SEA_LEVEL)
    ice = np.abs(lat) > ice_edge
    fields = {
        "elev": elev,
        "moist": moist,
        "lat": lat,
        "land": land,
        "ice": ice,
        "ice_soft": _smoothstep(0.0, 3.0, np.abs(lat) - ice_edge),
    }
    for a in fields.values():
        a.setflags(write=False)  # cached: shared between calls
    return fields


def planet_land_mask(size: int = 512, seed: int = 4620) -> np.ndarray:
    """Boolean ``(size // 2, size)`` land mask (row 0 = south) shared by the planet maps."""
    return _planet_fields(size, seed)["land"].copy()


@TEXTURES.register("TexGenPlanetColor", _PLANET_SIZE, _SEED)
def planet_color(size: int, seed: int) -> np.ndarray:
    """Equirectangular planet colour map (stand-in for earthmap1k.jpg), size × size//2 texels.

    MeshGenSphere's parameterisation (u = longitude from −Z, v = 0 the south pole), seamless in
    u.  Oceans blue, darker where deep; land green (moist) or tan (dry, strongest in the
    subtropics), brown then grey with height, snow on the highest peaks; ice caps poleward of
    about 75° latitude (noisy edge) over land and sea.  Same seed → same land as
    TexGenPlanetHeight.
    """
    f = _planet_fields(size, seed)
    elev, moist, lat = f["elev"], f["moist"], f["lat"]
    # Ocean: shallow → deep with depth below sea level.
    depth = _smoothstep(0.0, 0.35, _SEA_LEVEL - elev)
    ocean = _mix((0.14, 0.36, 0.62), (0.03, 0.10, 0.30), depth)
    # Land: vegetation by moisture and latitude (deserts in the subtropics), then altitude.
    a = np.clip((elev - _SEA_LEVEL) / (_PEAK - _SEA_LEVEL), 0.0, 1.0)
    subtropic = np.exp(-(((np.abs(lat) - 24.0) / 12.0) ** 2))
    dry = _smoothstep(0.0, 0.25, 0.5 * subtropic - moist - 0.2)
    green = _mix((0.17, 0.36, 0.12), (0.33, 0.45, 0.20), _smoothstep(-0.3, 0.3, moist))
    low = _mix(green, (0.76, 0.66, 0.44), dry)
    land = _mix(low, (0.45, 0.36, 0.25), _smoothstep(0.25, 0.55, a))
    land = _mix(land, (0.52, 0.50, 0.48), _smoothstep(0.55, 0.8, a))
    land = _mix(land, (0.93, 0.94, 0.95), _smoothstep(0.82, 0.95, a))
    rgb = np.where(f["land"][..., None], land, ocean)
    rgb = _mix(rgb, (0.92, 0.95, 0.98), f["ice_soft"] * f["ice"])
    return _rgb(rgb)


@TEXTURES.register("TexGenPlanetHeight", _PLANET_SIZE, _SEED)
def planet_height(size: int, seed: int) -> np.ndarray:
    """Equirectangular planet height map (stand-in for earthbump1k.jpg), grey, size × size//2.

    Ocean exactly 0 (flat); land 1..255, rising with elevation above sea level, so
    ``height > 0`` is exactly the land mask of TexGenPlanetColor with the same seed.
    """
    f = _planet_fields(size, seed)
    a = np.clip((f["elev"] - _SEA_LEVEL) / (_PEAK - _SEA_LEVEL), 0.0, 1.0)
    level = np.where(f["land"], 1.0 + np.floor(a * 254.0 + 0.5), 0.0)
    return _grey(level / 255.0)


# ---------------------------------------------------------------------------------------------
# Terrain (stand-ins for the course's terrain height and colour maps)
# ---------------------------------------------------------------------------------------------

_TERRAIN_SIZE = Param("size", int, 256, 1, MAX_SIZE, "width = height in texels")
_WATER = 0.30  # height of the (flat) water surface
_SAND, _GRASS, _ROCK = 0.33, 0.58, 0.76  # upper limits of each band; snow above _ROCK


@lru_cache(maxsize=4)
def _terrain_raw(size: int, seed: int) -> np.ndarray:
    """Fractal hills in [0, 1] before the water is flattened, (size, size), row 0 = v = 0."""
    u, v = texel_centres(size, size)
    p = np.stack([u * 3.0, v * 3.0, np.full_like(u, 0.5)], axis=-1)
    n = fractal_noise3(p, seed, octaves=6, frequency=1.0)
    # Stretch the roughly ±0.5 noise to [0, 1]; the small power flattens valleys a little.
    h = np.clip(0.5 + 1.1 * n, 0.0, 1.0) ** 1.15
    h.setflags(write=False)
    return h


@TEXTURES.register("TexGenTerrainHeight", _TERRAIN_SIZE, _SEED)
def terrain_height(size: int, seed: int) -> np.ndarray:
    """Square grey height map of seeded fractal hills; water flattened to its surface (0.30).

    Displacement reads the mean of rgb (docs/design.md §4 DispMapped), so grey = height in [0, 1].
    Same seed → the matching TexGenTerrainColor.
    """
    return _grey(np.maximum(_terrain_raw(size, seed), _WATER))


@TEXTURES.register("TexGenTerrainColor", _TERRAIN_SIZE, _SEED)
def terrain_color(size: int, seed: int) -> np.ndarray:
    """Square colour map matching TexGenTerrainHeight (same seed): coloured by height.

    Bands: water (height ≤ 0.30, darker where deeper), sand to 0.33, grass to 0.58, rock to
    0.76, snow above; a little seeded noise breaks up the band edges.
    """
    h = _terrain_raw(size, seed)
    u, v = texel_centres(size, size)
    jitter = 0.02 * fractal_noise3(
        np.stack([u * 24.0, v * 24.0, np.full_like(u, 3.7)], -1), seed + 5, octaves=1
    )
    hj = h + jitter
    water = _mix((0.16, 0.40, 0.62), (0.05, 0.16, 0.38), _smoothstep(0.0, 0.2, _WATER - h))
    sand = np.array((0.78, 0.72, 0.52))
    grass = _mix((0.24, 0.50, 0.17), (0.18, 0.36, 0.13), _smoothstep(_SAND, _GRASS, hj))
    rock = _mix((0.42, 0.36, 0.30), (0.55, 0.53, 0.52), _smoothstep(_GRASS, _ROCK, hj))
    snow = np.array((0.95, 0.96, 0.98))
    rgb = np.where((hj < _SAND)[..., None], sand, grass)
    rgb = np.where((hj >= _GRASS)[..., None], rock, rgb)
    rgb = np.where((hj >= _ROCK)[..., None], snow, rgb)
    rgb = np.where((h <= _WATER)[..., None], water, rgb)
    return _rgb(rgb)


# ---------------------------------------------------------------------------------------------
# Normal map from a height map
# ---------------------------------------------------------------------------------------------

NORMAL_SPACES = ("sphere", "tangent")
# Relief, for strength 1, of a height of 1 (grey 255): in sphere radii (sphere space) and in
# texture widths (tangent space).  Chosen so the default strength looks like a bump map.
SPHERE_RELIEF = 0.02
TANGENT_RELIEF = 0.1


@TEXTURES.register(
    "TexGenNormalFromHeight",
    Param("height", str, "TexGenPlanetHeight", doc="a registered height generator"),
    Param("space", str, "sphere", doc="sphere (object space, unit sphere) or tangent"),
    Param("strength", float, 1.0, 0.0, 1e6, "relief multiplier (beyond 1e6 the normals overflow)"),
    Param("size", int, 512, 1, MAX_SIZE, "width in texels, passed to the height generator"),
    _SEED,
)
def normal_from_height(
    height: str, space: str, strength: float, size: int, seed: int
) -> np.ndarray:
    """Normal map of a displaced surface, from a registered height generator's map.

    The height generator ``height`` is run with this ``size`` and ``seed`` (where it takes
    them); the height is the mean of its rgb in [0, 1], differentiated with central
    differences per unit u and v (wrapping in u for an equirectangular 2:1 map, one-sided at
    the other edges).  The result has the height map's shape.

    * ``space="sphere"``: object-space normals of the unit sphere (MeshGenSphere's
      parameterisation) displaced radially to r = 1 + a·h with a = 0.02·strength sphere radii:
      n ∝ r·N − a·∇h, ∇h = ∂h/∂u/(2π·sinφ)·east + ∂h/∂v/π·north.
    * ``space="tangent"``: tangent space, +X along +u, +Y along +v, +Z out of the surface, of
      the unit texture square displaced to z = a·h with a = 0.1·strength texture widths:
      n ∝ (−a·∂h/∂u, −a·∂h/∂v, 1).  strength 0 gives (128, 128, 255).

    Stored as floor((n + 1)/2·255 + 0.5).
    """
    mode = space.strip().lower()
    if mode not in NORMAL_SPACES:
        raise A4Error(
            f"TexGenNormalFromHeight: unknown space {space!r}; choose one of "
            f"{', '.join(NORMAL_SPACES)}"
        )
    gen = TEXTURES.get(height)
    if gen is None or gen.name == "TexGenNormalFromHeight":
        others = [n for n in TEXTURES.names() if n != "TexGenNormalFromHeight"]
        raise A4Error(
            f"TexGenNormalFromHeight: height must name a registered texture generator, got "
            f"{height!r}; choose one of {', '.join(others)}"
        )
    params: dict[str, object] = {}
    for name, value in (("size", size), ("seed", seed)):
        p = gen.param(name)
        if p is None:
            continue
        if (p.min is not None and value < p.min) or (p.max is not None and value > p.max):
            lo = "-inf" if p.min is None else f"{p.min:g}"
            hi = "inf" if p.max is None else f"{p.max:g}"
            raise A4Error(
                f"TexGenNormalFromHeight: {name} {value} is out of range for {gen.name} "
                f"({lo}..{hi})"
            )
        params[name] = value
    rgba = gen(**params)
    h = rgba[..., :3].astype(np.float64).mean(axis=-1) / 255.0
    rows, cols = h.shape
    if cols == 2 * rows:  # equirectangular: u wraps around the sphere
        h_u = (np.roll(h, -1, axis=1) - np.roll(h, 1, axis=1)) * (cols / 2.0)
    else:
        h_u = np.gradient(h, 1.0 / cols, axis=1) if cols > 1 else np.zeros_like(h)
    h_v = np.gradient(h, 1.0 / rows, axis=0) if rows > 1 else np.zeros_like(h)

    if mode == "tangent":
        a = TANGENT_RELIEF * strength
        n = np.stack([-a * h_u, -a * h_v, np.ones_like(h)], axis=-1)
    else:
        a = SPHERE_RELIEF * strength
        u, v = texel_centres(cols, rows)
        theta = 2.0 * np.pi * u
        phi = np.pi * (1.0 - v)
        sp, cp = np.sin(phi), np.cos(phi)
        st, ct = np.sin(theta), np.cos(theta)
        normal = np.stack([-st * sp, cp, -ct * sp], axis=-1)
        east = np.stack([-ct, np.zeros_like(ct), st], axis=-1)  # ∂N/∂u, normalised
        north = np.stack([st * cp, sp, ct * cp], axis=-1)  # ∂N/∂v, normalised
        # Texel centres never reach the poles, so sinφ ≥ sin(π/(2·rows)) > 0.
        grad = (h_u / (2.0 * np.pi * sp))[..., None] * east + (h_v / np.pi)[..., None] * north
        n = (1.0 + a * h)[..., None] * normal - a * grad
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return encode_normals(n)
