"""The package's own wiring: names that say what they are, one place for each number, modules
small enough to have one job, and no references a reader cannot follow."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import a4wgpu
from a4wgpu.scene.parser import load_scene
from a4wgpu.shaders.providers import SAMPLER_BINDING
from a4wgpu.shaders.sources import source_dir
from a4wgpu.shaders.variants import Variant, derive_variant
from a4wgpu.shaders.wgsl import assemble_wgsl

ROOT = Path(__file__).resolve().parents[1]


def test_render_is_the_function_and_the_module_has_another_name():
    from a4wgpu import api

    assert a4wgpu.render is api.render and callable(a4wgpu.render)
    assert "a4wgpu.render" not in sys.modules  # nothing to shadow: no module by that name
    assert not (ROOT / "a4wgpu" / "render.py").exists()


def _phong():
    scene = load_scene(ROOT / "scenes" / "TestScenePhong.xml")
    material = next(m for m in scene.materials.values() if m.shader == "Phong")
    return scene, material


def test_tangents_flag_follows_code_not_comments():
    scene, material = _phong()

    def flags_of(source: str) -> frozenset[str]:
        return derive_variant(scene, material, "wgsl", lambda *_: source).flags

    body = "fn f(uv: vec2<f32>) -> vec4<f32> { return getDiffuseColor(uv); }\n"
    assert "TANGENTS" not in flags_of("// vTangent is not read here\n" + body)
    assert "TANGENTS" not in flags_of("/* a block comment:\n vTangent */\n" + body)
    assert "TANGENTS" not in flags_of(body.replace("uv)", "uv + vTangentish)"))
    assert "TANGENTS" in flags_of(body.replace("uv)", "uv + in.vTangent.xy)"))


def test_sampler_binding_is_written_in_one_place():
    text = (source_dir("wgsl") / "providers" / "sampler.wgsl").read_text()
    assert re.search(r"@binding\(\d", text) is None  # the number comes from Python
    variant = Variant("Phong", "wgsl", (("diffuse", "texture"), ("specular", "constant")))
    assembled = assemble_wgsl(variant)
    assert f"@group(2) @binding({SAMPLER_BINDING}) var sLinear: sampler;" in assembled


def test_a_renderer_of_its_own_takes_other_chunks_and_leaves_the_shared_one_alone(gpu):
    import numpy as np

    from a4wgpu.backends import gpu as gpu_module
    from a4wgpu.backends import shader_backend
    from a4wgpu.diagnostics.stability import render_with_lighting

    scene = load_scene(ROOT / "scenes" / "TestSceneCookTorrance.xml")
    chunks = source_dir("wgsl") / "chunks"
    lighting = (chunks / "lighting.wgsl").read_text()
    same = render_with_lighting(scene, (48, 36), lighting)
    assert gpu_module.shader_backend is shader_backend  # no module global was swapped
    assert gpu.shader_backend("wgsl") is shader_backend("wgsl")
    reference = a4wgpu.render(scene, (48, 36), target_format="rgba32float")
    assert np.array_equal(same, reference)
    dark = render_with_lighting(
        scene, (48, 36), lighting.replace("return sum +", "return 0.0 * sum +")
    )
    assert not np.array_equal(dark, reference)  # the replacement chunk is what was drawn


GUARD = re.compile(r"\bMIN_\w+|\bclamp\(|\bselect\(")
TARGET = re.compile(r"\s*(let \w+|return)")


def _chunk_lines(name: str, flags: frozenset[str]) -> list[str]:
    from a4wgpu.shaders.preprocess import preprocess

    chunks = source_dir("wgsl") / "chunks"
    text = preprocess(chunks / f"{name}.wgsl", chunks, flags)
    return [line for line in text.splitlines() if not line.lstrip().startswith("//")]


def test_unguarded_chunks_differ_from_the_real_ones_only_in_the_guards():
    import difflib

    for name in ("lighting", "math"):
        guarded = _chunk_lines(name, frozenset())
        bare = _chunk_lines(name, frozenset({"UNGUARDED"}))
        ops = difflib.SequenceMatcher(a=guarded, b=bare, autojunk=False).get_opcodes()
        changed = [op for op in ops if op[0] != "equal"]
        assert changed, name
        for tag, a0, a1, b0, b1 in changed:
            assert tag == "replace" and a1 - a0 == b1 - b0, (name, guarded[a0:a1], bare[b0:b1])
            for g, u in zip(guarded[a0:a1], bare[b0:b1]):
                assert GUARD.search(g) and not GUARD.search(u), (g, u)
                assert TARGET.match(g)[0] == TARGET.match(u)[0], (g, u)  # the same value
        # nothing guarded is left: the floors are declared but no longer used
        code = [line for line in bare if not line.startswith("const ")]
        assert not any(GUARD.search(line) for line in code), name


def test_unguarded_variants_compile(gpu):
    from a4wgpu.scene.model import SHADERS
    from a4wgpu.shaders.providers import called_providers
    from a4wgpu.shaders.wgsl import scan_wgsl

    flags = frozenset({"UNGUARDED"})
    for shader in SHADERS:
        slots = called_providers(scan_wgsl(shader, None, flags))
        kinds = tuple((s, "cube" if s == "environment" else "constant") for s in slots)
        code = assemble_wgsl(Variant(shader, "wgsl", kinds, flags))
        gpu.device.create_shader_module(label=f"{shader} unguarded", code=code)  # naga validates


MAX_MODULE_LINES = 600


def test_no_module_is_over_600_lines():
    sizes = {
        path.relative_to(ROOT).as_posix(): len(path.read_text(encoding="utf-8").splitlines())
        for path in (ROOT / "a4wgpu").rglob("*.py")
    }
    assert len(sizes) > 50  # the package itself was walked, not an empty folder
    over = {name: n for name, n in sorted(sizes.items()) if n > MAX_MODULE_LINES}
    assert not over, f"modules over {MAX_MODULE_LINES} lines (split them by job): {over}"


# Written so that this file does not match itself: "[ ]" is a space, "[0-9]" a digit.
STALE_REFERENCE = re.compile(r"SPEC[ ]§|[Ii]ssue [0-9]")


def test_no_tracked_text_points_at_the_old_spec_or_at_issue_numbers():
    """The design reference is docs/design.md; issue numbers mean nothing to a reader."""
    listed = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    names = [name.decode() for name in listed if name]
    assert "tests/test_house.py" in names  # the listing is this repository's
    hits = []
    for name in names:
        path = ROOT / name
        if not path.is_file():
            continue
        data = path.read_bytes()
        if b"\0" in data[:8000]:  # binary, by git's own rule
            continue
        for number, line in enumerate(data.decode("utf-8", "replace").splitlines(), 1):
            if STALE_REFERENCE.search(line):
                hits.append(f"{name}:{number}: {line.strip()[:100]}")
    assert not hits, "stale references (write docs/design.md §N, or say what is meant):\n" + (
        "\n".join(hits)
    )


# A path to a module, shader, script or page of this repository, as text names one.
# (a4wgpu/wgsl/… is the wheel's copy of wgsl/, not a path of the checkout.)
NAMED_PATH = re.compile(
    r"(?<![\w/.-])(a4wgpu/[\w/.-]*\w\.py|(?:wgsl|glsl_ref|benchmarks|scripts|docs)/[\w/.-]*\w\."
    r"(?:py|wgsl|vert|frag|md))\b"
)


def test_every_file_the_texts_name_exists():
    """A comment or page that names a file names one that is there (a probe's comment once named
    a module that had moved); ``NAME`` stands for a placeholder."""
    listed = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    missing = []
    for name in (n.decode() for n in listed if n):
        path = ROOT / name
        if name.startswith("tests/snapshots/") or not path.is_file():
            continue
        data = path.read_bytes()
        if b"\0" in data[:8000]:
            continue
        for target in NAMED_PATH.findall(data.decode("utf-8", "replace")):
            if "NAME" not in target and not (ROOT / target).exists():
                missing.append(f"{name}: {target}")
    assert not missing, "\n".join(sorted(set(missing)))


# The rooms of docs/architecture.md and what each may import (its own room aside); "top" is
# api.py, bundled.py and plan.py.  commands/ and cli.py may import everything.
MAY_IMPORT = {
    "errors": set(),
    "limits": {"errors"},
    "scene": {"errors", "limits"},
    "resources": {"errors", "limits", "scene"},
    "shaders": {"errors", "scene"},
    "backends": {"errors", "limits", "scene", "resources", "shaders"},
    "top": {"errors", "limits", "scene", "resources", "shaders", "backends"},
    "io": {"errors"},
    "diagnostics": {"errors", "limits", "scene", "resources", "shaders", "backends", "top", "io"},
    "viewer": {"errors", "limits", "scene", "shaders", "backends", "top", "io"},
    "web": {"errors", "limits", "scene", "resources", "shaders", "backends", "top", "io",
            "viewer", "diagnostics"},
    "grading": {"errors", "limits", "scene", "shaders", "backends", "top", "io", "diagnostics"},
}  # fmt: skip
# The arrows back up that the page names: a generator's type and parameters checked at load.
BACK_UP = {
    ("scene/parser.py", "resources.loader"),
    ("scene/declarations.py", "resources.registry"),
    ("scene/objects.py", "resources.registry"),
}


def _room(module: list[str]) -> str:
    head = module[0]
    return {"api": "top", "bundled": "top", "plan": "top", "cli": "commands"}.get(head, head)


def _imports(path: Path) -> list[tuple[int, list[str]]]:
    """(line, module under a4wgpu as parts) of each package import in ``path``, lazy ones too."""
    import ast

    parts = list(path.relative_to(ROOT / "a4wgpu").with_suffix("").parts)
    package = parts[:-1]  # a module's (and an __init__'s) relative imports start here
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = package[: len(package) - node.level + 1]
            if node.module:
                found.append((node.lineno, base + node.module.split(".")))
            else:
                found += [(node.lineno, [*base, a.name]) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("a4wgpu."):
            found.append((node.lineno, node.module.split(".")[1:]))
        elif isinstance(node, ast.Import):
            found += [(node.lineno, a.name.split(".")[1:]) for a in node.names
                      if a.name.startswith("a4wgpu.")]  # fmt: skip
    return [(line, module) for line, module in found if module]


def test_each_room_imports_only_the_rooms_below_it():
    """The layering of docs/architecture.md, import by import (grading once imported commands/
    for a scene rule, api.py the GPU backend for a constant)."""
    wrong = []
    for path in sorted((ROOT / "a4wgpu").rglob("*.py")):
        rel = path.relative_to(ROOT / "a4wgpu")
        room = _room(list(rel.with_suffix("").parts))
        if room not in MAY_IMPORT:
            continue  # commands/, cli.py, __main__.py, the package's __init__
        for line, module in _imports(path):
            target = _room(module)
            allowed = target == room or target in MAY_IMPORT[room]
            if not allowed and (rel.as_posix(), ".".join(module)) not in BACK_UP:
                wrong.append(f"a4wgpu/{rel.as_posix()}:{line} imports {'.'.join(module)}")
    assert not wrong, "\n".join(wrong)


def test_api_takes_only_the_renderer_from_the_gpu_backend():
    """The numpy path names --lod's modes without the GPU backend (resources/lod.py states them)."""
    import ast

    tree = ast.parse((ROOT / "a4wgpu" / "api.py").read_text(encoding="utf-8"))
    names = {
        alias.name
        for node in ast.walk(tree)
        if isinstance(node, ast.ImportFrom) and node.module == "backends.gpu"
        for alias in node.names
    }
    assert names == {"renderer"}
