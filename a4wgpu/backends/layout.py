"""What a variant's pipeline streams, binds and draws into: the vertex arrays of its
attributes, the entries of its material group, the target and depth formats — shared by the
GPU renderer and the exported web page."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..resources.mesh import Mesh
from ..resources.uv_frame import uv_derivatives
from ..shaders.attributes import ATTRIBUTES
from ..shaders.providers import MATERIAL_UNIFORM_BINDING, SAMPLER_BINDING, TEXTURE_BINDINGS
from ..shaders.variants import Variant

DEPTH_FORMAT = "depth32float"
#: Render-target formats: bytes per pixel and the numpy type they read back as.
TARGET_FORMATS = {
    "rgba8unorm": (4, np.uint8),
    "rgba16float": (8, np.float16),
    "rgba32float": (16, np.float32),
}


def vertex_arrays(mesh: Mesh, attributes: tuple[str, ...]) -> list[np.ndarray]:
    """The contiguous float32 vertex arrays of ``attributes`` (a variant's vertex layout), in
    that order, each read from the mesh array its ``Attribute.source`` names: what the GPU
    backends upload and the exported web page carries."""
    sources = {ATTRIBUTES[a].source for a in attributes}
    named = {s: getattr(mesh, s) for s in sources if s in Mesh.__dataclass_fields__}
    if sources & {"dpdu", "dpdv"}:
        named["dpdu"], named["dpdv"] = uv_derivatives(mesh)
    return [np.ascontiguousarray(named[ATTRIBUTES[a].source], dtype=np.float32) for a in attributes]


def material_bindings(variant: Variant) -> list[dict[str, Any]]:
    """Group 2 of a variant as ``{"binding", "type"}`` entries: the uniform block where the
    shader reads it, the sampler when a texture is bound, and a ``2d``/``cube`` texture per
    textured slot — the layout of the renderer's bind group and of the exported web page's."""
    entries: list[dict[str, Any]] = []
    if variant.material_uniform:
        entries.append({"binding": MATERIAL_UNIFORM_BINDING, "type": "uniform"})
    if variant.texture_slots:
        entries.append({"binding": SAMPLER_BINDING, "type": "sampler"})
    for slot, kind in variant.providers:
        if kind != "constant":
            entries.append(
                {"binding": TEXTURE_BINDINGS[slot], "type": "cube" if kind == "cube" else "2d"}
            )
    return entries


def material_layout_entries(variant: Variant, visibility: int) -> list[dict[str, Any]]:
    """The material group's bind-group-layout entries (``material_bindings`` as wgpu takes
    them), visible to the stages in ``visibility``."""
    layouts = {
        "uniform": {"buffer": {"type": "uniform"}},
        "sampler": {"sampler": {"type": "filtering"}},
        "2d": {"texture": {"sample_type": "float", "view_dimension": "2d"}},
        "cube": {"texture": {"sample_type": "float", "view_dimension": "cube"}},
    }
    return [
        {"binding": e["binding"], "visibility": visibility, **layouts[e["type"]]}
        for e in material_bindings(variant)
    ]
