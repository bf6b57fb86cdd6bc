"""What runs around ``main``: stand-ins for inputs, split varyings, run-time initializers.

GLSL 1.20 gives a shader things that 450 for naga must build in code: the bitangent (derived
from the normal and the tangent), attributes the meshes do not supply (GL's generic default),
matrix and array varyings (one vector per location), globals initialised from uniforms,
varyings or function calls (naga wants constants).  Each helper returns the declarations that
replace the shader's own and appends statements to the prologue (before the shader's main) or
the epilogue (after it); the emitter wraps ``main`` when either is not empty.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from .lexer import Token, significant
from .names import BITANGENT, PRECISIONS, PREFIX, QUALIFIERS
from .sourcemap import Piece
from .stage import Stage, Var
from .toplevel import TopItem

_DEFAULTS = {"float": "0.0", "vec2": "vec2(0.0)", "vec3": "vec3(0.0)",
             "vec4": "vec4(0.0, 0.0, 0.0, 1.0)"}  # fmt: skip


def global_var(var: Var, type_tok: Token, name_tok: Token, init: str | None) -> list[Piece]:
    """A private global standing in for an input (``init`` a constant initializer)."""
    tail = "" if var.array is None else f"[{var.array}]"
    return [
        Piece(type_tok.text, type_tok, True),
        Piece(" ", None, False),
        Piece(var.name, name_tok, True),
        Piece(tail + (f" = {init}" if init else "") + ";\n", name_tok, False),
    ]


def attribute_default(var: Var, canonical: str | None) -> str | None:
    """An unbound attribute reads GL's generic default (0, 0, 0, 1), cut to its type."""
    if canonical is not None:
        return None  # set in main's prologue
    return _DEFAULTS.get(var.type, f"{var.type}(0.0)")


def _vertex_input(st: Stage, attributes: Sequence[str], canonical: str, want: str,
                  hidden: list[Piece]) -> str:  # fmt: skip
    """An expression of type ``want`` reading vertex input ``canonical``: the attribute that
    the shader binds to it, or a hidden input the translator declares."""
    for name, bound in st.bindings.items():
        if bound == canonical and name not in st.indirect:
            have = st.attributes[name].type
            return name if have == want else f"{want}({name})" if want == "vec3" else name
    name = PREFIX + canonical
    if not any(p.text.endswith(f" {name};\n") for p in hidden):
        hidden.append(Piece(f"layout(location={attributes.index(canonical)}) in {want} {name};\n",
                            None, False))  # fmt: skip
    return name


def derived_attributes(st: Stage, attributes: Sequence[str], prologue: list[Piece]) -> list[Piece]:
    """Hidden inputs and prologue statements for the bitangent (derived from the normal and
    the tangent, as ``resources/tangents.py`` defines it: ``w · cross(normal, tangent.xyz)``)
    and for attributes that must be read from such an input."""
    wanted = [name for name, c in st.bindings.items() if c == BITANGENT]
    if not wanted:
        return []
    hidden: list[Piece] = []
    tangent_user = next((n for n, c in st.bindings.items() if c == "vTangent"), None)
    if tangent_user is not None and st.attributes[tangent_user].type != "vec4":
        st.indirect.add(tangent_user)  # the tangent's w is needed: read it through a vec4
    normal = _vertex_input(st, attributes, "vNormal", "vec3", hidden)
    tangent = _vertex_input(st, attributes, "vTangent", "vec4", hidden)
    if tangent_user in st.indirect:
        type_ = st.attributes[tangent_user].type
        prologue.append(Piece(f"    {tangent_user} = {type_}({tangent});\n", None, False))
    for name in wanted:
        var = st.attributes[name]
        value = f"cross({normal}, {tangent}.xyz) * {tangent}.w"
        cast = {"vec3": "{}", "vec4": "vec4({}, 1.0)", "vec2": "({}).xy", "float": "({}).x"}
        expr = cast.get(var.type, var.type + "({})").format(value)
        prologue.append(Piece(f"    {name} = {expr};\n", var.tok, False))
    return hidden


def _varying_parts(type_: str, array: int | None) -> list[tuple[str, str]]:
    """(index suffix, vector type) of each location a matrix or array varying takes."""
    elems = [""] if array is None else [f"[{i}]" for i in range(array)]
    if not type_.startswith("mat"):
        return [(e, type_) for e in elems]
    dims = type_[3:]
    cols, rows = (int(dims[0]), int(dims[2])) if "x" in dims else (int(dims), int(dims))
    return [(f"{e}[{c}]", f"vec{rows}") for e in elems for c in range(cols)]


def split_varying(
    st: Stage, var: Var, type_tok: Token, name_tok: Token, loc: int, direction: str,
    centroid: bool, prologue: list[Piece], epilogue: list[Piece],
) -> list[Piece]:  # fmt: skip
    """A matrix or array varying, passed as one vector per location (WebGPU passes nothing
    else between stages): a private global in each stage, copied out after the vertex main
    and back in before the fragment main."""
    pieces = global_var(var, type_tok, name_tok, None)
    for k, (index, vtype) in enumerate(_varying_parts(var.type, var.array)):
        part = f"{PREFIX}{var.name}_{k}"
        pieces.append(Piece(f"layout(location={loc + k}) {'centroid ' if centroid else ''}"
                            f"{direction} {vtype} {part};\n", name_tok, False))  # fmt: skip
        if direction == "out":
            epilogue.append(Piece(f"    {part} = {var.name}{index};\n", name_tok, False))
        else:
            prologue.append(Piece(f"    {var.name}{index} = {part};\n", name_tok, False))
    return pieces


def move_initializers(ctx: Any, it: TopItem, initializers: list[Piece]) -> list[Piece] | None:
    """A plain global with an initializer (GLSL 1.20 lets it call functions and read uniforms
    and varyings; naga wants constants): declared bare, assigned before main in file order."""
    sig = significant(it.tokens)
    texts = [t.text for t in sig]
    if "=" not in texts or "const" in texts or "struct" in texts or "{" in texts:
        return None
    k = 0
    while k < len(sig) and sig[k].text in QUALIFIERS | PRECISIONS:
        k += 1
    if k < len(sig) and sig[k].text in ("uniform", "attribute", "varying", "in", "out"):
        return None
    head_end = k + 1
    if head_end < len(sig) and sig[head_end].text == "[":  # float[3] a = ...
        head_end = texts.index("]", head_end) + 1
    head = sig[:head_end]
    pieces: list[Piece] = []
    rest = sig[head_end:]
    parts: list[list[Token]] = [[]]
    depth = 0
    for tok in rest:
        depth += tok.text in "([{"
        depth -= tok.text in ")]}"
        if depth == 0 and tok.text in ",;":
            parts.append([])
        else:
            parts[-1].append(tok)
    for part in (p for p in parts if p):
        eq = next((j for j, tok in enumerate(part) if tok.text == "="), None)
        decl = part if eq is None else part[:eq]
        for tok in head:
            pieces += [Piece(tok.text, tok, True), Piece(" ", None, False)]
        pieces += ctx.rewrite(decl)  # a name that is a 450 keyword is renamed, as elsewhere
        pieces.append(Piece(";\n", part[0], False))
        if eq is not None:
            initializers.append(Piece("    ", part[0], False))
            initializers += ctx.rewrite(part[:1])
            initializers.append(Piece(" = ", part[0], False))
            initializers += ctx.rewrite(_spaced(part[eq + 1 :]))
            initializers.append(Piece(";\n", part[-1], False))
    return pieces


def _spaced(toks: list[Token]) -> list[Token]:
    """Tokens with a space between each (significant tokens lost their whitespace)."""
    out: list[Token] = []
    for tok in toks:
        if out:
            out.append(Token("ws", " ", tok.src, tok.pos))
        out.append(tok)
    return out
