"""``a4wgpu compare [SCENE ...] [--backends wgsl,glsl] [--diff DIR] [--tolerance T]``."""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import re
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from ..backends import BACKENDS, GPU_BACKENDS
from ..backends.numpy.sampling import FILTERS
from ..bundled import scene_paths
from ..diagnostics.compare import (
    MIN_COMPARED_SHARE,
    ONE_LEVEL,
    compare_renders,
    diff_image,
    flip_image,
    render_backend,
    table_header,
    table_row,
    table_widths,
)
from ..errors import A4Error
from ..io.files import check_writable, folder_option, refuse_shared, write_png
from ..io.progress import progress, write
from ..scene.parser import load_scene
from . import add_gpu_options, add_scene_options, load, parse_size

EXIT_FAILED = 1  # a pair over its bound, or too few pixels compared


def parse_backends(text: str) -> list[str]:
    """``wgsl,glsl,numpy`` or ``glsl:DIR,wgsl`` → the specs, each a known backend (the glsl one
    optionally with a shader folder), at least two, no repeats."""
    names = [n.strip() for n in text.split(",") if n.strip()]
    for spec in names:
        name, shader_dir = split_backend_spec(spec)
        if name not in BACKENDS:
            raise argparse.ArgumentTypeError(
                f"unknown backend {name!r}; choose from {', '.join(BACKENDS)}"
            )
        if shader_dir is not None and name != "glsl":
            raise argparse.ArgumentTypeError(
                f"{spec!r}: only the glsl backend takes a shader folder (glsl:DIR)"
            )
        if shader_dir is not None and not Path(shader_dir).is_dir():
            raise argparse.ArgumentTypeError(
                f"{spec!r}: {shader_dir} is not a folder; give glsl:DIR with DIR holding "
                "NAME.vert + NAME.frag"
            )
    if len(names) < 2 or len(set(names)) != len(names):
        raise argparse.ArgumentTypeError(
            f"give two or more different backends separated by commas, got {text!r}"
        )
    return names


def split_backend_spec(spec: str) -> tuple[str, str | None]:
    """``glsl:DIR`` → ("glsl", "DIR"); ``wgsl`` → ("wgsl", None)."""
    name, sep, shader_dir = spec.partition(":")
    return name, (shader_dir if sep else None)


def render_specs(path: Path, args: argparse.Namespace, render_fn) -> list:
    """The renders of scene ``path`` through each backend spec of ``args.backends``.

    A ``glsl:DIR`` spec loads the scene with DIR as its shader folder, so DIR's NAME.vert +
    NAME.frag replace the built-in shader NAME (a student's against the package's own); its
    renders are labelled with the spec."""
    renders = []
    for spec in args.backends:
        name, shader_dir = split_backend_spec(spec)
        if shader_dir is None:
            scene = load(path, args)
        else:
            scene = load_scene(path, asset_path=args.asset_path, shader_dir=shader_dir)
            if not replaced(scene):
                print(
                    f"a4wgpu: note: {spec} replaces no shader of {path.name} (no "
                    f"{' or '.join(glsl_pair(t) for t in drawn_types(scene))} there)",
                    file=sys.stderr,
                )
        if name == "oracle":
            from ..backends.oracle import check_supported

            check_supported(scene)
        render = render_backend(scene, args.size, name, render_fn)
        renders.append(dataclasses.replace(render, backend=spec))
    return renders


def drawn_types(scene) -> list[str]:
    """The material types (shader names) of the objects ``scene`` draws, sorted."""
    return sorted({scene.material_of(o).shader for o in scene.drawables()})


def replaced(scene) -> bool:
    """Whether a material of ``scene`` runs a user shader."""
    return any(m.shader_file for m in scene.materials.values())


def glsl_pair(shader: str) -> str:
    return f"{shader}.vert + {shader}.frag"


def check_shader_folders(paths: list[Path], args: argparse.Namespace) -> None:
    """An ``A4Error`` for a ``glsl:DIR`` spec whose folder replaces no shader of any scene
    compared: it would compare the built-in GLSL with the WGSL and call the user's shaders
    fine.  The message names the files expected (the scenes' material types) and what the
    folder holds."""
    from ..scene.shader_files import SUFFIXES, folder_files

    for spec in args.backends:
        _, shader_dir = split_backend_spec(spec)
        if shader_dir is None:
            continue
        types: set[str] = set()
        for path in paths:
            try:
                scene = load_scene(path, asset_path=args.asset_path, shader_dir=shader_dir)
            except A4Error:
                return  # the scene's own error is reported when it is rendered
            if replaced(scene):
                return
            types.update(drawn_types(scene))
        held = sorted(f for f in folder_files(Path(shader_dir))
                      if Path(f).suffix.casefold() in SUFFIXES)  # fmt: skip
        raise A4Error(
            f"{spec}: the folder replaces no shader of the scenes compared; expected "
            f"{', '.join(glsl_pair(t) for t in sorted(types))} (the scenes' material types; "
            "names compare case-insensitively), found "
            + (", ".join(held) if held else "no .vert, .frag or .wgsl files")
            + "; rename the files after the material type they implement",
            file=shader_dir,
        )


def parse_tolerance(text: str) -> float:
    """``1/255``, ``2/255`` or a float such as ``0.004`` (in [0, 1] units)."""
    m = re.fullmatch(r"\s*(\d+(?:\.\d*)?)\s*/\s*255\s*", text)
    try:
        value = float(m.group(1)) / 255.0 if m else float(text)
    except ValueError:
        value = -1.0
    if not value >= 0.0:
        raise argparse.ArgumentTypeError(
            f"expected a tolerance such as 1/255 or 0.004, got {text!r}"
        )
    return value


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "compare", help="render scenes through several backends and measure the differences",
        description="Render each SCENE (default: the bundled scenes) through each backend and "
        "print, per pair, the max abs difference, RMSE and share of pixels off by more than "
        "1/255 on rgba8, the max difference of rgba32float renders and the mean FLIP "
        "error, on the pixels both backends cover (a pixel is covered where it does not "
        "change with the background colour). Exit code 1 when a pair's max abs difference "
        "exceeds --tolerance (against the oracle: a shading term over its stated bound), or "
        f"when a pair compared no pixels or under {MIN_COMPARED_SHARE:.0%} of those either "
        "backend covers; 2 on bad input (a scene the oracle cannot draw, a glsl:DIR that "
        "replaces no shader).",
    )  # fmt: skip
    p.add_argument("scenes", nargs="*", metavar="SCENE",
                   help="scene XML files, folders of them, or bundled scene names")  # fmt: skip
    p.add_argument(
        "--backends", type=parse_backends, default=["wgsl", "glsl"], metavar="A,B[,C]",
        help=f"backends to compare, comma-separated, from {', '.join(BACKENDS)} "
        "(default: wgsl,glsl); glsl:DIR runs DIR's NAME.vert + NAME.frag for materials of type "
        "NAME (e.g. a student's CookTorrance against the package's own: glsl:DIR,wgsl); oracle "
        "is the independent ray-caster of the analytic shapes, judged per shading term",
    )  # fmt: skip
    p.add_argument(
        "--diff", metavar="DIR",
        help="write amplified diff images DIR/SCENE_A_vs_B.png (×32: one level shows as "
        "32/255; magenta where only one backend drew) and FLIP error maps "
        "DIR/SCENE_A_vs_B.flip.png (magma: black = no visible difference)",
    )  # fmt: skip
    p.add_argument(
        "--tolerance", type=parse_tolerance, default=ONE_LEVEL, metavar="T",
        help="largest allowed rgba8 max abs difference, e.g. 1/255 (default) or 0.01",
    )  # fmt: skip
    p.add_argument("--size", type=parse_size, default=(400, 300), metavar="WxH",
                   help="render size (default 400x300)")  # fmt: skip
    p.add_argument(
        "--numpy-filter", choices=FILTERS, metavar="{unorm8,exact}",
        help="how the numpy backend filters 2D textures: unorm8 emulates lavapipe's 8-bit "
        "filter (the default when a GPU backend is compared), exact is the float64 bilinear "
        "reference (the default otherwise)",
    )  # fmt: skip
    add_gpu_options(p)
    add_scene_options(p)
    p.set_defaults(run=run)


def numpy_filter(args: argparse.Namespace) -> str:
    """``unorm8`` (lavapipe's 8-bit texture filter emulated) when a GPU backend is compared,
    so that a default run measures the shaders, not the filter; else the exact reference."""
    if args.numpy_filter:
        return args.numpy_filter
    gpu = any(split_backend_spec(b)[0] in GPU_BACKENDS for b in args.backends)
    return "unorm8" if gpu else "exact"


def render_function(filtering: str, lod: str) -> Callable[..., np.ndarray]:
    """The render function of a run: ``api.render`` with ``--lod`` (looked up now, so a test may
    replace it), and numpy with the chosen texture filter."""
    from ..api import render

    def render_fn(scene, size, *, backend, target_format):
        if backend != "numpy":
            return render(scene, size, backend=backend, target_format=target_format, lod=lod)
        from ..backends.numpy import render_numpy

        return render_numpy(scene, *size, target_format=target_format, filtering=filtering, lod=lod)

    return render_fn


def diff_paths(args: argparse.Namespace, paths: list[Path]) -> dict[Path, list[Path]]:
    """Every file --diff will write, per scene, checked (distinct, writable) before rendering."""
    if not args.diff:
        return {p: [] for p in paths}
    folder = folder_option("--diff", args.diff)
    pairs = list(itertools.combinations(args.backends, 2))
    labels = [re.sub(r"[^\w.-]+", "-", f"{a}_vs_{b}") for a, b in pairs]  # glsl:DIR has a /
    planned = {
        p: [folder / f"{p.stem}_{label}{kind}.png" for label in labels for kind in ("", ".flip")]
        for p in paths
    }
    sources = [p for p in paths for _ in planned[p]]
    targets = [t for p in paths for t in planned[p]]
    refuse_shared("--diff", sources, targets)
    check_writable(targets, "--diff")
    return planned


def oracle_refusals(paths: list[Path], args: argparse.Namespace) -> tuple[list[Path], list[str]]:
    """With the oracle compared and no scene named (the bundled set): the scenes it can draw,
    and a note for each it refuses.  Named scenes are all kept: a refusal is their error."""
    if args.scenes or "oracle" not in [split_backend_spec(b)[0] for b in args.backends]:
        return paths, []
    from ..backends.oracle import check_supported

    kept, notes = [], []
    for path in paths:
        try:
            check_supported(load(path, args))
            kept.append(path)
        except A4Error as exc:
            notes.append(f"a4wgpu: note: {path.stem} skipped: {exc.detail.split('; the')[0]}")
    return kept, notes


def print_table_head(args: argparse.Namespace, filtering: str) -> None:
    """The lines above the table: size, tolerance, and how numpy filters."""
    width, height = args.size
    print(f"{width}x{height}, tolerance {args.tolerance * 255:g}/255 on rgba8")
    if "numpy" in args.backends:
        print(
            "numpy samples textures "
            + ("with lavapipe's 8-bit filter emulated (--numpy-filter exact for the float64 "
               "bilinear reference)" if filtering == "unorm8"
               else "with the exact float64 bilinear filter")
        )  # fmt: skip
    if "oracle" in [split_backend_spec(b)[0] for b in args.backends]:
        print("pairs with the oracle: the max abs difference per shading term, interior and "
              "silhouette band apart, each within the bound the oracle states for it "
              "(--tolerance does not apply to them; README, \"compare\")")  # fmt: skip


def run(args: argparse.Namespace) -> int:
    paths = scene_paths(args.scenes)
    check_shader_folders(paths, args)
    paths, skipped = oracle_refusals(paths, args)
    for note in skipped:
        print(note, file=sys.stderr)
    diffs = diff_paths(args, paths)
    filtering = numpy_filter(args)
    render_fn = render_function(filtering, args.lod)
    rows = []
    failures = 0
    timings = []
    print_table_head(args, filtering)
    pairs = [f"{a} vs {b}" for a, b in itertools.combinations(args.backends, 2)]
    widths = table_widths([p.stem for p in paths], pairs)
    print(table_header(widths), flush=True)
    for path in progress(paths, desc="compare"):
        try:
            renders = render_specs(path, args, render_fn)
        except A4Error as exc:
            failures += 1
            print(f"a4wgpu: error: {exc}", file=sys.stderr)
            continue
        timings.append((path.stem, renders))
        planned = iter(diffs[path])
        for metrics in compare_renders(renders):
            rows.append((path.stem, metrics))
            write(table_row(path.stem, metrics, args.tolerance, widths))  # as each finishes
            if args.diff:
                a = next(r for r in renders if r.backend == metrics.a)
                b = next(r for r in renders if r.backend == metrics.b)
                write_png(next(planned), diff_image(a, b))
                write_png(next(planned), flip_image(a, b))
    for scene, m in rows:
        for t in m.terms:
            inner, share = t.bounds
            print(f"  {scene} {m.pair}: {t.term:<22} interior {t.interior_max * 255:3.0f}/255 "
                  f"(bound {inner * 255:.0f}, {t.interior_px} px); silhouette band up to "
                  f"{t.silhouette_max * 255:3.0f}/255, {t.silhouette_share:.1%} of its "
                  f"{t.silhouette_px} px over {inner * 255:.0f} (allowed {share:.0%})")  # fmt: skip
    if timings:
        print(
            "time for the three renders of each backend (the first backend of a scene also "
            "pays texture generation and decoding; every backend its pipeline builds):"
        )
    for scene, renders in timings:
        times = ", ".join(f"{r.backend} {r.seconds:.2f} s" for r in renders)
        print(f"  {scene}: {times}")
    if failures:
        print(f"a4wgpu: {failures} of {len(paths)} scenes failed", file=sys.stderr)
        return 2
    failed = [f"{scene} ({m.pair}): {'; '.join(m.failures(args.tolerance))}"
              for scene, m in rows if m.failures(args.tolerance)]  # fmt: skip
    if failed:
        print("a4wgpu: compare failed: " + ", ".join(failed), file=sys.stderr)
        return EXIT_FAILED
    if not rows:
        print("a4wgpu: compare failed: no scene was compared", file=sys.stderr)
        return EXIT_FAILED
    return 0
