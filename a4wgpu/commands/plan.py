"""``a4wgpu plan SCENE [--wgsl] [--glsl]``: what rendering would build, without building it."""

from __future__ import annotations

import argparse

from ..backends import GPU_BACKENDS, shader_backend
from ..plan import make_plan
from . import add_scene_options, load


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "plan", help="show pipelines, variant keys, textures, providers and bindings",
        description="Print what rendering SCENE would build: one pipeline per variant key, "
        "the textures that will be decoded, and each material's providers and bindings.",
    )  # fmt: skip
    p.add_argument("scene", metavar="SCENE")
    p.add_argument("--backend", choices=GPU_BACKENDS,
                   help="whose pipelines (default: glsl with --glsl alone, else wgsl)")  # fmt: skip
    p.add_argument("--wgsl", action="store_true", help="print the assembled WGSL of each pipeline")
    p.add_argument(
        "--glsl", action="store_true",
        help="print the Vulkan GLSL 450 translated from glsl_ref/ for each pipeline",
    )  # fmt: skip
    add_scene_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    backend = args.backend or ("glsl" if args.glsl and not args.wgsl else "wgsl")
    plan = make_plan(load(args.scene, args), backend)
    print(plan.describe())
    if args.wgsl:
        for variant in plan.pipelines:
            wgsl = variant if variant.backend == "wgsl" else _as_wgsl(variant)
            print(f"\n// ===== {wgsl.key} =====")
            print(shader_backend("wgsl").source_text(wgsl))
    if args.glsl:
        for variant in plan.pipelines:
            glsl = variant if variant.backend == "glsl" else _as_wgsl(variant, "glsl")
            print(f"\n// ===== {glsl.key} =====")
            print(shader_backend("glsl").source_text(glsl))
    return 0


def _as_wgsl(variant, backend="wgsl"):  # the WGSL (or GLSL) twin of a variant
    from dataclasses import replace

    return replace(variant, backend=backend)
