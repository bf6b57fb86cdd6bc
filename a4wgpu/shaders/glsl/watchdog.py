"""The loop watchdog: every loop of a translated shader pair is bounded, and a stop is recorded.

A shader whose loop never ends hangs a hardware GPU (the display freezes, or the driver resets
it); lavapipe silently stops each loop after 65,535 iterations, so the picture may even look
right.  Every ``for`` and ``while`` condition (a ``do … while`` ends in one too) first calls
``a4_wd_tick()``, which counts the iterations of all loops of one shader invocation and, past
``LOOP_LIMIT``, records the stop and ends that loop and every later one at once.

The record is the picture: a fragment whose invocation (or whose triangle's vertex) had a loop
stopped is painted the sentinel colour ``STOPPED_RGBA8`` — magenta with alpha 7/255, a value
no shading computation writes by chance — and every other fragment is left exactly as the
shader wrote it.  A stop in the vertex stage reaches the fragment stage through one extra flat
varying.  ``stopped_pixels`` counts the sentinel in a rendered image.
"""

from __future__ import annotations

import re
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

from ...errors import A4Warning
from .names import FRAG_OUT, PREFIX
from .sourcemap import Piece, SourceMap, Translation

#: Iterations of all loops of one invocation (one vertex, one fragment) before the watchdog
#: stops them.  Below lavapipe's own cap of 65,535 per loop, so an endless loop is stopped —
#: and recorded — by the watchdog before the driver cuts it silently; far above an honest
#: shader's needs (16 lights × a 1,000-step inner loop is 16,000).
LOOP_LIMIT = 50_000

TICK = PREFIX + "wd_tick"
MAIN = PREFIX + "wd_main"
HIT = PREFIX + "wd_hit"
#: What a stopped fragment writes, as rgba8 (alpha 7/255: the course's own shaders write 1 or 0).
STOPPED_RGBA8 = (255, 0, 255, 7)
VERTEX_HIT = PREFIX + "wd_vertex_hit"

_GLOBALS = f"""
// the loop watchdog (a4wgpu/shaders/glsl/watchdog.py): every loop condition counts here
int {PREFIX}wd_count = 0;
bool {HIT} = false;
bool {TICK}() {{
    {PREFIX}wd_count += 1;
    if ({PREFIX}wd_count > {LOOP_LIMIT}) {{
        {HIT} = true;
        return false;
    }}
    return true;
}}
"""


def guard_loops(
    vertex: Translation, fragment: Translation, free_location: int
) -> tuple[Translation, Translation]:
    """The pair with every loop bounded; ``free_location``: a varying location neither stage
    uses (it carries a stop in the vertex stage to the fragment stage)."""
    vary = f"layout(location={free_location}) flat"
    vs_decl = f"{vary} out int {VERTEX_HIT};\n"
    vs_main = (
        f"\nvoid main() {{\n    {VERTEX_HIT} = 0;\n    {MAIN}();\n"
        f"    if ({HIT}) {{\n        {VERTEX_HIT} = 1;\n    }}\n}}\n"
    )
    fs_decl = f"{vary} in int {VERTEX_HIT};\n"
    fs_main = (
        f"\nvoid main() {{\n    {MAIN}();\n    if ({HIT} || {VERTEX_HIT} != 0) {{\n"
        f"        {FRAG_OUT} = vec4(1.0, 0.0, 1.0, {STOPPED_RGBA8[3]}.0 / 255.0);\n    }}\n}}\n"
    )
    return _guard(vertex, vs_decl, vs_main), _guard(fragment, fs_decl, fs_main)


def _guard(tr: Translation, declaration: str, entry: str) -> Translation:
    pieces = list(tr.source_map.pieces)
    out: list[Piece] = []
    k = 0
    while k < len(pieces):
        p = pieces[k]
        if _is_word(p, "for") or _is_word(p, "while"):
            k = _bound_loop(pieces, k, out)
            continue
        out.append(_renamed_main(p))
        k += 1
    head = 1
    while head < len(out) and out[head].origin is None and out[head].text.startswith("#define"):
        head += 1  # after #version and the flags' #defines
    out[head:head] = [Piece(_GLOBALS + declaration, None, False)]
    out.append(Piece(entry, None, False))
    text = "".join(p.text for p in out)
    functions, bodies = dict(tr.functions), dict(tr.bodies)
    if "main" in functions:  # naga names the renamed entry point in its messages
        functions[MAIN] = functions["main"]
    if "main" in bodies:
        bodies[MAIN] = bodies["main"]
    return replace(tr, text=text, source_map=SourceMap(out), functions=functions, bodies=bodies)


def _is_word(p: Piece, word: str) -> bool:
    return p.verbatim and p.text == word and p.origin is not None and p.origin.kind == "id"


_GENERATED_MAIN = re.compile(r"\bvoid main\(\)")


def _renamed_main(p: Piece) -> Piece:
    """The entry point renamed, whether the shader's own ``main`` or the translator's wrapper."""
    if _is_word(p, "main"):
        return Piece(MAIN, p.origin, False)
    if p.origin is None and _GENERATED_MAIN.search(p.text):
        return Piece(_GENERATED_MAIN.sub(f"void {MAIN}()", p.text), None, False)
    return p


def _bound_loop(pieces: list[Piece], k: int, out: list[Piece]) -> int:
    """Copy the loop keyword at ``k`` and its parenthesised header with the tick added to the
    condition; returns the index after the header."""
    keyword = pieces[k].text
    out.append(pieces[k])
    k += 1
    while k < len(pieces) and pieces[k].text != "(":
        out.append(pieces[k])  # whitespace, comments
        k += 1
    if k == len(pieces):
        return k
    close = _matching(pieces, k)
    header = pieces[k + 1 : close]
    out.append(pieces[k])
    if keyword == "while":
        out += [Piece(f"{TICK}() && (", None, False), *header, Piece(")", None, False)]
    else:  # for (init; cond; step): the condition is between the first two top-level ';'
        semis = [j for j, p in enumerate(header) if p.text == ";" and _depth(header, j) == 0]
        if len(semis) < 2:
            out += header  # not a for header naga would take: leave it to report the error
        else:
            a, b = semis[0], semis[1]
            cond = header[a + 1 : b]
            out += header[: a + 1]
            if any(p.text.strip() for p in cond):
                out += [Piece(f" {TICK}() && (", None, False), *cond, Piece(")", None, False)]
            else:
                out.append(Piece(f" {TICK}()", None, False))
            out += header[b:]
    out.append(pieces[close] if close < len(pieces) else Piece(")", None, False))
    return close + 1


def _matching(pieces: list[Piece], open_k: int) -> int:
    depth = 0
    for j in range(open_k, len(pieces)):
        t = pieces[j].text
        if t == "(":
            depth += 1
        elif t == ")":
            depth -= 1
            if depth == 0:
                return j
    return len(pieces)


def _depth(pieces: list[Piece], j: int) -> int:
    depth = 0
    for p in pieces[:j]:
        depth += p.text in ("(", "[", "{")
        depth -= p.text in (")", "]", "}")
    return depth


def stopped_pixels(image: np.ndarray) -> int:
    """How many pixels of an rgba8 render of translated shaders had a loop stopped by the
    watchdog (painted exactly ``STOPPED_RGBA8``)."""
    if image.dtype != np.uint8:
        return 0  # a float target: the sentinel is only exact in rgba8
    return int(np.count_nonzero((image[..., :4] == np.array(STOPPED_RGBA8, np.uint8)).all(-1)))


def loop_warning(image: np.ndarray) -> str | None:
    """The warning for a render whose shaders had loops stopped, or None."""
    n = stopped_pixels(image)
    if n == 0:
        return None
    return (
        f"a loop did not end in {n} pixel{'s' if n != 1 else ''}: the loop watchdog stopped it "
        f"after {LOOP_LIMIT:,} iterations and painted those pixels magenta (on a GPU without "
        "a watchdog this shader hangs the display); check every loop's condition and that its "
        "counter moves"
    )


def warn_if_stopped(image: np.ndarray, scene: Path) -> None:
    """An ``A4Warning`` (printed by the command line as ``a4wgpu: warning: …``) when the
    render of ``scene`` had loops stopped."""
    text = loop_warning(image)
    if text:
        warnings.warn(A4Warning(f"{scene}: {text}"), stacklevel=3)
