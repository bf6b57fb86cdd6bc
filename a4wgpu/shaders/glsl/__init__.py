"""GLSL 1.20 (the assignment's dialect) → Vulkan GLSL 450 for naga (docs/design.md §7).

The translation works on tokens, never on raw text, so a comment or a macro body that holds
``uniform`` or ``varying`` is left alone.  Per stage it

1. tokenizes the file (comments, line continuations, numbers, identifiers, strings);
2. resolves ``#if``/``#ifdef``/``#ifndef``/``#elif``/``#else``/``#endif`` with the variant's
   flags (``TANGENTS``, ``DISPLACED_NORMALS``) and the file's own ``#define``s — it must, since
   it moves functions and a conditional may not straddle a move; ``#define`` is passed through
   and the flags are also emitted as ``#define FLAG 1``;
3. splits the file into top-level items (directives, declarations, prototypes, functions);
4. replaces the loose ``uniform``s of the framework interface (docs/design.md §3) by std140
   blocks laid out by the one interface description (``a4wgpu/shaders/interface.py``) — the
   same buffers the WGSL backend binds;
5. turns ``attribute`` into ``layout(location=N) in`` in the variant's attribute order and
   ``varying`` into ``out``/``in`` with locations taken from the vertex stage's order, matched by
   name in the fragment stage; ``gl_FragColor`` becomes ``layout(location=0) out vec4``;
6. adds the providers the stage calls, written as the course framework wrote them (GLSL 1.20
   with ``texture2D``/``textureCube``) and translated like user code: ``texture2D(t, uv)``
   becomes ``texture(sampler2D(t, sLinear), uv)`` in the fragment stage and
   ``textureLod(..., 0.0)`` in the vertex stage (naga requires an explicit level there);
7. emits the functions callee-first (naga requires a function to be defined before a call to
   it; prototypes are dropped), keeping the file's order wherever it is already valid.

Every piece of output remembers the token it came from (``SourceMap``), so naga's byte-offset
spans map back to the original 1.20 file, line and column.  Anything the translator cannot turn
into 450 is refused with a ``ShaderError`` naming the construct and ``file:line:col``.

Where glslangValidator is installed, a user's file is checked by it first, with the framework's
prelude (``glslang.py``): its verdict (any non-zero exit) and its first error are the ones
reported; the provider scan that picks the variant reads a file that does not preprocess as
raw text, so that nothing of the translator's own reports before glslang.  What naga's GLSL
parser cannot take but GLSL 1.20 has is rewritten to 450 of the same meaning
(``naga_gaps.py``, and ``while (bool t = c)`` in ``emit.py``); a naga validation error without a
span is placed at the operator it names (``placement.py``).

Choices worth knowing:

- Block members a stage pair never declares are named ``a4_NAME`` (an undeclared uniform is
  not visible, as in GLSL); both stages use the same member names, so the pair also links as
  one program (glslangValidator checks that).  Identifiers that are keywords in 450 but legal
  in 1.20 (``sample``, ``buffer``, ``texture``...) are renamed ``a4_NAME``.
- The framework's prelude names (``cubeMap``, ``texX``, ``colX``) are the bound textures and the
  material block's colours.  A uniform nothing sets (``time``, or the shader's own) is a private
  global that reads zero, with a warning; samplers of a shader's own are refused (the framework
  binds none).  ``texelFetch`` and ``textureSize`` (GLSL 1.30) are accepted on the framework's
  textures as an extension of the dialect (``glsl_ref/`` uses them; glslang does not).
- Attributes bind by ``// Sem (NAME N)`` (the framework's regex), else by its names; the
  bitangent is derived from the normal and the tangent.  Matrix and array varyings, globals with
  run-time initializers and the bitangent need code around ``main``: the shader's ``main``
  becomes ``a4_main`` and a new ``main`` sets them up before it and copies varyings out after.
- The genType built-ins naga lacks on ``float`` (``dot``, ``normalize``, ``reflect``,
  ``refract``, ``faceforward``) and ``matrixCompMult`` go through ``a4_`` helpers where
  ``shapes.py`` can tell the argument is a scalar.
- ``#undef`` and redefining a macro are refused, because functions move: a macro has to mean
  one thing in the whole file.  Macros are passed through to naga's preprocessor untouched.
- ``gl_FragCoord`` keeps Vulkan's top-left origin (GL's is bottom-left); nothing in the
  framework's interface gives the viewport height that flipping it would need.
- The reference shaders in ``glsl_ref/`` are self-contained, like a student's (1.20 has no
  ``#include`` and naga refuses it); ``tests/test_glsl.py`` checks that the copies of a shared
  function are the same text and that the guard constants equal the WGSL ones.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

from ...errors import ShaderError
from ...scene.shader_files import find_shader_file
from ..providers import PROVIDERS, strip_comments
from ..sources import source_dir
from .interface import Block, Member, interface_blocks, provider_source, used_slots
from .lexer import Source, Token, tokenize
from .names import SEM_COMMENT
from .preprocessor import preprocess
from .translate import Translation, translate_program, translate_stage

__all__ = [
    "Block", "Member", "Source", "Token", "Translation", "glsl_shader_paths", "interface_blocks",
    "load_sources", "preprocess", "provider_source", "read_glsl", "scan_glsl", "scan_markers",
    "scan_text", "tokenize",
    "translate_program", "translate_stage",
]  # fmt: skip


# --- files ----------------------------------------------------------------------------------------


def glsl_shader_paths(shader: str, shader_file: Path | None = None) -> tuple[Path, Path]:
    """The ``.vert`` and ``.frag`` files of a built-in shader, or of the user's ``NAME.vert``."""
    if shader_file is not None:
        if shader_file.suffix.casefold() != ".vert":
            raise ShaderError(
                f"user shader {shader!r} is WGSL ({shader_file.name}), which the glsl backend "
                "cannot run; render it with --backend wgsl (or write NAME.vert + NAME.frag)",
                file=shader_file,
            )
        # the .frag beside it under the one naming rule (its spelling may differ)
        frag = find_shader_file(shader_file.parent, shader, ".frag")
        return shader_file, frag or shader_file.with_suffix(".frag")
    folder = source_dir("glsl_ref")
    return folder / f"{shader}.vert", folder / f"{shader}.frag"


def read_glsl(path: Path) -> Source:
    """A GLSL file as a ``Source`` named by its path.  Bytes that are not UTF-8 are kept (as
    lone surrogates, Python's ``surrogateescape``) so that glslang is handed the file's own bytes
    and the lexer can name the first such byte at its line, as glslang does."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ShaderError("shader file not found", file=path) from None
    except OSError as exc:
        why = exc.strerror or exc
        raise ShaderError(f"cannot read the shader file ({why})", file=path) from None
    return Source(str(path), data.decode("utf-8", errors="surrogateescape"), path)


def load_sources(shader: str, shader_file: Path | None = None) -> tuple[Source, Source]:
    """The two GLSL 1.20 sources of a shader, named by their paths for error messages."""
    vert, frag = glsl_shader_paths(shader, shader_file)
    return read_glsl(vert), read_glsl(frag)


def scan_text(src: Source, flags: frozenset[str]) -> str:
    """A stage's active text for the provider scan.  Where the file does not preprocess, its raw
    text: the scan only picks the variant, and the translation reports that error itself, after
    glslang's verdict (which must come first)."""
    try:
        return preprocess(src, flags).text()
    except ShaderError:
        return src.text


def scan_glsl(shader: str, shader_file: Path | None, flags: frozenset[str]) -> str:
    """Both stages' active text (conditionals resolved by ``flags``), for the provider scan."""
    vert, frag = load_sources(shader, shader_file)
    return _scan(vert.name, vert.text, frag.name, frag.text, flags)


@lru_cache(maxsize=64)
def _scan(
    vert_name: str, vert_text: str, frag_name: str, frag_text: str, flags: frozenset[str]
) -> str:
    # keyed by the files' text: every material of every prepared frame scans its shader
    vert, frag = Source(vert_name, vert_text), Source(frag_name, frag_text)
    text = scan_text(vert, flags) + "\n" + scan_text(frag, flags)
    return text + "\n" + " ".join(scan_markers(text))


def scan_markers(text: str) -> list[str]:
    """What the variant scan must see beyond the text's own provider calls and ``vTangent``:
    a provider call for each slot read through a prelude name (``texNormal``, ``colSpecular``,
    ``cubeMap``), and ``vTangent`` where an attribute is bound to TANGENT or BINORMAL."""
    slots = used_slots(strip_comments(text))
    markers = [f"{fn}()" for fn, slot in PROVIDERS.items() if slot in slots]
    for line in text.split("\n"):
        m = SEM_COMMENT.search(line)
        if m and m.group(2).upper() in ("TANGENT", "BINORMAL") and m.group(3) == "0":
            markers.append("vTangent")
            break
    if re.search(r"\bvBitangent\b", strip_comments(text)):
        markers.append("vTangent")
    return markers
