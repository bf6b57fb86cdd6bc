"""Top-level splitting: directives, declarations, prototypes and functions."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from .lexer import Token, significant, tok_error
from .preprocessor import Directive, Item

# --- top-level structure -------------------------------------------------------------------------


@dataclass
class TopItem:
    """A top-level piece: leading trivia, then a directive, declaration or function."""

    kind: str  # directive, decl, prototype, function, trailer
    lead: list[Item]
    body: list[Item]
    name: str = ""  # function / prototype name
    calls: list[str] = field(default_factory=list)  # identifiers called (and macros used)

    @property
    def tokens(self) -> list[Token]:
        return [t for t in self.body if isinstance(t, Token)]

    @property
    def first(self) -> Token:
        for t in self.body:
            return t if isinstance(t, Token) else t.at
        raise AssertionError("empty item")


def split_top_level(items: list[Item]) -> list[TopItem]:
    """Top-level items; trivia after an item up to the end of its line stays with it."""
    out: list[TopItem] = []
    lead: list[Item] = []
    i, n = 0, len(items)
    while i < n:
        item = items[i]
        if isinstance(item, Directive):
            out.append(TopItem("directive", lead, [item]))
            lead = []
            i += 1
            continue
        if item.trivia:
            lead.append(item)
            i += 1
            continue
        start = i
        depth = 0
        kind = None
        sig_before_brace: list[Token] = []
        while i < n:
            t = items[i]
            i += 1
            if isinstance(t, Directive) or t.trivia:
                continue
            if t.text in "([":
                depth += 1
            elif t.text in ")]":
                depth -= 1
            elif t.text == "{":
                if depth == 0 and kind is None:
                    sig = significant(x for x in items[start : i - 1] if isinstance(x, Token))
                    sig_before_brace = sig
                    if sig and sig[-1].text == ")" and not any(s.text == "=" for s in sig):
                        kind = "function"
                    else:
                        kind = "braced"
                depth += 1
            elif t.text == "}":
                depth -= 1
                if depth == 0 and kind == "function":
                    break
            elif t.text == ";" and depth == 0:
                break
            if depth < 0:
                raise tok_error(t, f"unbalanced {t.text!r}")
        else:
            last = items[i - 1]
            at = last if isinstance(last, Token) else last.at
            raise tok_error(at, "unexpected end of file (missing ';' or '}')")
        body = items[start:i]
        # trailing trivia on the same line belongs to this item
        while i < n and isinstance(items[i], Token) and items[i].kind in ("ws", "comment"):
            body.append(items[i])
            i += 1
        if i < n and isinstance(items[i], Token) and items[i].kind == "nl":
            body.append(items[i])
            i += 1
        sig = significant(t for t in body if isinstance(t, Token))
        if kind == "function":
            name = _function_name(sig_before_brace)
            out.append(TopItem("function", lead, body, name, _calls(body)))
        elif kind is None and _is_prototype(sig):
            out.append(TopItem("prototype", lead, body, _function_name(sig[:-1])))
        else:
            out.append(TopItem("decl", lead, body))
        lead = []
    if lead:
        out.append(TopItem("trailer", lead, []))
    return out


def _function_name(sig: list[Token]) -> str:
    depth = 0
    for k in range(len(sig) - 1, -1, -1):
        t = sig[k].text
        if t == ")":
            depth += 1
        elif t == "(":
            depth -= 1
            if depth == 0:
                if k == 0 or sig[k - 1].kind != "id":
                    raise tok_error(sig[k], "expected a function name before '('")
                return sig[k - 1].text
    raise tok_error(sig[0], "cannot find the function's name")


def _is_prototype(sig: list[Token]) -> bool:
    if len(sig) < 4 or sig[-1].text != ";" or sig[-2].text != ")":
        return False
    first_paren = next(k for k, t in enumerate(sig) if t.text in "(=[")
    return sig[first_paren].text == "(" and first_paren > 0 and sig[first_paren - 1].kind == "id"


def _calls(body: Sequence[Item]) -> list[str]:
    """Names a function body refers to, in order: calls (an identifier before '(') as they are,
    other identifiers prefixed with '?' (they matter only when they name a macro)."""
    toks = [t for t in body if isinstance(t, Token) and not t.trivia]
    start = next((k for k, t in enumerate(toks) if t.text == "{"), len(toks))
    toks = toks[start:]  # the body only: the function's own name is not a call
    names: list[str] = []
    for k, t in enumerate(toks):
        if t.kind != "id":
            continue
        call = k + 1 < len(toks) and toks[k + 1].text == "("
        name = t.text if call else "?" + t.text
        if name not in names:
            names.append(name)
    return names
