"""``a4wgpu plan SCENE [--size WxH] [--lod declared|auto] [--wgsl] [--glsl]``: what rendering
would build, without building it."""

from __future__ import annotations

import argparse

from ..backends import GPU_BACKENDS, shader_backend
from ..plan import make_plan
from ..resources.lod import LOD_MODES
from . import add_scene_options, load, parse_size


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "plan", help="show pipelines, what they stream and bind, meshes, lights and textures",
        description="Print what rendering SCENE would build: one pipeline per variant key with "
        "the attributes it streams and the groups it binds, each object's mesh and triangle "
        "count (declared and with --lod) or that it lies outside the view frustum, the lights "
        "kept and dropped, the textures that will be decoded, and each material's providers.",
    )  # fmt: skip
    p.add_argument("scene", metavar="SCENE")
    p.add_argument("--backend", choices=GPU_BACKENDS,
                   help="whose pipelines (default: glsl with --glsl alone, else wgsl)")  # fmt: skip
    p.add_argument(
        "--size",
        type=parse_size,
        default=(800, 600),
        metavar="WxH",
        help="the frame whose frustum and level of detail are planned (800x600)",
    )
    p.add_argument(
        "--lod",
        choices=LOD_MODES,
        default="declared",
        help="mesh tessellation: as declared, or tessellated for the size on screen",
    )
    p.add_argument("--wgsl", action="store_true", help="print the assembled WGSL of each pipeline")
    p.add_argument(
        "--glsl", action="store_true",
        help="print the Vulkan GLSL 450 translated from glsl_ref/ for each pipeline",
    )  # fmt: skip
    add_scene_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    backend = args.backend or ("glsl" if args.glsl and not args.wgsl else "wgsl")
    plan = make_plan(load(args.scene, args), backend, args.size, args.lod)
    print(plan.describe())
    for flag, twin in ((args.wgsl, "wgsl"), (args.glsl, "glsl")):
        if flag:
            for variant in plan.variants_for(twin):
                print(f"\n// ===== {variant.key} =====")
                print(shader_backend(twin).source_text(variant))
    return 0
