"""A small line-based preprocessor for the WGSL chunks (WGSL has none).

``#include <name>`` pastes ``chunks/name.wgsl`` once (later includes of the same chunk are
skipped); ``#if FLAG`` / ``#if !FLAG`` / ``#else`` / ``#endif`` keep or drop lines by the
variant's flags.  A caller may supply text for an include name (``<providers>`` is generated);
``<uniforms>`` is always generated, from the interface description (``interface.py``), and
``<vertex_input>`` from the attribute table (``attributes.py``) for the flags.
Every output line remembers where it came from (file and line), so a compiler error in the
assembled module can be reported at the line a person wrote.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

from ..errors import ShaderError
from .attributes import streamed, wgsl_vertex_input
from .interface import wgsl_light_count, wgsl_uniforms
from .sources import read_source

_DIRECTIVE = re.compile(r"^\s*#(include|if|else|endif)\b\s*(.*?)\s*$")


Origin = tuple[str, int]  # (file, 1-based line) of one output line


def preprocess(
    path: Path,
    chunk_dir: Path,
    flags: frozenset[str],
    generated: Mapping[str, str] | None = None,
) -> str:
    """The text of ``path`` with includes expanded and conditionals resolved."""
    return preprocess_mapped(path, chunk_dir, flags, generated)[0]


def preprocess_mapped(
    path: Path,
    chunk_dir: Path,
    flags: frozenset[str],
    generated: Mapping[str, str] | None = None,
) -> tuple[str, list[Origin]]:
    """Like ``preprocess``, also returning the origin of each output line."""
    seen: set[str] = set()
    # ``<uniforms>`` is the interface's generated WGSL (a4wgpu/shaders/interface.py), and
    # ``<light_count>`` reads the uniform light count unless the caller fixes it; the
    # ``<vertex_input>`` struct holds the attributes the flags stream (Variant.attributes).
    defaults = {
        "uniforms": wgsl_uniforms(),
        "light_count": wgsl_light_count(None),
        "vertex_input": wgsl_vertex_input(streamed(flags)),
    }
    generated = {**defaults, **(generated or {})}
    lines = _expand(path, read_source(path), chunk_dir, flags, generated, seen)
    return "\n".join(text for text, _ in lines) + "\n", [origin for _, origin in lines]


def _expand(
    path: Path,
    text: str,
    chunk_dir: Path,
    flags: frozenset[str],
    generated: dict[str, str],
    seen: set[str],
) -> list[tuple[str, Origin]]:
    out: list[tuple[str, Origin]] = []
    stack: list[bool] = []  # for each open #if: is its current branch kept?
    for lineno, line in enumerate(text.splitlines(), 1):
        m = _DIRECTIVE.match(line)
        keep = all(stack)
        if m is None:
            if keep:
                out.append((line, (str(path), lineno)))
            continue
        kind, arg = m.groups()
        if kind == "if":
            name = arg.lstrip("!")
            if not name.isidentifier():
                raise ShaderError(f"#if needs a flag name, got {arg!r}", file=path, line=lineno)
            stack.append((name in flags) != arg.startswith("!"))
        elif kind == "else":
            if not stack:
                raise ShaderError("#else without #if", file=path, line=lineno)
            stack[-1] = not stack[-1]
        elif kind == "endif":
            if not stack:
                raise ShaderError("#endif without #if", file=path, line=lineno)
            stack.pop()
        elif keep:
            name = arg.strip('<>" ')
            if name in seen:
                continue
            seen.add(name)
            # Each pasted piece ends with a blank line, so the assembled text reads in sections.
            # Generated text is preprocessed like a chunk (its #if and #include resolved too).
            if name in generated:
                if generated[name].strip():
                    where = Path(f"<generated {name}>")
                    text = generated[name].rstrip("\n")
                    out += _expand(where, text, chunk_dir, flags, generated, seen)
                    out.append(("", (str(where), text.count("\n") + 2)))
                continue
            chunk = chunk_dir / f"{name}.wgsl"
            if not chunk.is_file():
                raise ShaderError(f"#include <{name}>: no chunk {chunk}", file=path, line=lineno)
            out += _expand(chunk, read_source(chunk), chunk_dir, flags, generated, seen)
            out.append(("", (str(chunk), 0)))
    if stack:
        raise ShaderError("#if without #endif", file=path)
    return out
