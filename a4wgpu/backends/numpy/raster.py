"""Clipping, culling and rasterisation with the Vulkan rules, vectorised in numpy.

What the GPU does, step by step, and what this module does the same way:

* **Clipping** in homogeneous clip space against the near plane z ≥ 0 and the far plane
  z ≤ w (WebGPU depth is [0, 1]; depth clamping is off), and against a guard band
  |x|, |y| ≤ GUARD_BAND·w.  The guard band changes no covered pixel (everything it removes lies
  outside the viewport); it only keeps the fixed-point screen coordinates below 2²⁴ so the
  integer edge functions stay exact.  New vertices interpolate every varying linearly in clip
  space, as the hardware clipper does.
  A triangle with a vertex that is NaN, Inf or beyond the float32 range is dropped
  first, as lavapipe's clipper discards it (:func:`drop_non_finite`).
* **Viewport**: X = (x/w + 1)·W/2, Y = (1 − y/w)·H/2 (wgpu flips y: row 0 is the top),
  depth = z/w.  For coverage X and Y are snapped to 1/256 pixel (8 sub-pixel bits, as
  llvmpipe), after which every coverage decision is exact integer arithmetic; interpolation
  (depth and varyings) uses the unsnapped positions, as llvmpipe's setup does.
* **Culling**: as the draw state says (``frame.DrawState``): front faces counter-clockwise in
  normalised device coordinates (y up), i.e. negative signed area in the y-down framebuffer
  (clockwise for a mirrored object's draw); back faces and zero-area triangles are dropped.
* **Coverage**: pixel (px, py) is sampled at its centre (px + ½, py + ½).  A centre exactly on
  an edge belongs to the triangle only if the edge is a *top* edge (horizontal, interior below)
  or a *left* edge (interior to its right): the top-left rule of Vulkan and D3D, so a pixel on
  the shared edge of two triangles is drawn exactly once.
* **Interpolation**: depth is affine in screen space (Σ bᵢ zᵢ/wᵢ); varyings are perspective-
  correct, weights bᵢ/wᵢ renormalised.  (Measured on lavapipe: interpolating from the snapped
  positions instead makes a Phong highlight's numpy-vs-GPU difference 30× larger.)
* **Depth test** less-equal against a buffer cleared to 1, in submission order.  As nothing is
  blended, the final image is the fragment of least depth at each pixel, ties going to the
  fragment submitted last — so fragments are resolved first and only the visible ones are
  shaded (deferred shading gives exactly the forward result).

Triangles are processed in vectorised batches (a bounded number of bounding-box pixels each):
every (triangle, bounding-box row) pair solves the three integer edge inequalities for its
exact span of covered columns, the spans are expanded into fragments with ``np.repeat`` (no
padding to a common size, no per-pixel Python loop, no candidate wasted), and the fragments
are depth-resolved against the buffer.

MSAA and supersampling use the same machinery with the sample point moved off the centre
(``to_screen``'s ``offset``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SUBPIXEL_BITS = 8
ONE = 1 << SUBPIXEL_BITS  # fixed-point units per pixel
HALF = ONE // 2
GUARD_BAND = 4.0  # clip |x|, |y| ≤ GUARD_BAND·w: screen coordinates stay within ±2.5 viewports
BATCH_CANDIDATES = 1 << 19  # candidate pixels per vectorised batch (memory ≈ 100 bytes each)


@dataclass
class Primitives:
    """Triangles after the vertex stage: per-vertex clip position and varyings, index triples."""

    clip: np.ndarray  # (V, 4) float64
    varyings: np.ndarray  # (V, K) float64
    triangles: np.ndarray  # (T, 3) int64


def _clip_planes() -> list[np.ndarray]:
    g = GUARD_BAND
    return [
        np.array([0.0, 0.0, 1.0, 0.0]),  # near: z ≥ 0
        np.array([0.0, 0.0, -1.0, 1.0]),  # far: z ≤ w
        np.array([1.0, 0.0, 0.0, g]),  # guard band x ≥ −g·w
        np.array([-1.0, 0.0, 0.0, g]),  # x ≤ g·w
        np.array([0.0, 1.0, 0.0, g]),  # y ≥ −g·w
        np.array([0.0, -1.0, 0.0, g]),  # y ≤ g·w
    ]


FLOAT32_MAX = float(np.finfo(np.float32).max)


def drop_non_finite(prims: Primitives) -> Primitives:
    """Drop every triangle with a vertex whose clip position is NaN, ±Inf or beyond the float32
    range (where the GPU's float32 position is ±Inf; float64 keeps it finite).

    Vulkan leaves such primitives undefined; lavapipe's clipper (Mesa's draw module,
    ``do_clip_tri``) discards a triangle as soon as a plane distance of one of its vertices is
    Inf or NaN, and one whose vertices are all beyond a plane is rejected before that — either
    way it draws nothing.  The dropped vertices' positions are zeroed so that no later step
    computes with them (they would only make NaNs and numpy warnings)."""
    clip = prims.clip
    bad = ~np.all(np.isfinite(clip) & (np.abs(clip) <= FLOAT32_MAX), axis=1)
    if not np.any(bad):
        return prims
    keep = ~bad[prims.triangles].any(axis=1)
    return Primitives(np.where(bad[:, None], 0.0, clip), prims.varyings, prims.triangles[keep])


# A triangle whose clip coordinates exceed this × its smallest |w| scale is clipped exactly:
# interpolating a vertex near the eye between two 1e36 away cancels to an error of 1e20 in
# float64, which moves a huge ground plane's near-plane edge anywhere (docs/stability.md).
EXACT_CLIP_RANGE = 1e9


def clip_primitives(
    prims: Primitives, view_projection: np.ndarray | None = None, near_w: float = 0.0
) -> Primitives:
    """Drop triangles with non-finite vertices (:func:`drop_non_finite`), then clip every
    triangle against the near, far and guard-band planes (Sutherland-Hodgman, one plane at a
    time, vectorised over triangles); winding is preserved.

    With ``view_projection`` (the frame's VP; the varyings' first three columns are the world
    position, as ``stages`` packs them), a triangle that crosses a plane with clip coordinates
    beyond ``EXACT_CLIP_RANGE`` × ``near_w`` (the clip w at the near plane) is clipped in exact
    rational arithmetic from its world positions (:func:`clip_exactly`), as a float32 GPU that
    clips in its own range keeps such a triangle's visible part."""
    prims = drop_non_finite(prims)
    exact = None
    if view_projection is not None and len(prims.triangles):
        corners = prims.clip[prims.triangles]  # (T, 3, 4)
        huge = np.abs(corners).max(axis=(1, 2)) > EXACT_CLIP_RANGE * near_w
        dist = corners @ np.stack(_clip_planes(), axis=1)  # (T, 3, planes)
        crossing = ((dist >= 0).any(axis=1) & (dist < 0).any(axis=1)).any(axis=1)
        huge &= crossing  # one outside a plane entirely is dropped; one inside needs no clip
        if huge.any():
            exact = clip_exactly(prims, prims.triangles[huge], view_projection)
            prims = Primitives(prims.clip, prims.varyings, prims.triangles[~huge])
    for plane in _clip_planes():
        prims = _clip_plane(prims, plane)
    if exact is None or not len(exact.triangles):
        return prims
    base = len(prims.clip)
    return Primitives(
        np.concatenate([prims.clip, exact.clip]),
        np.concatenate([prims.varyings, exact.varyings]),
        np.concatenate([prims.triangles, exact.triangles + base]),
    )


def clip_exactly(
    prims: Primitives, triangles: np.ndarray, view_projection: np.ndarray
) -> Primitives:
    """Clip ``triangles`` of ``prims`` against the six planes in exact rationals (Python
    ``Fraction``s of the float64 inputs): each clip position is VP·worldPos computed exactly,
    each new vertex interpolates the varyings with an exact t, and only the final vertices are
    rounded to float64, so a vertex near the eye has the precision of its own size.  Slow
    (pure Python), for the few huge triangles that cross a plane."""
    from fractions import Fraction

    vp = [[Fraction(float(x)) for x in row] for row in view_projection]
    planes = [[Fraction(float(x)) for x in plane] for plane in _clip_planes()]
    clips: list[list[float]] = []
    varyings: list[list[float]] = []
    out: list[list[int]] = []
    for tri in triangles:
        polygon = []
        for v in tri:
            var = [Fraction(float(x)) for x in prims.varyings[v]]
            world = [*var[:3], Fraction(1)]
            polygon.append(([sum(r[k] * world[k] for k in range(4)) for r in vp], var))
        for plane in planes:
            kept = []
            for i, (c, var) in enumerate(polygon):
                c2, var2 = polygon[(i + 1) % len(polygon)]
                d1 = sum(p * x for p, x in zip(plane, c))
                d2 = sum(p * x for p, x in zip(plane, c2))
                if d1 >= 0:
                    kept.append((c, var))
                if (d1 >= 0) != (d2 >= 0):
                    t = d1 / (d1 - d2)
                    v = [a + t * (b - a) for a, b in zip(var, var2)]
                    world = [*v[:3], Fraction(1)]
                    kept.append(([sum(r[k] * world[k] for k in range(4)) for r in vp], v))
            polygon = kept
            if len(polygon) < 3:
                break
        if len(polygon) < 3:
            continue
        first = len(clips)
        for c, var in polygon:
            clips.append([float(x) for x in c])
            varyings.append([float(x) for x in var])
        out += [[first, first + k, first + k + 1] for k in range(1, len(polygon) - 1)]
    width = prims.varyings.shape[1]
    return Primitives(
        np.array(clips, dtype=np.float64).reshape(-1, 4),
        np.array(varyings, dtype=np.float64).reshape(-1, width),
        np.array(out, dtype=np.int64).reshape(-1, 3),
    )


def _clip_plane(prims: Primitives, plane: np.ndarray) -> Primitives:
    dist = prims.clip @ plane
    tris = prims.triangles
    d = dist[tris]
    inside = d >= 0.0
    n_in = inside.sum(axis=1)
    if np.all(n_in == 3):
        return prims
    clip, var = prims.clip, prims.varyings
    parts = [tris[n_in == 3]]
    new_clip: list[np.ndarray] = []
    new_var: list[np.ndarray] = []
    next_index = len(clip)

    def rotate(sel: np.ndarray, first: np.ndarray) -> np.ndarray:
        """Rotate the rows of ``tris[sel]`` so column ``first`` comes first (winding kept)."""
        cols = (first[:, None] + np.arange(3)[None, :]) % 3
        return np.take_along_axis(tris[sel], cols, axis=1)

    def intersect(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """New vertices where edges a→b (a inside, b outside) cross the plane; their indices."""
        nonlocal next_index
        t = (dist[a] / (dist[a] - dist[b]))[:, None]
        new_clip.append(clip[a] + t * (clip[b] - clip[a]))
        new_var.append(var[a] + t * (var[b] - var[a]))
        idx = np.arange(next_index, next_index + len(a))
        next_index += len(a)
        return idx

    one = n_in == 1  # A inside, B and C outside → (A, AB, AC)
    if np.any(one):
        r = rotate(one, np.argmax(inside[one], axis=1))
        a, b, c = r[:, 0], r[:, 1], r[:, 2]
        ab, ac = intersect(a, b), intersect(a, c)
        parts.append(np.stack([a, ab, ac], axis=1))
    two = n_in == 2  # A, B inside, C outside → (A, B, BC), (A, BC, CA)
    if np.any(two):
        r = rotate(two, (np.argmin(inside[two], axis=1) + 1) % 3)
        a, b, c = r[:, 0], r[:, 1], r[:, 2]
        bc, ca = intersect(b, c), intersect(a, c)
        parts.append(np.stack([a, b, bc], axis=1))
        parts.append(np.stack([a, bc, ca], axis=1))
    return Primitives(
        clip=np.concatenate([clip, *new_clip]),
        varyings=np.concatenate([var, *new_var]),
        triangles=np.concatenate(parts).astype(np.int64),
    )


@dataclass
class ScreenTriangles:
    """Front-facing triangles in the framebuffer, oriented so their fixed-point area is > 0."""

    triangles: np.ndarray  # (T, 3) vertex indices into the Primitives' arrays
    fixed: np.ndarray  # (V, 2) int64 snapped X, Y (1/ONE pixel units): decides coverage
    position: np.ndarray  # (V, 2) float64 unsnapped X, Y: drives interpolation
    depth: np.ndarray  # (V,) float64 z/w
    inv_w: np.ndarray  # (V,) float64 1/w


def to_screen(
    prims: Primitives,
    width: int,
    height: int,
    offset: tuple[float, float] = (0.0, 0.0),
    *,
    front_face: str = "ccw",
    cull_mode: str = "back",
) -> ScreenTriangles:
    """Viewport transform, sub-pixel snapping and face culling of clipped primitives.

    ``offset`` (in pixels) moves the sample point of every pixel from its centre to centre +
    offset (the geometry moves the other way): sub-pixel jitter for a supersampled reference.
    ``front_face``, ``cull_mode``: the draw state's (``frame.DrawState``; ``cw`` fronts for a
    mirrored object's draw, as the GPU renderer's pipeline for det(mWorld) < 0).
    """
    clip = prims.clip
    w = clip[:, 3]
    safe_w = np.where(w > 0.0, w, 1.0)  # every vertex a kept triangle uses has w > 0
    x = (clip[:, 0] / safe_w + 1.0) * (0.5 * width) - offset[0]
    y = (1.0 - clip[:, 1] / safe_w) * (0.5 * height) - offset[1]
    # Every vertex is finite (clip_primitives dropped the others), but one no kept triangle
    # uses (clipped away, e.g. w ≤ 0) may be far beyond the int64 range: clamp before the cast.
    # Kept ones lie within the guard band, far inside this limit.
    limit = float(2**40)
    fixed = np.stack([np.rint(x * ONE), np.rint(y * ONE)], axis=1)
    fixed = np.clip(fixed, -limit, limit).astype(np.int64)
    tris = prims.triangles
    p0, p1, p2 = fixed[tris[:, 0]], fixed[tris[:, 1]], fixed[tris[:, 2]]
    area = (p1[:, 0] - p0[:, 0]) * (p2[:, 1] - p0[:, 1]) - (p2[:, 0] - p0[:, 0]) * (
        p1[:, 1] - p0[:, 1]
    )
    # CCW in NDC (y up) is negative area in the y-down framebuffer.  Zero-area triangles are
    # neither front nor back: always dropped.
    front = area > 0 if front_face == "cw" else area < 0
    back = (area != 0) & ~front
    keep = {"back": front, "front": back, "none": front | back}[cull_mode]
    # Swapping two vertices makes the area positive, the orientation the edge functions use.
    kept = np.where((area < 0)[keep, None], tris[keep][:, [0, 2, 1]], tris[keep])
    return ScreenTriangles(kept, fixed, np.stack([x, y], 1), clip[:, 2] / safe_w, 1.0 / safe_w)


@dataclass
class FragmentBuffer:
    """The resolved visible fragment at every pixel (flattened row-major, row 0 at the top)."""

    width: int
    height: int
    depth: np.ndarray  # (H·W,) float64, 1.0 where nothing was drawn
    draw: np.ndarray  # (H·W,) int32 draw index, −1 = background
    triangle: np.ndarray  # (H·W,) int64 triangle index within that draw's ScreenTriangles
    bary: np.ndarray  # (H·W, 3) float64 screen-space barycentrics

    @classmethod
    def empty(cls, width: int, height: int) -> FragmentBuffer:
        n = width * height
        return cls(
            width,
            height,
            np.ones(n),
            np.full(n, -1, np.int32),
            np.zeros(n, np.int64),
            np.zeros((n, 3)),
        )


def rasterize(screen: ScreenTriangles, buffer: FragmentBuffer, draw_index: int) -> int:
    """Rasterise ``screen``'s triangles into ``buffer`` with the depth test (less-equal).

    Returns the number of fragments that covered a pixel (before the depth test).
    """
    tris = screen.triangles
    if len(tris) == 0:
        return 0
    width, height = buffer.width, buffer.height
    X = screen.fixed[:, 0][tris]  # (T, 3)
    Y = screen.fixed[:, 1][tris]
    # Pixels whose centre px·ONE + HALF lies within [min, max] of the triangle.
    x0 = np.clip(-((HALF - X.min(axis=1)) // ONE), 0, width)
    x1 = np.clip((X.max(axis=1) - HALF) // ONE, -1, width - 1)
    y0 = np.clip(-((HALF - Y.min(axis=1)) // ONE), 0, height)
    y1 = np.clip((Y.max(axis=1) - HALF) // ONE, -1, height - 1)
    bw = np.maximum(x1 - x0 + 1, 0)
    bh = np.maximum(y1 - y0 + 1, 0)
    counts = bw * bh
    live = np.flatnonzero(counts)
    if len(live) == 0:
        return 0
    edges = _edge_equations(X, Y)
    cum = np.cumsum(counts[live])
    covered = 0
    start = 0
    while start < len(live):
        base = cum[start - 1] if start else 0
        stop = max(int(np.searchsorted(cum, base + BATCH_CANDIDATES, side="right")), start + 1)
        ids = live[start:stop]
        covered += _rasterize_batch(screen, buffer, draw_index, ids, counts[ids],
                                    x0, y0, bw, edges)  # fmt: skip
        start = stop
    return covered


def _edge_equations(X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """(T, 3 edges, 3) int64 coefficients (a, b, c): edge i, the one opposite vertex i, is
    E = a·X + b·Y + c in fixed-point coordinates, > 0 inside a positive-area triangle.

    The edge of a→b is (b − a) × (p − a) = −dy·X + dx·Y + (dy·ax − dx·ay).
    """
    out = np.empty((len(X), 3, 3), np.int64)
    for i, (j, k) in enumerate(((1, 2), (2, 0), (0, 1))):
        dx, dy = X[:, k] - X[:, j], Y[:, k] - Y[:, j]
        out[:, i, 0] = -dy
        out[:, i, 1] = dx
        out[:, i, 2] = dy * X[:, j] - dx * Y[:, j]
    return out


def _pixel_equations(edges: np.ndarray, top_left: np.ndarray) -> np.ndarray:
    """Edge equations in whole pixels: E(px, py) at the centre (px·ONE + HALF, py·ONE + HALF),
    with the top-left bias folded into the constant: +1 on top and left edges, so that an exact
    0 there passes the integer test E > 0 (E > 0 or E = 0 on a top/left edge ⇔ E + 1 > 0)."""
    a, b, c = edges[..., 0], edges[..., 1], edges[..., 2]
    out = np.empty_like(edges)
    out[..., 0] = a * ONE
    out[..., 1] = b * ONE
    out[..., 2] = c + (a + b) * HALF + np.where(top_left, 1, 0)
    return out


def _rasterize_batch(screen, buffer, draw_index, ids, counts, x0, y0, bw, edges):
    # An edge a→b is top (dy = 0, going right) or left (going up): a = −dy > 0, or a = 0, b > 0.
    e = edges[ids]
    top_left = (e[..., 0] > 0) | ((e[..., 0] == 0) & (e[..., 1] > 0))
    eq = _pixel_equations(e, top_left)
    # One span per (triangle, bounding-box row): the covered columns solved exactly from the
    # three integer edge inequalities A·px + (B·py + C) > 0, so no candidate is wasted.
    rows = counts // bw[ids]
    row_tri = np.repeat(np.arange(len(ids)), rows)
    py = y0[ids][row_tri] + np.arange(len(row_tri)) - np.repeat(np.cumsum(rows) - rows, rows)
    lo = x0[ids][row_tri]
    hi = lo + bw[ids][row_tri] - 1
    for i in range(3):
        q = eq[row_tri, i]
        A, K = q[:, 0], q[:, 1] * py + q[:, 2]
        pos, neg = A > 0, A < 0
        safe = np.where(A == 0, 1, np.abs(A))
        lo = np.where(pos, np.maximum(lo, (-K) // safe + 1), lo)
        hi = np.where(neg, np.minimum(hi, -((-K) // safe) - 1), hi)
        hi = np.where((A == 0) & (K <= 0), lo - 1, hi)  # parallel to the row, row outside
    span = np.maximum(hi - lo + 1, 0)
    total = int(span.sum())
    if total == 0:
        return 0
    frag_row = np.repeat(np.arange(len(span)), span)
    px = lo[frag_row] + np.arange(total) - np.repeat(np.cumsum(span) - span, span)
    py = py[frag_row]
    local_tri = row_tri[frag_row]
    tri = ids[local_tri]
    vid = screen.triangles[tri]
    b0, b1, b2 = barycentrics(screen.position, vid, px + 0.5, py + 0.5)
    vid = screen.triangles[tri]
    z = screen.depth
    depth = b0 * z[vid[:, 0]] + b1 * z[vid[:, 1]] + b2 * z[vid[:, 2]]
    pixel = py * buffer.width + px
    sel = _nearest_per_pixel(pixel, depth, tri, buffer.width * buffer.height)
    pixel, depth, tri = pixel[sel], depth[sel], tri[sel]
    passed = depth <= buffer.depth[pixel]
    sel, pixel = sel[passed], pixel[passed]
    buffer.depth[pixel] = depth[passed]
    buffer.draw[pixel] = draw_index
    buffer.triangle[pixel] = tri[passed]
    buffer.bary[pixel] = np.stack([b0[sel], b1[sel], b2[sel]], axis=1)
    return total


def barycentrics(position, vid, x, y) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Screen-space barycentrics of the points (x, y) in triangles ``vid`` (F, 3).

    From the *unsnapped* vertex positions, in float64: lavapipe decides coverage on the
    snapped grid but sets up its interpolation planes from the float positions (measured:
    interpolating from the snapped ones instead makes the numpy-vs-GPU difference of a Phong
    highlight 30× larger).
    """
    p0, p1, p2 = position[vid[:, 0]], position[vid[:, 1]], position[vid[:, 2]]

    def edge(a, b):
        return (b[:, 0] - a[:, 0]) * (y - a[:, 1]) - (b[:, 1] - a[:, 1]) * (x - a[:, 0])

    area = (p1[:, 0] - p0[:, 0]) * (p2[:, 1] - p0[:, 1]) - (p2[:, 0] - p0[:, 0]) * (
        p1[:, 1] - p0[:, 1]
    )
    # A sliver can have positive snapped area and zero float area (or the reverse sign):
    # fall back to the centroid rather than divide by zero.
    ok = area != 0.0
    inv = 1.0 / np.where(ok, area, 1.0)
    b0 = np.where(ok, edge(p1, p2) * inv, 1.0 / 3.0)
    b1 = np.where(ok, edge(p2, p0) * inv, 1.0 / 3.0)
    return b0, b1, 1.0 - b0 - b1


def _nearest_per_pixel(pixel, depth, tri, n_pixels) -> np.ndarray:
    """Indices of the winning fragment per pixel: least depth, ties to the last triangle
    (rasterisation order).  Sorting only where a pixel has several fragments."""
    hits = np.bincount(pixel, minlength=n_pixels)
    multi = hits[pixel] > 1
    if not np.any(multi):
        return np.arange(len(pixel))
    single = np.flatnonzero(~multi)
    many = np.flatnonzero(multi)
    order = many[np.lexsort((-tri[many], depth[many], pixel[many]))]
    p = pixel[order]
    first = np.ones(len(order), bool)
    first[1:] = p[1:] != p[:-1]
    return np.concatenate([single, order[first]])


def interpolate(
    prims: Primitives, screen: ScreenTriangles, triangle: np.ndarray, bary: np.ndarray
) -> np.ndarray:
    """Perspective-correct varyings (F, K) of fragments given their triangle and barycentrics."""
    vid = screen.triangles[triangle]  # (F, 3)
    q = bary * screen.inv_w[vid]
    q /= q.sum(axis=1, keepdims=True)
    var = prims.varyings
    return q[:, 0:1] * var[vid[:, 0]] + q[:, 1:2] * var[vid[:, 1]] + q[:, 2:3] * var[vid[:, 2]]
