"""Shared fixtures: one wgpu device and renderer, and one headless Chromium, for the whole test
session (docs/design.md §8)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

# Never let anything open a window or abort on a missing display during tests.
os.environ.setdefault("RENDERCANVAS_FORCE_OFFSCREEN", "1")

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"


@pytest.fixture(scope="session")
def glslang() -> str:
    """glslangValidator, the reference compiler the GLSL tests are checked against; the suite
    needs it (``make test`` installs Debian's glslang-tools), so a missing one fails."""
    path = shutil.which("glslangValidator")
    if path is None:
        pytest.fail("glslangValidator is not installed: apt-get install glslang-tools "
                    "(make test installs it)")  # fmt: skip
    return path


@pytest.fixture(scope="session")
def gpu():
    """The process's shared ``GpuRenderer`` (one device for the session)."""
    from a4wgpu.backends.gpu import renderer

    return renderer()


@pytest.fixture(scope="session")
def browser():
    """The session's one headless Chromium (a start costs seconds: every test that needs a
    browser shares this one; tests/test_browser.py tests the page in it)."""
    from a4wgpu.web import chromium

    with chromium.Browser() as b:
        yield b


@pytest.fixture
def commands_share_the_browser(browser, monkeypatch):
    """Commands that start a browser (export's Tint check, check-wgsl, export --screenshot)
    get the session's instead; how a command finds and starts Chromium (find_chromium, its
    errors) still runs as the user meets it."""
    from a4wgpu.web import chromium

    class Shared:
        def __init__(self):
            self.version = browser.version

        def __enter__(self):
            return browser

        def __exit__(self, *exc):
            return None

        def __getattr__(self, name):
            return getattr(browser, name)

        def close(self):
            return None

    monkeypatch.setattr(chromium, "Browser", Shared)


@pytest.fixture(scope="session")
def scenes_dir() -> Path:
    return SCENES


# The bundled scenes with an optional feature switched on: (file, element to insert before, it).
FLAG_VARIANTS = {
    "TANGENTS": ("TestSceneNormalMapped.xml", "<normal>", "<normalSpace>tangent</normalSpace>"),
    "DISPLACED_NORMALS": (
        "TestSceneDispMapped.xml", "<dispMagnitude>", "<displacedNormals>true</displacedNormals>"
    ),
}  # fmt: skip


@pytest.fixture(params=sorted(FLAG_VARIANTS))
def flag_scene(request, tmp_path):
    """(flag, scene): a bundled scene with TANGENTS or DISPLACED_NORMALS turned on (a copy)."""
    from a4wgpu.scene.parser import load_scene

    name, before, extra = FLAG_VARIANTS[request.param]
    text = (SCENES / name).read_text().replace(before, extra + before)
    (tmp_path / name).write_text(text)
    return request.param, load_scene(tmp_path / name)
