"""One grading task: a submission's shader pair rendered on one scene in place of the built-in,
against the package's own shader on the same scene.  ``execute`` runs inside a sandbox process
(``sandbox.py``): a shader that hangs or crashes takes that process down, never the run.

A task is a plain dict (it travels to local processes and to Dask workers alike); its result is
a plain dict too: metrics, verdict, error text and three PNGs (reference, submission, difference).
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

OK, DIFFERS, NO_COMPILE, TIMED_OUT, CRASHED, MISSING = (
    "ok", "differs", "does not compile", "timed out", "crashed", "missing",
)  # fmt: skip
LOOP = "loop did not end"  # the loop watchdog stopped a loop (shaders/glsl/watchdog.py)
OBJECT_SPACE, TANGENT_SPACE = "object-space normals", "tangent-space normals"
#: From best to worst; a submission × shader gets the worst of its scenes' verdicts.
VERDICTS = (OK, OBJECT_SPACE, TANGENT_SPACE, DIFFERS, LOOP, NO_COMPILE, TIMED_OUT, CRASHED,
            MISSING)  # fmt: skip
NORMAL_SPACES = ("object", "tangent", "either")
LEVEL4 = 4.0 / 255.0
METRICS = ("max_abs", "rmse", "share_over_4", "flip_mean")  # max_abs, rmse: in 1/255 levels


def task_key(task: dict[str, Any]) -> tuple[str, str, str]:
    return task["submission"], task["shader"], task["scene"]


def make_task(
    submission: str,
    pair: Any,
    scene: str,
    scene_ref: str,
    size: tuple[int, int],
    tolerance: float,
    normal_space: str = "object",
    asset_path: tuple[str, ...] = (),
) -> dict[str, Any]:
    """A task for ``pair`` (a ``ShaderPair``) on ``scene``; ``scene_ref`` is a bundled scene's
    path inside the package (found in each worker's own installation) or a path every worker
    can read; ``normal_space``: the convention a NormalMapped submission is held to."""
    task = {
        "submission": submission, "shader": pair.shader, "scene": scene, "scene_ref": scene_ref,
        "vert": pair.vert, "frag": pair.frag, "vert_name": pair.vert_name,
        "frag_name": pair.frag_name, "size": tuple(size), "tolerance": float(tolerance),
        "normal_space": normal_space, "asset_path": tuple(asset_path),
    }  # fmt: skip
    task["digest"] = task_digest(task)
    return task


def task_digest(task: dict[str, Any]) -> str:
    """What decides a task's result: a resumed run redoes a task whose digest changed."""
    h = hashlib.sha256()
    for k in ("shader", "scene", "scene_ref", "vert", "frag", "size", "tolerance",
              "normal_space", "asset_path"):  # fmt: skip
        h.update(repr(task[k]).encode("utf-8", "surrogatepass") + b"\0")
    h.update(_catalogue_digest().encode())  # a changed catalogue names mistakes anew
    return h.hexdigest()[:16]


@lru_cache(maxsize=1)
def _catalogue_digest() -> str:
    from .mistakes import CATALOGUE

    return hashlib.sha256(CATALOGUE.read_bytes()).hexdigest()[:16]


def empty_result(task: dict[str, Any], verdict: str, error: str = "") -> dict[str, Any]:
    """A result without images (a refused pair, a timeout, a crash)."""
    return {
        "submission": task["submission"], "shader": task["shader"], "scene": task["scene"],
        "digest": task.get("digest", ""), "verdict": verdict, "error": error,
        **dict.fromkeys(METRICS), "images": {}, "mistakes": [], "detail": "", "objects": [],
        "warnings": [], "stopped_pixels": 0, "space": "object",
    }  # fmt: skip


BUNDLED = "bundled:"  # a scene_ref of a bundled scene: its path inside scenes/


def scene_path(scene_ref: str) -> Path:
    """A bundled scene (``bundled:REL``, found in this installation), else the path as given."""
    if scene_ref.startswith(BUNDLED):
        from ..shaders.sources import source_dir

        return source_dir("scenes") / scene_ref[len(BUNDLED) :]
    return Path(scene_ref)


def _load(scene_ref: str, asset_path: tuple[str, ...], shader_dir: Path | None = None) -> Any:
    from ..scene.parser import load_scene

    return load_scene(scene_path(scene_ref), asset_path=asset_path, shader_dir=shader_dir)


def in_space(scene: Any, space: str) -> Any:
    """``scene`` with every NormalMapped material reading its map in ``space``."""
    from dataclasses import replace

    materials = {
        n: replace(m, normal_space=space) if m.shader == "NormalMapped" else m
        for n, m in scene.materials.items()
    }
    return replace(scene, materials=materials)


@lru_cache(maxsize=64)
def _reference(
    scene_ref: str,
    size: tuple[int, int],
    asset_path: tuple[str, ...],
    space: str = "object",
    term: tuple[str, str] | None = None,
) -> np.ndarray:
    """The package's own shaders (WGSL, the product) on the scene, NormalMapped in ``space``
    (``object``: as the scene declares it), or on its variant with one term of one shader
    isolated (``term`` = (shader, term), ``term_scene``); once per process."""
    from ..api import render

    scene = _load(scene_ref, asset_path)
    if space != "object":
        scene = in_space(scene, space)
    if term is not None:
        scene = term_scene(scene, *term)
    return render(scene, size, backend="wgsl")


@lru_cache(maxsize=256)
def _mistake_image(
    key: str, scene_ref: str, size: tuple[int, int], asset_path: tuple[str, ...]
) -> np.ndarray | None:
    """The picture of one catalogued mistake on the scene (None: it does not render)."""
    from ..errors import A4Error
    from .mistakes import mistakes

    mistake = next(m for m in mistakes() if m.key == key)
    try:
        return _render_pair(mistake.shader, mistake.vert, mistake.frag, scene_ref, size,
                            asset_path)[0]  # fmt: skip
    except A4Error:
        return None


#: The course shaders that sum separable lighting terms, and those terms: each is isolated by a
#: variant of the scene (``term_scene``) on which the submission is compared again when it
#: differs and no catalogued mistake matches.
LIT_SHADERS = ("CookTorrance", "Phong", "NormalMapped", "DispMapped")
TERMS = ("ambient", "diffuse", "specular")


def term_scene(scene: Any, shader: str, term: str) -> Any:
    """``scene`` with one term of ``shader``'s lighting left: ``ambient`` (every point light at
    intensity 0, their number kept), ``diffuse`` (no ambient light, the shader's materials'
    specular colour black) or ``specular`` (no ambient light, their diffuse colour black)."""
    from dataclasses import replace

    if term == "ambient":
        dark = tuple(replace(light, intensity=(0.0, 0.0, 0.0)) for light in scene.lights)
        return replace(scene, lights=dark)
    out = replace(scene, ambient=(0.0, 0.0, 0.0))
    black = "specular" if term == "diffuse" else "diffuse"
    for name, material in scene.materials.items():
        if material.shader == shader:
            out = out.with_material(name, **{black: (0, 0, 0)})
    return out


def differing_terms(task: dict[str, Any], assets: tuple[str, ...], space: str) -> list[str]:
    """The lighting terms (``TERMS``) on whose isolated scene the submission still differs
    from the package's shader by more than the tolerance; [] when none does (the difference
    lies in how the terms combine, or cannot be isolated).  ``space``: the normal-map
    convention the submission is compared in."""
    from ..errors import A4Error

    size = tuple(task["size"])
    limit = task["tolerance"] * 255 + 1e-9
    out = []
    for term in TERMS:
        ref = _reference(task["scene_ref"], size, assets, space, (task["shader"], term))
        try:
            image = _render_pair(task["shader"], task["vert"], task["frag"], task["scene_ref"],
                                 size, assets, term)[0]  # fmt: skip
        except A4Error:  # a variant that does not render tells nothing
            continue
        if image_metrics(ref, image, flip=False)["max_abs"] > limit:
            out.append(term)
    return out


def _render_pair(
    shader: str,
    vert: str,
    frag: str,
    scene_ref: str,
    size: tuple[int, int],
    asset_path: tuple[str, ...],
    term: str | None = None,
) -> tuple[np.ndarray, Any, list[str]]:
    """(image, scene, translator warnings) of a shader pair in place of the built-in one, on
    the scene or on its variant with one ``term`` isolated (``term_scene``)."""
    from ..api import render

    with tempfile.TemporaryDirectory(prefix="a4grade-") as tmp:
        folder = Path(os.path.realpath(tmp))
        (folder / f"{shader}.vert").write_text(vert, encoding="utf-8")
        (folder / f"{shader}.frag").write_text(frag, encoding="utf-8")
        scene = _load(scene_ref, asset_path, shader_dir=folder)
        if term is not None:
            scene = term_scene(scene, shader, term)
        image = render(scene, size, backend="glsl")
        return image, scene, _translator_warnings(scene, shader, folder)


def _translator_warnings(scene: Any, shader: str, folder: Path) -> list[str]:
    """The translator's warnings for the submission's pair (unset uniforms and the like)."""
    from ..backends.glsl import translate_variant
    from ..backends.gpu import renderer

    out: list[str] = []
    gpu = renderer()
    for material in scene.materials.values():
        if material.shader == shader:
            for tr in translate_variant(gpu.variant(scene, material, "glsl")):
                out += list(tr.warnings)
    return list(dict.fromkeys(out))


def execute(
    task: dict[str, Any],
    started: Callable[[], None] = lambda: None,
    own_work: Callable[[], None] = lambda: None,
) -> dict[str, Any]:
    """Run ``task``: the reference render (cached), then ``started()`` — from there on the time
    limit counts — then the submission's render and the metrics, then ``own_work()`` — the
    limit stops — and for a submission that differs the catalogued mistakes it matches."""
    from ..errors import A4Error, DeviceError
    from ..io.files import png_bytes
    from ..shaders.glsl.watchdog import loop_warning, stopped_pixels

    size = tuple(task["size"])
    assets = tuple(task.get("asset_path", ()))
    path = scene_path(task["scene_ref"])
    shader = task["shader"]
    space = task.get("normal_space", "object")
    try:
        ref = _reference(task["scene_ref"], size, assets)
        other = None
        if shader == "NormalMapped":
            other = _reference(task["scene_ref"], size, assets, "tangent")
    except A4Error as exc:
        return empty_result(task, CRASHED, f"the reference render of {path.name} failed: {exc}")
    started()
    try:
        image, scene, translator = _render_pair(shader, task["vert"], task["frag"],
                                            task["scene_ref"], size, assets)  # fmt: skip
    except DeviceError as exc:  # the shader took the device down (lost, out of memory)
        return empty_result(task, CRASHED, f"the GPU device failed: {exc}")
    except A4Error as exc:
        return empty_result(task, NO_COMPILE, _submission_text(str(exc), task, path))
    metrics = image_metrics(ref, image)
    within = metrics["max_abs"] <= task["tolerance"] * 255 + 1e-9
    result = empty_result(task, OK if within else DIFFERS)
    result.update(metrics)
    result["objects"] = [o.name for o in scene.drawables() if scene.material_of(o).shader == shader]
    result["warnings"] = [*scene.warnings, *(_submission_text(w, task, path) for w in translator)]
    if other is not None:
        _normal_space_verdict(result, image, ref, other, space, task["tolerance"])
    stopped = stopped_pixels(image)
    if stopped:
        result["verdict"], result["stopped_pixels"] = LOOP, stopped
        result["error"] = loop_warning(image) or ""
    elif result["verdict"] == DIFFERS and task.get("name_mistakes", True):
        own_work()
        result["mistakes"] = matching_mistakes(task, image, assets)
        if not result["mistakes"] and shader in LIT_SHADERS:
            result["terms"] = differing_terms(task, assets, result.get("space", "object"))
    against = other if result.get("space") == "tangent" else ref
    result["images"] = {
        "reference": png_bytes(opaque(against)),
        "submission": png_bytes(opaque(image)),
        "difference": png_bytes(difference_heat_map(against, image)),
    }
    return result


def _submission_text(text: str, task: dict[str, Any], path: Path) -> str:
    """A message with the sandbox's temporary paths replaced by the submission's own names."""
    text = re.sub(r"/[^\s:]*/a4grade-[^/\s]*/", "", text)
    for ext in ("vert", "frag"):
        text = text.replace(f"{task['shader']}.{ext}", task[f"{ext}_name"])
    return text.replace(str(path), path.name)


def _normal_space_verdict(
    result: dict[str, Any],
    image: np.ndarray,
    obj: np.ndarray,
    tan: np.ndarray,
    space: str,
    tolerance: float,
) -> None:
    """A NormalMapped result held to ``space``: one that matches the other convention instead
    gets that convention's verdict (or ok under ``either``), never a plain "differs"."""
    limit = tolerance * 255 + 1e-9
    obj_max = result["max_abs"]
    tan_metrics = image_metrics(tan, image)
    ok_obj, ok_tan = obj_max <= limit, tan_metrics["max_abs"] <= limit
    if space == "tangent" or (space == "either" and not ok_obj and ok_tan):
        result.update(tan_metrics)
        result["space"] = "tangent"
    result["detail"] = f"object space max {obj_max:.0f}/255, tangent space max " \
                       f"{tan_metrics['max_abs']:.0f}/255"  # fmt: skip
    if space == "either":
        result["verdict"] = OK if ok_obj or ok_tan else DIFFERS
        if ok_obj or ok_tan:
            result["detail"] = f"ok in {'object' if ok_obj else 'tangent'} space"
    elif space == "object" and not ok_obj and ok_tan:
        result["verdict"] = TANGENT_SPACE
        result["detail"] = (
            "matches the tangent-space convention; the handout asks for object space (grade "
            "with --normal-space tangent or either to accept it)"
        )
    elif space == "tangent":
        if ok_tan:
            result["verdict"] = OK
        elif ok_obj:
            result["verdict"] = OBJECT_SPACE
            result["detail"] = ("matches the object-space convention (the handout's); this run "
                                "asks for tangent space (--normal-space)")  # fmt: skip
        else:
            result["verdict"] = DIFFERS


def matching_mistakes(
    task: dict[str, Any], image: np.ndarray, assets: tuple[str, ...]
) -> list[str]:
    """The catalogued mistakes of the task's shader whose picture on this scene is within
    1/255 of the submission's (and visibly differs from the reference)."""
    from .mistakes import MATCH, mistakes_of

    found = []
    for m in mistakes_of(task["shader"]):
        pic = _mistake_image(m.key, task["scene_ref"], tuple(task["size"]), assets)
        if (
            pic is not None
            and image_metrics(pic, image, flip=False)["max_abs"] <= MATCH * 255 + 1e-9
        ):
            found.append(m.name)
    return found


def opaque(image: np.ndarray) -> np.ndarray:
    """The image as the metrics see it: RGB, alpha forced to 1 (the course idiom
    ``vec4(color, 0)`` would otherwise show as a hole)."""
    out = image.copy()
    out[..., 3] = 255
    return out


#: The heat map's colours at 0, 1, 4, 16, 64 and 255 levels of difference (on log2(1 + d)):
#: one level and a wrong normal never look alike.  report.py draws the same scale bar.
HEAT_STOPS = ((0, (0, 0, 0)), (1, (40, 40, 150)), (4, (0, 150, 200)), (16, (60, 200, 60)),
              (64, (250, 200, 0)), (255, (255, 255, 255)))  # fmt: skip


def difference_heat_map(ref: np.ndarray, img: np.ndarray) -> np.ndarray:
    """(H, W, 4) uint8: the largest RGB difference of each pixel, coloured by ``HEAT_STOPS``."""
    d = np.abs(ref[..., :3].astype(np.int16) - img[..., :3].astype(np.int16)).max(axis=-1)
    x = np.log2(1.0 + d)
    xs = np.log2(1.0 + np.array([s for s, _ in HEAT_STOPS], dtype=np.float64))
    out = np.full((*d.shape, 4), 255, dtype=np.uint8)
    for c in range(3):
        out[..., c] = np.round(np.interp(x, xs, [col[c] for _, col in HEAT_STOPS]))
    return out


def image_metrics(ref: np.ndarray, img: np.ndarray, *, flip: bool = True) -> dict[str, Any]:
    """On the RGB channels of two rgba8 images: max abs difference and RMSE in levels of
    1/255, the share of pixels with a channel off by more than 4/255, and FLIP's mean error
    (``flip=False``: None, for quick matching)."""
    a = ref[..., :3].astype(np.float64) / 255.0
    b = img[..., :3].astype(np.float64) / 255.0
    d = np.abs(a - b)
    return {
        "max_abs": float(np.round(d.max() * 255, 6)),
        "rmse": float(np.sqrt(np.mean(d**2)) * 255),
        "share_over_4": float(np.mean((d > LEVEL4 + 1e-9).any(axis=-1))),
        "flip_mean": flip_mean(a, b) if flip else None,
    }


def flip_mean(reference: np.ndarray, test: np.ndarray) -> float:
    """NVIDIA FLIP's mean error of two (H, W, 3) images in [0, 1].

    The framework writes linear values straight to an 8-bit target that a display shows as
    sRGB, so the images are what the viewer sees: LDR, sRGB-encoded."""
    from ..diagnostics.compare import flip_error

    return flip_error(reference, test)[1]
