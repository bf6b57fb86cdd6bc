"""The GLSL backend: ``glsl_ref/`` GLSL 1.20, translated to Vulkan GLSL 450, compiled by naga.

It shares the WGSL backend's buffers, bind groups and pipeline state (``gpu.py``); only the
shader modules differ.  naga's GLSL front end reports errors as Rust debug text with byte
offsets into the 450 text; they are mapped back through the translation's source map to the
original 1.20 file, line and column.
"""

from __future__ import annotations

import logging
import re
import threading
import warnings
from collections.abc import Hashable
from functools import cache, lru_cache
from pathlib import Path
from typing import Any

from ..errors import A4Warning, ShaderError
from ..shaders.glsl import (
    Source,
    Translation,
    glsl_shader_paths,
    load_sources,
    scan_glsl,
    translate_program,
)
from ..shaders.glsl.glslang import glslang_executable
from ..shaders.glsl.placement import place_operation
from ..shaders.sources import content_version
from ..shaders.variants import Variant

# wgpu-py takes a string as GLSL when it starts with '#version' and reads the stage from the
# label ("comp" checked before "vert" before "frag"), so the label must not hold a shader name
# (a user shader called "Invert" or "Composite" would pick the wrong stage).
_LABELS = {"vertex": "glsl vert", "fragment": "glsl frag"}
_SPAN = re.compile(r"Error \{ kind: (.*?), meta: Span \{ start: (\d+), end: (\d+) \} \}")
_OPERATION = re.compile(
    r"Operation (\w+) can't work with \[\d+\] \(of type (\w+)\) and \[\d+\] \(of type (\w+)\)"
)
_FUNCTION = re.compile(r"Function \[\d+\] '([^']+)' is invalid")


def translate_variant(variant: Variant) -> tuple[Translation, Translation]:
    """The translated (vertex, fragment) stages of ``variant``.

    The files are read on every call and the translation is cached by their text, so an edited
    shader (a viewer's live reload) is translated again and an unchanged one is not."""
    vert, frag = load_sources(variant.shader, variant.shader_file)
    reference = glslang_executable()  # in the key: a verdict depends on who gave it
    return _translate(variant, vert.name, vert.text, frag.name, frag.text, reference)


@lru_cache(maxsize=128)
def _translate(
    variant: Variant,
    vert_name: str,
    vert_text: str,
    frag_name: str,
    frag_text: str,
    reference: str | None,
) -> tuple[Translation, Translation]:
    return translate_program(
        Source(vert_name, vert_text, Path(vert_name)),
        Source(frag_name, frag_text, Path(frag_name)),
        attributes=variant.attributes,
        providers=variant.providers,
        flags=variant.flags,
    )


class GlslBackend:
    name = "glsl"

    def scan_source(self, shader: str, shader_file: Path | None, flags: frozenset[str]) -> str:
        return scan_glsl(shader, shader_file, flags)

    def source_version(self, variant: Variant) -> Hashable:
        """What the variant's modules are built from, besides the variant: the contents of its
        two files and the glslang that checks them (without translating them)."""
        paths = glsl_shader_paths(variant.shader, variant.shader_file)
        return (content_version(paths), glslang_executable())

    def source_text(self, variant: Variant) -> str:
        vs, fs = translate_variant(variant)
        return f"// ----- vertex stage -----\n{vs.text}\n// ----- fragment stage -----\n{fs.text}"

    def create_modules(self, device: Any, variant: Variant) -> tuple[Any, str, Any, str]:
        stages = translate_variant(variant)
        modules = [compile_stage(device, tr, variant) for tr in stages]
        for tr in stages:
            for warning in tr.warnings:
                # Scene warnings' category: the command line prints each once per command as
                # "a4wgpu: warning: …"; an API caller filters or records them as it likes.
                warnings.warn(A4Warning(warning), stacklevel=2)
        return modules[0], "main", modules[1], "main"


#: Stack for naga's GLSL front end, which recurses once per nesting level of an expression
#: (and per term of a long ``a + b + …`` chain): on the main thread's 8 MiB it overflows
#: (SIGSEGV, no message) near 4 000 levels, which glslangValidator accepts.  Only the pages
#: touched are committed.
NAGA_STACK_BYTES = 512 * 1024 * 1024


def compile_stage(device: Any, tr: Translation, variant: Variant | None = None) -> Any:
    """naga's shader module of a translated stage; its errors as a ShaderError at the 1.20
    file:line:col.  naga runs on a thread with ``NAGA_STACK_BYTES`` of stack."""
    _quiet_naga_thread()
    outcome: list[Any] = []

    def create() -> None:
        try:
            outcome.append(device.create_shader_module(label=_LABELS[tr.stage], code=tr.text))
        except Exception as exc:  # wgpu.GPUValidationError
            outcome.append(exc)

    with _STACK_LOCK:  # stack_size applies to threads started after it: set, start, restore
        previous = threading.stack_size(NAGA_STACK_BYTES)
        try:
            worker = threading.Thread(target=create, name=_NAGA_THREAD)
            worker.start()
        finally:
            threading.stack_size(previous)
    worker.join()
    if isinstance(outcome[0], Exception):
        raise naga_error(tr, str(outcome[0]), variant) from None
    return outcome[0]


_STACK_LOCK = threading.Lock()
_NAGA_THREAD = "a4wgpu-naga"


@cache
def _quiet_naga_thread() -> None:
    """naga logs a rejected module's Rust debug text ("Matrix component[0] type Value(…)") on
    wgpu's logger before raising; the ShaderError says it in GLSL terms at the file's line, so
    drop what the naga thread logs.  (After wgpu's import, which installs its own logger.)"""
    logging.getLogger("wgpu").addFilter(lambda record: record.threadName != _NAGA_THREAD)


def naga_error(tr: Translation, message: str, variant: Variant | None = None) -> ShaderError:
    """A naga error on translated text ``tr``, reported at the original 1.20 file:line:col."""
    data = tr.text.encode("utf-8")
    found = []
    for m in _SPAN.finditer(message):
        kind, start = m.group(1), int(m.group(2))
        out_pos = len(data[:start].decode("utf-8", errors="ignore"))
        found.append((_describe(kind), tr.source_map.locate(out_pos)))
    whole_file = False
    if not found:  # a validation error after parsing: no span; name the function when we can
        fn = _FUNCTION.search(message)
        tok = tr.functions.get(fn.group(1)) if fn else None
        detail = _validation_detail(message)
        op = _operation(message)
        if tok is not None and fn is not None and op is not None:  # the operator itself
            body = tr.bodies.get(fn.group(1), [])
            tok = place_operation(body, tr.types, tr.returns, *op) or tok
        if fn and tok is None:
            detail = f"in function {fn.group(1)}: {detail}"
        loc = (tok.src, tok.pos) if tok is not None else None
        whole_file = loc is None
        found.append((detail, loc))
    lines = []
    first: tuple[Source, int] | None = None
    for detail, loc in found:
        if loc is None:
            where = "" if whole_file else " (in code the translator generated)"
            lines.append(f"{tr.source.name}: {tr.stage} stage{where}: {detail}")
            continue
        src, pos = loc
        first = first or loc
        line, col = src.line_col(pos)
        text = src.line_text(line)
        lines.append(f"{src.name}:{line}:{col}: {detail}")
        lines.append(f"    {text.rstrip()}")
        lines.append("    " + _caret(text, col))
    where = f" (variant {variant.key})" if variant is not None else ""
    err_src = first[0] if first else tr.source
    err = ShaderError(
        f"naga rejected the translated {tr.stage} shader{where}:\n" + "\n".join(lines)
        + "\n(`a4wgpu translate FILE` prints the translated text)",
        file=None,
    )  # fmt: skip
    err.file = str(err_src.path or err_src.name)
    if first is not None:
        err.line, err.column = first[0].line_col(first[1])  # type: ignore[attr-defined]
    return err


def _operation(message: str) -> tuple[str, str, str] | None:
    """(naga's operation, left type, right type) in GLSL terms of a binary operation naga
    refused, or None."""
    m = re.search(r"Operation (\w+) can't work with \[\d+\] \(of type (.+?)\) and \[\d+\] "
                  r"\(of type (.+?)\)\s*$", message, re.M)  # fmt: skip
    if m is None:
        return None
    return m.group(1), _glsl_terms(m.group(2)), _glsl_terms(m.group(3))


def _caret(text: str, col: int) -> str:
    # keep tabs so the caret lines up under the column
    return "".join(c if c == "\t" else " " for c in text[: col - 1]) + "^"


def _unmangle(text: str) -> str:
    return re.sub(r"\ba4_FragColor\b", "gl_FragColor", re.sub(r"\ba4_(\w+)", r"\1", text))


def _describe(kind: str) -> str:
    """naga's Rust debug ``kind`` as a sentence."""
    m = re.fullmatch(r'SemanticError\("(.*)"\)', kind)
    if m:
        return _unmangle(m.group(1).replace("\\'", "'"))
    m = re.fullmatch(r'UnknownVariable\("(.*)"\)', kind)
    if m:
        return f"unknown variable {_unmangle(m.group(1))!r}"
    m = re.fullmatch(r'UnknownType\("(.*)"\)', kind)
    if m:
        return f"unknown type {_unmangle(m.group(1))!r}"
    m = re.fullmatch(r"InvalidToken\((.*), \[(.*)\]\)", kind)
    if m:
        got = _token_text(m.group(1))
        expected = [_token_text(t) for t in re.findall(r"Token\((\w+)", m.group(2))]
        text = f"unexpected {got}" + (f" (expected {' or '.join(expected)})" if expected else "")
        if "';'" in expected:  # naga stops at the token after the missing ';'
            text += "; is a ';' missing before it?"
        return text
    m = re.fullmatch(r"EndOfFile", kind)
    if m:
        return "unexpected end of file"
    return _unmangle(kind)


_PUNCT = {
    "Semicolon": "';'", "Comma": "','", "LeftParen": "'('", "RightParen": "')'",
    "LeftBrace": "'{'", "RightBrace": "'}'", "LeftBracket": "'['", "RightBracket": "']'",
    "Dot": "'.'", "Assign": "'='", "Colon": "':'",
}  # fmt: skip


def _token_text(tok: str) -> str:
    m = re.fullmatch(r'Identifier\("(.*)"\)', tok)
    if m:
        return f"identifier {_unmangle(m.group(1))!r}"
    if tok.startswith("TypeName("):
        return "type name"
    m = re.fullmatch(r"(?:Int|Float|Bool)Constant\((.*)\)", tok)
    if m:
        return f"constant {m.group(1)}"
    inner = re.fullmatch(r"Token\((.*)\)", tok)
    name = inner.group(1) if inner else tok
    return _PUNCT.get(name, name)


def _validation_detail(message: str) -> str:
    notes = [ln.strip()[2:] for ln in message.splitlines() if ln.strip().startswith("= ")]
    head = next((ln.strip() for ln in message.splitlines() if "error" in ln.lower()), "")
    return _glsl_terms(_unmangle("; ".join(notes) or head or message.strip().splitlines()[-1]))


_SIZES = {"Bi": 2, "Tri": 3, "Quad": 4}
_KINDS = {"Float": "", "Sint": "i", "Uint": "u", "Bool": "b"}
_SCALARS = {"Float": "float", "Sint": "int", "Uint": "uint", "Bool": "bool"}
_OPERATORS = {
    "Add": "+", "Subtract": "-", "Multiply": "*", "Divide": "/", "Modulo": "%", "Equal": "==",
    "NotEqual": "!=", "Less": "<", "LessEqual": "<=", "Greater": ">", "GreaterEqual": ">=",
    "LogicalAnd": "&&", "LogicalOr": "||",
}  # fmt: skip


def _glsl_terms(text: str) -> str:
    """naga's IR wording (``Vector { size: Quad, scalar: ... }``, ``Expression [13]``) in GLSL
    terms, for the errors glslangValidator did not catch first (or where it is not installed)."""
    scalar = r"Scalar \{ kind: (\w+), width: \d+ \}"
    text = re.sub(
        r"Vector \{ size: (\w+), scalar: " + scalar + r" \}",
        lambda m: f"{_KINDS.get(m.group(2), '')}vec{_SIZES.get(m.group(1), '?')}",
        text,
    )
    text = re.sub(
        r"Matrix \{ columns: (\w+), rows: (\w+), scalar: " + scalar + r" \}",
        lambda m: (
            f"mat{_SIZES.get(m.group(1))}"
            if m.group(1) == m.group(2)
            else f"mat{_SIZES.get(m.group(1))}x{_SIZES.get(m.group(2))}"
        ),
        text,
    )
    text = re.sub(scalar, lambda m: _SCALARS.get(m.group(1), m.group(1)), text)  # fmt: skip
    m = _OPERATION.search(text)
    if m:
        op = _OPERATORS.get(m.group(1), m.group(1))
        return (f"type mismatch: {m.group(2)} {op} {m.group(3)} is not defined in GLSL; convert "
                "one side so the types fit, e.g. a swizzle (.xyz) or a constructor "
                "(vec4(v, 1.0))")  # fmt: skip
    if re.fullmatch(r"The type of \[\d+\] doesn't match the type stored in \[\d+\]", text):
        return (
            "in this function a value of another type is assigned or initialised (GLSL "
            "converts only int to float by itself); use a constructor (vec3(...)) or a swizzle"
            " (or, where a whole array is copied to or from an array member of a struct, which "
            "naga cannot take, copy it element by element)"
        )
    return re.sub(r"^Expression \[\d+\] is invalid; ", "", text)


GLSL = GlslBackend()
