"""The error-against-run-time report: quality knobs swept per scene.

For each scene, one knob at a time is moved away from the *baseline* (the scene as declared,
rendered through ``wgsl`` into rgba8unorm at the report size without MSAA):

* ``divisions`` — divLatitude of every MeshGenSphere / MeshGenPlane mesh (divLongitude keeps the
  declared ratio), from 8 up to 4× the declared value;
* ``size`` — the render size (the image is then resampled to the report size for comparison:
  box-averaged when larger by a whole factor, bilinear otherwise);
* ``texture`` — the ``size`` parameter of every generated 2D texture, × 0.25 … × 2;
* ``filtering`` — 2D texture filtering, where a drawn material reads a texture: the numpy
  backend's exact float64 bilinear against its emulation of lavapipe's 8-bit filter (the GPU
  always filters in 8 bits; there are no mipmaps, every lookup reads level 0);
* ``format`` — rgba8unorm, rgba16float, rgba32float;
* ``msaa`` — 1 or 4 samples (rgba32float cannot be multisampled, so MSAA runs on rgba8unorm);
* ``backend`` — wgsl, glsl, numpy;
* ``lod`` — ``auto``: generated meshes tessellated for their size on screen
  (a4wgpu/resources/lod.py), against the declared tessellation of the baseline;
* ``msaa×lod`` — the two knobs that interact (MSAA smooths the silhouettes LOD moves), as a
  grid: 1 and 4 samples × declared and auto;
* ``adapter`` — with ``--adapters A,B,…``: every GPU point runs on the first (default:
  lavapipe), and the baseline again on each of the others (one wgpu device per adapter in
  the process, each warmed up alike).

Knobs change **copies** of the scene's declarations (``dataclasses.replace``); the parsed
scene is never mutated.

**The reference** each point is measured against: the numpy float64 backend, with every sphere
and plane at 4× the declared divLatitude (the top of the divisions sweep), every teapot at 4×
its divisions per patch, generated textures at 2× their declared size, rendered at the report
size with 4×4 jittered samples per pixel, each sample clamped to [0, 1] and the 16 averaged — a
box-filtered, anti-aliased image of the display values.  OBJ meshes and boxes are exact as
declared (the report names them).  Its own *uncertainty* is the RMSE between it and a reference
refined once more (6×6 samples, 8× divisions); points whose RMSE is within it of the
baseline's are marked indistinguishable, and no point beats another in error by less than
it.  ``--quick``: 2× divisions, textures as declared, 2×2 samples (refined: 3×3, 3×), at
160×120.

**Errors**, in display units ([0, 1], 1/255 = one rgba8 level), of every render as an 8-bit
display shows it: rgba8 as stored, float targets clamped and rounded the same way (so the
formats meet the reference on the same footing).  Over all pixels (max abs, RMSE, the share of
pixels with a channel off by more than 1/255, mean FLIP), over the *interior* — pixels more
than two 4-neighbour steps from any edge between objects or between an object and the
background in the reference's object map — and over those *edges*; and the interior RMSE of
each object.  The edges carry the aliasing; the interior shows precision (shading, filtering,
target formats).

**Run time**: *steady* = repeated frames of a prepared scene (draw + read back), the repeats
interleaved across the scene's points (one frame of each point per round, so a slow spell of
the machine falls on all alike), given as the median, the interquartile range and the min–max;
a point is on the *Pareto front* unless another is both better in RMSE beyond the reference's
uncertainty and faster beyond both interquartile ranges; front points within that uncertainty
of each other are *tied* (lettered groups): the reference cannot rank them
(``front.mark_pareto`` says why both conditions, and why quartiles).  *First frame* = a fresh
renderer on the point's device (fresh pipelines, meshes and textures generated and uploaded)
to the first image read back, after a warm-up render on each adapter has paid the process's
one-time costs; *cold* = ``a4wgpu render`` of
the scene as declared in a fresh process with Mesa's shader cache empty.  The numpy backend has
no separate preparation: its first frame includes generating meshes and textures, its steady
frames reuse them.

**Per object**: the same front on each object's interior RMSE (tolerance: the reference's
interior uncertainty on that object), marked P in the per-object table where it leaves some
point out, and a line per object: its best point and how many more are within that
uncertainty of it, or that no point moves its error beyond it.

Outputs: ``report.md`` (a table per scene and one of the interior RMSE per object),
``report.csv`` (one row per point, the columns in ``CSV_COLUMNS``) and ``plots/SCENE.png``
(RMSE against steady time, log–log, one colour per knob, the interquartile range as bars, the
Pareto front circled).

This module runs the sweep and writes the files; ``sweep.py`` moves the knobs and measures each
point, ``front.py`` marks the fronts, ``report_files.py`` writes the tables and draws the plots.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ..scene.model import Scene
from .front import mark_object_fronts, mark_pareto
from .report_files import csv_text, markdown, plot_png
from .sweep import (
    PointResult,
    Reference,
    SweepConfig,
    cold_first_frame,
    make_reference,
    prepare_point,
    sweep_points,
    time_interleaved,
    warm_up,
)


class Progress:
    """The sweep's progress bar: tqdm on stderr, silent when stderr is not a terminal."""

    def __init__(self, total: int, stream=None):
        from tqdm import tqdm

        from ..io.progress import enabled

        stream = stream or sys.stderr
        tty = stream.isatty() if stream is not sys.stderr else enabled()
        self.bar = tqdm(total=total, file=stream, disable=not tty, leave=False, unit="point")

    def step(self, label: str) -> None:
        self.bar.set_postfix_str(label, refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


@dataclass
class Report:
    """Everything measured, and where the files went."""

    results: list[PointResult]
    seconds: float
    config: SweepConfig
    files: list[Path] = field(default_factory=list)
    references: dict[str, Reference] = field(default_factory=dict)  # by scene name
    adapters: dict[str, str] = field(default_factory=dict)  # --adapters choice: its device
    objects: dict[str, dict[str, str]] = field(default_factory=dict)  # scene: object: best


def run_report(
    scenes: Sequence[Scene],
    out_dir: str | Path,
    *,
    quick: bool = False,
    progress: Callable[[int], Progress] | None = None,
    adapters: Sequence[str] = ("lavapipe",),
) -> Report:
    """Sweep every scene, write report.md, report.csv and plots/SCENE.png into ``out_dir``.
    ``adapters``: the GPU points' adapter first, then those the ``adapter`` knob moves the
    baseline to (as ``--adapter`` takes them); a missing one raises ``DeviceError`` before
    anything is measured."""
    from ..backends.device import adapter_description, device_for
    from ..io.files import write_atomic, write_text

    adapters = tuple(dict.fromkeys(adapters)) or ("lavapipe",)
    # Every device first: a missing adapter fails now, not after minutes of sweeping.
    described = {a: adapter_description(device_for(a, "--adapters")) for a in adapters}
    config = SweepConfig.quick() if quick else SweepConfig.full()
    plans = [(scene, sweep_points(scene, config, adapters)) for scene in scenes]
    bar = (progress or Progress)(sum(len(points) + 1 for _, points in plans))
    start = time.perf_counter()
    if plans:
        for adapter in adapters:
            warm_up(plans[0][0], adapter)
    results: list[PointResult] = []
    references = {}
    object_lines: dict[str, dict[str, str]] = {}
    try:
        for scene, points in plans:
            reference = make_reference(scene, config)
            references[scene.name] = reference
            bar.step(f"{scene.name}: reference")
            prepared = []
            for knob, value, settings in points:
                prepared.append(prepare_point(scene, knob, value, settings, reference))
                bar.step(f"{scene.name}: {knob} {value}")
            time_interleaved(prepared, config)
            scene_results = [result for result, _ in prepared]
            del prepared  # the frames' GPU objects
            if config.cold and scene_results and scene_results[0].ok:
                scene_results[0].cold_s = cold_first_frame(scene, config.size, adapters[0])
            mark_pareto(scene_results, reference.uncertainty)
            object_lines[scene.name] = mark_object_fronts(scene_results, reference)
            results += scene_results
    finally:
        bar.close()
    report = Report(results, time.perf_counter() - start, config, references=references,
                    adapters=described, objects=object_lines)  # fmt: skip
    out = Path(out_dir)
    report.files.append(write_text(out / "report.md", markdown(report)))
    report.files.append(write_text(out / "report.csv", csv_text(results)))
    for scene, _ in plans:
        png = plot_png(scene.name, [r for r in results if r.scene == scene.name])
        if png is not None:
            report.files.append(write_atomic(out / "plots" / f"{scene.name}.png", png))
    return report
