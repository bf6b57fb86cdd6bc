"""One module per subcommand of the ``a4wgpu`` command line; options shared by several."""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable
from pathlib import Path

from ..bundled import bundled_scenes, one_scene
from ..resources.lod import LOD_MODES
from ..scene.model import Scene
from ..scene.parser import load_scene
from ..scene.shader_files import expected_files


def parse_size(text: str) -> tuple[int, int]:
    """``800x600`` → (800, 600)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", text)
    if not m:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 800x600, got {text!r}")
    if min(int(m.group(1)), int(m.group(2))) < 1:
        raise argparse.ArgumentTypeError(
            f"width and height must be at least 1 pixel, such as 800x600, got {text!r}"
        )
    return int(m.group(1)), int(m.group(2))


def existing_folder(what: str) -> Callable[[str], str]:
    """An argparse type: the text of an existing folder, else an error (exit 2) that says
    what the option expects — a mistyped --shader-dir must not silently render built-ins."""

    def check(text: str) -> str:
        path = Path(text)
        if path.is_dir():
            return text
        state = "is a file, not a folder" if path.exists() else "does not exist"
        raise argparse.ArgumentTypeError(f"{text} {state}; give the folder that holds {what}")

    return check


def add_scene_options(parser: argparse.ArgumentParser, *, shader_dir: bool = True) -> None:
    """--asset-path and --shader-dir, for every command that loads scenes (``grade`` takes no
    --shader-dir: the submissions' shaders replace the built-in ones)."""
    parser.add_argument(
        "--asset-path", action="append", default=[], metavar="DIR",
        type=existing_folder("the scene's texture, mesh or cube-map files"),
        help="extra folder to look for texture/mesh/cube-map files (repeatable; also the "
        "A4WGPU_ASSET_PATH environment variable)",
    )  # fmt: skip
    if not shader_dir:
        return
    parser.add_argument(
        "--shader-dir", metavar="DIR",
        type=existing_folder(f"the user shaders ({expected_files('NAME')}, NAME a material "
                             "type; names compare case-insensitively)"),
        help="folder of user shaders NAME.wgsl or NAME.vert + NAME.frag, NAME a material type, "
        "compared case-insensitively (default: the scene's folder)",
    )  # fmt: skip


def add_gpu_options(parser: argparse.ArgumentParser, lod: str = "declared") -> None:
    """--lod and --adapter, for every command that renders on the GPU."""
    parser.add_argument(
        "--lod", choices=LOD_MODES, default=lod,
        help="mesh tessellation: as declared, or 'auto' — generated meshes tessellated for their "
        "size on screen (silhouettes within 0.25 px of the true surface, shading within 1/255 "
        f"of the declared mesh; default: {lod})",
    )  # fmt: skip
    parser.add_argument(
        "--adapter", default="lavapipe", metavar="lavapipe|gpu|NAME",
        help="Vulkan adapter: lavapipe (the CPU rasteriser, default), gpu (the first hardware "
        "GPU) or part of an adapter's name",
    )  # fmt: skip


def load(path: str | Path, args: argparse.Namespace) -> Scene:
    """The one scene ``path`` stands for (a file, a bundled name, a folder of one scene),
    loaded with the command's --asset-path and --shader-dir."""
    return load_scene(one_scene(path), asset_path=args.asset_path, shader_dir=args.shader_dir)


def list_scenes() -> str:
    """The bundled scenes, one a line: the name to give and the file it is."""
    return "\n".join(f"{p.stem:28s} {p}" for p in bundled_scenes())
