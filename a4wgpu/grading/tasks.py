"""One grading task: a submission's shader pair rendered on one scene in place of the built-in,
against the package's own shader on the same scene.  ``execute`` runs inside a sandbox process
(``sandbox.py``): a shader that hangs or crashes takes that process down, never the run.

A task is a plain dict (it travels to local processes and to Dask workers alike); its result is
a plain dict too: metrics, verdict, error text and three PNGs (reference, submission, difference).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

OK, DIFFERS, NO_COMPILE, TIMED_OUT, CRASHED, MISSING = (
    "ok", "differs", "does not compile", "timed out", "crashed", "missing",
)  # fmt: skip
VERDICTS = (OK, DIFFERS, NO_COMPILE, TIMED_OUT, CRASHED, MISSING)
LEVEL4 = 4.0 / 255.0
METRICS = ("max_abs", "rmse", "share_over_4", "flip_mean")


def task_key(task: dict[str, Any]) -> tuple[str, str, str]:
    return task["submission"], task["shader"], task["scene"]


def make_task(
    submission: str, pair: Any, scene: str, scene_ref: str, size: tuple[int, int], tolerance: float
) -> dict[str, Any]:
    """A task for ``pair`` (a ``ShaderPair``) on ``scene``; ``scene_ref`` is a bundled scene's
    file name (found in each worker's own installation) or a path every worker can read."""
    task = {
        "submission": submission, "shader": pair.shader, "scene": scene, "scene_ref": scene_ref,
        "vert": pair.vert, "frag": pair.frag, "vert_name": pair.vert_name,
        "frag_name": pair.frag_name, "size": tuple(size), "tolerance": float(tolerance),
    }  # fmt: skip
    task["digest"] = task_digest(task)
    return task


def task_digest(task: dict[str, Any]) -> str:
    """What decides a task's result: a resumed run redoes a task whose digest changed."""
    h = hashlib.sha256()
    for k in ("shader", "scene", "scene_ref", "vert", "frag", "size", "tolerance"):
        h.update(repr(task[k]).encode("utf-8", "surrogatepass") + b"\0")
    return h.hexdigest()[:16]


def empty_result(task: dict[str, Any], verdict: str, error: str = "") -> dict[str, Any]:
    """A result without images (a refused pair, a timeout, a crash)."""
    return {
        "submission": task["submission"], "shader": task["shader"], "scene": task["scene"],
        "digest": task.get("digest", ""), "verdict": verdict, "error": error,
        **dict.fromkeys(METRICS), "images": {},
    }  # fmt: skip


def scene_path(scene_ref: str) -> Path:
    """A bundled scene by file name, else the path as given."""
    if os.sep not in scene_ref and "/" not in scene_ref:
        from ..shaders.sources import source_dir

        bundled = source_dir("scenes") / scene_ref
        if bundled.is_file():
            return bundled
    return Path(scene_ref)


@lru_cache(maxsize=16)
def _reference(scene_ref: str, size: tuple[int, int]) -> np.ndarray:
    """The package's own shaders (WGSL, the product) on the scene; once per process."""
    from ..api import render
    from ..scene.parser import load_scene

    return render(load_scene(scene_path(scene_ref)), size, backend="wgsl")


def execute(task: dict[str, Any], started: Callable[[], None] = lambda: None) -> dict[str, Any]:
    """Run ``task``: the reference render (cached), then ``started()`` — from there on the time
    limit counts — then the submission's render and the metrics."""
    from ..api import render
    from ..diagnostics.compare import amplified_difference
    from ..errors import A4Error, DeviceError
    from ..io.files import png_bytes
    from ..scene.parser import load_scene

    size = tuple(task["size"])
    path = scene_path(task["scene_ref"])
    try:
        ref = _reference(task["scene_ref"], size)
    except A4Error as exc:
        return empty_result(task, CRASHED, f"the reference render of {path.name} failed: {exc}")
    started()
    with tempfile.TemporaryDirectory(prefix="a4grade-") as tmp:
        folder = Path(os.path.realpath(tmp))
        shader = task["shader"]
        (folder / f"{shader}.vert").write_text(task["vert"], encoding="utf-8")
        (folder / f"{shader}.frag").write_text(task["frag"], encoding="utf-8")
        try:
            scene = load_scene(path, shader_dir=folder)
            image = render(scene, size, backend="glsl")
        except DeviceError as exc:  # the shader took the device down (lost, out of memory)
            return empty_result(task, CRASHED, f"the GPU device failed: {exc}")
        except A4Error as exc:
            text = str(exc)
            for ext in ("vert", "frag"):
                text = text.replace(str(folder / f"{shader}.{ext}"), task[f"{ext}_name"])
            text = text.replace(str(folder), "<submission>").replace(str(path), path.name)
            return empty_result(task, NO_COMPILE, text)
    metrics = image_metrics(ref, image)
    result = empty_result(task, OK if metrics["max_abs"] <= task["tolerance"] + 1e-12 else DIFFERS)
    result.update(metrics)
    result["images"] = {
        "reference": png_bytes(ref),
        "submission": png_bytes(image),
        "difference": png_bytes(amplified_difference(ref, image)),  # as compare --diff
    }
    return result


def image_metrics(ref: np.ndarray, img: np.ndarray) -> dict[str, float]:
    """On the RGB channels of two rgba8 images, in [0, 1] units: max abs difference, RMSE,
    the share of pixels with a channel off by more than 4/255, and FLIP's mean error."""
    a = ref[..., :3].astype(np.float64) / 255.0
    b = img[..., :3].astype(np.float64) / 255.0
    d = np.abs(a - b)
    return {
        "max_abs": float(d.max()),
        "rmse": float(np.sqrt(np.mean(d**2))),
        "share_over_4": float(np.mean((d > LEVEL4 + 1e-9).any(axis=-1))),
        "flip_mean": flip_mean(a, b),
    }


def flip_mean(reference: np.ndarray, test: np.ndarray) -> float:
    """NVIDIA FLIP's mean error of two (H, W, 3) images in [0, 1].

    The framework writes linear values straight to an 8-bit target that a display shows as
    sRGB, so the images are what the viewer sees: LDR, sRGB-encoded."""
    from ..diagnostics.compare import flip_error

    return flip_error(reference, test)[1]
