"""``a4wgpu stress --invariance [SCENE ...] [--backends LIST] [--size WxH[,WxH]]``.

Runs the invariance checks of :mod:`a4wgpu.diagnostics.invariance` on each scene (default: the
bundled ones) through each backend: the whole scene scaled, translated, rotated with its camera,
a light split in two, exposure traded against intensity, objects mirrored or reordered, unused
declarations added — each printed as Δ (1/255 steps of rgba8unorm) against the untransformed
render with its stated bound.  Exit code 1 when a check is over its bound or fails to render.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from .. import api  # api.render looked up at each call: the one place a test replaces
from ..bundled import scene_paths
from ..diagnostics import invariance
from ..io.progress import progress, write
from ..scene.model import Scene
from . import load


def run(args: argparse.Namespace, backends: list[str]) -> int:
    """The checks on ``args.cases`` (scene names or files) through ``backends``, at each of
    ``args.size`` (a list of sizes)."""
    paths = scene_paths(args.cases)
    sizes = args.size
    print(f"{'backend':6s} {'size':7s} {'scene':26s} {'check':22s} Δ against the untransformed "
          "render")  # fmt: skip
    bad = 0
    for path in progress(paths, desc="invariance"):
        scene = load(path, args)
        for size in sizes:
            for backend in backends:

                def draw(variant: Scene, at: tuple[int, int], backend: str = backend) -> np.ndarray:
                    return api.render(variant, at, backend=backend)

                for outcome in invariance.run_checks(scene, size, draw):
                    bad += not outcome.ok
                    where = f"{size[0]}x{size[1]}"
                    write(f"{backend:6s} {where:7s} {invariance.format_outcome(outcome)}")
    shown = ",".join(f"{w}x{h}" for w, h in sizes)
    checked = f"{len(paths)} scene(s), {shown}, backends {','.join(backends)}"
    if bad:
        print(f"{checked}: {bad} check(s) over their bound")
        print("a4wgpu: stress --invariance: a picture changed under a transformation that must "
              "not change it; see above", file=sys.stderr)  # fmt: skip
        return 1
    print(f"{checked}: every check within its bound")
    return 0
