"""The WGSL backend: hand-written shaders from ``wgsl/`` with generated providers."""

from __future__ import annotations

import re
from collections.abc import Hashable
from pathlib import Path
from typing import Any

from ..errors import ShaderError
from ..shaders.preprocess import Origin
from ..shaders.sources import content_version, source_dir
from ..shaders.variants import Variant
from ..shaders.wgsl import assemble_wgsl, assemble_wgsl_mapped, scan_wgsl, wgsl_shader_path


class WgslBackend:
    name = "wgsl"

    def scan_source(self, shader: str, shader_file: Path | None, flags: frozenset[str]) -> str:
        if shader_file is not None and shader_file.suffix.casefold() != ".wgsl":
            raise ShaderError(
                f"user shader {shader!r} is GLSL 1.20 ({shader_file.name} + "
                f"{shader_file.with_suffix('.frag').name}), which the wgsl backend cannot run; "
                "render it with --backend glsl, compare it with the built-in WGSL through "
                f"--backends glsl:{shader_file.parent},wgsl, or write a .wgsl twin",
                file=shader_file,
            )
        return scan_wgsl(shader, shader_file, flags)

    def source_text(self, variant: Variant) -> str:
        return assemble_wgsl(variant)

    def source_version(self, variant: Variant) -> Hashable:
        """What the variant's module is built from, besides the variant: the contents of its
        shader file and of the chunks it may include (without assembling them)."""
        chunks = sorted((source_dir("wgsl") / "chunks").glob("*.wgsl"))
        return content_version([wgsl_shader_path(variant.shader, variant.shader_file), *chunks])

    def create_modules(self, device: Any, variant: Variant) -> tuple[Any, str, Any, str]:
        code, origins = assemble_wgsl_mapped(variant)
        try:
            module = device.create_shader_module(label=f"{variant.shader}.wgsl", code=code)
        except Exception as exc:  # wgpu.GPUValidationError, formatted with line:col
            raise wgsl_error(str(exc), variant, origins) from None
        return module, "vs_main", module, "fs_main"


# naga points at the assembled module: "┌─ wgsl:190:36".
_LOCATION = re.compile(r"wgsl:(\d+):(\d+)")


def wgsl_error(message: str, variant: Variant, origins: list[Origin]) -> ShaderError:
    """naga's message, located at the file and line a person wrote (chunk or shader)."""
    found = _LOCATION.search(message)
    if found and 1 <= int(found.group(1)) <= len(origins):
        file, line = origins[int(found.group(1)) - 1]
        column = int(found.group(2))
        detail = message[message.find("error:") + 6 :].strip() if "error:" in message else message
        return ShaderError(
            f"WGSL error in the {variant.shader} shader: {detail}\n"
            f"(variant {variant.key}; assembled line {found.group(1)})",
            file=file,
            line=line,
            column=column,
        )
    path = wgsl_shader_path(variant.shader, variant.shader_file)
    return ShaderError(
        f"WGSL compilation failed for the assembled {variant.shader} shader "
        f"(variant {variant.key}):\n{message}",
        file=path,
    )


WGSL = WgslBackend()
