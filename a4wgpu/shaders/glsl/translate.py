"""Analysis and the entry points: declarations checked against the framework."""

from __future__ import annotations

from collections.abc import Sequence

from ...errors import ShaderError
from ..providers import PROVIDERS, strip_comments
from .emit import emit
from .glslang import check_stages_with_glslang, wants_reference_check
from .interface import (
    fiber_source,
    interface_uniforms,
    provider_source,
    type_text,
    used_slots,
)  # fmt: skip
from .lexer import Source, Token, significant, tok_error, tokenize
from .names import (
    BIT_OPERATOR_ERROR,
    BIT_OPERATORS,
    BITANGENT,
    FALLBACK_ATTRIBUTES,
    NOT_IN_120,
    PRECISION_ERROR,
    PRECISIONS,
    QUALIFIERS,
    RESERVED_120,
    SEM_COMMENT,
    SEMANTIC_OF,
    SEMANTICS,
    STAGES,
    TEXTURE_UNIFORMS,
    VARYING_TYPES,
)  # fmt: skip
from .preprocessor import Macro, glsl_int, group_directives, preprocess
from .shapes import TYPES
from .sourcemap import Translation
from .stage import Stage, Var
from .toplevel import TopItem, split_top_level
from .watchdog import guard_loops


def translate_program(
    vertex: Source,
    fragment: Source,
    *,
    attributes: Sequence[str],
    providers: Sequence[tuple[str, str]],
    flags: frozenset[str] = frozenset(),
    reference: bool | None = None,
) -> tuple[Translation, Translation]:
    """Translate a vertex + fragment pair of GLSL 1.20 sources to Vulkan GLSL 450.

    ``attributes`` is the vertex layout (location = index), ``providers`` the variant's
    ``(slot, texture|constant|cube)`` pairs, ``flags`` the variant's feature flags.
    ``reference``: ask glslangValidator first (None: where installed, for files outside
    ``glsl_ref/``).  Raises ``ShaderError`` naming the construct and ``file:line:col`` of the
    1.20 source.
    """
    _reference_check([(vertex, "vertex"), (fragment, "fragment")], providers, flags, reference)
    vs = _analyse("vertex", vertex, providers, flags)
    fs = _analyse("fragment", fragment, providers, flags)
    _check_attributes(vs, attributes)
    locations = _varying_locations(vs, fs)
    pair = (
        emit(vs, attributes, locations, flags, set(vs.uniforms) | set(fs.uniforms)),
        emit(fs, attributes, locations, flags, set(vs.uniforms) | set(fs.uniforms)),
    )
    free = max((locations[n] + location_count(v) for n, v in vs.varyings.items()), default=0)
    return guard_loops(*pair, free)  # every loop bounded (watchdog.py)


def translate_stage(
    source: Source,
    stage: str,
    *,
    attributes: Sequence[str],
    providers: Sequence[tuple[str, str]],
    flags: frozenset[str] = frozenset(),
    reference: bool | None = None,
) -> Translation:
    """Translate one stage alone (``a4wgpu translate`` of a file without its twin): varyings
    get locations in this file's declaration order."""
    _reference_check([(source, stage)], providers, flags, reference)
    st = _analyse(stage, source, providers, flags)
    _check_attributes(st, attributes)
    locations = {}
    next_loc = 0
    for name, var in st.varyings.items():
        locations[name] = next_loc
        next_loc += location_count(var)
    return emit(st, attributes, locations, flags, set(st.uniforms))


def _reference_check(
    stages: list[tuple[Source, str]],
    providers: Sequence[tuple[str, str]],
    flags: frozenset[str],
    reference: bool | None,
) -> None:
    if reference is None:
        stages = [(src, stage) for src, stage in stages if wants_reference_check(src)]
    if reference is False or not stages:
        return
    textures = [slot for slot, kind in providers if kind == "texture"]
    check_stages_with_glslang(stages, textures, flags)


def _check_attributes(vs: Stage, attributes: Sequence[str]) -> None:
    bound: dict[str, Var] = {}
    for name, var in vs.attributes.items():
        canonical = vs.bindings[name]
        if canonical is None:
            continue  # unbound: reads the generic default, with a warning
        if canonical in bound:
            raise tok_error(
                var.tok,
                f"attributes {bound[canonical].name} and {name} are both bound to "
                f"{SEMANTIC_OF[canonical]}",
                "bind each vertex input once",
            )
        bound[canonical] = var
        needed = "vTangent" if canonical == BITANGENT else canonical
        if needed not in attributes:
            raise tok_error(
                var.tok,
                f"attribute {name} is not a vertex attribute of this mesh layout",
                f"the framework supplies {', '.join(attributes)}",
            )


def _analyse(
    stage: str, src: Source, providers: Sequence[tuple[str, str]], flags: frozenset[str]
) -> Stage:
    if stage not in STAGES:
        raise ShaderError(f"unknown stage {stage!r}; expected vertex or fragment")
    pre = preprocess(src, flags)
    _check_dialect(pre.items)
    items = split_top_level(pre.items)
    code = strip_comments(pre.text())  # a commented-out call is no call (nor a declaration)
    called = set(used_slots(code))  # #define bodies included
    stage_providers = [(slot, kind) for slot, kind in providers if slot in called]
    missing = called - {slot for slot, _ in stage_providers}
    if missing:  # the variant was made from other text than this: a bug, but say it plainly
        raise ShaderError(f"{stage} stage calls providers {sorted(missing)} the variant lacks")
    text = provider_source(stage_providers) + fiber_source(code)
    gen = Source("<providers>", text)
    provider_items = split_top_level(group_directives(tokenize(gen)))
    st = Stage(stage, src, pre, items, provider_items)
    defined = {it.name: it for it in items if it.kind == "function"}
    for name in PROVIDERS:
        if name in defined:
            raise tok_error(
                defined[name].first,
                f"function {name} is supplied by the framework",
                "remove your definition and call it as the assignment does",
            )
    if "main" not in defined:
        # at the first code of the file; a file of only comments, blank lines or inactive
        # #if blocks has none, and is told so at its first line
        at = next((it.first for it in items if it.body), Token("ws", "", src, 0))
        raise tok_error(
            at, f"the {stage} shader has no main()",
            "a stage needs 'void main() { ... }'" if any(it.body for it in items) else
            "the file holds no code (only comments, blank lines or inactive #if blocks); "
            "write 'void main() { ... }'",
        )  # fmt: skip
    _check_main(defined["main"])
    consts = _int_constants(items, pre.macros)
    for it in provider_items + items:
        if it.kind == "decl":
            _declare(st, it, consts)
    _check_const_initializers(st)
    return st


def _check_main(main: TopItem) -> None:
    """``void main()``: no parameters, no result (GLSL 1.20 §7; naga would say less, later)."""
    sig = significant(main.tokens)
    at = next(k for k, t in enumerate(sig) if t.text == "main")
    params = []
    for t in sig[at + 2 :]:
        if t.text == ")":
            break
        params.append(t)
    if params and [t.text for t in params] != ["void"]:
        raise tok_error(sig[at], "main() takes no parameters", "declare it 'void main()'")
    if [t.text for t in sig[:at]] != ["void"]:
        raise tok_error(sig[at], "main() returns nothing", "declare it 'void main()'")


def _check_const_initializers(st: Stage) -> None:
    """A ``const`` must be initialised by a constant expression: refuse one that reads a
    uniform, attribute or varying (naga would take it, GLSL does not)."""
    inputs = {**st.uniforms, **st.unset, **st.attributes, **st.varyings}
    for it in st.items:
        sig = significant(it.tokens)
        for k, tok in enumerate(sig):
            if tok.text != "const":
                continue
            eq = next((j for j in range(k, len(sig)) if sig[j].text in ("=", ";", ")")), None)
            if eq is None or sig[eq].text != "=":
                continue
            name = sig[eq - 1].text if sig[eq - 1].kind == "id" else "?"
            depth, j = 0, eq + 1
            while j < len(sig) and not (depth == 0 and sig[j].text in ",;"):
                depth += sig[j].text in "([{"
                depth -= sig[j].text in ")]}"
                if sig[j].text in inputs:
                    raise tok_error(
                        sig[j], f"const {name}: its initializer reads {sig[j].text}, which is "
                        "not a constant", "drop 'const', or initialise it with constants only",
                    )  # fmt: skip
                j += 1


#: Deepest bracket nesting and longest statement (in tokens) handed to naga, whose GLSL parser
#: recurses once per level and per term of an operator chain: twice these ran within the
#: stack it gets (backends/glsl.py NAGA_STACK_BYTES); beyond, it would crash the process.
MAX_NESTING = 50_000
MAX_STATEMENT = 200_000


def _check_dialect(items: list) -> None:
    """Refuse what GLSL 1.20 does not have but a 450 compiler would take (as glslang does), and
    what is too deep for naga."""
    depth = statement = 0
    sig = [tok for tok in items if isinstance(tok, Token) and not tok.trivia]
    for k, tok in enumerate(sig):
        depth += tok.text in ("(", "[", "{")
        depth -= tok.text in (")", "]", "}")
        statement = 0 if tok.text in (";", "{", "}") else statement + 1
        if depth > MAX_NESTING or statement > MAX_STATEMENT:
            what = f"brackets nested over {MAX_NESTING} deep" if depth > MAX_NESTING else \
                f"a statement of over {MAX_STATEMENT} tokens"  # fmt: skip
            raise tok_error(
                tok, f"{what}: more than a4wgpu's GLSL compiler (naga) can parse",
                "split the expression into several statements with temporaries",
            )  # fmt: skip
        if tok.kind == "id" and tok.text in RESERVED_120:
            fix = "use if/else instead" if tok.text in ("switch", "case", "default") else \
                "use another name"  # fmt: skip
            raise tok_error(tok, f"'{tok.text}' is a reserved word in GLSL 1.20", fix)
        after = sig[k + 1].text if k + 1 < len(sig) else ""
        at_statement_start = k == 0 or sig[k - 1].text in (";", "}")
        if (
            depth == 0
            and at_statement_start
            and tok.text in ("in", "out", "inout")
            and (after in TYPES or after in ("centroid", "smooth", "flat", "invariant"))
        ):  # in file order with the rest, so the first of these errors is the one reported
            raise tok_error(
                tok, f"'{tok.text}' at global scope is GLSL 1.30+, not 1.20",
                "use 'attribute' (vertex inputs) or 'varying' as the assignment does",
            )  # fmt: skip
        if tok.kind == "id" and tok.text in NOT_IN_120 and (after in TYPES or after in PRECISIONS):
            # a qualifier (`precision highp float;`, `lowp vec4 c`); as a name (`float lowp;`)
            # it is legal 1.20, as glslang takes it, and renamed (a keyword in 450)
            message, fix = PRECISION_ERROR
            raise tok_error(tok, message.format(word=tok.text), fix)
        if tok.kind == "punct" and tok.text in BIT_OPERATORS:
            message, fix = BIT_OPERATOR_ERROR
            raise tok_error(tok, message.format(word=tok.text), fix)


def _int_constants(items: list[TopItem], macros: dict[str, Macro]) -> dict[str, int]:
    """Integer constants usable as array sizes: ``const int N = 16;`` and ``#define N 16``."""
    out = {}
    for name, macro in macros.items():
        if macro.params is None and len(macro.body) == 1 and macro.body[0].kind == "num":
            value = glsl_int(macro.body[0].text)
            if value is not None:
                out[name] = value
    for it in items:
        sig = significant(it.tokens)
        texts = [t.text for t in sig]
        if it.kind == "decl" and texts[:2] == ["const", "int"] and len(sig) == 6:  # noqa: SIM102
            if texts[3] == "=" and sig[4].kind == "num" and texts[5] == ";":
                value = glsl_int(texts[4])
                if value is not None:
                    out[texts[2]] = value
    return out


def _declare(st: Stage, it: TopItem, consts: dict[str, int]) -> None:
    """Record a uniform/attribute/varying declaration (and check it against the interface)."""
    sig = significant(it.tokens)
    quals = []
    k = 0
    while k < len(sig) and sig[k].text in QUALIFIERS | PRECISIONS:
        quals.append(sig[k])
        k += 1
    storage = [q for q in quals if q.text in ("uniform", "attribute", "varying")]
    if not storage:
        for q in quals:
            if q.text in ("in", "out", "inout"):
                raise tok_error(
                    q, f"'{q.text}' at global scope is GLSL 1.30+, not 1.20",
                    "use 'attribute' (vertex inputs) or 'varying' as the assignment does",
                )  # fmt: skip
        return
    if len(storage) > 1:
        raise tok_error(storage[1], f"'{storage[0].text} {storage[1].text}' is not valid")
    storage_kw = storage[0].text
    if k >= len(sig) or sig[k].kind != "id":
        raise tok_error(storage[0], f"{storage_kw}: expected a type")
    type_tok = sig[k]
    if k + 1 < len(sig) and sig[k + 1].text == "{":
        raise tok_error(
            type_tok, f"{storage_kw} blocks are not GLSL 1.20", "declare loose uniforms"
        )
    for q in quals:
        if q.text not in ("uniform", "attribute", "varying", *PRECISIONS) and not (
            q.text == "centroid" and storage_kw == "varying"
        ):
            raise tok_error(q, f"qualifier '{q.text}' on a {storage_kw} is not supported")
    declarators = _declarators(sig[k + 1 :], type_tok, consts)
    for name_tok, array, init in declarators:
        var = Var(name_tok.text, type_tok.text, array, name_tok)
        if init is not None:
            raise tok_error(
                init, f"{storage_kw} {var.name}: initializers are not supported",
                "the framework sets every uniform; remove '= ...'",
            )  # fmt: skip
        if storage_kw == "uniform":
            _declare_uniform(st, var)
        elif storage_kw == "attribute":
            if st.stage != "vertex":
                raise tok_error(storage[0], "'attribute' is only allowed in the vertex shader")
            st.attributes[var.name] = var
            st.bindings[var.name] = _attribute_binding(st, var, it)
        else:
            if var.name in st.varyings:
                raise tok_error(name_tok, f"varying {var.name} is declared twice")
            if var.type not in VARYING_TYPES:
                raise tok_error(
                    name_tok,
                    f"varying {var.type} {var.name}: a varying must be a float, vector or "
                    "matrix (or an array of them)",
                )
            st.varyings[var.name] = var


def _declarators(
    sig: list[Token], type_tok: Token, consts: dict[str, int]
) -> list[tuple[Token, int | None, Token | None]]:
    out = []
    k = 0
    while k < len(sig):
        if sig[k].kind != "id":
            raise tok_error(sig[k], f"expected a variable name after {type_tok.text}")
        name_tok = sig[k]
        k += 1
        array = None
        init = None
        if k < len(sig) and sig[k].text == "[":
            if k + 2 >= len(sig) or sig[k + 2].text != "]":
                raise tok_error(sig[k], f"{name_tok.text}[...]: array size must be one number "
                                 "or one constant name")  # fmt: skip
            size = sig[k + 1]
            if size.kind == "num" and glsl_int(size.text) is not None:
                array = glsl_int(size.text)
            elif size.text in consts:
                array = consts[size.text]
            else:
                raise tok_error(
                    size, f"array size {size.text} is not an integer constant the translator "
                    "knows", "use a number, 'const int N = 16;' or '#define N 16'",
                )  # fmt: skip
            k += 3
        if k < len(sig) and sig[k].text == "=":
            init = sig[k]
            depth = 0
            while k < len(sig) and not (depth == 0 and sig[k].text in ",;"):
                depth += sig[k].text in "([{"
                depth -= sig[k].text in ")]}"
                k += 1
        out.append((name_tok, array, init))
        if k < len(sig) and sig[k].text == ",":
            k += 1
            continue
        if k < len(sig) and sig[k].text == ";":
            k += 1
            break
        if k < len(sig):
            raise tok_error(sig[k], f"unexpected {sig[k].text!r} in a declaration")
    return out


def _declare_uniform(st: Stage, var: Var) -> None:
    if var.name in TEXTURE_UNIFORMS:
        type_ = TEXTURE_UNIFORMS[var.name][1]
        if var.type != type_ or var.array is not None:
            raise tok_error(var.tok, f"uniform {var.name} is a {type_} in the framework")
        if var.tok.src.name != "<providers>":
            raise tok_error(
                var.tok, f"'{var.name}' is declared twice",
                "the framework's prelude declares it before your file; remove your declaration",
            )  # fmt: skip
        st.uniforms[var.name] = var
        return
    if var.type in ("sampler2D", "samplerCube", "sampler1D", "sampler3D"):
        raise tok_error(
            var.tok,
            f"uniform {var.type} {var.name}: the framework binds no samplers of a shader's own",
            "read textures through getDiffuseColor(uv), getSpecularColor(uv), "
            "getNormalColor(uv) and getEnvironmentColor(dir)",
        )
    table = interface_uniforms()
    if var.name not in table:
        # As in GL, a uniform nothing sets reads zero: a private global, zero-initialised.
        if var.name not in st.unset:
            what = (
                "(the framework's clock) is not set: a4wgpu renders still frames"
                if var.name == "time"
                else "(the framework's fiber input) is not set: a4wgpu's materials have none"
                if var.tok.src.name == "<providers>"
                else "is not set by the framework"
            )
            where = st.source.name if var.tok.src.name == "<providers>" else \
                var.tok.src.where(var.tok.pos)  # fmt: skip
            st.warnings.append(f"{where}: uniform {var.name} {what}, so it reads zero")
        st.unset[var.name] = var
        return
    member = table[var.name][1]
    if (var.type, var.array) != (member.type, member.array):
        raise tok_error(
            var.tok,
            f"uniform {var.name} is declared {type_text(var.type, var.array)}, but the "
            f"framework supplies {type_text(member.type, member.array)}",
            f"declare 'uniform {member.type} {var.name}"
            + (f"[{member.array}]" if member.array is not None else "")
            + ";'",
        )
    st.uniforms[var.name] = var


def _attribute_binding(st: Stage, var: Var, it: TopItem) -> str | None:
    """The vertex input an attribute reads: by its ``// Sem (NAME N)`` comment (the framework's
    own regex, on the declaration's line), else by the names the framework's shaders use;
    None when the mesh supplies nothing for it (it then reads (0, 0, 0, 1), as in GL)."""
    end = significant(it.tokens)[-1]
    m = SEM_COMMENT.search(end.src.line_text(end.src.line_col(end.pos)[0]))
    if m is not None and m.group(1) == var.name:
        semantic, index = m.group(2).upper(), int(m.group(3))
        if semantic not in SEMANTICS:
            raise tok_error(
                var.tok,
                f"attribute {var.name}: unknown semantic {m.group(2)} in its // Sem comment",
                f"use one of {', '.join(SEMANTICS)}",
            )
        canonical = SEMANTICS[semantic] if index == 0 else None
        if canonical is None:
            st.warnings.append(
                f"{var.tok.src.where(var.tok.pos)}: attribute {var.name} ({semantic} {index}): "
                "the meshes supply no such vertex input, so it reads (0, 0, 0, 1)"
            )
        return canonical
    if var.name in FALLBACK_ATTRIBUTES:
        return var.name
    st.warnings.append(
        f"{var.tok.src.where(var.tok.pos)}: attribute {var.name} has no // Sem (...) comment "
        "and is not one of the framework's names (vPosition, vNormal, vUV, vTangent, "
        "vBitangent), so nothing feeds it and it reads (0, 0, 0, 1); add e.g. "
        "'// Sem (POSITION 0)' after its ';'"
    )
    return None


def location_count(var: Var) -> int:
    per = {"mat2": 2, "mat3": 3, "mat4": 4}.get(var.type, 1)
    return per * (var.array or 1)


def _varying_locations(vs: Stage, fs: Stage) -> dict[str, int]:
    """Locations by the vertex stage's declaration order; the fragment stage matches by name."""
    locations = {}
    next_loc = 0
    for name, var in vs.varyings.items():
        locations[name] = next_loc
        next_loc += location_count(var)
    for name, var in fs.varyings.items():
        out = vs.varyings.get(name)
        if out is None:
            raise tok_error(
                var.tok,
                f"varying {name} is read by the fragment shader but the vertex shader does "
                "not declare it",
                "declare and write it in the .vert file (varyings are matched by name)",
            )
        if (out.type, out.array) != (var.type, var.array):
            raise tok_error(
                var.tok,
                f"varying {name} is {type_text(var.type, var.array)} here but "
                f"{type_text(out.type, out.array)} in the vertex shader "
                f"({out.tok.src.where(out.tok.pos)})",
            )
    return locations
