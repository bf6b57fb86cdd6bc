"""GLSL 1.20 that glslang takes and naga's GLSL front end does not, and the 450 that means the
same (each checked by rendering its value in tests/test_glsl_gaps.py):

- ``mat2(v)`` of a ``vec4`` (naga: "Composing 0's component type is not expected"): every
  one-argument ``mat2(x)`` becomes ``a4_mat2(x)``, overloaded for each type it takes (of a
  vec4: ``mat2(v.xy, v.zw)``);
- ``outerProduct`` of vectors of different sizes (naga returns the wrong matrix shape):
  ``a4_outerProduct``, column by column, for every size pair;
- ``m[i].xy = e;`` (naga cannot assign through a swizzle of a matrix column): the column is
  copied out, assigned through the swizzle and written back;
- ``==`` and ``!=`` of two structs (naga has no struct comparison): ``a4_equal_S(a, b)``,
  member by member (arrays element by element, nested structs by their own helper);
- a struct constructor when the struct has an array member (naga refuses the array as a
  component, even one of the same type): ``a4_make_S(...)``, which fills a local member by
  member and element by element;
- ``(c ? a : b)[i]`` (naga stores the conditional of two variables as a pointer it cannot keep):
  ``(c ? (a)[i] : (b)[i])``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from .lexer import Token, next_significant, previous_significant, significant, split_args, tok_error
from .names import PREFIX
from .shapes import TYPES
from .sourcemap import Piece


@dataclass(frozen=True)
class Member:
    type: str
    name: str
    size: str | None  # the array size as written (a number or a constant's name)


def struct_members(tokens: list[Token]) -> dict[str, list[Member]]:
    """``struct NAME { TYPE a, b[N]; ... }`` definitions among ``tokens`` (a stage's globals)."""
    sig = significant(tokens)
    out: dict[str, list[Member]] = {}
    k = 0
    while k + 2 < len(sig):
        if sig[k].text != "struct" or sig[k + 1].kind != "id" or sig[k + 2].text != "{":
            k += 1
            continue
        name, j, members = sig[k + 1].text, k + 3, []
        while j < len(sig) and sig[j].text != "}":
            type_ = sig[j].text
            j += 1
            while j < len(sig) and sig[j].text not in (";", "}"):
                if sig[j].kind == "id":
                    size = None
                    if j + 3 < len(sig) and sig[j + 1].text == "[" and sig[j + 3].text == "]":
                        size = sig[j + 2].text
                    members.append(Member(type_, sig[j].text, size))
                    j += 4 if size is not None else 1
                else:
                    j += 1
            j += 1
        out[name] = members
        k = j
    return out


def has_array_member(name: str, structs: dict[str, list[Member]]) -> bool:
    return any(m.size is not None for m in structs.get(name, []))


def mat2_from_one() -> str:
    """``a4_mat2(x)`` for every one-argument ``mat2(x)`` GLSL 1.20 has: naga takes all but the
    vec4 (of any kind), and overloads let naga pick by the argument's type, which the
    translator need not know."""
    lines = [f"mat2 {PREFIX}mat2(float x) {{ return mat2(x); }}",
             f"mat2 {PREFIX}mat2(int x) {{ return mat2(float(x)); }}",
             f"mat2 {PREFIX}mat2(bool x) {{ return mat2(float(x)); }}"]  # fmt: skip
    for p in ("", "i", "b"):
        cast = "v" if not p else "vec4(v)"
        lines.append(
            f"mat2 {PREFIX}mat2({p}vec4 v) {{ vec4 f = {cast}; return mat2(f.xy, f.zw); }}"
        )
    lines += [f"mat2 {PREFIX}mat2(mat{n} m) {{ return mat2(m); }}" for n in (2, 3, 4)]
    return "\n".join(lines)


def outer_products() -> str:
    """``outerProduct(vecC c, vecR r)`` is the matrix of R columns and C rows, column j = c·r[j]."""
    lines = []
    for c in (2, 3, 4):
        for r in (2, 3, 4):
            t = f"mat{r}" if c == r else f"mat{r}x{c}"
            cols = ", ".join(f"c * r[{j}]" for j in range(r))
            lines.append(f"{t} {PREFIX}outerProduct(vec{c} c, vec{r} r) {{ return {t}({cols}); }}")
    return "\n".join(lines)


def struct_equal(name: str, structs: dict[str, list[Member]], into: dict[str, str]) -> str:
    """The name of the helper comparing two ``name`` structs; its text (and those of the
    helpers of nested structs, first) added to ``into``."""
    helper = f"{PREFIX}equal_{name}"
    if helper in into:
        return helper
    terms = []
    for m in structs[name]:
        elements = [f".{m.name}"] if m.size is None else \
            [f".{m.name}[{i}]" for i in range(int(m.size))]  # fmt: skip
        for e in elements:
            if m.type in structs:
                terms.append(f"{struct_equal(m.type, structs, into)}(a{e}, b{e})")
            else:
                terms.append(f"a{e} == b{e}")
    into[helper] = f"bool {helper}({name} a, {name} b) {{ return {' && '.join(terms) or 'true'}; }}"
    return helper


def struct_maker(name: str, structs: dict[str, list[Member]], into: dict[str, str]) -> str:
    """The name of the helper constructing a ``name`` struct member by member."""
    helper = f"{PREFIX}make_{name}"
    if helper in into:
        return helper
    members = structs[name]
    params = ", ".join(f"{m.type} {m.name}" + (f"[{m.size}]" if m.size else "") for m in members)
    body = [f"{name} s;"]
    for m in members:
        if m.size is None:
            body.append(f"s.{m.name} = {m.name};")
        else:
            body.append(f"for (int i = 0; i < {m.size}; i++) s.{m.name}[i] = {m.name}[i];")
    into[helper] = f"{name} {helper}({params}) {{ {' '.join(body)} return s; }}"
    return helper


def split_conditional(toks: list[Token]) -> tuple[list[Token], list[Token], list[Token]] | None:
    """``c ? a : b`` at the top level of ``toks`` as (c, a, b); None if it is not one."""
    depth, question, nested = 0, None, 0
    for k, t in enumerate(toks):
        depth += t.text in "([{"
        depth -= t.text in ")]}"
        if depth:
            continue
        if t.text == "?":
            if question is None:
                question = k
            else:
                nested += 1
        elif t.text == ":" and question is not None:
            if nested:
                nested -= 1
            else:
                return toks[:question], toks[question + 1 : k], toks[k + 1 :]
    return None


def rewrite_naga_gap(
    ctx: Any, toks: list[Token], i: int, open_i: int | None
) -> tuple[list[Piece], int] | None:
    """The rewrites of naga_gaps.py that start at the identifier ``toks[i]``."""
    t = toks[i]
    name = t.text
    if open_i is not None and name in ("mat2", "mat2x2"):
        args, _ = split_args(toks, open_i)
        if len(args) == 1:
            ctx.gap_helpers.setdefault(PREFIX + "mat2", mat2_from_one())
            return [Piece(PREFIX + "mat2", t, False)], i + 1
    if open_i is not None and name == "outerProduct":
        ctx.gap_helpers.setdefault(PREFIX + "outerProduct", outer_products())
        return [Piece(PREFIX + "outerProduct", t, False)], i + 1
    if open_i is not None and has_array_member(name, ctx.structs):
        return [Piece(struct_maker(name, ctx.structs, ctx.gap_helpers), t, False)], i + 1
    before = previous_significant(toks, i)
    after_member = before is not None and toks[before].text == "."
    if name in ctx.struct_vars and not after_member:
        op_i = next_significant(toks, i + 1)
        other_i = next_significant(toks, op_i + 1) if op_i is not None else None
        end_i = next_significant(toks, other_i + 1) if other_i is not None else None
        if op_i is not None and toks[op_i].text in ("==", "!=") and other_i is not None \
                and ctx.struct_vars.get(toks[other_i].text) == ctx.struct_vars[name] \
                and (end_i is None or toks[end_i].text not in (".", "[", "(")):  # fmt: skip
            helper = struct_equal(ctx.struct_vars[name], ctx.structs, ctx.gap_helpers)
            neg = "!" if toks[op_i].text == "!=" else ""
            other = toks[other_i]
            return [Piece(f"{neg}{helper}(", t, False), Piece(name, t, True),
                    Piece(", ", toks[op_i], False), Piece(other.text, other, True),
                    Piece(")", other, False)], other_i + 1  # fmt: skip
    return _column_swizzle_assignment(ctx, toks, i, before)


def _column_swizzle_assignment(
    ctx: Any, toks: list[Token], i: int, before: int | None
) -> tuple[list[Piece], int] | None:
    """``m[i].xy op= e;`` of a matrix ``m``, a statement of its own, as
    ``{ vecR a4_column = m[i]; a4_column.xy op= e; m[i] = a4_column; }``."""
    type_ = ctx.shapes.types.get(toks[i].text, "")
    m = re.fullmatch(r"mat([234])(?:x([234]))?", type_)
    open_i = next_significant(toks, i + 1)
    if m is None or open_i is None or toks[open_i].text != "[":
        return None
    if before is not None and toks[before].text not in (";", "{", "}", ")", "else"):
        return None
    _, close_i = split_args(toks, open_i)
    dot_i = next_significant(toks, close_i + 1)
    field_i = next_significant(toks, dot_i + 1) if dot_i is not None else None
    op_i = next_significant(toks, field_i + 1) if field_i is not None else None
    if op_i is None or toks[dot_i].text != "." or len(toks[field_i].text) < 2 or \
            toks[op_i].text not in ("=", "+=", "-=", "*=", "/="):  # fmt: skip
        return None
    depth, end = 0, op_i
    while end < len(toks) and not (depth == 0 and toks[end].text == ";"):
        depth += toks[end].text in "([{"
        depth -= toks[end].text in ")]}"
        if depth < 0:
            return None  # inside a for (...) header: not a statement of its own
        end += 1
    if end >= len(toks):
        return None
    t, column = toks[i], f"{PREFIX}column"
    index = ctx.rewrite(toks[open_i : close_i + 1])
    pieces = [Piece(f"{{ vec{m.group(2) or m.group(1)} {column} = ", t, False),
              Piece(t.text, t, True), *index, Piece(f"; {column}", t, False)]  # fmt: skip
    pieces += ctx.rewrite(toks[dot_i:end])
    pieces += [Piece("; ", toks[end], False), Piece(t.text, t, True)]
    pieces += ctx.rewrite(toks[open_i : close_i + 1])
    pieces.append(Piece(f" = {column}; }}", toks[end], False))
    return pieces, end + 1


def indexed_conditional(
    ctx: Any, toks: list[Token], i: int, close_i: int | None = None
) -> tuple[list[Piece], int] | None:
    """``(c ? a : b)[i]`` as ``(c ? (a)[i] : (b)[i])`` (naga_gaps.py).  ``close_i``: the index
    of the ``)`` closing ``toks[i]`` where the caller knows it (``closing_brackets``)."""
    if close_i is None:
        _, close_i = split_args(toks, i)  # raises "missing ')'" where there is none
    open_index = next_significant(toks, close_i + 1) if close_i < len(toks) else None
    if open_index is None or toks[open_index].text != "[":
        return None
    inner = toks[i + 1 : close_i]
    if split_conditional(significant(inner)) is None:
        return None
    _, close_index = split_args(toks, open_index)
    index = toks[open_index : close_index + 1]

    def branch(part: list[Token]) -> list[Piece]:
        parts = split_conditional(significant(part))
        if parts is None:
            return [Piece("(", part[0] if part else toks[i], False), *ctx.rewrite(part),
                    Piece(")", toks[close_i], False), *ctx.rewrite(index)]  # fmt: skip
        cond, then, other = parts
        return [Piece("(", toks[i], False), *ctx.rewrite(cond), Piece(" ? ", toks[i], False),
                *branch(then), Piece(" : ", toks[i], False), *branch(other),
                Piece(")", toks[close_i], False)]  # fmt: skip

    return branch(inner), close_index + 1


def while_declaration(
    ctx: Any, toks: list[Token], i: int, open_i: int
) -> tuple[list[Piece], int] | None:
    """``while (bool t = c) BODY`` (a declaration as the condition, GLSL 1.20 §6.3), which
    naga cannot parse, as ``while (true) { bool t = c; if (!t) break; BODY }``: the same
    meaning, ``continue`` included (it comes back to the declaration).  None where the
    condition is an expression."""
    head = next_significant(toks, open_i + 1)
    if head is None or toks[head].text not in TYPES:
        return None
    name_i = next_significant(toks, head + 1)
    if name_i is None or toks[name_i].kind != "id":
        return None
    _, close_i = split_args(toks, open_i)
    body_i = next_significant(toks, close_i + 1)
    if body_i is None:
        return None
    depth, end = 0, body_i
    while end < len(toks):
        x = toks[end].text
        depth += x in "([{"
        depth -= x in ")]}"
        if depth == 0 and (x == "}" if toks[body_i].text == "{" else x == ";"):
            break
        end += 1
    if toks[body_i].text in ("if", "for", "while", "do") or end >= len(toks):
        raise tok_error(
            toks[head], "a declaration as the condition of a while loop around a "
            "statement of its own is more than the translator rewrites",
            f"declare {toks[name_i].text} before the loop, or put the body in braces",
        )  # fmt: skip
    t, name = toks[i], toks[name_i].text
    pieces = [Piece("while (true) { ", t, False)]
    pieces += ctx.rewrite(toks[open_i + 1 : close_i])
    pieces.append(Piece(f"; if (!{name}) break; ", t, False))
    pieces += ctx.rewrite(toks[body_i : end + 1])
    pieces.append(Piece(" }", toks[end], False))
    return pieces, end + 1
