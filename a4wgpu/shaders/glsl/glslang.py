"""The reference compiler's verdict: glslangValidator on the student's file, in its context.

The course framework compiled every shader with a one-line prelude before it (the providers,
``cubeMap``, ``texX``/``colX``); validity is what Khronos' glslangValidator says of the file with
that prelude, so where it is installed it is asked first and its first error is the one
reported, at the student's own line (the prelude's line is subtracted) and at the column of the
token it names, rewritten in GLSL terms with a fix.  naga only sees what glslang accepted.

The package's own ``glsl_ref/`` shaders are not checked here (the test suite checks them), and
``A4WGPU_GLSLANG=0`` turns the check off (to time the translator alone).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

from ...errors import ShaderError, did_you_mean
from ..sources import source_dir
from .interface import framework_prelude, interface_uniforms
from .lexer import BOM, Source, error
from .names import BIT_OPERATOR_ERROR, BIT_OPERATORS, NOT_IN_120, PRECISION_ERROR

ENV = "A4WGPU_GLSLANG"
_SUFFIX = {"vertex": "vert", "fragment": "frag"}
_ERROR = re.compile(r"^ERROR: .+?:(\d+): '(.*?)' : +(.*?)\s*$", re.M)
_VERSION = re.compile(r"#[ \t]*version\b")
_GLSLANG_TOKENS = {
    "RIGHT_BRACE": "}", "LEFT_BRACE": "{", "SEMICOLON": ";", "RIGHT_PAREN": ")",
    "LEFT_PAREN": "(", "COMMA": ",", "RIGHT_BRACKET": "]", "LEFT_BRACKET": "[", "DOT": ".",
    "EQUAL": "=", "assign": "=", "bitwise and": "&", "bitwise inclusive or": "|",
    "bitwise exclusive or": "^", "bitwise not": "~", "bit shift left": "<<",
    "bit shift right": ">>",
}  # fmt: skip


def glslang_executable() -> str | None:
    """The glslangValidator to ask, or None (not installed, or turned off by A4WGPU_GLSLANG=0)."""
    if os.environ.get(ENV, "1") == "0":
        return None
    return shutil.which("glslangValidator")


def wants_reference_check(src: Source) -> bool:
    """True for a shader of the user's (the package's own glsl_ref/ files are checked by the
    test suite) when glslangValidator is available."""
    if glslang_executable() is None:
        return False
    if src.path is None:
        return True
    try:
        Path(src.path).resolve().relative_to(source_dir("glsl_ref").resolve())
    except ValueError:
        return True
    return False


def check_with_glslang(
    src: Source, stage: str, textures: Sequence[str], flags: frozenset[str] = frozenset()
) -> None:
    """Raise the first error glslangValidator finds in ``src`` with the framework's prelude for a
    material whose ``textures`` slots are textures; return quietly when it accepts the file."""
    check_stages_with_glslang([(src, stage)], textures, flags)


def check_stages_with_glslang(
    stages: Sequence[tuple[Source, str]],
    textures: Sequence[str],
    flags: frozenset[str] = frozenset(),
) -> None:
    """``check_with_glslang`` of several stages in one glslangValidator run (it takes several
    files; a process start is most of its time); the first stage with an error raises."""
    exe = glslang_executable()
    if exe is None:
        return
    key = tuple((src.text, stage) for src, stage in stages)
    found = _run(exe, key, tuple(sorted(textures)), tuple(sorted(flags)))
    for (src, _), result in zip(stages, found, strict=True):
        if result is not None:
            raise _diagnostic(src, *result)


#: Comments and blank space before a ``#version`` (which may follow them, GLSL 1.20 §3.3)
_LEADING = re.compile(r"(?:[ \t\r\f\v\n\ufeff]|//[^\n]*|/\*.*?\*/)*", re.S)


#: The line number the prelude is given (``#line``): far beyond any file's own lines, so that
#: an error in it (a clash with a name of the file's) is told apart from the file's lines
PRELUDE_LINE = 2_000_000_000


def _with_prelude(text: str, textures: tuple[str, ...], flags: tuple[str, ...]) -> tuple[str, int]:
    """The file with the prelude after its #version line (which must come first, after
    comments only), and the number of that line (0: no #version).  The prelude is numbered
    from ``PRELUDE_LINE`` on and followed by ``#line AT``, so glslang numbers the file's own
    lines as the file does (also after a ``#line`` of the file's)."""
    lead = _LEADING.match(text)
    at = 0
    if lead is not None and _VERSION.match(text, lead.end()):
        at = text.count("\n", 0, lead.end()) + 1
    lines = text.split("\n")
    inserted = [f"#line {PRELUDE_LINE}"] + [f"#define {flag} 1" for flag in flags]
    inserted += [framework_prelude(textures), f"#line {at}"]  # 1.20: the next line is AT + 1
    if at == 0:  # no #version: GLSL 1.10, as the framework's desktop GL took it (glslang
        inserted.insert(0, "#version 110")  # would otherwise read the file as GLSL ES 1.00)
    return "\n".join(lines[:at] + inserted + lines[at:]), at


#: What glslang reported of one stage: (line in the student's file, token, message)
Found = tuple[int, str, str]


@lru_cache(maxsize=256)
def _run(
    exe: str,
    stages: tuple[tuple[str, str], ...],
    textures: tuple[str, ...],
    flags: tuple[str, ...],
) -> tuple[Found | None, ...]:
    """Per stage, glslang's first error or None.  Any non-zero exit is a rejection: an error
    without a line (``#version 120 core``) is placed at the #version line, or the first."""
    with tempfile.TemporaryDirectory(prefix="a4wgpu-glslang-") as tmp:
        files, versions = [], []
        for k, (text, stage) in enumerate(stages):
            full, at = _with_prelude(text, textures, flags)
            path = Path(tmp) / f"s{k}.{_SUFFIX[stage]}"
            # the file's own bytes, undecodable ones included (read_glsl kept them)
            path.write_bytes(full.encode("utf-8", errors="surrogateescape"))
            files.append(str(path))
            versions.append(at)
        try:
            proc = subprocess.run(
                [exe, "-l", *files], capture_output=True, text=True, errors="replace", timeout=60,
                check=False,
            )  # fmt: skip
        except (OSError, subprocess.SubprocessError):
            return (None,) * len(stages)  # the reference could not run: naga still validates
    if proc.returncode == 0:
        return (None,) * len(stages)
    # glslang prints each file's path on a line of its own before that file's messages
    sections: dict[str, list[str]] = {}
    current = None
    for line in (proc.stdout + proc.stderr).splitlines():
        if line.strip() in files:
            current = line.strip()
            sections.setdefault(current, [])
        elif current is not None:
            sections[current].append(line)
    out = [
        _first_error("\n".join(sections.get(path, [])), at)
        for path, at in zip(files, versions, strict=True)
    ]
    text = proc.stdout + proc.stderr
    if all(found is None for found in out) and "ERROR: Linking" not in text:
        # rejected, but by nothing we could read: say so, at the first stage
        found = _first_error(text, versions[0])
        out[0] = found or (
            max(versions[0], 1),
            "",
            f"glslangValidator exited with {proc.returncode}",
        )
    return tuple(out)


_ERROR_NO_LINE = re.compile(r"^ERROR: (?!.+?:\d+: ')(?!\d+ compilation errors)(.+?)\s*$", re.M)
#: glslang's link errors (-l: a stage without main, varyings of the two stages that differ) carry
#: no line; the translator's own checks report each of them at its line, so they are left to it
_LINKING = "Linking "


def _first_error(output: str, at: int) -> Found | None:
    for m in _ERROR.finditer(output):
        line, token, message = int(m.group(1)), m.group(2), m.group(3)
        if "compilation terminated" in message:
            continue
        if line > PRELUDE_LINE:  # in the prelude: a clash with it, where the file starts
            line = at + 1
        return line, token, message
    for m in _ERROR_NO_LINE.finditer(output):  # "#version: versions before 150 do not allow…"
        if m.group(1).startswith(_LINKING):
            continue
        token, _, message = m.group(1).partition(": ")
        return max(at, 1), token if message else "", message or token
    return None


def _glsl_type(phrase: str) -> str:
    """glslang's type text (`` temp 4-component vector of float``) as GLSL (``vec4``)."""
    m = re.search(r"(\d)-component vector of (float|int|bool|uint)", phrase)
    if m:
        return {"float": "", "int": "i", "bool": "b", "uint": "u"}[m.group(2)] + "vec" + m.group(1)
    m = re.search(r"(\d)X(\d) matrix of float", phrase)
    if m:
        cols, rows = m.groups()
        return f"mat{cols}" if cols == rows else f"mat{cols}x{rows}"
    if "structure" in phrase:
        return "struct"
    m = re.search(r"\b(float|int|bool|uint|void|sampler2D|samplerCube)\b", phrase)
    return m.group(1) if m else phrase.strip()


def _types_in(message: str) -> str:
    """Every quoted glslang type in ``message`` rewritten as GLSL."""
    return re.sub(
        r"'( [^']*(?:of|float|int|bool|void|sampler)[^']*)'",
        lambda m: f"'{_glsl_type(m.group(1))}'",
        message,
    )


def _identifiers(src: Source) -> list[str]:
    words = set(
        re.findall(r"\b[A-Za-z_]\w*\b", re.sub(r"//[^\n]*|/\*.*?\*/", "", src.text, flags=re.S))
    )
    return sorted(words | set(interface_uniforms()) | {"cubeMap", "texDiffuse", "texNormal",
                  "texSpecular", "colDiffuse", "colNormal", "colSpecular"})  # fmt: skip


def _explain(src: Source, line: int, token: str, message: str) -> tuple[str, str, str]:
    """(message, fix, token to place the column at) in GLSL terms."""
    text = src.line_text(line) if 1 <= line <= src.text.count("\n") + 1 else ""
    m = re.match(
        r"wrong operand types: no operation '(.+?)' exists that takes a left-hand operand of "
        r"type '(.+?)' and a right operand of type '(.+?)'",
        message,
    )
    if m:
        op, left, right = m.group(1), _glsl_type(m.group(2)), _glsl_type(m.group(3))
        fix = (
            "convert one side so the types fit, e.g. a swizzle (.xyz) or a constructor "
            "(vec4(v, 1.0))"
        )
        return f"type mismatch: {left} {op} {right} is not defined in GLSL", fix, op
    m = re.match(
        r"wrong operand type: no operation '(.+?)' exists that takes an operand of type '(.+?)'",
        message,
    )
    if m:
        return (f"type mismatch: {m.group(1)} does not apply to a {_glsl_type(m.group(2))}",
                "convert the operand with a constructor", m.group(1))  # fmt: skip
    m = re.match(r"cannot convert from '(.+?)' to '(.+?)'", message)
    if m:
        have, want = _glsl_type(m.group(1)), _glsl_type(m.group(2))
        fix = f"GLSL 1.20 converts only int to float by itself; write {want}(...)"
        if re.fullmatch(r"[ib]?vec[234]", have):  # a swizzle picks components of a vector only
            fix += " or pick the components you mean with a swizzle"
        return f"cannot convert {have} to {want}", fix, "="
    if message.startswith("undeclared identifier"):
        if token == "new":
            made = re.search(r"\bnew\s+(\w+)", text)
            kind = made.group(1) if made else "vec4"
            return (f"'new {kind}(...)': GLSL has no 'new'",
                    f"build the value by calling its type: {kind}(...)", "new")  # fmt: skip
        close = did_you_mean(token, _identifiers(src))
        fix = (f"did you mean '{close}'?" if close else
               "declare it before its first use (the framework sets mWorld, mView, mProj, "
               "mViewProjection, worldCam, lightPosition, lightIntensity, ...)")  # fmt: skip
        return f"undeclared identifier '{token}'", fix, token
    if token == "constructor" and message.startswith("too many arguments"):
        made = re.search(r"\b(?:[ib]?vec[234]|mat[234](?:x[234])?)\s*\(", text)
        return ("too many arguments to a constructor: it has all its components before the "
                "last argument", "drop the extra arguments or use a swizzle (v.xy)",
                made.group(0).rstrip("( ") if made else "")  # fmt: skip
    if message.startswith("no matching overloaded function found"):
        return (f"no function '{token}' takes these arguments",
                "check the number and the types of the arguments", token)  # fmt: skip
    if line == 1 and src.text.startswith(BOM) and token in (BOM, "\ufffd"):
        return ("the file starts with a UTF-8 byte-order mark, which this glslangValidator "
                "refuses (glslang reads it since 9f37ad360)",
                "save the file as UTF-8 without a byte-order mark", "")  # fmt: skip
    m = re.match(r"syntax error, unexpected (\w+)(?:, expecting (.+))?", message)
    word = next((w for w in re.findall(r"\w+", _code(text)) if w in NOT_IN_120), None)
    if m and word is not None:  # glslang says "syntax error" of `precision highp float;`
        return PRECISION_ERROR[0].format(word=word), PRECISION_ERROR[1], word
    if m:
        got = _GLSLANG_TOKENS.get(m.group(1), m.group(1).lower().replace("_", " "))
        fix = "check the end of the statement before it"
        if m.group(2) and "SEMICOLON" in m.group(2):
            fix = "is a ';' missing at the end of the statement before it?"
        return f"syntax error: unexpected {got!r}" if len(got) == 1 else \
            f"syntax error: unexpected {got}", fix, got if len(got) == 1 else ""  # fmt: skip
    if "do not allow a profile token" in message:
        return (f"{text.strip() or '#version'}: a profile (core, compatibility, es) after the "
                "version came with GLSL 1.50", "write '#version 120'", "#version")  # fmt: skip
    if message.startswith("Reserved word"):
        return (f"'{token}' is a reserved word in GLSL 1.20",
                "use if/else instead of switch" if token == "switch" else "use another name",
                token)  # fmt: skip
    if message.startswith("not supported for this version"):
        op = _GLSLANG_TOKENS.get(token, token)
        if op in BIT_OPERATORS:
            return BIT_OPERATOR_ERROR[0].format(word=op), BIT_OPERATOR_ERROR[1], op
        m = re.fullmatch(r"(in|out|inout) for stage (?:inputs|outputs)", token)
        if m:
            return (f"'{m.group(1)}' at global scope is GLSL 1.30+, not 1.20",
                    "use 'attribute' (vertex inputs) or 'varying' as the assignment does",
                    m.group(1))  # fmt: skip
        return f"'{op}' is not part of GLSL 1.20", "write it as GLSL 1.20 has it", op
    m = re.match(r"required extension not requested: (\w+)", message)
    if m:
        return (f"'{token}' needs the extension {m.group(1)} in GLSL 1.20",
                f"add '#extension {m.group(1)} : enable' after #version", token)  # fmt: skip
    if message.startswith("redefinition"):
        prelude = (
            {"cubeMap", "getEnvironmentColor"}
            | {f"{p}{n}" for p in ("tex", "col") for n in ("Diffuse", "Normal", "Specular")}
            | {f"get{n}Color" for n in ("Diffuse", "Normal", "Specular")}
        )
        fix = ("the framework's prelude declares it before your file; remove your declaration"
               if token in prelude else "give one of them another name")  # fmt: skip
        return f"'{token}' is declared twice", fix, token
    readable = _types_in(message)
    return (f"'{token}': {readable}" if token else readable,
            "see the GLSL 1.20 specification for this construct", token)  # fmt: skip


def _code(text: str) -> str:
    """A line without its // comment (a word there is no code)."""
    return text.split("//", 1)[0]


def _column(text: str, token: str) -> int:
    token = _GLSLANG_TOKENS.get(token, token)
    if token:
        pattern = rf"\b{re.escape(token)}\b" if re.fullmatch(r"\w+", token) else re.escape(token)
        m = re.search(pattern, text)
        if m:
            return m.start() + 1
    return len(text) - len(text.lstrip()) + 1


def _diagnostic(src: Source, line: int, token: str, message: str) -> ShaderError:
    msg, fix, place = _explain(src, line, token, message)
    lines = src.text.split("\n")
    text = lines[line - 1] if 1 <= line <= len(lines) else ""
    if not 1 <= line <= len(lines):  # numbered by the file's own #line: glslang's number
        err = ShaderError(f"{src.name}:{line}: {msg}" + (f"; {fix}" if fix else ""))
        err.file, err.line = str(src.path or src.name), line
        return err
    col = _column(text, place)
    pos = sum(len(x) + 1 for x in lines[: line - 1]) + col - 1
    return error(src, min(pos, len(src.text)), msg, fix)
