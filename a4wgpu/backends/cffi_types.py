"""Fast C type-string parsing for wgpu-py's cffi instance (most of a fresh process's first frame).

Every distinct type string wgpu-py hands to ``ffi.new``/``ffi.cast``/``ffi.callback`` (about 75
per render, e.g. ``"WGPURenderPipelineDescriptor *"``) is parsed once by cffi's
``Parser.parse_type_and_quals``, which runs pycparser over a prelude declaring *every* typedef
name of wgpu.h (~900 lines) before the one-line type: ~12 ms a string, ~0.9 s of a 1.4 s first
frame.  pycparser needs a typedef name declared only if the name occurs in the text it parses,
so :func:`install` gives the ffi's parser a ``parse_type_and_quals`` that declares just the
typedef names occurring in the type string and then turns the tree into cffi's type model with
cffi's own code (``_get_type_and_quals``) — the same result, in ~0.2 ms.

Safety: ``install`` checks at import that the cffi internals it uses exist and that the fast
parse agrees with the declarations for a few known types; if anything differs it leaves cffi
alone (the first frame is then slow, never wrong).  tests/test_cffi_types.py compares the fast
parse with cffi's own full-prelude parse for every type string wgpu-py uses.
"""

from __future__ import annotations

import re
import weakref
from typing import Any

_IDENTIFIER = re.compile(r"[A-Za-z_]\w*")

#: Set by :func:`install`: "installed", or why the fast path was not installed.
STATE = "not tried"
#: Every type string parsed through the fast path (tests compare each with cffi's parse).
SEEN: set[str] = set()


def _parse_small(parser: Any, csource: str) -> Any:
    """cffi's ``Parser._parse`` with a prelude of only the typedef names ``csource`` uses."""
    from cffi import cparser

    csource, macros = cparser._preprocess(csource)
    typenames = sorted(_typedef_names(parser) & set(_IDENTIFIER.findall(csource)))
    common = cparser._common_type_names(csource) - set(typenames)
    lines = ['# 1 "<cdef automatic initialization code>"']
    lines += [f"typedef int {name};" for name in (*typenames, *sorted(common))]
    lines.append("typedef int __dotdotdotint__, __dotdotdotfloat__, __dotdotdot__;")
    lines += [f'# 1 "{cparser.CDEF_SOURCE_STRING}"', csource, ""]
    if cparser.lock is not None:
        cparser.lock.acquire()  # pycparser is not thread-safe (as cffi says)
    try:
        ast = cparser._get_parser().parse("\n".join(lines))
    except cparser.pycparser.c_parser.ParseError as exc:
        parser.convert_pycparser_error(exc, csource)
        raise
    finally:
        if cparser.lock is not None:
            cparser.lock.release()
    return ast, macros


#: Per parser (held weakly: a parser that goes does not leave its names, or an id, behind).
_TYPEDEFS: weakref.WeakKeyDictionary[Any, tuple[int, frozenset[str]]] = weakref.WeakKeyDictionary()


def _typedef_names(parser: Any) -> frozenset[str]:
    """The typedef names ``parser`` knows, recomputed when its declarations change in size."""
    size = len(parser._declarations)
    cached = _TYPEDEFS.get(parser)
    if cached is None or cached[0] != size:
        names = frozenset(k[8:] for k in parser._declarations if k.startswith("typedef "))
        _TYPEDEFS[parser] = cached = (size, names)
    return cached[1]


def fast_parse_type_and_quals(parser: Any, cdecl: str) -> tuple[Any, int]:
    """What ``parser.parse_type_and_quals(cdecl)`` returns, without the full prelude."""
    from cffi import CDefError, cparser

    ast, macros = _parse_small(parser, f"void __dummy(\n{cdecl}\n);")
    assert not macros
    node = ast.ext[-1].type.args.params[0]
    if isinstance(node, cparser.pycparser.c_ast.ID):
        raise CDefError(f"unknown identifier '{node.name}'")
    SEEN.add(cdecl)
    return parser._get_type_and_quals(node.type)


def cffi_parse_many(parser: Any, cdecls: list[str]) -> list[tuple[Any, int]]:
    """cffi's own parse (full prelude) of many type strings in one pycparser run, as
    ``parse_type_and_quals`` parses one: each string is a parameter of a dummy function."""
    ast = type(parser)._parse(parser, "void __dummy(\n" + ",\n".join(cdecls) + "\n);")[0]
    params = ast.ext[-1].type.args.params
    return [parser._get_type_and_quals(p.type) for p in params]


def _agrees(parser: Any) -> bool:
    """The fast parse gives the declared types for a struct, a pointer, an array, a function
    pointer type (cheap: compared with the declarations, no full-prelude parse)."""
    from cffi import model

    color = parser._declarations["typedef WGPUColor"][0]
    level = parser._declarations["typedef WGPULogLevel"][0]
    fn = fast_parse_type_and_quals(parser, "void(WGPULogLevel, void *)")[0]
    return (
        fast_parse_type_and_quals(parser, "WGPUColor")[0] is color
        and fast_parse_type_and_quals(parser, "WGPUColor *")[0] == model.PointerType(color)
        and fast_parse_type_and_quals(parser, "WGPUColor[]")[0] == model.ArrayType(color, None)
        and isinstance(fn, model.RawFunctionType)
        and fn.args == (level, model.voidp_type)
        and fn.result == model.void_type
    )


def install(ffi: Any) -> str:
    """Give ``ffi``'s parser the fast type-string parse if it checks out; returns ``STATE``."""
    global STATE
    parser = getattr(ffi, "_parser", None)
    try:
        from cffi import cparser

        needed = (cparser._preprocess, cparser._common_type_names, cparser._get_parser)
        assert all(callable(f) for f in needed) and hasattr(cparser, "CDEF_SOURCE_STRING")
        assert isinstance(parser._declarations, dict) and callable(parser._get_type_and_quals)
        if "parse_type_and_quals" in vars(parser):
            STATE = "installed"
            return STATE
        ok = _agrees(parser)
    except Exception as exc:  # any change inside cffi: keep its own (slow, correct) parse
        STATE = f"not installed: {type(exc).__name__}: {exc}"
        return STATE
    if not ok:
        STATE = "not installed: the fast parse disagreed with cffi's declarations"
        return STATE
    parser.parse_type_and_quals = lambda cdecl: fast_parse_type_and_quals(parser, cdecl)
    STATE = "installed"
    return STATE
