"""The report's sweep: copies of a scene with one quality knob moved (or two that interact),
each rendered and measured against the float64 reference — on the interior of every object and
on its edges separately — and timed with its repeats interleaved across the points (what is
swept and how: ``report.py``).
"""

from __future__ import annotations

import dataclasses
import gc
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field

import numpy as np

from ..errors import A4Error
from ..resources.registry import MESHES, TEXTURES, short_type_name
from ..scene.model import Scene

DIVISION_MESHES = ("MeshGenSphere", "MeshGenPlane")
#: Meshes refined for the reference by a factor of their own ``divisions`` (Bézier patches).
PATCH_MESHES = ("MeshGenTeapot",)
FORMATS = ("rgba8unorm", "rgba16float", "rgba32float")
BACKENDS = ("wgsl", "glsl", "numpy")
ONE_LEVEL = 1.0 / 255.0
QUICK_FRAMES = 15

CSV_COLUMNS = (
    "scene", "knob", "value", "backend", "divisions", "width", "height", "texture_scale",
    "target_format", "samples", "lod", "filtering", "max_abs", "rmse", "share_over_1_255",
    "interior_max_abs", "interior_rmse", "edge_rmse", "objects_interior_rmse",
    "reference_uncertainty", "indistinguishable_from_baseline", "first_frame_s",
    "cold_first_frame_s", "steady_median_s", "steady_q1_s", "steady_q3_s", "steady_min_s",
    "steady_max_s", "steady_frames", "pareto", "note", "flip", "tie_group", "adapter",
    "objects_pareto",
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
    filtering: str = "exact"  # 2D texture filtering of the numpy backend (the GPU's is 8-bit)
    adapter: str = "lavapipe"  # the Vulkan adapter of the GPU backends, as --adapter takes it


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
    # The reference refined once more (grid, × divisions) to estimate its own uncertainty.
    refined_grid: int = 6
    refined_divisions: int = 8
    cold: bool = True  # time the baseline's first frame in a fresh process, no shader cache

    @classmethod
    def full(cls) -> SweepConfig:
        return cls((800, 600), (8, 16, 32, "×0.5", "×1", "×2", "×4"), (0.25, 0.5, 1.0, 2.0),
                   (0.25, 0.5, 1.0, 2.0), 4, 4, 2.0, 15, 5, 6, 8)  # fmt: skip

    @classmethod
    def quick(cls) -> SweepConfig:
        # 15 steady frames: at 160x120 a frame is a millisecond or two, and with fewer the
        # medians are noise that reorders the points (and the Pareto front).
        return cls((160, 120), (8, "×1"), (0.5, 1.0), (0.5, 1.0), 2, 2, 1.0, QUICK_FRAMES, 3,
                   3, 3)  # fmt: skip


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
    interior_max_abs: float = float("nan")  # away from silhouettes and object edges
    interior_rmse: float = float("nan")
    edge_rmse: float = float("nan")  # on them
    objects: dict[str, float] = field(default_factory=dict)  # interior RMSE per object
    uncertainty: float = float("nan")  # the reference's own RMSE uncertainty (its scene's)
    indistinguishable: bool = False  # from the baseline, within that uncertainty
    flip: float = float("nan")  # mean FLIP error of the shown image against the reference
    first_s: float = float("nan")
    cold_s: float = float("nan")  # a fresh process with an empty shader cache (baseline)
    steady_s: float = float("nan")  # median
    steady_q1_s: float = float("nan")  # the interquartile range: the spread the front must beat
    steady_q3_s: float = float("nan")
    steady_min_s: float = float("nan")  # min–max: the outliers, shown, not ranked on
    steady_max_s: float = float("nan")
    frames: int = 0
    pareto: bool = False
    tie: str = ""  # the letter of its tie group on the front ("": none)
    object_fronts: list[str] = field(default_factory=list)  # objects whose front it is on
    note: str = ""
    times: list[float] = field(default_factory=list, repr=False)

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
            "filtering": s.filtering, "max_abs": _num(self.max_abs), "rmse": _num(self.rmse),
            "share_over_1_255": _num(self.share_off),
            "interior_max_abs": _num(self.interior_max_abs),
            "interior_rmse": _num(self.interior_rmse), "edge_rmse": _num(self.edge_rmse),
            "objects_interior_rmse": ";".join(f"{k}={_num(v)}" for k, v in self.objects.items()),
            "reference_uncertainty": _num(self.uncertainty),
            "indistinguishable_from_baseline": int(self.indistinguishable),
            "first_frame_s": _num(self.first_s), "cold_first_frame_s": _num(self.cold_s),
            "steady_median_s": _num(self.steady_s), "steady_q1_s": _num(self.steady_q1_s),
            "steady_q3_s": _num(self.steady_q3_s), "steady_min_s": _num(self.steady_min_s),
            "steady_max_s": _num(self.steady_max_s), "steady_frames": self.frames,
            "pareto": int(self.pareto), "note": self.note, "flip": _num(self.flip),
            "tie_group": self.tie, "objects_pareto": ";".join(self.object_fronts),
            "adapter": "" if s.backend == "numpy" else s.adapter,
        }  # fmt: skip

    def set_times(self, times: Sequence[float]) -> None:
        """The steady frames' median, quartiles and minimum."""
        self.times = list(times)
        self.frames = len(times)
        if times:
            q1, q3 = np.percentile(times, [25, 75])
            self.steady_s, self.steady_min_s = statistics.median(times), min(times)
            self.steady_max_s = max(times)
            self.steady_q1_s, self.steady_q3_s = float(q1), float(q3)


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


def _drawn_generated_meshes(scene: Scene, types: Collection[str]) -> list[str]:
    """The drawn meshes made by a generator of one of ``types``."""
    used = {obj.mesh for obj in scene.drawables()}
    return [
        name
        for name, decl in scene.meshes.items()
        if name in used
        and decl.generator is not None
        and short_type_name(decl.generator.type) in types
    ]


def _division_meshes(scene: Scene) -> list[str]:
    return _drawn_generated_meshes(scene, DIVISION_MESHES)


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


def with_knobs(
    scene: Scene, divisions: int | None, texture_scale: float, patch_factor: int = 1
) -> Scene:
    """A copy of ``scene`` with its spheres/planes at ``divisions`` (divLatitude; divLongitude
    keeps the declared ratio), its generated textures at ``texture_scale`` × their size and its
    teapots at ``patch_factor`` × their divisions per patch.  The parsed scene and its
    declarations are left untouched (new objects throughout)."""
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
    if patch_factor != 1:
        for name in _patch_meshes(scene):
            gen = scene.meshes[name].generator
            assert gen is not None
            params = MESHES.lookup(gen.type).defaults() | gen.kwargs()
            params["divisions"] = min(64, params["divisions"] * patch_factor)
            new_gen = dataclasses.replace(gen, params=tuple(sorted(params.items())))
            meshes[name] = dataclasses.replace(scene.meshes[name], generator=new_gen)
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


def _patch_meshes(scene: Scene) -> list[str]:
    return _drawn_generated_meshes(scene, PATCH_MESHES)


def exact_meshes(scene: Scene) -> list[str]:
    """Drawn meshes the reference cannot refine (OBJ files, boxes): exact as declared."""
    refinable = set(_division_meshes(scene)) | set(_patch_meshes(scene))
    used = {obj.mesh for obj in scene.drawables()}
    return sorted(n for n in used if n is not None and n not in refinable)


# ------------------------------------------------------------------------------------------
# The sweep


def sweep_points(
    scene: Scene, config: SweepConfig, adapters: Sequence[str] = ("lavapipe",)
) -> list[tuple[str, str, Settings]]:
    """(knob, value label, settings) of every point, the baseline first, duplicates removed.
    Every GPU point runs on ``adapters[0]``; the ``adapter`` knob moves the baseline onto each
    of the others."""
    base = Settings(size=config.size, adapter=adapters[0])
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
    if _textured(scene):
        # Texture filtering: lavapipe filters 8-bit texels in 8 bits; the numpy backend does
        # it exactly or emulates that (there are no mipmaps: every lookup reads level 0).
        numpy_base = dataclasses.replace(base, backend="numpy")
        for f in ("exact", "unorm8"):
            point = dataclasses.replace(numpy_base, filtering=f)
            points.append(("filtering", f"numpy {f}", point))
    for fmt in FORMATS:
        points.append(("format", fmt, dataclasses.replace(base, target_format=fmt)))
    for n in (1, 4):
        points.append(("msaa", f"{n}x", dataclasses.replace(base, samples=n)))
    for b in BACKENDS:
        points.append(("backend", b, dataclasses.replace(base, backend=b)))
    for a in adapters[1:]:
        points.append(("adapter", a, dataclasses.replace(base, adapter=a)))
    points.append(("lod", "auto", dataclasses.replace(base, lod="auto")))
    # Knobs that interact, as a grid: MSAA smooths the silhouettes LOD moves.
    for n in (1, 4):
        for lod in ("declared", "auto"):
            grid = dataclasses.replace(base, samples=n, lod=lod)
            points.append(("msaa×lod", f"{n}x {lod}", grid))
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


def _textured(scene: Scene) -> bool:
    return any(
        inp.texture is not None
        for obj in scene.drawables()
        for inp in scene.material_of(obj).inputs().values()
    )


@dataclass
class Reference:
    """The reference image, where each pixel's object is, and the reference's uncertainty."""

    image: np.ndarray  # (H, W, 3) float64 display values
    ids: np.ndarray  # (H, W) int: the index of the object at the pixel centre, −1 background
    names: list[str]  # object names by index
    interior: np.ndarray  # (H, W) bool: more than two pixels from any edge between objects
    uncertainty: float = float("nan")  # RMSE between this and a once more refined reference
    interior_uncertainty: float = float("nan")  # the same over the interior pixels
    object_uncertainty: dict[str, float] = field(default_factory=dict)  # interior, per object
    exact: list[str] = field(default_factory=list)  # meshes not refined (exact as declared)


def reference_image(scene: Scene, config: SweepConfig, grid: int = 0, factor: int = 0):
    """The high-accuracy reference (see the module docstring): (H, W, 3) float64 in [0, 1];
    ``grid``/``factor`` override the config's samples per pixel side and division factor."""
    from ..backends.numpy import render_supersampled

    grid = grid or config.reference_grid
    factor = factor or config.reference_divisions
    declared = declared_divisions(scene)
    fine = None if declared is None else declared * factor
    ref_scene = with_knobs(scene, fine, config.reference_textures, patch_factor=factor)
    w, h = config.size
    image = render_supersampled(ref_scene, w, h, grid, clamp=True)
    return image[..., :3]


def object_ids(scene: Scene, size: tuple[int, int]) -> tuple[np.ndarray, list[str]]:
    """(H, W) index of the object visible at each pixel centre (−1: background), and names."""
    from ..backends.numpy import prepare, raster

    w, h = size
    prepared = prepare(scene, w, h)
    buffer = raster.FragmentBuffer.empty(w, h)
    for index, (_draw, prims) in enumerate(prepared.draws):
        raster.rasterize(raster.to_screen(prims, w, h, (0.0, 0.0)), buffer, index)
    names = [draw.obj.name for draw, _ in prepared.draws]
    return buffer.draw.reshape(h, w).astype(np.int64), names


def interior_of(ids: np.ndarray, reach: int = 2) -> np.ndarray:
    """(H, W) bool: pixels whose every pixel within ``reach`` 4-neighbour steps shows the same
    object (or background): away from silhouettes and object edges."""
    h, w = ids.shape
    padded = np.pad(ids, reach, mode="edge")
    same = np.ones(ids.shape, bool)
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            if abs(dx) + abs(dy) <= reach:
                shifted = padded[reach + dy : reach + dy + h, reach + dx : reach + dx + w]
                same &= shifted == ids
    return same


def make_reference(scene: Scene, config: SweepConfig) -> Reference:
    """The reference, its object map, and its uncertainty from one more refinement."""
    image = reference_image(scene, config)
    ids, names = object_ids(scene, config.size)
    ref = Reference(image, ids, names, interior_of(ids), exact=exact_meshes(scene))
    refined = reference_image(scene, config, config.refined_grid, config.refined_divisions)
    sq = (refined - image) ** 2
    ref.uncertainty = float(np.sqrt(np.mean(sq)))
    if ref.interior.any():
        ref.interior_uncertainty = float(np.sqrt(np.mean(sq[ref.interior])))
    for index, name in enumerate(names):
        where = ref.interior & (ids == index)
        if where.any():
            ref.object_uncertainty[name] = float(np.sqrt(np.mean(sq[where])))
    return ref


def display_values(image: np.ndarray) -> np.ndarray:
    """What a display shows of a render: [0, 1] RGB in 8-bit levels — rgba8 /255, floats clamped
    and rounded as an rgba8 target would store them, so every format meets the reference on
    the same footing (a float target's extra precision is not shown by an 8-bit display)."""
    rgb = image[..., :3]
    if rgb.dtype == np.uint8:
        return rgb.astype(np.float64) / 255.0
    clipped = np.clip(np.nan_to_num(rgb.astype(np.float64), nan=0.0), 0.0, 1.0)
    return np.floor(clipped * 255.0 + 0.5) / 255.0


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


def split_errors(image: np.ndarray, ref: Reference) -> dict[str, object]:
    """Errors on the interior pixels and on the edges, and the interior RMSE per object."""
    shown = resample(display_values(image), (ref.image.shape[1], ref.image.shape[0]))
    sq = (shown - ref.image) ** 2
    out: dict[str, object] = {}
    inner, edge = ref.interior, ~ref.interior
    out["interior_max_abs"] = float(np.sqrt(sq[inner].max())) if inner.any() else float("nan")
    out["interior_rmse"] = float(np.sqrt(sq[inner].mean())) if inner.any() else float("nan")
    out["edge_rmse"] = float(np.sqrt(sq[edge].mean())) if edge.any() else float("nan")
    objects = {}
    for index, name in enumerate(ref.names):
        where = inner & (ref.ids == index)
        if where.any():
            objects[name] = float(np.sqrt(sq[where].mean()))
    out["objects"] = objects
    return out


def flip_of(shown: np.ndarray, reference: np.ndarray) -> float:
    """Mean LDR FLIP of two (H, W, ≥3) images of display values in [0, 1]."""
    from .compare import flip_error

    return flip_error(reference, shown)[1]


#: A prepared point: one call renders a steady frame (draw + read back) and returns it.
Frame = Callable[[], np.ndarray]


def _prepare_gpu(scene: Scene, s: Settings) -> tuple[Frame, np.ndarray, float]:
    from ..backends.device import device_for
    from ..backends.gpu import GpuRenderer

    device = device_for(s.adapter, "--adapters")
    start = time.perf_counter()
    fresh = GpuRenderer(device=device)  # new pipelines, meshes, textures
    frame = fresh.prepare(
        scene, *s.size, backend=s.backend, target_format=s.target_format, sample_count=s.samples,
        lod=s.lod,
    )  # fmt: skip
    image = frame.render()
    return frame.render, image, time.perf_counter() - start


def _prepare_numpy(scene: Scene, s: Settings) -> tuple[Frame, np.ndarray, float]:
    from ..backends.numpy import render_numpy
    from ..resources.loader import ResourceCache

    cache = ResourceCache()

    def frame() -> np.ndarray:
        return render_numpy(scene, *s.size, target_format=s.target_format, resources=cache,
                            sample_count=s.samples, filtering=s.filtering)  # fmt: skip

    start = time.perf_counter()
    image = frame()
    return frame, image, time.perf_counter() - start


def prepare_point(
    scene: Scene, knob: str, value: str, s: Settings, ref: Reference
) -> tuple[PointResult, Frame | None]:
    """Render one point (its first frame timed), measure its errors against ``ref``; returns
    the result and the prepared frame for the interleaved steady timing (None: skipped)."""
    result = PointResult(scene.name, knob, value, s, uncertainty=ref.uncertainty)
    # Collect the previous points' renderers now, not in the middle of this point's timing.
    gc.collect()
    variant_scene = with_knobs(scene, s.divisions, s.texture_scale)
    try:
        prepare = _prepare_numpy if s.backend == "numpy" else _prepare_gpu
        frame, image, first = prepare(variant_scene, s)
    except A4Error as exc:
        result.note = f"skipped: {exc}"
        return result, None
    result.first_s = first
    result.max_abs, result.rmse, result.share_off, result.flip = errors(image, ref.image)
    split = split_errors(image, ref)
    result.interior_max_abs = split["interior_max_abs"]  # type: ignore[assignment]
    result.interior_rmse = split["interior_rmse"]  # type: ignore[assignment]
    result.edge_rmse = split["edge_rmse"]  # type: ignore[assignment]
    result.objects = split["objects"]  # type: ignore[assignment]
    return result, frame


def time_interleaved(
    points: Sequence[tuple[PointResult, Frame | None]], config: SweepConfig
) -> None:
    """Steady frames, one per point per round, so a slow spell of the machine falls on every
    point alike; numpy points take part in the first ``numpy_frames`` rounds."""
    times: list[list[float]] = [[] for _ in points]
    for round_ in range(config.steady_frames):
        for (result, frame), out in zip(points, times, strict=True):
            if frame is None:
                continue
            if result.settings.backend == "numpy" and round_ >= config.numpy_frames:
                continue
            t0 = time.perf_counter()
            frame()
            out.append(time.perf_counter() - t0)
    for (result, frame), out in zip(points, times, strict=True):
        if frame is not None:
            result.set_times(out)


def cold_first_frame(scene: Scene, size: tuple[int, int], adapter: str = "lavapipe") -> float:
    """Seconds of ``a4wgpu render SCENE --adapter ADAPTER`` in a fresh process with Mesa's
    shader cache empty (every pipeline compiled by LLVM again): what a user's first render
    costs."""
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "MESA_SHADER_CACHE_DIR": tmp, "MESA_SHADER_CACHE_DISABLE": "true"}
        argv = [sys.executable, "-m", "a4wgpu", "render", str(scene.path),
                "--size", f"{size[0]}x{size[1]}", "--adapter", adapter,
                "-o", os.path.join(tmp, "cold.png")]  # fmt: skip
        start = time.perf_counter()
        done = subprocess.run(argv, env=env, capture_output=True, text=True, check=False)
        seconds = time.perf_counter() - start
    return seconds if done.returncode == 0 else float("nan")


def warm_up(scene: Scene, adapter: str = "lavapipe") -> None:
    """Pay the one-time costs of the process on ``adapter`` (device, wgpu's C type parsing,
    the first LLVM JIT) before anything is timed, so "first frame" means a fresh renderer, not
    a fresh process (that one is ``cold_first_frame``)."""
    from ..backends.device import device_for
    from ..backends.gpu import GpuRenderer

    fresh = GpuRenderer(device=device_for(adapter, "--adapters"))
    for fmt, samples in (("rgba8unorm", 1), ("rgba16float", 1), ("rgba32float", 1),
                         ("rgba8unorm", 4)):  # fmt: skip
        fresh.prepare(scene, 8, 8, target_format=fmt, sample_count=samples).render()
