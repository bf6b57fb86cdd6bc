"""The emitter: Vulkan GLSL 450 text, callee-first, with every piece located."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from ..providers import SAMPLER_BINDING, TEXTURE_BINDINGS
from .around_main import (
    attribute_default,
    derived_attributes,
    global_var,
    move_initializers,
    split_varying,
)  # fmt: skip
from .interface import LEGACY_TEXTURES, interface_blocks
from .lexer import (
    Token,
    closing_brackets,
    next_significant,
    significant,
    split_args,
    tok_error,
)
from .naga_gaps import indexed_conditional, rewrite_naga_gap, struct_members, while_declaration
from .names import (
    ALLOWED_BUILTINS,
    BITANGENT,
    FRAG_OUT,
    PRECISIONS,
    PREFIX,
    QUALIFIERS,
    RENAMED,
    SAMPLER,
    TEXTURE_CALLS,
    TEXTURE_UNIFORMS,
    UNSUPPORTED_CALLS,
)  # fmt: skip
from .preprocessor import Directive, Item
from .shapes import SCALAR, SCALAR_HELPERS, Shapes, declared_types, matrix_comp_mult
from .sourcemap import Piece, SourceMap, Translation
from .stage import Stage
from .toplevel import TopItem


def emit(
    st: Stage,
    attributes: Sequence[str],
    locations: dict[str, int],
    flags: frozenset[str],
    declared: set[str],
) -> Translation:
    pieces: list[Piece] = []

    def gen(text: str, origin: Token | None = None) -> None:
        pieces.append(Piece(text, origin, False))

    name = Path(st.source.name).name
    gen(f"#version 450\n// {name}: {st.stage} stage, translated from GLSL 1.20 by a4wgpu "
        "(do not edit)\n")  # fmt: skip
    for flag in sorted(flags):
        gen(f"#define {flag} 1\n")
    # uniform blocks: a member neither stage declared gets a name it cannot clash with (the
    # same names in both stages, so the pair also links as one program, e.g. in glslang)
    for block in interface_blocks():
        used = [m for m in block.members if m.name in st.uniforms]
        if not used:
            continue
        gen(f"layout(set={block.group}, binding={block.binding}, std140) uniform {block.name} {{\n")
        for m in block.members:
            gname = m.name
            var = st.uniforms.get(gname)
            name = gname if gname in declared else PREFIX + gname
            gen(f"    {m.type} ")
            gen(name, var.tok if var else None)
            gen(f"{'' if m.array is None else f'[{m.array}]'};\n")
        gen("};\n")
    textures = [v for v in st.uniforms.values() if v.name in TEXTURE_UNIFORMS]
    if textures:
        gen(f"layout(set=2, binding={SAMPLER_BINDING}) uniform sampler {SAMPLER};\n")
        for var in textures:
            slot, type_ = TEXTURE_UNIFORMS[var.name]
            gen(f"layout(set=2, binding={TEXTURE_BINDINGS[slot]}) uniform "
                f"{'textureCube' if type_ == 'samplerCube' else 'texture2D'} ")  # fmt: skip
            gen(var.name, var.tok)
            gen(";\n")
    if st.stage == "fragment":
        gen(f"layout(location=0) out vec4 {FRAG_OUT};\n")
    for var in st.unset.values():  # uniforms nothing sets read zero, as in GL
        gen(f"{var.type} ")
        gen(var.name, var.tok)
        init = f" = {var.type}(0)" if var.array is None and var.type in _ZERO_OK else ""
        gen(f"{'' if var.array is None else f'[{var.array}]'}{init};\n")
    ctx = _Rewriter(st)
    prologue: list[Piece] = []  # statements run before the shader's own main, in order
    epilogue: list[Piece] = []  # and after it
    pieces += derived_attributes(st, attributes, prologue)
    initializers: list[Piece] = []
    # globals in file order (providers' first), then functions callee-first
    functions: dict[str, list[TopItem]] = {}
    order: list[str] = []
    for it in st.provider_items + st.items:
        if it.kind == "function":
            if it.name not in functions:
                order.append(it.name)
            functions.setdefault(it.name, []).append(it)
            continue
        if it.kind == "prototype":
            continue  # definitions are emitted callee-first instead
        if it.kind == "decl":
            replaced = _rewrite_decl(st, it, attributes, locations, prologue, epilogue)
            if replaced is None:
                replaced = move_initializers(ctx, it, initializers)
            if replaced is not None:
                pieces += ctx.trivia(it.lead) + replaced
                continue
        pieces += ctx.rewrite(it.lead + it.body)
    prologue += initializers
    warnings = list(st.warnings)
    if st.stage == "vertex" and not any(
        t.text == "gl_Position" for it in st.items for t in _all_tokens(it)
    ):  # GL leaves it undefined; naga refuses a vertex stage without it: w = 0, nothing drawn
        prologue.insert(0, Piece("    gl_Position = vec4(0.0);\n", None, False))
        warnings.append(f"{st.source.name}: the vertex shader never writes gl_Position, so "
                           "nothing it draws is visible; set it, e.g. gl_Position = mProj * "
                           "mView * mWorld * vec4(vPosition, 1.0)")  # fmt: skip
    ctx.rename_main = bool(prologue or epilogue)
    provider_names = {it.name for it in st.provider_items if it.kind == "function"}
    helpers_at = len(pieces)
    for it in _callee_first(functions, order, st):
        if it.name in provider_names and provider_names:
            gen("\n// the providers this stage calls, generated for the material's inputs\n")
            provider_names = set()
        ctx.enter_function(it)
        pieces += ctx.rewrite(it.lead + it.body)
        ctx.leave_function()
    if ctx.rename_main:
        # globals that need run-time values, bitangents, matrix varyings: set around main
        gen("\n// set up what GLSL 1.20 gives before main and passes on after it\nvoid main() {\n")
        pieces += prologue
        gen(f"    {PREFIX}main();\n")
        pieces += epilogue
        gen("}\n")
    if ctx.helpers or ctx.gap_helpers:  # built-ins and constructs naga lacks (naga_gaps.py)
        text = "\n".join(
            [matrix_comp_mult() if h == "matrixCompMult" else SCALAR_HELPERS[h]
             for h in sorted(ctx.helpers)] + list(ctx.gap_helpers.values())
        )  # fmt: skip
        pieces[helpers_at:helpers_at] = [
            Piece(
                f"\n// GLSL 1.20 built-ins naga lacks, of the same meaning\n{text}\n", None, False
            )
        ]
    # a byte of the file that is not UTF-8 can only be left in a comment (the lexer refuses it
    # elsewhere): '?' for it, one character for one, so the source map's offsets hold
    text = re.sub("[\udc80-\udcff]", "?", "".join(p.text for p in pieces))
    fn_tokens = {
        name: next(t for t in its[0].tokens if t.text == name) for name, its in functions.items()
    }
    bodies = {name: its[0].tokens for name, its in functions.items()}
    return Translation(st.stage, st.source, text, SourceMap(pieces), fn_tokens, tuple(warnings),
                       bodies, dict(ctx.global_types), dict(ctx.returns))  # fmt: skip


def _rewrite_decl(
    st: Stage,
    it: TopItem,
    attributes: Sequence[str],
    locations: dict[str, int],
    prologue: list[Piece],
    epilogue: list[Piece],
) -> list[Piece] | None:
    """Pieces replacing a uniform/attribute/varying declaration ([] drops it), or None."""
    sig = significant(it.tokens)
    storage = next((t for t in sig if t.text in ("uniform", "attribute", "varying")), None)
    if storage is None or storage.text not in [t.text for t in sig[:4]]:
        return None
    if storage.text == "uniform":
        return []  # the blocks above hold it
    type_i = next(k for k, t in enumerate(sig) if t.kind == "id" and t.text not in
                  QUALIFIERS | PRECISIONS)  # fmt: skip
    type_tok = sig[type_i]
    pieces: list[Piece] = []
    names = [t for t in sig[type_i + 1 :] if t.kind == "id" and t.text in
             (st.attributes if storage.text == "attribute" else st.varyings)]  # fmt: skip
    centroid = any(t.text == "centroid" for t in sig[:type_i])
    for name_tok in names:
        var = (st.attributes if storage.text == "attribute" else st.varyings)[name_tok.text]
        if var.tok is not name_tok:
            continue
        if storage.text == "attribute":
            canonical = st.bindings[var.name]
            if canonical is None or canonical == BITANGENT or var.name in st.indirect:
                pieces += global_var(var, type_tok, name_tok, attribute_default(var, canonical))
                continue
            loc, direction = attributes.index(canonical), "in"
        else:
            loc, direction = locations.get(var.name), "out" if st.stage == "vertex" else "in"
            if loc is None:
                continue  # unreachable: unmatched fragment varyings were refused
            if var.array is not None or var.type.startswith("mat"):
                pieces += split_varying(st, var, type_tok, name_tok, loc, direction, centroid,
                                         prologue, epilogue)  # fmt: skip
                continue
        text = f"layout(location={loc}) {'centroid ' if centroid else ''}{direction} "
        pieces.append(Piece(text, storage, False))
        pieces.append(Piece(type_tok.text, type_tok, True))
        pieces.append(Piece(" ", None, False))
        pieces.append(Piece(var.name, name_tok, True))
        if var.array is not None:
            pieces.append(Piece(f"[{var.array}]", name_tok, False))
        pieces.append(Piece(";", name_tok, False))
        pieces.append(Piece("\n", None, False))
    trailing = it.body[len(it.body) - 1]
    if isinstance(trailing, Token) and trailing.kind == "nl" and pieces:
        last = pieces.pop()  # the generated newline, replaced by the file's own (and comments)
        if last.text != "\n":
            pieces.append(Piece(last.text.removesuffix("\n"), last.origin, False))
        tail = [t for t in it.body[::-1] if isinstance(t, Token)]
        comments = []
        for t in tail[1:]:
            if t.kind == "comment":
                comments.append(t)
            elif t.kind != "ws":
                break
        for c in reversed(comments):
            pieces += [Piece(" ", None, False), Piece(c.text, c, True)]
        pieces.append(Piece("\n", trailing, True))
    return pieces


_COMPONENT = {c: k for names in ("xyzw", "rgba", "stpq") for k, c in enumerate(names)}
_ZERO_OK = frozenset(
    "float int bool vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 mat2x2 "  # noqa: SIM905
    "mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4".split()
)


def _callee_first(
    functions: dict[str, list[TopItem]], order: list[str], st: Stage
) -> list[TopItem]:
    """Function definitions ordered so each comes after everything it may call (every overload
    of a name it calls), else in file order; recursion is refused."""
    macro_refs = {
        name: [t.text for t in m.body if t.kind == "id"] for name, m in st.pre.macros.items()
    }

    def callees(item: TopItem) -> list[TopItem]:
        # calls, and (transitively) every identifier in the body of a macro the function uses
        out: list[TopItem] = []
        stack = list(item.calls)
        seen = set()
        while stack:
            c = stack.pop(0)
            if c in seen:
                continue
            seen.add(c)
            bare = c.lstrip("?")
            if bare in st.pre.macros:
                stack.extend(macro_refs[bare])
            elif c in functions:
                overloads = functions[c]
                if len(overloads) == 1 and overloads[0] is item:
                    out.append(item)  # a call of itself: recursion
                out += [o for o in overloads if o is not item and o not in out]
        return out

    result: list[TopItem] = []
    state: dict[int, int] = {}  # 1 visiting, 2 done
    path: list[TopItem] = []

    def visit(item: TopItem) -> None:
        if state.get(id(item)) == 2:
            return
        if state.get(id(item)) == 1:
            cycle = [x.name for x in path[path.index(item) :]] + [item.name]
            raise tok_error(
                item.first, f"recursion ({' → '.join(cycle)}) is not allowed in GLSL",
                "rewrite it as a loop",
            )  # fmt: skip
        state[id(item)] = 1
        path.append(item)
        for callee in callees(item):
            visit(callee)
        path.pop()
        state[id(item)] = 2
        result.append(item)

    for name in order:
        for item in functions[name]:
            visit(item)
    return result


class _Rewriter:
    """Token-level rewriting of code: built-ins, texture calls, renamed identifiers."""

    def __init__(self, st: Stage):
        self.st = st
        self.rename_main = False  # the shader's main becomes a4_main, called by a new main
        self.helpers: set[str] = set()  # helper functions the rewritten calls need
        self.global_types: dict[str, str] = {}
        self.returns: dict[str, str] = {}
        for it in st.provider_items + st.items:
            if it.kind == "decl":
                declared_types(it.tokens, self.global_types)
            elif it.kind in ("function", "prototype"):
                head = [t.text for t in significant(it.tokens) if t.text not in PRECISIONS]
                self.returns[it.name] = head[0] if head else ""
        for var in [*st.uniforms.values(), *st.unset.values(), *st.attributes.values(),
                    *st.varyings.values()]:  # fmt: skip
            self.global_types[var.name] = var.type + ("[]" if var.array is not None else "")
        self.shapes = Shapes(self.global_types, self.returns)
        self.as_float: set[int] = set()  # ids of int literals returned by a float function
        globals_ = [t for it in st.items if it.kind == "decl" for t in it.tokens]
        self.structs = struct_members(globals_)
        self.gap_helpers: dict[str, str] = {}  # name → text, in the order they are needed
        self.global_structs = self._struct_vars(globals_, {})
        self.struct_vars = self.global_structs

    def enter_function(self, it: TopItem) -> None:
        """Typing context of a function: its parameters and locals, and ``return 0;`` in a
        float function (naga converts no returned int, GLSL 1.20 does)."""
        types = declared_types(it.tokens, dict(self.global_types))
        self.shapes = Shapes(types, self.returns)
        self.struct_vars = self._struct_vars(it.tokens, dict(self.global_structs))
        if self.returns.get(it.name) != "float":
            return
        sig = significant(it.tokens)
        for k, tok in enumerate(sig[:-2]):
            if tok.text == "return":
                j = k + 1 + (sig[k + 1].text == "-")
                if sig[j].kind == "num" and re.fullmatch(r"[1-9]\d*|0", sig[j].text) and \
                        sig[j + 1].text == ";":  # fmt: skip
                    self.as_float.add(id(sig[j]))

    def _check_constructor(self, t: Token, args: list[list[Token]]) -> None:
        """GLSL refuses a vector constructor with arguments left over once it is full (naga
        drops them silently)."""
        sizes = [self.shapes.components(a) for a in args]
        want = int(t.text[-1])
        if len(args) > 1 and None not in sizes and sum(sizes[:-1]) >= want:  # type: ignore[arg-type]
            raise tok_error(
                t, f"too many arguments to {t.text}(...): it has all {want} components before "
                "the last argument", "drop the extra arguments or use a swizzle (v.xy)",
            )  # fmt: skip

    def leave_function(self) -> None:
        self.shapes = Shapes(self.global_types, self.returns)
        self.as_float = set()
        self.struct_vars = self.global_structs

    def _struct_vars(self, toks: list[Token], into: dict[str, str]) -> dict[str, str]:
        """``name → struct type`` of every ``S name`` (not an array) among ``toks``."""
        sig = significant(toks)
        for k in range(len(sig) - 2):
            if sig[k].text in self.structs and sig[k + 1].kind == "id" and \
                    sig[k + 2].text != "[" and (k == 0 or sig[k - 1].text != "struct"):  # fmt: skip
                into[sig[k + 1].text] = sig[k].text
        return into

    def trivia(self, items: list[Item]) -> list[Piece]:
        return self.rewrite(items)

    def rewrite(self, items: Sequence[Item]) -> list[Piece]:
        out: list[Piece] = []
        toks: list[Token] = []
        for item in items:
            if isinstance(item, Directive):
                out += self._tokens(toks)
                toks = []
                out += self._directive(item)
            else:
                toks.append(item)
        out += self._tokens(toks)
        return out

    def _directive(self, d: Directive) -> list[Piece]:
        if d.name == "extension" and d.args and d.args[0].text == "GL_ARB_shader_texture_lod":
            return [Piece("// " + "".join(t.text for t in d.tokens), d.at, False)]  # built in
        if d.name == "define":  # rewrite the body like code (it may hold gl_FragColor)
            sig_idx = [i for i, t in enumerate(d.tokens) if not t.trivia]
            head = d.tokens[: sig_idx[2] + 1]
            return [Piece(t.text, t, True) for t in head] + self._tokens(d.tokens[sig_idx[2] + 1 :])
        return [Piece(t.text, t, True) for t in d.tokens]

    def _column_components(self, toks: list[Token]) -> dict[int, str]:
        """``m[i].y`` of a matrix ``m`` as ``m[i][1]`` (token id → replacement text; the '.'
        becomes nothing): naga cannot assign through a swizzle of a matrix column."""
        out: dict[int, str] = {}
        sig = [t for t in toks if not t.trivia]
        for k, tok in enumerate(sig[:-4]):
            type_ = self.shapes.types.get(tok.text) if tok.kind == "id" else None
            if type_ is None or not type_.startswith("mat") or sig[k + 1].text != "[":
                continue
            depth, j = 0, k + 1
            while j < len(sig):
                depth += sig[j].text == "["
                depth -= sig[j].text == "]"
                if depth == 0:
                    break
                j += 1
            if j + 2 < len(sig) and sig[j + 1].text == "." and sig[j + 2].kind == "id":
                index = _COMPONENT.get(sig[j + 2].text)
                if index is not None:
                    out[id(sig[j + 1])] = ""
                    out[id(sig[j + 2])] = f"[{index}]"
        return out

    def _tokens(self, toks: list[Token]) -> list[Piece]:
        out: list[Piece] = []
        i = 0
        stage = self.st.stage
        columns = self._column_components(toks)
        closers = closing_brackets(toks)
        while i < len(toks):
            t = toks[i]
            if id(t) in columns:
                out.append(Piece(columns[id(t)], t, False))
                i += 1
                continue
            if t.text == "(" and t.kind == "punct":
                rewritten = indexed_conditional(self, toks, i, closers.get(i))
                if rewritten is not None:
                    pieces, i = rewritten
                    out += pieces
                    continue
            if t.kind != "id":
                if id(t) in self.as_float:
                    out.append(Piece(t.text + ".0", t, False))
                else:
                    out.append(Piece(t.text, t, True))
                i += 1
                continue
            name = t.text
            nxt = next_significant(toks, i + 1)
            is_call = nxt is not None and toks[nxt].text == "("
            gap = rewrite_naga_gap(self, toks, i, nxt if is_call else None)
            if gap is not None:
                pieces, i = gap
                out += pieces
                continue
            if name == "while" and is_call:
                assert nxt is not None
                rewritten = while_declaration(self, toks, i, nxt)
                if rewritten is not None:
                    pieces, i = rewritten
                    out += pieces
                    continue
            if name == "gl_FragColor":
                if stage != "fragment":
                    raise tok_error(t, "gl_FragColor is only available in the fragment shader")
                out.append(Piece(FRAG_OUT, t, False))
            elif name == "gl_FragData":
                index = [toks[j].text for j in _sig_indices(toks, i + 1, 3)]
                if stage != "fragment" or index != ["[", "0", "]"]:
                    raise tok_error(
                        t, "gl_FragData[n] with n other than 0: the framework renders to one "
                        "colour target", "write gl_FragColor or gl_FragData[0]",
                    )  # fmt: skip
                out.append(Piece(FRAG_OUT, t, False))
                i = _sig_indices(toks, i + 1, 3)[-1] + 1
                continue
            elif (name in SCALAR_HELPERS or name == "matrixCompMult") and is_call:
                assert nxt is not None
                args, _ = split_args(toks, nxt)
                looked = args if name == "dot" else args[:1]
                if name == "matrixCompMult" or any(self.shapes.shape(a) == SCALAR for a in looked):
                    self.helpers.add(name)
                    out.append(Piece(PREFIX + name, t, False))
                else:
                    out.append(Piece(name, t, True))
            elif is_call and re.fullmatch(r"[ib]?vec[234]", name):
                assert nxt is not None
                self._check_constructor(t, split_args(toks, nxt)[0])
                out.append(Piece(name, t, True))
            elif name == "main" and self.rename_main:
                out.append(Piece(PREFIX + "main", t, False))
            elif name.startswith("gl_") and name not in ALLOWED_BUILTINS[stage]:
                raise tok_error(
                    t,
                    f"built-in {name} is not available to {stage} shaders of this framework",
                    "use the framework's uniforms (mWorld, mView, mProj, mViewProjection, ...) "
                    "and attributes (vPosition, vNormal, vUV)",
                )
            elif name in TEXTURE_CALLS and is_call:
                assert nxt is not None
                pieces, i = self._texture_call(toks, i, nxt)
                out += pieces
                continue
            elif name in UNSUPPORTED_CALLS or (name in TEXTURE_CALLS and not is_call):
                raise tok_error(
                    t,
                    f"{name} is not supported by the translator",
                    "read textures through the providers (getDiffuseColor(uv), ...)",
                )
            elif name in RENAMED or name.startswith(PREFIX):
                out.append(Piece(PREFIX + name, t, False))  # a 450 keyword: rename
            else:
                out.append(Piece(name, t, True))
            i += 1
        return out

    def _texture_call(self, toks: list[Token], i: int, open_i: int) -> tuple[list[Piece], int]:
        fn = toks[i]
        sampler_type, kind, want = TEXTURE_CALLS[fn.text]
        args, close_i = split_args(toks, open_i)
        bias = kind == "sample" and len(args) == 3
        if len(args) != want and not bias:
            raise tok_error(fn, f"{fn.text} takes {want} arguments, got {len(args)}")
        first = significant(args[0])
        if len(first) == 1 and first[0].text not in self.st.uniforms:
            alias = LEGACY_TEXTURES.get(first[0].text)  # glsl_ref's earlier names
            if alias is not None and alias in self.st.uniforms:
                first = [Token("id", alias, first[0].src, first[0].pos)]
        var = self.st.uniforms.get(first[0].text) if len(first) == 1 else None
        if var is not None and kind == "size" and var.type == "samplerCube":
            sampler_type = "samplerCube"
        if var is None and len(first) == 1 and first[0].text in TEXTURE_UNIFORMS:
            slot = TEXTURE_UNIFORMS[first[0].text][0]
            raise tok_error(
                first[0],
                f"{fn.text}({first[0].text}, ...): {first[0].text} exists only where the "
                f"material's {slot} input is a texture (for a colour the framework declares "
                f"col{slot.capitalize()})",
                f"call get{slot.capitalize()}Color(...), which works for both",
            )
        if var is None or var.type != sampler_type:
            raise tok_error(
                first[0] if first else fn,
                f"{fn.text}: the first argument must be a framework {sampler_type}",
                "read textures through the providers (getDiffuseColor(uv), ...)",
            )
        if bias and self.st.stage == "vertex":
            raise tok_error(fn, f"{fn.text} with a bias is not allowed in the vertex stage")
        # naga rejects implicit-LOD sampling in the vertex stage: level 0 (no mipmaps anyway)
        implicit_in_vertex = kind == "sample" and self.st.stage == "vertex"
        name = {"sample": "texture", "lod": "textureLod", "fetch": "texelFetch",
                "size": "textureSize"}[kind]  # fmt: skip
        out = [Piece("textureLod" if implicit_in_vertex else name, fn, False)]
        out.append(Piece("(", toks[open_i], True))
        out.append(Piece(f"{sampler_type}(", fn, False))
        out.append(Piece(first[0].text, first[0], True))
        out.append(Piece(f", {SAMPLER})", fn, False))
        for arg in args[1:]:
            out.append(Piece(",", fn, False))
            out += self._tokens(arg)
        if implicit_in_vertex:
            out.append(Piece(", 0.0", fn, False))
        out.append(Piece(")", toks[close_i], True))
        return out, close_i + 1


def _all_tokens(it: TopItem) -> list[Token]:
    """An item's tokens, those of its directives (a #define's body) included."""
    out: list[Token] = []
    for x in it.body:
        out += x.tokens if isinstance(x, Directive) else [x]
    return out


def _sig_indices(toks: list[Token], i: int, count: int) -> list[int]:
    """Indices of the next ``count`` significant tokens from ``i`` (fewer at the end)."""
    out = []
    while i < len(toks) and len(out) < count:
        if not toks[i].trivia:
            out.append(i)
        i += 1
    return out
