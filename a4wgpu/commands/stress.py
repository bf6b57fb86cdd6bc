"""``a4wgpu stress [CASE ...] [-o DIR] [--backends wgsl,glsl,numpy] [--size WxH[,WxH]]``.

Renders every case of the numerical-stability catalogue (``scenes/stress/*.xml``,
docs/stability.md) through each backend into rgba32float, at 64×48 and at the odd size 161×121
by default, and prints, per case, size and backend: NaN and Inf counts, the largest value, and
the largest difference to the numpy float64 reference (absolute, and relative to max(1, the
reference's peak)) beside the case's stated bound (``a4wgpu.diagnostics.stress_bounds``:
textured cases against numpy with lavapipe's 8-bit filter emulated).  ``reject_*`` cases must be
refused at load: their error is printed.  Exit code 1 when any image holds NaN or Inf, a
difference is over its case's bound, or a case ends otherwise than expected (a reject_ case that
loads, another case that is refused).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import api  # api.render looked up at each call: the one place a test replaces
from ..diagnostics.stress_bounds import CaseBound, case_bound, reference_filtering
from ..errors import A4Error
from ..io.files import (
    check_writable,
    folder_option,
    refuse_shared,
    write_npy,
    write_png,
    write_text,
)
from ..io.progress import progress, write
from ..shaders.sources import source_dir
from . import add_scene_options, load, parse_size

REJECT_PREFIX = "reject_"
STRESS_BACKENDS = ("wgsl", "glsl", "numpy")  # not the oracle: it draws few of the cases
DEFAULT_SIZES = [(64, 48), (161, 121)]


def parse_sizes(text: str) -> list[tuple[int, int]]:
    """``64x48,161x121`` → [(64, 48), (161, 121)]."""
    return [parse_size(part) for part in text.split(",") if part.strip()] or [parse_size(text)]


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "stress",
        help="render the numerical-stability cases; exit 1 on NaN/Inf or a bound exceeded",
        description="Render each stress case (default: every scene under scenes/stress/) into "
        "rgba32float through each backend at each size and print NaN/Inf counts, the largest "
        "value and the largest difference to numpy against the case's stated bound. reject_* "
        "cases must be refused at load (their error is printed). Exit code 1 on any NaN/Inf, "
        "a difference over its bound, or an unexpected outcome.",
    )  # fmt: skip
    p.add_argument("cases", nargs="*", metavar="CASE",
                   help="case names (e.g. roughness_0) or scene files; default: all")  # fmt: skip
    p.add_argument("-o", "--output", metavar="DIR",
                   help="also write CASE.WxH.BACKEND.npy (float32; CASE.BACKEND.npy with one "
                   "--size) and .png (clamped) and stress.txt (the table) there")  # fmt: skip
    p.add_argument(
        "--backends", default=",".join(STRESS_BACKENDS), metavar="LIST",
        help=f"comma-separated backends (default: {','.join(STRESS_BACKENDS)})",
    )  # fmt: skip
    p.add_argument("--size", type=parse_sizes, default=DEFAULT_SIZES, metavar="WxH[,WxH]",
                   help="image sizes, comma-separated (default 64x48,161x121: the bounds "
                   "must hold at an odd size too)")  # fmt: skip
    p.add_argument("--invariance", action="store_true",
                   help="instead, run the invariance checks (scale, translation, rotation, "
                   "split light, exposure, mirror, order, unused declarations) on the "
                   "named scenes (default: the bundled ones); exit 1 when one is over "
                   "its bound")  # fmt: skip
    add_scene_options(p)
    p.set_defaults(run=run)


def stress_dir() -> Path:
    return source_dir("scenes") / "stress"


def case_paths(names: list[str]) -> list[Path]:
    """The scenes of the named cases (a name or a path), or every case when none is named."""
    folder = stress_dir()
    if not names:
        return sorted(folder.glob("*.xml"))
    paths = []
    for name in names:
        path = Path(name)
        if path.suffix != ".xml":
            path = folder / f"{name}.xml"
        if not path.is_file():
            known = ", ".join(p.stem for p in sorted(folder.glob("*.xml")))
            raise A4Error(f"no stress case {name!r}; the cases are: {known}")
        paths.append(path)
    return paths


def requested_backends(requested: list[str]) -> list[str]:
    """The ``--backends`` list, each name checked (all of them ship with the package)."""
    for name in requested:
        if name not in STRESS_BACKENDS:
            raise A4Error(
                f"unknown backend {name!r} in --backends; choose from {', '.join(STRESS_BACKENDS)}"
            )
    return requested


@dataclass
class Result:
    case: str
    backend: str
    nan: int
    inf: int
    peak: float
    diff: float | None  # max |image − numpy| over rgb, None without a numpy reference
    rel: float | None  # diff / max(1, numpy peak)

    def within(self, bound: CaseBound) -> bool:
        """Finite, and within ``bound`` where there is a reference to measure against."""
        return self.nan + self.inf == 0 and (self.rel is None or bound.holds(self.rel))


def measure(case: str, backend: str, image: np.ndarray, reference: np.ndarray | None) -> Result:
    rgb = image[..., :3].astype(np.float64)
    finite = np.isfinite(rgb)
    peak = float(rgb[finite].max()) if finite.any() else float("nan")
    diff = rel = None
    if reference is not None:
        ref = reference[..., :3].astype(np.float64)
        with np.errstate(invalid="ignore"):
            delta = np.abs(np.where(finite, rgb, np.inf) - ref)
        diff = float(delta.max())
        rel = diff / max(1.0, float(np.abs(ref).max()))
    return Result(case, backend, int(np.isnan(rgb).sum()), int(np.isinf(rgb).sum()), peak,
                  diff, rel)  # fmt: skip


def render_case(scene, size: tuple[int, int], backends: list[str]) -> dict[str, np.ndarray]:
    """rgba32float renders of one case: each backend, and numpy as the reference with the
    texture filter the case's bound is stated against (``stress_bounds``)."""
    images = {}
    for backend in backends:
        if backend == "numpy" and len(backends) > 1:
            from ..backends.numpy import render_numpy

            images[backend] = render_numpy(scene, *size, target_format="rgba32float",
                                           filtering=reference_filtering(scene))  # fmt: skip
        else:
            images[backend] = api.render(scene, size, backend=backend, target_format="rgba32float")
    return images


def run(args: argparse.Namespace) -> int:
    if args.invariance:
        from . import stress_invariance

        usable = requested_backends([b for b in args.backends.split(",") if b])
        return stress_invariance.run(args, usable)
    paths = case_paths(args.cases)
    backends = requested_backends([b for b in args.backends.split(",") if b])
    notes = []
    if "numpy" not in backends:
        notes.append("no numpy reference: the Δnumpy columns are left empty")
    sizes = args.size if isinstance(args.size, list) else [args.size]
    out = folder_option("-o", args.output) if args.output else None
    suffixes = [""] if len(sizes) == 1 else [f".{w}x{h}" for w, h in sizes]
    if out is not None:
        # Two cases of one name (a/x.xml b/x.xml) would write one set of files.
        refuse_shared("-o", paths, [out / f"{p.stem}.npy" for p in paths])
        check_writable([out / "stress.txt"], "-o")
    lines = [f"{'case':24s} {'size':>7s} {'backend':7s} {'NaN':>5s} {'Inf':>5s} {'max':>10s} "
             f"{'Δnumpy':>9s} {'Δ/peak':>9s} {'bound':>9s}  result"]  # fmt: skip
    print(lines[0])
    bad = 0

    def emit(line: str) -> None:
        lines.append(line)
        write(line)  # above the progress bar, which stays on the last line

    for path in progress(paths, desc="stress"):
        case = path.stem
        expect_reject = case.startswith(REJECT_PREFIX)
        try:
            scene = load(path, args)
        except A4Error as exc:
            if not expect_reject:
                bad += 1
            tag = "rejected" if expect_reject else "REJECTED (unexpected)"
            emit(f"{case:24s} {tag}: {exc.detail}" + (f" (line {exc.line})" if exc.line else ""))
            continue
        if expect_reject:
            bad += 1
            emit(f"{case:24s} LOADED, but it should be rejected at load")
            continue
        bound = case_bound(case, scene)
        for size, suffix in zip(sizes, suffixes):
            shown = f"{size[0]}x{size[1]}"
            try:
                images = render_case(scene, size, backends)
            except A4Error as exc:
                bad += 1
                emit(f"{case:24s} {shown:>7s} error: {exc}")
                continue
            reference = images.get("numpy")
            for backend, image in images.items():
                r = measure(case, backend, image, reference if backend != "numpy" else None)
                ok = r.within(bound)
                bad += not ok
                diff = "" if r.diff is None else f"{r.diff:9.2e}"
                rel = "" if r.rel is None else f"{r.rel:9.2e}"
                limit = "" if r.rel is None else ("none" if bound.rel is None
                                                  else f"{bound.rel:9.0e}")  # fmt: skip
                emit(f"{case:24s} {shown:>7s} {backend:7s} {r.nan:5d} {r.inf:5d} {r.peak:10.3e} "
                     f"{diff:>9s} {rel:>9s} {limit:>9s}  {'ok' if ok else 'OVER'}")  # fmt: skip
                if out is not None:
                    write_npy(out / f"{case}{suffix}.{backend}.npy", image)
                    write_png(out / f"{case}{suffix}.{backend}.png", image)
    for note in notes:
        emit(f"note: {note}")
    shown = ", ".join(f"{w}x{h}" for w, h in sizes)
    summary = (f"{len(paths)} cases, {shown}, backends {','.join(backends)}: "
               + ("all finite, every case within its bound and as expected" if not bad
                  else f"{bad} problem(s) (NaN/Inf, a bound exceeded or an unexpected "
                  "outcome)"))  # fmt: skip
    emit(summary)
    if out is not None:
        write_text(out / "stress.txt", "\n".join(lines) + "\n")
    if bad:
        print("a4wgpu: stress: NaN/Inf, a difference over its bound or an unexpected outcome; "
              "see above (the bounds and their reasons: docs/stability.md)",
              file=sys.stderr)  # fmt: skip
        return 1
    return 0
