"""The vertex attributes (docs/design.md §3), stated once: name, WGSL type, vertex format,
stride, the flag that streams it and the mesh array it is read from.

Everything else is derived from ``ATTRIBUTES``: which attributes a variant streams and in what
order (``streamed``; the order is the shader location), the WGSL ``VertexInput`` struct
(``#include <vertex_input>``, ``wgsl_vertex_input``), the GLSL translator's ``layout(location=N)``
(the index in ``Variant.attributes``), the GPU renderer's and the web page's vertex buffer
layouts and the arrays uploaded (``backends/frame.py``, ``backends/layout.py``).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass


@dataclass(frozen=True)
class Attribute:
    """One vertex attribute of the shader interface."""

    name: str
    wgsl_type: str
    format: str  # the WebGPU vertex format of its buffer
    stride: int  # bytes per vertex
    when: str = ""  # the variant flag that streams it ("!FLAG": unless FLAG); "" always
    source: str = ""  # the mesh array (``Mesh`` field or uv-frame derivative) it is read from
    note: str = ""  # a comment for the generated struct

    def streamed(self, flags: Iterable[str]) -> bool:
        """Whether a variant with ``flags`` streams this attribute."""
        if not self.when:
            return True
        return (self.when.lstrip("!") in set(flags)) != self.when.startswith("!")


#: In shader-location order: a variant streams the attributes its flags select, in this order.
ATTRIBUTES: dict[str, Attribute] = {
    a.name: a
    for a in (
        Attribute("vPosition", "vec4<f32>", "float32x3", 12, source="positions",
                  note="fed by float32x3: w reads as 1"),
        Attribute("vNormal", "vec3<f32>", "float32x3", 12, "!NO_NORMAL", "normals"),
        Attribute("vUV", "vec2<f32>", "float32x2", 8, "!NO_UV", "uvs"),
        Attribute("vTangent", "vec4<f32>", "float32x4", 16, "TANGENTS", "tangents",
                  "xyz tangent along +u, w = handedness"),
        # DispMapped +DISPLACED_NORMALS: ∂P/∂u, ∂P/∂v with their lengths (resources/uv_frame.py)
        Attribute("vDPdu", "vec3<f32>", "float32x3", 12, "DISPLACED_NORMALS", "dpdu"),
        Attribute("vDPdv", "vec3<f32>", "float32x3", 12, "DISPLACED_NORMALS", "dpdv"),
    )
}  # fmt: skip


def streamed(flags: Iterable[str]) -> tuple[str, ...]:
    """The attributes a variant with ``flags`` streams, in shader-location order."""
    flags = frozenset(flags)
    return tuple(name for name, a in ATTRIBUTES.items() if a.streamed(flags))


def wgsl_vertex_input(attributes: tuple[str, ...]) -> str:
    """The WGSL ``VertexInput`` struct of ``attributes``: location = position in the tuple."""
    lines = ["struct VertexInput {"]
    for location, name in enumerate(attributes):
        a = ATTRIBUTES[name]
        note = f"  // {a.note}" if a.note else ""
        lines.append(f"    @location({location}) {name}: {a.wgsl_type},{note}")
    return "\n".join([*lines, "};"]) + "\n"
