"""The report's sweep: copies of a scene with one quality knob moved, each rendered, timed and
measured against the float64 reference (what is swept and how: ``report.py``).
"""

from __future__ import annotations

import dataclasses
import gc
import statistics
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import A4Error
from ..resources.registry import MESHES, TEXTURES, short_type_name
from ..scene.model import Scene

DIVISION_MESHES = ("MeshGenSphere", "MeshGenPlane")
FORMATS = ("rgba8unorm", "rgba16float", "rgba32float")
BACKENDS = ("wgsl", "glsl", "numpy")
ONE_LEVEL = 1.0 / 255.0
QUICK_FRAMES = 15

CSV_COLUMNS = (
    "scene", "knob", "value", "backend", "divisions", "width", "height", "texture_scale",
    "target_format", "samples", "lod", "max_abs", "rmse", "share_over_1_255", "first_frame_s",
    "steady_median_s", "steady_min_s", "steady_frames", "pareto", "note", "flip",
)  # fmt: skip


@dataclass(frozen=True)
class Settings:
    """One point of the sweep (None = as the scene declares it)."""

    backend: str = "wgsl"
    divisions: int | None = None
    size: tuple[int, int] = (800, 600)
    texture_scale: float = 1.0
    target_format: str = "rgba8unorm"
    samples: int = 1
    lod: str = "declared"


@dataclass(frozen=True)
class SweepConfig:
    """The shape of a sweep: the full report, or ``--quick``'s tiny one."""

    size: tuple[int, int]
    divisions: tuple[int | str, ...]  # ints, or "×k" factors of the declared value
    sizes: tuple[float, ...]  # factors of ``size``
    texture_scales: tuple[float, ...]
    reference_grid: int  # jittered samples per pixel: grid × grid
    reference_divisions: int  # × the declared divLatitude
    reference_textures: float  # × the declared texture size
    steady_frames: int
    numpy_frames: int

    @classmethod
    def full(cls) -> SweepConfig:
        return cls((800, 600), (8, 16, 32, "×0.5", "×1", "×2", "×4"), (0.25, 0.5, 1.0, 2.0),
                   (0.25, 0.5, 1.0, 2.0), 4, 4, 2.0, 7, 2)  # fmt: skip

    @classmethod
    def quick(cls) -> SweepConfig:
        # 15 steady frames: at 160x120 a frame is a millisecond or two, and with fewer the
        # medians are noise that reorders the points (and the Pareto front).
        return cls((160, 120), (8, "×1"), (0.5, 1.0), (0.5, 1.0), 2, 2, 1.0, QUICK_FRAMES, 1)


@dataclass
class PointResult:
    """A measured point: the settings, which knob it varies, errors and times."""

    scene: str
    knob: str
    value: str
    settings: Settings
    max_abs: float = float("nan")
    rmse: float = float("nan")
    share_off: float = float("nan")
    flip: float = float("nan")  # mean FLIP error of the shown image against the reference
    first_s: float = float("nan")
    steady_s: float = float("nan")  # median
    steady_min_s: float = float("nan")  # the least noisy estimate on a shared machine
    frames: int = 0
    pareto: bool = False
    note: str = ""

    @property
    def ok(self) -> bool:
        return not self.note.startswith("skipped")

    def row(self) -> dict[str, object]:
        s = self.settings
        return {
            "scene": self.scene, "knob": self.knob, "value": self.value, "backend": s.backend,
            "divisions": "" if s.divisions is None else s.divisions, "width": s.size[0],
            "height": s.size[1], "texture_scale": s.texture_scale,
            "target_format": s.target_format, "samples": s.samples, "lod": s.lod,
            "max_abs": _num(self.max_abs), "rmse": _num(self.rmse),
            "share_over_1_255": _num(self.share_off), "first_frame_s": _num(self.first_s),
            "steady_median_s": _num(self.steady_s), "steady_min_s": _num(self.steady_min_s),
            "steady_frames": self.frames,
            "pareto": int(self.pareto), "note": self.note, "flip": _num(self.flip),
        }  # fmt: skip


def _num(x: float) -> str:
    return "" if not np.isfinite(x) else f"{x:.6g}"


# ------------------------------------------------------------------------------------------
# Scene copies with knobs applied


def declared_divisions(scene: Scene) -> int | None:
    """divLatitude of the first drawn sphere/plane mesh (None: the scene has none)."""
    for name in _division_meshes(scene):
        decl = scene.meshes[name]
        assert decl.generator is not None
        params = MESHES.lookup(decl.generator.type).defaults() | decl.generator.kwargs()
        return int(params["divLatitude"])
    return None


def _division_meshes(scene: Scene) -> list[str]:
    used = {obj.mesh for obj in scene.drawables()}
    return [
        name
        for name, decl in scene.meshes.items()
        if name in used
        and decl.generator is not None
        and short_type_name(decl.generator.type) in DIVISION_MESHES
    ]


def _sized_textures(scene: Scene) -> list[str]:
    """Generated 2D textures with a ``size`` parameter that a drawn material reads."""
    used = set()
    for obj in scene.drawables():
        for inp in scene.material_of(obj).inputs().values():
            if inp.texture is not None:
                used.add(inp.texture)
    out = []
    for name in sorted(used):
        decl = scene.textures.get(name)
        if decl is None or decl.generator is None:
            continue
        gen = TEXTURES.get(decl.generator.type)
        if gen is not None and gen.param("size") is not None:
            out.append(name)
    return out


def with_knobs(scene: Scene, divisions: int | None, texture_scale: float) -> Scene:
    """A copy of ``scene`` with its spheres/planes at ``divisions`` (divLatitude; divLongitude
    keeps the declared ratio) and its generated textures at ``texture_scale`` × their size.
    The parsed scene and its declarations are left untouched (new objects throughout)."""
    meshes = dict(scene.meshes)
    if divisions is not None:
        for name in _division_meshes(scene):
            decl = scene.meshes[name]
            gen = decl.generator
            assert gen is not None
            params = MESHES.lookup(gen.type).defaults() | gen.kwargs()
            ratio = params["divLongitude"] / params["divLatitude"]
            params["divLatitude"] = max(2, int(divisions))
            params["divLongitude"] = max(3, round(divisions * ratio))
            new_gen = dataclasses.replace(gen, params=tuple(sorted(params.items())))
            meshes[name] = dataclasses.replace(decl, generator=new_gen)
    textures = dict(scene.textures)
    if texture_scale != 1.0:
        for name in _sized_textures(scene):
            decl = scene.textures[name]
            gen = decl.generator
            assert gen is not None
            params = TEXTURES.lookup(gen.type).defaults() | gen.kwargs()
            params["size"] = max(2, round(params["size"] * texture_scale))
            new_gen = dataclasses.replace(gen, params=tuple(sorted(params.items())))
            textures[name] = dataclasses.replace(decl, generator=new_gen)
    return dataclasses.replace(scene, meshes=meshes, textures=textures)


# ------------------------------------------------------------------------------------------
# The sweep


def sweep_points(scene: Scene, config: SweepConfig) -> list[tuple[str, str, Settings]]:
    """(knob, value label, settings) of every point, the baseline first, duplicates removed."""
    base = Settings(size=config.size)
    points: list[tuple[str, str, Settings]] = [("baseline", "as declared", base)]
    declared = declared_divisions(scene)
    if declared is not None:
        for d in config.divisions:
            n = round(declared * float(d[1:])) if isinstance(d, str) else d
            points.append(("divisions", str(n), dataclasses.replace(base, divisions=n)))
    w, h = config.size
    for f in config.sizes:
        size = (max(1, round(w * f)), max(1, round(h * f)))
        points.append(("size", f"{size[0]}x{size[1]}", dataclasses.replace(base, size=size)))
    if _sized_textures(scene):
        for f in config.texture_scales:
            points.append(("texture", f"×{f:g}", dataclasses.replace(base, texture_scale=f)))
    for fmt in FORMATS:
        points.append(("format", fmt, dataclasses.replace(base, target_format=fmt)))
    for n in (1, 4):
        points.append(("msaa", f"{n}x", dataclasses.replace(base, samples=n)))
    for b in BACKENDS:
        points.append(("backend", b, dataclasses.replace(base, backend=b)))
    points.append(("lod", "auto", dataclasses.replace(base, lod="auto")))
    # The baseline reappears in every sweep: measure it once, keep it under "baseline".
    seen: set[Settings] = set()
    out = []
    for knob, value, settings in points:
        if settings.divisions == declared and declared is not None:
            settings = dataclasses.replace(settings, divisions=None)
        if settings in seen:
            continue
        seen.add(settings)
        out.append((knob, value, settings))
    return out


def reference_image(scene: Scene, config: SweepConfig) -> np.ndarray:
    """The high-accuracy reference (see the module docstring): (H, W, 3) float64 in [0, 1]."""
    from ..backends.numpy import render_supersampled

    declared = declared_divisions(scene)
    fine = None if declared is None else declared * config.reference_divisions
    ref_scene = with_knobs(scene, fine, config.reference_textures)
    w, h = config.size
    image = render_supersampled(ref_scene, w, h, config.reference_grid, clamp=True)
    return image[..., :3]


def display_values(image: np.ndarray) -> np.ndarray:
    """What a display shows of a render: [0, 1] float64 RGB (rgba8 /255, floats clamped)."""
    rgb = image[..., :3]
    if rgb.dtype == np.uint8:
        return rgb.astype(np.float64) / 255.0
    return np.clip(np.nan_to_num(rgb.astype(np.float64), nan=0.0), 0.0, 1.0)


def resample(image: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """(H, W, C) → size (w, h): a box average when larger by a whole factor, else bilinear
    with pixel centres aligned and edges clamped."""
    h, w = image.shape[:2]
    tw, th = size
    if (w, h) == (tw, th):
        return image
    if w % tw == 0 and h % th == 0 and w // tw == h // th:
        k = w // tw
        return image.reshape(th, k, tw, k, -1).mean(axis=(1, 3))

    def axis(n_src: int, n_dst: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        x = np.clip((np.arange(n_dst) + 0.5) * n_src / n_dst - 0.5, 0.0, n_src - 1.0)
        i0 = np.floor(x).astype(int)
        i1 = np.minimum(i0 + 1, n_src - 1)
        return i0, i1, x - i0

    r0, r1, fy = axis(h, th)
    c0, c1, fx = axis(w, tw)
    rows = image[r0] * (1 - fy)[:, None, None] + image[r1] * fy[:, None, None]
    return rows[:, c0] * (1 - fx)[None, :, None] + rows[:, c1] * fx[None, :, None]


def errors(image: np.ndarray, reference: np.ndarray) -> tuple[float, float, float, float]:
    """(max abs, RMSE, share of pixels with a channel off by more than 1/255, mean FLIP)."""
    shown = resample(display_values(image), (reference.shape[1], reference.shape[0]))
    diff = np.abs(shown - reference)
    worst = diff.max(axis=-1)
    return (float(diff.max()), float(np.sqrt(np.mean(diff**2))),
            float(np.mean(worst > ONE_LEVEL)), flip_of(shown, reference))  # fmt: skip


def flip_of(shown: np.ndarray, reference: np.ndarray) -> float:
    """Mean LDR FLIP of two (H, W, ≥3) images of display values in [0, 1]."""
    from .compare import flip_error

    return flip_error(reference, shown)[1]


def _time_gpu(scene: Scene, s: Settings, frames: int) -> tuple[np.ndarray, float, list[float]]:
    from ..backends.gpu import GpuRenderer, renderer

    shared = renderer()
    start = time.perf_counter()
    fresh = GpuRenderer(device=shared.device)  # new pipelines, meshes, textures
    frame = fresh.prepare(
        scene, *s.size, backend=s.backend, target_format=s.target_format, sample_count=s.samples,
        lod=s.lod,
    )  # fmt: skip
    image = frame.render()
    first = time.perf_counter() - start
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        image = frame.render()
        times.append(time.perf_counter() - t0)
    return image, first, times


def _time_numpy(scene: Scene, s: Settings, frames: int) -> tuple[np.ndarray, float, list[float]]:
    from ..backends.numpy import render_numpy
    from ..resources.loader import ResourceCache

    cache = ResourceCache()
    start = time.perf_counter()
    image = render_numpy(scene, *s.size, target_format=s.target_format, resources=cache)
    first = time.perf_counter() - start
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        image = render_numpy(scene, *s.size, target_format=s.target_format, resources=cache)
        times.append(time.perf_counter() - t0)
    return image, first, times


def measure(
    scene: Scene, knob: str, value: str, s: Settings, reference: np.ndarray, config: SweepConfig
) -> PointResult:
    """Render one point, time it and measure its error against ``reference``."""
    result = PointResult(scene.name, knob, value, s)
    # Collect the previous points' renderers now, not in the middle of this point's timing.
    gc.collect()
    variant_scene = with_knobs(scene, s.divisions, s.texture_scale)
    try:
        if s.backend == "numpy":
            image, first, steady = _time_numpy(variant_scene, s, config.numpy_frames)
            result.frames = config.numpy_frames
        else:
            image, first, steady = _time_gpu(variant_scene, s, config.steady_frames)
            result.frames = config.steady_frames
    except A4Error as exc:
        result.note = f"skipped: {exc}"
        return result
    result.first_s = first
    result.steady_s, result.steady_min_s = statistics.median(steady), min(steady)
    result.max_abs, result.rmse, result.share_off, result.flip = errors(image, reference)
    return result


def warm_up(scene: Scene) -> None:
    """Pay the one-time costs of the process (device, wgpu's C type parsing, the first LLVM
    JIT) before anything is timed, so "first frame" means a fresh renderer, not a fresh
    process."""
    from ..backends.gpu import GpuRenderer, renderer

    fresh = GpuRenderer(device=renderer().device)
    for fmt, samples in (("rgba8unorm", 1), ("rgba16float", 1), ("rgba32float", 1),
                         ("rgba8unorm", 4)):  # fmt: skip
        fresh.prepare(scene, 8, 8, target_format=fmt, sample_count=samples).render()


def mark_pareto(results: Sequence[PointResult]) -> None:
    """Mark the points no other point beats on both steady time and RMSE (ties kept)."""
    pts = [r for r in results if r.ok and np.isfinite(r.steady_s) and np.isfinite(r.rmse)]
    for r in pts:
        r.pareto = not any(
            (o.steady_s <= r.steady_s and o.rmse <= r.rmse)
            and (o.steady_s < r.steady_s or o.rmse < r.rmse)
            for o in pts
        )
