"""Single-token mutants of the reference shaders: how much of each course shader the grading
scenes can see (``scripts/grading_mutants.py`` runs them all; the suite runs a sample).

A mutant changes one token of ``glsl_ref/NAME.vert`` or ``.frag`` as a student's slip would:
a constant (``2.0`` → ``3.0``), an operator (``+`` → ``-``, ``<`` → ``>``, ``*`` → ``/``), a
swizzle (``.xyz`` → ``.zyx``, ``.rgb`` → ``.bgr``) or the name of a uniform, attribute or
varying (``exposure`` → ``shininess``: another of the same type).  It is *detected* when the
grading verdict is anything but ok on some scene: it differs, does not compile, or a loop
did not end.  The reference is mutated as a student sees it: the optional ``#ifdef`` parts of
the package (TANGENTS, DISPLACED_NORMALS) resolved off, so every mutant is of graded code.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass

from ..shaders.glsl.lexer import Source, Token, tokenize

_OPERATORS = {
    "+": "-", "-": "+", "*": "/", "/": "*", "<": ">", ">": "<", "<=": ">=", ">=": "<=",
    "==": "!=", "!=": "==", "&&": "||", "||": "&&", "+=": "-=", "-=": "+=", "*=": "/=",
    "/=": "*=", "++": "--", "--": "++",
}  # fmt: skip
_TYPES = ("float", "int", "bool", "vec2", "vec3", "vec4", "mat3", "mat4", "sampler2D")


@dataclass(frozen=True)
class Mutant:
    shader: str
    stage: str  # vert or frag
    line: int
    column: int
    before: str
    after: str
    vert: str
    frag: str

    @property
    def label(self) -> str:
        return f"{self.shader}.{self.stage}:{self.line}:{self.column}: {self.before} → {self.after}"


def resolve_flags(text: str, on: frozenset[str] = frozenset()) -> str:
    """``text`` with its ``#ifdef FLAG`` / ``#else`` / ``#endif`` blocks resolved for the flags
    in ``on`` (the others off): the shader as a student writes it, without the options."""
    out: list[str] = []
    stack: list[tuple[bool, bool]] = []  # (keeping before the block, this branch's condition)
    keep = True
    for line in text.splitlines(keepends=True):
        s = line.strip()
        m = re.fullmatch(r"#ifn?def\s+(\w+)", s)
        if m:
            cond = (m.group(1) in on) != s.startswith("#ifndef")
            stack.append((keep, cond))
            keep = keep and cond
        elif s == "#else" and stack:
            outer, cond = stack[-1]
            keep = outer and not cond
        elif s == "#endif" and stack:
            keep = stack.pop()[0]
        elif keep:
            out.append(line)
    return "".join(out)


def _declared(tokens: list[Token]) -> dict[str, str]:
    """Interface names (uniform, attribute, varying) → their type."""
    sig = [t for t in tokens if not t.trivia]
    out = {}
    for k, t in enumerate(sig[:-2]):
        if t.text in ("uniform", "attribute", "varying") and sig[k + 1].text in _TYPES:
            out[sig[k + 2].text] = sig[k + 1].text
    return out


def _number(text: str) -> str:
    if re.fullmatch(r"\d+", text):
        return str(int(text) + 1)
    value = float(text.rstrip("fF"))
    changed = value * 1.5 + 0.25 if value != 0 else 0.5
    return repr(changed)


def _swizzle(text: str) -> str | None:
    if not re.fullmatch(r"[xyzw]{1,4}|[rgba]{1,4}", text):
        return None
    if len(text) == 1:
        ring = "xyzw" if text in "xyzw" else "rgba"
        return ring[(ring.index(text) + 1) % 3]
    flipped = text[::-1]
    return flipped if flipped != text else text[1:] + text[0]


def token_mutants(shader: str, stage: str, text: str) -> Iterator[tuple[int, int, str, str]]:
    """(offset, length, before, after) for every single-token mutation of ``text``."""
    tokens = tokenize(Source(f"{shader}.{stage}", text))
    declared = _declared(tokens)
    by_type: dict[str, list[str]] = {}
    for name, type_ in declared.items():
        by_type.setdefault(type_, []).append(name)
    sig = [t for t in tokens if not t.trivia]
    skip_line = -1
    for k, t in enumerate(sig):
        line = text.count("\n", 0, t.pos)
        if t.text == "#" or (k > 0 and sig[k - 1].text in ("uniform", "attribute", "varying")):
            skip_line = line  # directives and declarations are not mutated
        if line == skip_line or t.text in _TYPES:
            continue
        after: str | None = None
        if t.kind == "num":
            after = _number(t.text)
        elif t.kind == "punct" and t.text in _OPERATORS:
            after = _OPERATORS[t.text]
        elif t.kind == "id" and k > 0 and sig[k - 1].text == ".":
            after = _swizzle(t.text)
        elif t.kind == "id" and t.text in declared and sig[k - 1].text not in _TYPES:
            # (after a type: a parameter that shadows the uniform, not a use of it)
            others = [n for n in by_type[declared[t.text]] if n != t.text]
            after = others[0] if others else None
        if after is not None:
            yield t.pos, len(t.text), t.text, after


def mutants(shader: str) -> list[Mutant]:
    """Every single-token mutant of one course shader (both stages)."""
    from ..shaders.sources import source_dir

    ref = source_dir("glsl_ref")
    texts = {e: resolve_flags((ref / f"{shader}.{e}").read_text("utf-8")) for e in ("vert", "frag")}
    out = []
    for stage in ("vert", "frag"):
        text = texts[stage]
        for pos, length, before, after in token_mutants(shader, stage, text):
            changed = text[:pos] + after + text[pos + length :]
            pair = {**texts, stage: changed}
            line = text.count("\n", 0, pos) + 1
            column = pos - (text.rfind("\n", 0, pos) + 1) + 1
            out.append(Mutant(shader, stage, line, column, before, after, pair["vert"],
                              pair["frag"]))  # fmt: skip
    return out
