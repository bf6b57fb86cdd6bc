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
import warnings
from collections import Counter
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ..errors import A4Error, A4Warning
from .report import Report, shader_verdicts
from .tasks import (
    LEVEL4,
    MISSING,
    NO_COMPILE,
    NORMAL_SPACES,
    empty_result,
    make_task,
    task_key,
)

DEFAULT_TIME_LIMIT = 60.0
#: The bundled scenes ``grade`` uses by default: every term of every course shader visible
#: (README: Grading a class); ``--scenes course`` grades on the course's own scenes.
SCENE_SETS = {"grading": "grading", "course": "."}


def scene_table(
    scenes: Sequence[str | Path] | None, asset_path: Sequence[str | Path] = ()
) -> list[tuple[str, str, frozenset[str]]]:
    """(name, reference for the workers, shader types its drawn objects use) per scene.

    ``scenes`` takes what ``render`` takes — scene files, folders of them, bundled scene names —
    and the names of the bundled sets (``grading``, the default, and ``course``).  A bundled
    scene is referred to by its place in the package (each worker finds its own copy), any
    other by its absolute path."""
    from ..bundled import scene_paths
    from ..scene.parser import load_scene
    from ..shaders.sources import source_dir
    from .tasks import BUNDLED

    bundled_root = source_dir("scenes").resolve()
    paths: list[Path] = []
    for name in scenes or ["grading"]:
        if str(name) in SCENE_SETS and not Path(name).exists():
            paths += sorted((bundled_root / SCENE_SETS[str(name)]).glob("*.xml"))
        else:
            paths += scene_paths([str(name)])
    table = []
    for path in paths:
        # a bad scene is the teacher's error: exit 2 before grading
        scene = load_scene(path, asset_path=asset_path)
        types = frozenset(scene.material_of(o).shader for o in scene.drawables())
        full = path.resolve()
        inside = full.is_relative_to(bundled_root)
        ref = BUNDLED + full.relative_to(bundled_root).as_posix() if inside else str(full)
        table.append((path.stem, ref, types))
    names = [n for n, _, _ in table]
    if len(set(names)) != len(names):
        raise A4Error(f"two scenes share a name ({', '.join(names)}); rename one of them")
    return table


def _submissions(root: Path) -> tuple[list[Any], str]:
    """The submissions under ``root`` and a note for the teacher: a folder that holds course
    shader files itself is one submission, graded as one."""
    from .submissions import COURSE_SHADERS, display_name, find_submissions, read_submission

    wanted = {f"{s}.{e}".lower() for s in COURSE_SHADERS for e in ("vert", "frag")}
    own = sorted(p.name for p in root.iterdir() if p.name.lower() in wanted)
    if own:
        name = display_name(root.resolve().name)
        files = ", ".join(own[:3]) + (", …" if len(own) > 3 else "")
        note = (f"{root} holds shader files itself ({files}): graded as one submission, "
                f"{name}; to grade a class, give the folder that holds one sub-folder per "
                "submission")  # fmt: skip
        return [read_submission(root, name)], note
    return find_submissions(root), ""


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
    normal_space: str = "object",
    asset_path: Sequence[str | Path] = (),
    name_mistakes: bool = True,
    progress: Callable[[str], None] = lambda line: None,
) -> dict[str, Any]:
    """Grade every sub-folder of ``submissions`` (or ``submissions`` itself when it holds
    shader files) into ``report_dir``; ``normal_space`` (object, tangent or either) is the
    normal-map convention NormalMapped is held to; ``name_mistakes=False`` skips matching the
    catalogue (scripts that only need verdicts).  Returns a summary: ``verdicts`` (count per
    verdict, one per submission × shader), ``ran`` (tasks rendered now), ``resumed`` (found
    done), ``seconds`` (of rendering) and ``replaced`` (sandbox processes killed or lost)."""
    try:
        import flip_evaluator  # noqa: F401
    except ImportError:
        raise A4Error(
            "grading needs the FLIP metric: pip install 'a4wgpu[grade]' (flip-evaluator)"
        ) from None
    if normal_space not in NORMAL_SPACES:
        raise A4Error(
            f"normal space must be one of {', '.join(NORMAL_SPACES)}, got {normal_space!r}"
        )
    root = Path(submissions)
    if not root.is_dir():
        raise A4Error("not a folder of submissions (one sub-folder each)", file=root)
    assets = tuple(str(Path(a).resolve()) for a in asset_path)
    table = scene_table(scenes, assets)
    from .runner import connect, run_dask, run_local

    client = connect(scheduler) if scheduler else None  # before REPORT/ is touched
    check_output(Path(report_dir))
    subs, note = _submissions(root)
    if note:  # printed by the command line, -q or not
        warnings.warn(A4Warning(note), stacklevel=2)
    meta = {"size": list(size), "tolerance": tolerance * 255, "scenes": [n for n, _, _ in table],
            "normal_space": normal_space, "note": note,
            "scene_objects": {n: sorted(t) for n, _, t in table}}  # fmt: skip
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
            if pair.error:  # refused before rendering: one row, the error shown once
                stub = {"submission": sub.name, "shader": pair.shader, "scene": ""}
                report.add_unless_same(empty_result(stub, NO_COMPILE, pair.error))
                continue
            for name, ref in used:
                task = make_task(sub.name, pair, name, ref, size, tolerance, normal_space, assets)
                task["name_mistakes"] = name_mistakes
                if report.done(task_key(task), task["digest"]):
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
    counts = Counter(v["verdict"] for v in shader_verdicts(report.sorted_results()))
    return {"verdicts": dict(counts), "ran": done[0], "resumed": kept,
            "seconds": seconds, "replaced": replaced}  # fmt: skip


def check_output(folder: Path) -> None:
    """Refuse, before anything runs, a REPORT that cannot be a writable folder."""
    for parent in [folder, *folder.parents]:
        if parent.exists():
            if not parent.is_dir():
                what = "is a file" if parent == folder else f"is inside {parent}, which is a file"
                raise A4Error(f"the report folder {what}; give -o a folder (it is created if "
                              "missing)", file=folder)  # fmt: skip
            break
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / ".a4wgpu-write-test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise A4Error(f"cannot write the report folder ({exc.strerror or exc}); give -o a "
                      "folder you may write to", file=folder) from None  # fmt: skip
