"""Reading scene XML: elements that know their line, and the values in them.

``read_xml`` parses through defusedxml (DTDs, entity expansion and external entities are
refused) and gives each element its ``sourceline``; ``ElementReader`` turns elements into
values — numbers, booleans, resource names — or into an ``A4Error`` naming file and line.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import defusedxml
import defusedxml.ElementTree as DET

from ..errors import A4Error, did_you_mean
from .model import Origin

# Numbers reach the shaders as float32; beyond this they would be ±Inf (docs/stability.md).
FLOAT32_MAX = 3.4028234663852886e38


class _Element(ET.Element):
    """An element that can carry its ``sourceline`` (the C Element type takes no attributes)."""


class _LineTreeBuilder(ET.TreeBuilder):
    """Records each element's start line as ``element.sourceline``."""

    def __init__(self) -> None:
        super().__init__(element_factory=_Element)
        self.expat: Any = None

    def start(self, tag: str, attrs: dict[str, str]) -> ET.Element:
        element = super().start(tag, attrs)
        element.sourceline = self.expat.CurrentLineNumber
        return element


# What the commonest expat messages mean, for someone who has not met them before.
_XML_HINTS = {
    "no element found": ": the file ends before its elements are closed — is it cut short?",
    "not well-formed (invalid token)": ": a stray '<' or '&' (write &lt; and &amp;), or not a "
    "text file",
}


def read_xml(path: Path) -> ET.Element:
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise A4Error("scene file not found; check the path", file=path) from None
    except OSError as exc:
        raise A4Error(
            f"cannot read the scene file ({exc.strerror}); check that it is a file you may read",
            file=path,
        ) from None
    if not data.strip():
        raise A4Error("the scene file is empty; it must hold a <scene> element", file=path)
    builder = _LineTreeBuilder()
    parser = DET.DefusedXMLParser(target=builder, forbid_dtd=True)
    builder.expat = parser.parser
    try:
        parser.feed(data)
        root = parser.close()
    except LookupError as exc:  # <?xml … encoding="…"?> that Python does not know
        raise A4Error(
            f"the XML declaration names an encoding Python does not know ({exc}); save the "
            'file as UTF-8 with <?xml version="1.0" encoding="UTF-8"?>',
            file=path,
            line=1,
        ) from None
    except ET.ParseError as exc:
        line = exc.position[0] if exc.position else None
        msg = str(exc).split(":")[0]
        msg += _XML_HINTS.get(msg, "")
        where = {"file": path, "line": line}
        raise A4Error(f"malformed XML ({msg}); fix the markup there", **where) from None
    except defusedxml.DTDForbidden:
        raise A4Error(
            "refused: the file has a DTD (<!DOCTYPE …>); scene files must not declare entities "
            "or DTDs — remove the <!DOCTYPE> block",
            file=path,
            line=parser.parser.CurrentLineNumber,
        ) from None
    except (defusedxml.EntitiesForbidden, defusedxml.ExternalReferenceForbidden):
        raise A4Error(
            "refused: the file declares or references XML entities; remove them",
            file=path,
            line=parser.parser.CurrentLineNumber,
        ) from None
    if root.tag != "scene":
        raise A4Error(
            f"the root element is <{root.tag}>, expected <scene>", file=path, line=line_of(root)
        )
    return root


def exists(path: Path, *, directory: bool = False) -> bool:
    """``is_dir``/``is_file`` answering False, not OSError, for a name the OS refuses (too long)."""
    try:
        return path.is_dir() if directory else path.is_file()
    except (OSError, ValueError):
        return False


def line_of(el: ET.Element) -> int | None:
    return getattr(el, "sourceline", None)


def text_of(el: ET.Element) -> str:
    return (el.text or "").strip()


# What an empty naming element should hold, for its error message.
_WHAT_TO_NAME = {
    "texture": "name a declared texture",
    "mesh": "name a declared or built-in mesh (e.g. Sphere)",
    "material": "name a declared material",
    "parent": "name the object this one hangs from",
    "file": "give a path relative to the scene file",
}


class ElementReader:
    """The values of a scene file's elements, each error naming the file and the line."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.file = str(path)

    def error(self, message: str, el: ET.Element | None = None) -> A4Error:
        return A4Error(message, file=self.file, line=line_of(el) if el is not None else None)

    @staticmethod
    def suggest_tag(tag: str, known: Iterable[str]) -> str:
        """`` (did you mean <tag>?)`` for a misspelt element name, or ``""``."""
        close = did_you_mean(tag, known)
        return f" (did you mean <{close}>?)" if close else ""

    def origin(self, el: ET.Element) -> Origin:
        return Origin(self.file, line_of(el))

    def resource(self, el: ET.Element, registry: dict[str, Any]) -> tuple[str, ET.Element]:
        """The (name, <data>) of a ``<kind><name/><data/></kind>`` element, name unique."""
        allowed = {"name", "data"}
        for child in el:
            if child.tag not in allowed:
                raise self.error(
                    f"unknown element <{child.tag}> in <{el.tag}>"
                    f"{self.suggest_tag(child.tag, allowed)}; expected <name> and <data>",
                    child,
                )
        name_el = el.find("name")
        if name_el is None or not text_of(name_el):
            raise self.error(f"<{el.tag}> has no <name>; add <name>SomeName</name>", el)
        name = text_of(name_el)
        if name in registry:
            raise self.error(
                f"duplicate {el.tag} name {name!r} (first declared at line "
                f"{registry[name].origin.line}); give each {el.tag} its own name",
                name_el,
            )
        data = el.find("data")
        if data is None:
            raise self.error(f"<{el.tag}> {name!r} has no <data> element", el)
        return name, data

    def empty(self, el: ET.Element) -> str:
        """Raises: an element that must name something (a texture, a mesh, a parent) is empty."""
        raise self.error(f"<{el.tag}> is empty; {_WHAT_TO_NAME.get(el.tag, 'give its value')}", el)

    def floats(self, el: ET.Element, count: int | tuple[int, ...]) -> list[float]:
        """The whitespace-separated numbers of an element, exactly ``count`` of them, finite."""
        parts = text_of(el).replace(",", " ").split()
        counts = (count,) if isinstance(count, int) else count
        if len(parts) not in counts:
            want = " or ".join(map(str, counts))
            raise self.error(
                f"<{el.tag}> needs {want} number{'s' if counts != (1,) else ''}, got "
                f"{len(parts)} ({text_of(el)!r})",
                el,
            )
        values = []
        for part in parts:
            try:
                value = float(part)
            except ValueError:
                raise self.error(f"<{el.tag}>: {part!r} is not a number", el) from None
            if not math.isfinite(value):
                raise self.error(f"<{el.tag}>: {part!r} is not a finite number", el)
            if abs(value) > FLOAT32_MAX:
                raise self.error(
                    f"<{el.tag}>: {part!r} is beyond the float32 range (±3.4e38) the shaders "
                    "compute in",
                    el,
                )
            values.append(value)
        return values

    def boolean(self, el: ET.Element) -> bool:
        text = text_of(el).lower()
        if text not in ("true", "false"):
            raise self.error(f"<{el.tag}> must be true or false, got {text_of(el)!r}", el)
        return text == "true"
