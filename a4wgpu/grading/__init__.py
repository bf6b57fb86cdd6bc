"""Grading a class: every submission's course shaders rendered on the scenes that use them, in
place of the built-in ones, and compared with the package's own shaders (``a4wgpu grade``).

``grade`` builds the tasks (one per submission × shader × scene), runs them on local sandbox
processes or on a Dask cluster (``runner.py``) and writes REPORT/ as results arrive
(``report.py``).  Submissions are hostile input (``submissions.py``); each task runs in a
sandbox process with a time limit (``sandbox.py``).
"""

from __future__ import annotations

import os
import time
from collections import Counter
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ..errors import A4Error
from .report import Report
from .submissions import find_submissions
from .tasks import LEVEL4, MISSING, NO_COMPILE, empty_result, make_task, task_key

DEFAULT_TIME_LIMIT = 60.0


def scene_table(scenes: Sequence[str | Path] | None) -> list[tuple[str, str, frozenset[str]]]:
    """(name, reference for the workers, shader types its drawn objects use) per scene: the
    bundled scenes by file name (each worker finds its own copy), given ones by absolute path."""
    from ..commands import bundled_scenes
    from ..scene.parser import load_scene

    paths = [Path(s) for s in scenes] if scenes else bundled_scenes()
    bundled = {p.resolve() for p in bundled_scenes()}
    table = []
    for path in paths:
        scene = load_scene(path)  # a bad scene is the teacher's error: exit 2 before grading
        types = frozenset(scene.material_of(o).shader for o in scene.drawables())
        ref = path.name if path.resolve() in bundled else str(path.resolve())
        table.append((path.stem, ref, types))
    names = [n for n, _, _ in table]
    if len(set(names)) != len(names):
        raise A4Error(f"two scenes share a name ({', '.join(names)}); rename one of them")
    return table


def grade(
    submissions: str | Path,
    report_dir: str | Path,
    *,
    scenes: Sequence[str | Path] | None = None,
    size: tuple[int, int] = (160, 120),
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = False,
    time_limit: float = DEFAULT_TIME_LIMIT,
    tolerance: float = LEVEL4,
    progress: Callable[[str], None] = lambda line: None,
) -> dict[str, Any]:
    """Grade every sub-folder of ``submissions`` into ``report_dir``; returns a summary:
    ``verdicts`` (count per verdict), ``ran`` (tasks rendered now), ``resumed`` (found done),
    ``seconds`` (of rendering) and ``replaced`` (sandbox processes killed or lost)."""
    try:
        import flip_evaluator  # noqa: F401
    except ImportError:
        raise A4Error(
            "grading needs the FLIP metric: pip install 'a4wgpu[grade]' (flip-evaluator)"
        ) from None
    root = Path(submissions)
    if not root.is_dir():
        raise A4Error("not a folder of submissions (one sub-folder each)", file=root)
    table = scene_table(scenes)
    from .runner import connect, run_dask, run_local

    client = connect(scheduler) if scheduler else None  # before REPORT/ is touched
    subs = find_submissions(root)
    meta = {"size": list(size), "tolerance": tolerance, "scenes": [n for n, _, _ in table]}
    report = Report(Path(report_dir), meta, resume=resume)
    report.rows = [s.name for s in subs]
    tasks = []
    kept = 0
    for sub in subs:
        for pair in sub.pairs:
            used = [(name, ref) for name, ref, types in table if pair.shader in types]
            if pair.missing:
                stub = {"submission": sub.name, "shader": pair.shader, "scene": ""}
                report.add_unless_same(empty_result(stub, MISSING, pair.error))
                continue
            for name, ref in used:
                task = make_task(sub.name, pair, name, ref, size, tolerance)
                if pair.error:
                    report.add_unless_same(empty_result(task, NO_COMPILE, pair.error))
                elif report.done(task_key(task), task["digest"]):
                    kept += 1
                else:
                    tasks.append(task)
    resumed = f" ({kept} renders kept from the interrupted run)" if resume else ""
    progress(f"{len(subs)} submissions, {len(tasks)} renders to do{resumed}")
    done = [0]

    def arrived(result: dict[str, Any]) -> None:
        report.add(result)
        done[0] += 1
        progress(f"[{done[0]}/{len(tasks)}] {result['submission']} {result['shader']} "
                 f"{result['scene']}: {result['verdict']}")  # fmt: skip

    start = time.perf_counter()
    try:
        if client is not None:
            replaced = run_dask(tasks, client, time_limit, arrived)
        else:
            n = workers or os.cpu_count() or 1
            replaced = run_local(tasks, n, time_limit, arrived)
    finally:
        report.close()
    seconds = time.perf_counter() - start
    counts = Counter(e["verdict"] for e in report.results.values())
    return {"verdicts": dict(counts), "ran": done[0], "resumed": kept,
            "seconds": seconds, "replaced": replaced}  # fmt: skip
