"""The package's one error type: a message a user can act on, never a traceback."""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from pathlib import Path


class A4Error(Exception):
    """A user-facing error: says which file and place, what is wrong, and how to fix it.

    The CLI prints ``str(error)`` on stderr and exits with code 2.
    """

    def __init__(
        self,
        message: str,
        *,
        file: str | Path | None = None,
        line: int | None = None,
        column: int | None = None,
    ):
        self.file = str(file) if file is not None else None
        self.line = line
        self.column = column
        self.detail = message
        where = ""
        if self.file is not None:
            place = "".join(f":{n}" for n in (line, column if line else None) if n is not None)
            where = f"{self.file}{place}: "
        super().__init__(where + message)


class DeviceError(A4Error):
    """No usable GPU adapter (e.g. lavapipe is not installed) or the device was lost."""


class ShaderError(A4Error):
    """A shader failed to assemble, translate or compile."""


class A4Warning(UserWarning):
    """Something in a scene that renders but is likely not what was meant (two cameras, more
    lights than the shaders take).  Raised through ``warnings.warn`` by ``load_scene``; the
    command line prints each once per command as ``a4wgpu: warning: …``."""


def did_you_mean(word: str, choices: Iterable[str]) -> str | None:
    """The one of ``choices`` closest to a misspelt ``word`` (difflib's ratio ≥ 0.6), or None:
    the suggestion every "did you mean …?" of the package makes (GLSL identifiers, options,
    scene names, XML tags, shader types, mesh names).  A prefix that all choices and the word
    share is left out of the comparison: it tells nothing apart (MeshGenTorus is not close to
    MeshGenTeapot)."""
    others = [c for c in choices if c != word]
    shared = 0
    if len(others) > 1:
        for letters in zip(word, *others):
            if len(set(letters)) > 1:
                break
            shared += 1
    by_rest = {c[shared:]: c for c in others}
    close = difflib.get_close_matches(word[shared:], list(by_rest), n=1)
    return by_rest[close[0]] if close else None
