"""GLSL 1.20 that glslang takes and naga's GLSL front end does not, and the 450 that means the
same (each checked by rendering its value in tests/test_glsl_gaps.py):

- ``mat2(v)`` of a ``vec4`` (naga: "Composing 0's component type is not expected"):
  ``a4_mat2(v)``, which is ``mat2(v.xy, v.zw)``;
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

from dataclasses import dataclass

from .lexer import Token, significant

PREFIX = "a4_"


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


def mat2_from_vec4() -> str:
    return f"mat2 {PREFIX}mat2(vec4 v) {{ return mat2(v.xy, v.zw); }}"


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
