"""``a4wgpu translate FILE``: the Vulkan GLSL 450 the glsl backend makes of a GLSL 1.20 shader.

Where Node.js and the npm package ``naga-wasm`` are installed (``npm install naga-wasm``, in
the working directory, the repository, globally, or a folder named by ``A4WGPU_NAGA_WASM``)
it also prints the WGSL that naga makes of the translated text.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from ..errors import A4Error
from ..shaders.glsl import read_glsl, scan_markers, scan_text, translate_program, translate_stage
from ..shaders.providers import TEXTURE_BINDINGS, called_providers
from ..shaders.variants import Variant
from ..web.naga_wasm import NAGA_WASM_ENV

_STAGE_OF = {".vert": "vertex", ".frag": "fragment"}
_NODE_SCRIPT = r"""
const [url, stage] = process.argv.slice(1);
const { parseGlsl, validate, writeWgsl } = await import(url);
const chunks = [];
for await (const c of process.stdin) chunks.push(c);
try {
  const module = parseGlsl(Buffer.concat(chunks).toString("utf8"), { stage });
  process.stdout.write(writeWgsl(module, validate(module), {}));
} catch (e) {
  process.stderr.write((e && (e.formatted || e.message)) || String(e));
  process.exit(1);
}
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "translate", help="print the Vulkan GLSL 450 made of a GLSL 1.20 shader",
        description="Translate FILE (NAME.vert, NAME.frag, or NAME for both; GLSL 1.20 as in "
        "the assignment) to the Vulkan GLSL 450 that the glsl backend hands to naga. With "
        "both files present, varyings get the locations of the pair. Where Node.js and the "
        "npm package naga-wasm are installed, also prints the WGSL naga makes of it.",
    )  # fmt: skip
    p.add_argument("file", metavar="FILE")
    p.add_argument(
        "--textures", default="", metavar="SLOTS",
        help="material inputs that are textures, e.g. diffuse,normal (default: constants)",
    )  # fmt: skip
    p.add_argument(
        "-D", "--define", action="append", default=[], metavar="FLAG",
        help="a variant flag such as TANGENTS or DISPLACED_NORMALS (repeatable)",
    )  # fmt: skip
    p.add_argument("--no-wgsl", action="store_true", help="do not try naga-wasm")
    p.add_argument(
        "--no-validate", action="store_true",
        help="only translate: do not compile the result with naga (no GPU device needed)",
    )  # fmt: skip
    p.set_defaults(run=run)


def _files(name: str) -> tuple[Path | None, Path | None, list[str]]:
    """(vert, frag, stages to print) for FILE."""
    path = Path(name)
    if path.suffix in _STAGE_OF:
        twin = path.with_suffix(".frag" if path.suffix == ".vert" else ".vert")
        pair = (path, twin) if path.suffix == ".vert" else (twin, path)
        vert, frag = (p if p.is_file() or p == path else None for p in pair)
        return vert, frag, [_STAGE_OF[path.suffix]]
    if path.suffix and path.is_file():  # README.md: a file, but not a shader stage
        raise A4Error(
            f"not a GLSL shader file (the suffix {path.suffix} is neither .vert nor .frag); "
            "give NAME.vert, NAME.frag, or NAME for both",
            file=path,
        )
    vert, frag = path.with_suffix(".vert"), path.with_suffix(".frag")
    if not vert.is_file() and not frag.is_file():
        raise A4Error(f"no {vert.name} or {frag.name} found", file=path.parent)
    return (
        vert if vert.is_file() else None,
        frag if frag.is_file() else None,
        [s for s, p in (("vertex", vert), ("fragment", frag)) if p.is_file()],
    )


def run(args: argparse.Namespace) -> int:
    vert, frag, stages = _files(args.file)
    sources = {
        stage: read_glsl(p) for stage, p in (("vertex", vert), ("fragment", frag)) if p is not None
    }
    flags = frozenset(args.define)
    textures = {s.strip() for s in args.textures.split(",") if s.strip()}
    bad = textures - set(TEXTURE_BINDINGS) - {"environment"}
    if bad:
        raise A4Error(f"--textures: unknown slot {sorted(bad)[0]!r}; use diffuse, specular, normal")
    text = "\n".join(scan_text(src, flags) for src in sources.values())
    text += "\n" + " ".join(scan_markers(text))
    providers = tuple(
        (slot, "cube" if slot == "environment" else "texture" if slot in textures else "constant")
        for slot in called_providers(text)
    )
    if "vTangent" in text:  # as derive_variant: a shader reading vTangent gets the tangents
        flags = flags | {"TANGENTS"}
    # the variant's vertex layout (locations), the same rule as for a scene's material
    variant = Variant("translate", "glsl", providers, flags)
    opts = {"attributes": variant.attributes, "providers": providers, "flags": flags}
    if len(sources) == 2:
        vs, fs = translate_program(sources["vertex"], sources["fragment"], **opts)
        results = {"vertex": vs, "fragment": fs}
    else:
        stage, src = next(iter(sources.items()))
        results = {stage: translate_stage(src, stage, **opts)}
    if not args.no_validate:  # naga validates as render would, with the same message
        from ..backends.device import get_device
        from ..backends.glsl import compile_stage

        device = get_device()
        for tr in results.values():
            compile_stage(device, tr, variant)
    for tr in results.values():
        for warning in tr.warnings:
            print(f"a4wgpu: warning: {warning}", file=sys.stderr)
    naga = None if args.no_wgsl else _naga_wasm()
    for stage in stages:
        tr = results[stage]
        print(f"// ===== {tr.source.name} → Vulkan GLSL 450 ({stage}) =====")
        print(tr.text, end="" if tr.text.endswith("\n") else "\n")
        if naga is not None:
            print(f"\n// ===== WGSL made by naga-wasm ({stage}) =====")
            print(_to_wgsl(naga, tr.text, stage))
    if naga is None and not args.no_wgsl:
        print(
            "a4wgpu: note: to also see the WGSL naga makes of this, install Node.js and run "
            f"'npm install naga-wasm' here (or point {NAGA_WASM_ENV} at its folder)",
            file=sys.stderr,
        )
    return 0


def _naga_wasm() -> tuple[str, Path] | None:
    """(node executable, naga-wasm's node entry point), or None when either is missing."""
    from ..web.naga_wasm import find_naga_wasm

    found = find_naga_wasm()
    return None if found is None else (found.node, found.entry)


def _to_wgsl(naga: tuple[str, Path], glsl: str, stage: str) -> str:
    node, entry = naga
    try:
        proc = subprocess.run(
            [node, "--input-type=module", "-e", _NODE_SCRIPT, entry.as_uri(), stage],
            input=glsl, capture_output=True, text=True, timeout=60, check=False,
        )  # fmt: skip
    except (OSError, subprocess.SubprocessError) as exc:
        return f"// naga-wasm could not run: {exc}"
    if proc.returncode != 0:
        return "// naga-wasm rejected the translated text:\n" + "\n".join(
            "// " + line for line in proc.stderr.strip().splitlines()
        )
    return proc.stdout.rstrip("\n")
