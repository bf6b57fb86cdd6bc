"""A small line-based preprocessor for the WGSL chunks (WGSL has none).

``#include <name>`` pastes ``chunks/name.wgsl`` once (later includes of the same chunk are
skipped); ``<folder/name>`` is ``folder/name.wgsl`` beside ``chunks/`` (``<providers/texture>``).
``#include <name> KEY=value …`` pastes a template: in that file's own lines each word ``KEY``
becomes ``value`` (the provider templates: ``GETTER=getDiffuseColor BINDING=1``); the same
template with the same values is pasted once, with others again.  ``#if FLAG`` / ``#if !FLAG``
/ ``#else`` / ``#endif`` keep or drop lines by the variant's flags.  The one template syntax of
the WGSL sources.  A caller may supply text for an include name (``<providers>`` is generated:
a list of template includes); ``<uniforms>`` is always generated, from the interface
description (``interface.py``), and ``<vertex_input>`` from the attribute table
(``attributes.py``) for the flags.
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
_INCLUDE = re.compile(r"<([\w/]+)>((?:\s+\w+=[\w.]+)*)")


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


def _parameters(path: Path, lineno: int, arg: str) -> tuple[str, dict[str, str]]:
    """(name, {KEY: value}) of an ``#include`` line's argument."""
    m = _INCLUDE.fullmatch(arg.strip())
    if m is None:
        raise ShaderError(
            f"#include needs <name> and optional KEY=value words, got {arg!r}", file=path,
            line=lineno,
        )  # fmt: skip
    values = dict(word.split("=") for word in m.group(2).split())
    return m.group(1), values


def _substitute(text: str, values: Mapping[str, str]) -> tuple[str, list[str]]:
    """``text`` with each word ``KEY`` of ``values`` replaced, and the KEYs it never uses (a
    misspelt parameter would otherwise pass unseen)."""
    unused = []
    for key, value in values.items():
        text, count = re.subn(rf"\b{key}\b", value, text)
        if not count:
            unused.append(key)
    return text, unused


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
            name, values = _parameters(path, lineno, arg)
            key = " ".join([name, *(f"{k}={v}" for k, v in values.items())])
            if key in seen:
                continue
            seen.add(key)
            # Each pasted piece ends with a blank line, so the assembled text reads in sections.
            # Generated text is preprocessed like a chunk (its #if and #include resolved too).
            if name in generated and not values:
                if generated[name].strip():
                    where = Path(f"<generated {name}>")
                    text = generated[name].rstrip("\n")
                    pasted = _expand(where, text, chunk_dir, flags, generated, seen)
                    out += pasted
                    if pasted and pasted[-1][0]:  # a list of includes ends with their blank
                        out.append(("", (str(where), text.count("\n") + 2)))
                continue
            chunk = (chunk_dir if "/" not in name else chunk_dir.parent) / f"{name}.wgsl"
            if not chunk.is_file():
                raise ShaderError(f"#include <{name}>: no chunk {chunk}", file=path, line=lineno)
            body, unused = _substitute(read_source(chunk), values)
            if unused:
                raise ShaderError(
                    f"#include <{name}>: {chunk} has no {', '.join(unused)} to replace",
                    file=path, line=lineno,
                )  # fmt: skip
            out += _expand(chunk, body, chunk_dir, flags, generated, seen)
            out.append(("", (str(chunk), 0)))
    if stack:
        raise ShaderError("#if without #endif", file=path)
    return out
