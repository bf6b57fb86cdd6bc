"""Tint as a second WGSL gate: every module the package can assemble, compiled in Chromium.

naga (wgpu 0.32) does not enforce WGSL's uniformity rules in fragment shaders (wgpu issue
4369): a ``textureSample`` or ``dpdx`` in non-uniform control flow compiles here and is an
error in Chrome's Tint.  This module lists every WGSL module the package can build —
:func:`package_modules`: each built-in shader × every provider combination × every flag a
material can turn on (derived through the real ``derive_variant``), the same with the
pre-guard lighting chunk that ``stability.render_with_lighting`` pastes in, the probe and
stability compute modules, the window's blit shader — and :func:`compile_modules` compiles a
batch of them in one page of one browser, builds their pipelines, and reports every error and
warning of ``getCompilationInfo()`` and of validation, at the file and line a person wrote.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import A4Error
from ..scene.model import SHADERS, CubeMapDecl, Input, MaterialDecl, Origin
from ..shaders.attributes import ATTRIBUTES
from ..shaders.preprocess import preprocess_mapped
from ..shaders.sources import read_source, source_dir
from ..shaders.variants import Variant, derive_variant
from ..shaders.wgsl import assemble_wgsl_mapped, scan_wgsl, wgsl_providers, wgsl_shader_path
from .chromium import Browser, BrowserError

_COMPUTE = re.compile(r"@compute\b[^;{]*?\bfn\s+([A-Za-z_]\w*)")
_DIRECTIVE = re.compile(r"^\s*#(include|if)\b", re.M)


@dataclass(frozen=True)
class WgslModule:
    """One module to compile: its text, where each line came from, and its pipelines."""

    name: str
    code: str
    origins: tuple[tuple[str, int], ...] = ()  # per line: (file, line) a person wrote
    attributes: tuple[str, ...] | None = None  # vertex attributes of vs_main/fs_main, if any
    depth: bool = True  # the render pipeline has the renderer's depth32float attachment
    compute: tuple[str, ...] = ()  # compute entry points

    def payload(self) -> dict[str, Any]:
        """What ``page/tint.js`` takes for this module (JSON-able)."""
        render = None
        if self.attributes is not None:
            render = [
                {"format": ATTRIBUTES[a].format, "stride": ATTRIBUTES[a].stride}
                for a in self.attributes
            ]
        return {
            "name": self.name,
            "code": self.code,
            "render": render,
            "depth": self.depth,
            "compute": list(self.compute),
        }

    def locate(self, line: int) -> tuple[str, int]:
        """(file, line) of assembled line ``line`` (1-based)."""
        if 1 <= line <= len(self.origins):
            return self.origins[line - 1]
        return (self.name, line)


@dataclass(frozen=True)
class Message:
    """One compiler or validation message, at the file and line a person wrote."""

    kind: str  # "error" | "warning" | "info" | "validation"
    file: str
    line: int
    column: int
    text: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.column}" if self.line else self.file
        return f"{where}: {self.kind}: {self.text}"


@dataclass
class Report:
    """What the browser said about one module."""

    module: WgslModule
    messages: list[Message] = field(default_factory=list)

    @property
    def problems(self) -> list[Message]:
        """Errors, warnings and validation errors: anything that fails the gate."""
        return [m for m in self.messages if m.kind != "info"]

    @property
    def ok(self) -> bool:
        return not self.problems


class _AnyScene:
    """derive_variant asks a scene only for its cube map and its light count: say there is one
    cube map and three lights."""

    environment = CubeMapDecl("gate", Origin("<gate>"), directory=Path("."))
    lights = (None, None, None)


def _materials(shader: str, shader_file: Path | None) -> list[MaterialDecl]:
    """One material per combination of the options that select a variant."""
    out = []
    for kinds in itertools.product((False, True), repeat=3):
        inputs = {
            slot: Input(texture=f"t{slot}") if textured else Input(color=(128, 128, 255, 255))
            for slot, textured in zip(("diffuse", "normal", "specular"), kinds)
        }
        for space, displaced in itertools.product(("object", "tangent"), (False, True)):
            out.append(
                MaterialDecl(
                    "gate",
                    Origin("<gate>"),
                    shader=shader,
                    normal_space=space,
                    displaced_normals=displaced,
                    shader_file=shader_file,
                    **inputs,
                )
            )
    return out


def shader_variants(shader: str, shader_file: Path | None = None) -> list[Variant]:
    """Every variant the package can build of ``shader``: all provider combinations (texture
    or constant per called slot) × the flags a material can turn on, through derive_variant."""
    seen: dict[Variant, None] = {}
    for material in _materials(shader, shader_file):
        seen.setdefault(derive_variant(_AnyScene(), material, "wgsl", scan_wgsl))  # type: ignore[arg-type]
    return list(seen)


def _variant_module(variant: Variant, lighting: str | None = None, tag: str = "") -> WgslModule:
    if lighting is None:
        code, origins = assemble_wgsl_mapped(variant)
    else:
        path = wgsl_shader_path(variant.shader, variant.shader_file)
        generated = {"providers": wgsl_providers(variant), "lighting": lighting}
        code, origins = preprocess_mapped(
            path, source_dir("wgsl") / "chunks", variant.flags, generated
        )
    name = variant.key.split(" attrs=")[0] + tag
    return WgslModule(name, code, tuple(origins), attributes=variant.attributes)


def _compute_module(name: str, path: Path) -> WgslModule:
    wgsl = source_dir("wgsl")
    code, origins = preprocess_mapped(path, wgsl / "chunks", frozenset())
    return WgslModule(name, code, tuple(origins), compute=tuple(_COMPUTE.findall(code)))


def package_modules() -> list[WgslModule]:
    """Every WGSL module the package can assemble (see the module docstring)."""
    from ..diagnostics.stability import legacy_lighting_chunk
    from ..viewer.present import BLIT_WGSL

    modules = []
    legacy = legacy_lighting_chunk()
    for shader in SHADERS:
        for variant in shader_variants(shader):
            plain = _variant_module(variant)
            modules.append(plain)
            pre_guard = _variant_module(variant, legacy, " (pre-guard lighting)")
            if pre_guard.code != plain.code:  # the shader includes the lighting chunk
                modules.append(pre_guard)
    wgsl = source_dir("wgsl")
    probes = wgsl / "probes" / "terms.wgsl"
    modules.append(_compute_module("probes (wgsl/probes/terms.wgsl)", probes))
    modules.append(
        _compute_module(
            "stability probes (wgsl/stability/probe.wgsl)", wgsl / "stability" / "probe.wgsl"
        )
    )
    blit_origin = tuple(
        ("a4wgpu/viewer/present.py BLIT_WGSL", i) for i in range(1, BLIT_WGSL.count("\n") + 2)
    )
    modules.append(
        WgslModule(
            "window blit (a4wgpu/viewer/present.py)",
            BLIT_WGSL,
            blit_origin,
            attributes=(),
            depth=False,
        )
    )
    return modules


def user_modules(path: Path) -> list[WgslModule]:
    """The modules of a user's ``.wgsl`` file.

    A shader written for a4wgpu (it uses ``#include``/``#if`` or calls a provider such as
    ``getDiffuseColor``) is assembled like a built-in one, in every variant a material can
    ask for, and its render pipeline is built with the renderer's vertex layout.  Any other
    file is compiled as it stands, with a pipeline for each ``@compute`` entry point.
    """
    path = Path(path)
    if path.suffix != ".wgsl":
        raise A4Error("check-wgsl takes a .wgsl file (WGSL source)", file=path)
    text = read_source(path)
    from ..shaders.providers import called_providers

    if _DIRECTIVE.search(text) or called_providers(text):
        # Lines of the file are named as the user named it, as for a plain file.
        resolved, given = str(path.resolve()), str(path)
        return [
            dataclasses.replace(
                m, origins=tuple((given if f == resolved else f, n) for f, n in m.origins)
            )
            for m in (_variant_module(v) for v in shader_variants(path.stem, path.resolve()))
        ]
    origins = tuple((str(path), i) for i in range(1, text.count("\n") + 2))
    return [WgslModule(str(path), text, origins, compute=tuple(_COMPUTE.findall(text)))]


def compile_modules(modules: list[WgslModule], browser: Browser | None = None) -> list[Report]:
    """Compile ``modules`` in one page of Chromium (a fresh browser unless one is given)."""
    from .export import page_file  # export imports this module (through bundle)

    own = browser is None
    browser = browser or Browser()
    try:
        page = browser.new_page()
        with tempfile.TemporaryDirectory(prefix="a4wgpu-tint-") as folder:
            html = Path(folder) / "tint.html"
            script = page_file("tint.js")
            html.write_text(f"<!doctype html><meta charset=utf-8><script>{script}</script>")
            page.goto(html.as_uri())
            payload = json.dumps([m.payload() for m in modules])
            try:
                results = page.evaluate(f"window.a4wgpuCompile({payload})", timeout=120.0)
            finally:
                page.close()
    finally:
        if own:
            browser.close()
    return _reports(modules, results)


def _reports(modules: list[WgslModule], results: list[dict[str, Any]]) -> list[Report]:
    reports = []
    for module, result in zip(modules, results):
        if result["name"] != module.name:
            found, wanted = result["name"], module.name
            raise BrowserError(f"the gate page answered for {found!r}, not {wanted!r}")
        report = Report(module)
        for m in result["messages"]:
            file, line = module.locate(m["line"])
            report.messages.append(Message(m["type"], file, line, m["column"], m["text"]))
        for text in result["errors"]:
            file = module.origins[0][0] if module.origins else module.name
            report.messages.append(Message("validation", file, 0, 0, " ".join(text.split())))
        reports.append(report)
    for extra in results[len(modules) :]:  # errors the device raised outside any scope
        messages = [Message("validation", "(device)", 0, 0, e) for e in extra["errors"]]
        reports.append(Report(WgslModule(extra["name"], ""), messages))
    return reports
