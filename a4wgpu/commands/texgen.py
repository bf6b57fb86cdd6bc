"""``a4wgpu texgen TYPE [--set NAME=VALUE ...] [--size N] -o OUT.png``: write a generator's output.

Texture generators (``TexGen…``) write their texture as an image — flipped to image order, since
a texture's row 0 is v = 0, the bottom.  Cube generators (``CubeGen…``) write the six faces as a
horizontal cross (faces as stored, row 0 at the top)::

          +Y
      -X  +Z  +X  -Z
          -Y

so neighbouring faces meet along their shared edges; the empty cells are transparent.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import A4Error
from ..io.files import check_writable, output_targets, write_png
from ..io.progress import busy
from ..resources.loader import register_all
from ..resources.registry import CUBEMAPS, TEXTURES, Generator, Param

# (row, column) of each layer +X −X +Y −Y +Z −Z in the 3 × 4 cross.
CROSS_CELLS = ((1, 2), (1, 0), (0, 1), (2, 1), (1, 1), (1, 3))


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "texgen", help="write a texture or cube-map generator's output to a PNG",
        description="Run a registered texture generator (TexGen…) or cube-map generator "
        "(CubeGen…) and write its output as a PNG: textures in image order (v = 0 at the "
        "bottom), cube maps as a horizontal cross (+Y above, -X +Z +X -Z across, -Y below). "
        "Example (the assignment's Figure 7): a4wgpu texgen TexGenSphereNormalMap "
        "--set bumpRadius=0.5 --set resolution=10 -o f7.png",
    )  # fmt: skip
    p.add_argument(
        "type", nargs="?", metavar="TYPE", help="generator type, e.g. TexGenSphereNormalMap"
    )
    p.add_argument(
        "--set", action="append", default=[], metavar="NAME=VALUE", dest="params",
        help="a generator parameter (repeatable); see --list for each generator's parameters",
    )  # fmt: skip
    p.add_argument("--size", type=int, metavar="N", help="shorthand for --set size=N")
    p.add_argument(
        "-o", "--output", metavar="OUT.png",
        help="the PNG to write, or a folder (an existing one, or ending in '/') for TYPE.png",
    )  # fmt: skip
    p.add_argument("--list", action="store_true", help="list the generators and their parameters")
    p.set_defaults(run=run)


def describe_param(p: Param) -> str:
    kind = {int: "integer", float: "number", bool: "true|false", str: "text"}[p.kind]
    fmt = (lambda x: str(int(x))) if p.kind is int else (lambda x: f"{x:g}")
    lo = "" if p.min is None else fmt(p.min)
    hi = "" if p.max is None else fmt(p.max)
    limits = f", {lo}..{hi}" if (lo or hi) else ""
    doc = f": {p.doc}" if p.doc else ""
    return f"{p.name} ({kind}, default {p.default}{limits}){doc}"


def list_generators() -> str:
    register_all()
    lines = []
    for title, registry in (("texture generators", TEXTURES), ("cube-map generators", CUBEMAPS)):
        lines.append(f"{title}:")
        for name in registry.names():
            gen = registry.get(name)
            assert gen is not None
            lines.append(f"  {name} — {gen.doc}")
            for p in gen.params:
                lines.append(f"      {describe_param(p)}")
    return "\n".join(lines)


def find_generator(type_name: str) -> tuple[Generator, bool]:
    """The generator called ``type_name`` and whether it makes a cube map."""
    register_all()
    gen = TEXTURES.get(type_name)
    if gen is not None:
        return gen, False
    gen = CUBEMAPS.get(type_name)
    if gen is not None:
        return gen, True
    raise A4Error(
        f"unknown generator type {type_name!r}; texture generators: "
        f"{', '.join(TEXTURES.names())}; cube-map generators: {', '.join(CUBEMAPS.names())}"
    )


def parse_params(gen: Generator, settings: list[str], size: int | None) -> dict[str, Any]:
    """``NAME=VALUE`` strings (and ``--size``) → validated parameters, each through Param.parse."""
    items = []
    for text in settings:
        name, sep, value = text.partition("=")
        if not sep or not name.strip():
            raise A4Error(f"--set {text!r}: expected NAME=VALUE, e.g. --set resolution=10")
        items.append((name.strip(), value, f"--set {text}"))
    if size is not None:
        items.append(("size", str(size), f"--size {size}"))
    params: dict[str, Any] = {}
    for name, value, origin in items:
        param = gen.param(name)
        if param is None:
            known = "; ".join(describe_param(p) for p in gen.params) or "none"
            raise A4Error(
                f"{origin}: {gen.name} has no parameter {name!r}; its parameters are: {known}"
            )
        if name in params:
            raise A4Error(f"{origin}: {name} is given twice; give it once")
        try:
            params[name] = param.parse(value)
        except ValueError as exc:
            raise A4Error(f"{origin}: {name} of {gen.name} {exc}") from None
    return params


def cube_cross(faces: np.ndarray) -> np.ndarray:
    """(6, S, S, 4) faces → (3S, 4S, 4) horizontal cross, empty cells transparent black."""
    size = faces.shape[1]
    out = np.zeros((3 * size, 4 * size, 4), np.uint8)
    for layer, (row, col) in enumerate(CROSS_CELLS):
        out[row * size : (row + 1) * size, col * size : (col + 1) * size] = faces[layer]
    return out


def generate_image(type_name: str, settings: list[str], size: int | None = None) -> np.ndarray:
    """The PNG image (row 0 at the top) that ``a4wgpu texgen`` writes."""
    gen, is_cube = find_generator(type_name)
    result = gen(**parse_params(gen, settings, size))
    if is_cube:
        return cube_cross(result)
    return np.ascontiguousarray(result[::-1])  # row 0 = v = 0 is the bottom of the picture


def run(args: argparse.Namespace) -> int:
    if args.list:
        print(list_generators())
        return 0
    if not args.type:
        raise A4Error("name a generator TYPE (see a4wgpu texgen --list)")
    if not args.output:
        raise A4Error("give the output file with -o OUT.png")
    (out,) = output_targets("-o", args.output, [Path(args.type)], ".png")
    check_writable([out], "-o")
    image = busy(f"texgen {args.type}", lambda: generate_image(args.type, args.params, args.size))
    path = write_png(out, image)
    print(f"{path}  ({image.shape[1]}x{image.shape[0]}, {args.type})")
    return 0
