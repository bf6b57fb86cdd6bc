"""The error-against-run-time report: quality knobs swept per scene.

For each scene, one knob at a time is moved away from the *baseline* (the scene as declared,
rendered through ``wgsl`` into rgba8unorm at the report size without MSAA):

* ``divisions`` — divLatitude of every MeshGenSphere / MeshGenPlane mesh (divLongitude keeps the
  declared ratio), from 8 up to 4× the declared value;
* ``size`` — the render size (the image is then resampled to the report size for comparison:
  box-averaged when larger by a whole factor, bilinear otherwise);
* ``texture`` — the ``size`` parameter of every generated 2D texture, × 0.25 … × 2;
* ``format`` — rgba8unorm, rgba16float, rgba32float;
* ``msaa`` — 1 or 4 samples (rgba32float cannot be multisampled, so MSAA runs on rgba8unorm);
* ``backend`` — wgsl, glsl, numpy;
* ``lod`` — ``auto``: generated meshes tessellated for their size on screen
  (a4wgpu/resources/lod.py), against the declared tessellation of the baseline.

Knobs change **copies** of the scene's declarations (``dataclasses.replace``); the parsed scene
is never mutated.

**The reference** each point is measured against: the numpy float64 backend, with every sphere
and plane at 4× the declared divLatitude (the top of the divisions sweep), generated textures
at 2× their declared size, rendered at the report size with 4×4 jittered samples per pixel,
each sample clamped to [0, 1] and the 16 averaged — a box-filtered, anti-aliased image of the
display values.  ``--quick``: 2× divisions, textures as declared, 2×2 samples, at 160×120.
Errors are over all pixels and the RGB channels, in display units ([0, 1], 1/255 = one rgba8
level): max abs, RMSE and the share of pixels with a channel off by more than 1/255.

**Run time**: *first frame* = a fresh renderer on the process's device (fresh pipelines, meshes
and textures generated and uploaded) to the first image read back, after a warm-up render has
paid the process's one-time costs; *steady* = the median of repeated frames of a prepared
scene (draw + read back; the CSV also has their minimum, the steadier estimate on a shared
machine).  The numpy backend has no separate preparation: its first frame includes generating
meshes and textures, its steady frames reuse them.

Outputs: ``report.md`` (a table per scene), ``report.csv`` (one row per point, the columns in
``CSV_COLUMNS``) and ``plots/SCENE.png`` (RMSE against steady time, log–log, one colour per
knob, the Pareto front — points no other point beats on both time and error — joined).

This module runs the sweep and writes the files; ``sweep.py`` moves the knobs and measures each
point, ``report_files.py`` writes the tables and draws the plots.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ..scene.model import Scene
from .report_files import csv_text, markdown, plot_png
from .sweep import (
    PointResult,
    Reference,
    SweepConfig,
    cold_first_frame,
    make_reference,
    mark_pareto,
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


def run_report(
    scenes: Sequence[Scene],
    out_dir: str | Path,
    *,
    quick: bool = False,
    progress: Callable[[int], Progress] | None = None,
) -> Report:
    """Sweep every scene, write report.md, report.csv and plots/SCENE.png into ``out_dir``."""
    from ..io.files import write_atomic, write_text

    config = SweepConfig.quick() if quick else SweepConfig.full()
    plans = [(scene, sweep_points(scene, config)) for scene in scenes]
    bar = (progress or Progress)(sum(len(points) + 1 for _, points in plans))
    start = time.perf_counter()
    if plans:
        warm_up(plans[0][0])
    results: list[PointResult] = []
    references = {}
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
                scene_results[0].cold_s = cold_first_frame(scene, config.size)
            mark_pareto(scene_results, reference.uncertainty)
            results += scene_results
    finally:
        bar.close()
    report = Report(results, time.perf_counter() - start, config, references=references)
    out = Path(out_dir)
    report.files.append(write_text(out / "report.md", markdown(report)))
    report.files.append(write_text(out / "report.csv", csv_text(results)))
    for scene, _ in plans:
        png = plot_png(scene.name, [r for r in results if r.scene == scene.name])
        if png is not None:
            report.files.append(write_atomic(out / "plots" / f"{scene.name}.png", png))
    return report
