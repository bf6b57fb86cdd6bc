"""Cross-checks between backends (docs/design.md §7): how far apart two renders of one scene are.

Every backend renders the scene three times: rgba8unorm (what a user sees), rgba32float (the
shader's values before clamping) and rgba32float again with another background colour.  A pixel
is *covered* by a backend where the two float renders agree — a pixel that shows the background
changes with it, a shaded one does not — so coverage needs no cooperation from the backend and
works through ``a4wgpu.api.render`` for any backend name.  The scene is never mutated: the
second background goes into a copy made with ``dataclasses.replace``.

Metrics are taken on the pixels covered in both renders, over the RGB channels (alpha is 1
everywhere): max abs difference, RMSE and the share of pixels with some channel off by more
than 1/255 on rgba8 (values in [0, 1]), and the max abs difference of the float32 renders.
Beside them, NVIDIA's FLIP (``flip-evaluator``, the perceptual metric of wgpu's and other
renderers' image tests): the mean of its per-pixel error over the whole rgba8 image, in [0, 1],
with the PNG bytes taken as sRGB as an image viewer shows them.

A pair *fails* (:meth:`PairMetrics.failures`) when its max abs difference is over the
tolerance, and also when it compared too little to say anything: no pixel at all, or fewer than
``MIN_COMPARED_SHARE`` of the pixels either backend covers — a backend that draws nothing, or
draws somewhere else, is not "ok".  A pair with the ``oracle`` backend is judged per shading
term instead of by the one tolerance: interior and silhouette band each within the bound the
oracle states for that term (``a4wgpu.diagnostics.oracle_terms``).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..scene.model import Scene
from .oracle_terms import TermMetrics, term_metrics

ONE_LEVEL = 1.0 / 255.0
#: The least share of the pixels covered by either backend that both must cover for a pair to
#: count as compared.  Backends that rasterise the same meshes cover the same pixels (measured:
#: 0 px differ between wgsl, glsl and numpy on every bundled scene); the oracle's exact
#: silhouettes differ from tessellated ones by well under 1 % of the covered pixels (measured
#: ≤ 0.07 % on the bundled scenes at 64×48 and 400×300, ≤ 0.25 % on the stress cases at 64×48).
MIN_COMPARED_SHARE = 0.98

RenderFn = Callable[..., np.ndarray]


@dataclass(frozen=True)
class Renders:
    """One backend's renders of one scene."""

    backend: str
    rgba8: np.ndarray  # (H, W, 4) uint8
    rgba32: np.ndarray  # (H, W, 4) float32
    covered: np.ndarray  # (H, W) bool: the backend drew something there
    seconds: float
    # The oracle only: which drawable each pixel shows (−1: none) and each drawable's term.
    drawable: np.ndarray | None = None
    terms: tuple[str, ...] = ()


@dataclass(frozen=True)
class PairMetrics:
    """How far backend ``b`` is from backend ``a`` on the pixels both cover."""

    a: str
    b: str
    max_abs: float  # rgba8, in [0, 1] units (1/255 = one level)
    rmse: float  # rgba8, in [0, 1] units
    share_off: float  # fraction of compared pixels with a channel off by more than 1/255
    float_max: float  # max abs difference of the rgba32float renders
    compared: int  # pixels covered in both
    coverage_mismatch: int  # pixels covered by exactly one of the two
    flip: float = 0.0  # mean FLIP error of the rgba8 images (0 = identical)
    covered_any: int = 0  # pixels covered by either
    terms: tuple[TermMetrics, ...] = ()  # against the oracle: per shading term

    def exceeds(self, tolerance: float) -> bool:
        """True when the rgba8 max abs difference is above ``tolerance`` (in [0, 1] units)."""
        return not self.max_abs <= tolerance + 1e-12  # NaN exceeds too

    @property
    def compared_share(self) -> float:
        """Compared pixels over the pixels either backend covers (0 when neither covers any)."""
        return self.compared / self.covered_any if self.covered_any else 0.0

    def failures(self, tolerance: float) -> list[str]:
        """Why this pair fails, one short reason each (empty: it passes): too few pixels
        compared, the max abs over ``tolerance`` — or, against the oracle, a term over its
        stated bound."""
        out = []
        if self.compared == 0:
            out.append(f"compared no pixels ({self.coverage_mismatch} covered by one only)")
        elif self.compared_share < MIN_COMPARED_SHARE:
            out.append(
                f"compared {self.compared} of the {self.covered_any} pixels either covers "
                f"({self.compared_share:.1%}, under the {MIN_COMPARED_SHARE:.0%} required)"
            )
        if self.terms:
            for t in self.terms:
                if t.exceeds():
                    inner, share = t.bounds
                    out.append(
                        f"{t.term}: {t.interior_max * 255:.0f}/255 interior (bound "
                        f"{inner * 255:.0f}), {t.silhouette_share:.1%} of the silhouette band "
                        f"over {inner * 255:.0f}/255 (allowed {share:.0%})"
                    )
        elif self.exceeds(tolerance):
            out.append(f"max abs {self.max_abs * 255:.0f}/255 over {tolerance * 255:g}/255")
        return out

    @property
    def pair(self) -> str:
        return f"{self.a} vs {self.b}"


def other_background(background: Sequence[float]) -> tuple[float, float, float]:
    """A background that differs from ``background`` by 0.5 in every channel."""
    return tuple((float(c) + 0.5) % 1.0 for c in background[:3])  # type: ignore[return-value]


def render_backend(
    scene: Scene, size: tuple[int, int], backend: str, render_fn: RenderFn | None = None
) -> Renders:
    """The three renders of ``scene`` through ``backend`` (see the module docstring)."""
    import time

    if render_fn is None:
        from ..api import render as render_fn
    start = time.perf_counter()
    rgba8 = render_fn(scene, size, backend=backend, target_format="rgba8unorm")
    rgba32 = render_fn(scene, size, backend=backend, target_format="rgba32float")
    shifted = dataclasses.replace(scene, background=other_background(scene.background))
    alt = render_fn(shifted, size, backend=backend, target_format="rgba32float")
    covered = coverage(rgba32, alt)
    drawable, terms = None, ()
    if backend == "oracle":  # the object map that splits its differences by term and region
        from ..backends.oracle import trace
        from .oracle_terms import term_of

        drawable = trace(scene, *size).drawable
        terms = tuple(term_of(scene, i) for i in range(len(scene.drawables())))
    seconds = time.perf_counter() - start
    return Renders(backend, rgba8, rgba32, covered, seconds, drawable, terms)


# Below this magnitude lavapipe does not reproduce its own bits: two renders of one scene in one
# process gave 9.30639935e-32 and 9.30639994e-32 at a pixel (and 1.2e-38 against 0 elsewhere)
# once earlier work had run in the process. Two values both below it count as equal; nothing
# this small survives into any output format (rgba8, rgba16float).
NOISE_FLOOR = 1e-30


def _both_below_floor(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return (np.abs(a) < NOISE_FLOOR) & (np.abs(b) < NOISE_FLOOR)


def coverage(image: np.ndarray, other_background_image: np.ndarray) -> np.ndarray:
    """(H, W) bool: pixels whose value does not change with the background colour."""
    a = image[..., :3]
    b = other_background_image[..., :3]
    same = (a == b) | (np.isnan(a) & np.isnan(b)) | _both_below_floor(a, b)
    return same.all(axis=-1)


def off_silhouette(covered: np.ndarray) -> np.ndarray:
    """(H, W) bool: the ``covered`` pixels more than two pixels (4-neighbour steps) from the edge
    of the coverage, where a rasteriser's sub-pixel decisions cannot reach."""

    def grow(mask: np.ndarray) -> np.ndarray:
        out = mask.copy()
        out[1:] |= mask[:-1]
        out[:-1] |= mask[1:]
        out[:, 1:] |= mask[:, :-1]
        out[:, :-1] |= mask[:, 1:]
        return out

    return covered & ~grow(grow(covered) & grow(~covered))


def compare_pair(a: Renders, b: Renders) -> PairMetrics:
    """Metrics of ``b`` against ``a`` on the pixels both cover."""
    both = a.covered & b.covered
    n = int(both.sum())
    mismatch = int((a.covered ^ b.covered).sum())
    union = int((a.covered | b.covered).sum())
    flip = flip_mean(a.rgba8, b.rgba8)
    if n == 0:
        return PairMetrics(a.backend, b.backend, 0.0, 0.0, 0.0, 0.0, 0, mismatch, flip, union)
    oracle, other = (a, b) if a.drawable is not None else (b, a)
    terms: tuple[TermMetrics, ...] = ()
    if oracle.drawable is not None:
        terms = tuple(term_metrics(oracle.terms, oracle.drawable, oracle.rgba8, other.rgba8,
                                   both))  # fmt: skip
    d8 = np.abs(a.rgba8[..., :3].astype(np.int32) - b.rgba8[..., :3].astype(np.int32))[both]
    d8 = d8.astype(np.float64) / 255.0
    df = float_difference(a.rgba32[..., :3][both], b.rgba32[..., :3][both])
    return PairMetrics(
        a=a.backend,
        b=b.backend,
        max_abs=float(d8.max()),
        rmse=float(np.sqrt(np.mean(d8**2))),
        share_off=float(np.mean((d8 > ONE_LEVEL + 1e-9).any(axis=-1))),
        float_max=float(df.max()),
        compared=n,
        coverage_mismatch=mismatch,
        flip=flip,
        covered_any=union,
        terms=terms,
    )


def flip_error(reference: np.ndarray, test: np.ndarray) -> tuple[np.ndarray, float]:
    """(H, W) NVIDIA FLIP error in [0, 1] and its mean, of two (H, W, ≥3) images of display
    values in [0, 1] (LDR FLIP, default viewing conditions of 67 pixels per degree). The one
    place the package calls FLIP (pip ``flip-evaluator``): compare, report and grade use it."""
    import flip_evaluator

    ref = np.ascontiguousarray(np.clip(reference[..., :3], 0.0, 1.0), dtype=np.float32)
    tst = np.ascontiguousarray(np.clip(test[..., :3], 0.0, 1.0), dtype=np.float32)
    if np.array_equal(ref, tst):  # FLIP of identical images is 0
        return np.zeros(ref.shape[:2], np.float32), 0.0
    error, mean, _ = flip_evaluator.evaluate(ref, tst, "LDR", applyMagma=False)
    return np.asarray(error)[..., 0], float(mean)


def flip_map(reference: np.ndarray, test: np.ndarray) -> tuple[np.ndarray, float]:
    """:func:`flip_error` of two (H, W, ≥3) uint8 images."""
    return flip_error(reference[..., :3] / 255.0, test[..., :3] / 255.0)


def flip_mean(reference: np.ndarray, test: np.ndarray) -> float:
    """The mean FLIP error of two uint8 images (see :func:`flip_map`)."""
    return flip_map(reference, test)[1]


def flip_image(a: Renders, b: Renders) -> np.ndarray:
    """(H, W, 4) uint8: the FLIP error map of ``b`` against ``a`` in FLIP's magma colour map
    (black = no visible difference, pale yellow = FLIP error 1)."""
    import flip_evaluator

    ref = a.rgba8[..., :3].astype(np.float32) / 255.0
    tst = b.rgba8[..., :3].astype(np.float32) / 255.0
    coloured, _, _ = flip_evaluator.evaluate(ref, tst, "LDR", applyMagma=True)
    out = np.empty((*ref.shape[:2], 4), np.uint8)
    out[..., :3] = np.round(np.clip(np.asarray(coloured), 0.0, 1.0) * 255.0).astype(np.uint8)
    out[..., 3] = 255
    return out


def float_difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a − b| in float64; NaN or ±Inf on one side only counts as an infinite difference, and
    two values both under ``NOISE_FLOOR`` as none."""
    a64, b64 = a.astype(np.float64), b.astype(np.float64)
    with np.errstate(invalid="ignore"):
        d = np.abs(a64 - b64)
    same_special = (np.isnan(a64) & np.isnan(b64)) | (np.isinf(a64) & (a64 == b64))
    d[same_special | _both_below_floor(a64, b64)] = 0.0
    d[np.isnan(d)] = np.inf
    return d


def compare_renders(renders: Sequence[Renders]) -> list[PairMetrics]:
    """Every pair (in the order given: first vs second, first vs third, ...)."""
    return [compare_pair(a, b) for a, b in itertools.combinations(renders, 2)]


DIFF_AMPLIFY = 32.0  # one level off shows as 32/255


def amplified_difference(a: np.ndarray, b: np.ndarray, amplify: float = DIFF_AMPLIFY) -> np.ndarray:
    """(H, W, 4) uint8, opaque: |a − b| per RGB channel of two rgba8 images, times
    ``amplify``."""
    d = np.abs(a[..., :3].astype(np.float64) - b[..., :3].astype(np.float64))
    out = np.full(a.shape, 255, dtype=np.uint8)
    out[..., :3] = np.clip(np.round(d * amplify), 0, 255).astype(np.uint8)
    return out


def diff_image(a: Renders, b: Renders, amplify: float = DIFF_AMPLIFY) -> np.ndarray:
    """:func:`amplified_difference` of two renders' rgba8 images; pixels covered by only one
    backend are magenta, pixels covered by neither are black."""
    out = amplified_difference(a.rgba8, b.rgba8, amplify)
    one_side = a.covered ^ b.covered
    out[one_side, :3] = (255, 0, 255)
    out[~(a.covered | b.covered), :3] = 0
    return out


def table_widths(scenes: Sequence[str], pairs: Sequence[str]) -> tuple[int, int]:
    """(scene, pair) column widths that fit every name (at least 28 and 16), known before any
    row is computed so that rows can be printed as they finish."""
    return max([28, *map(len, scenes)]), max([16, *map(len, pairs)])


def table_header(widths: tuple[int, int]) -> str:
    """The header of compare's table, and its rule."""
    header = (
        f"{'scene':<{widths[0]}} {'pair':<{widths[1]}} {'max abs':>9} {'RMSE':>9} {'>1/255':>8} "
        f"{'float32 max':>12} {'FLIP':>8} {'pixels':>8}  result"
    )
    return f"{header}\n{'-' * len(header)}"


def table_row(scene: str, m: PairMetrics, tolerance: float, widths: tuple[int, int]) -> str:
    """One (scene, pair) row of compare's table, printed as soon as the pair is measured."""
    failures = m.failures(tolerance)
    verdict = "FAIL: " + "; ".join(failures) if failures else "ok"
    if m.coverage_mismatch and m.compared:
        verdict += f" ({m.coverage_mismatch} px covered by one only)"
    return (
        f"{scene:<{widths[0]}} {m.pair:<{widths[1]}} {m.max_abs * 255:>5.0f}/255 {m.rmse:>9.2e} "
        f"{m.share_off * 100:>7.3f}% {m.float_max:>12.3e} {m.flip:>8.5f} {m.compared:>8}  "
        f"{verdict}"
    )
