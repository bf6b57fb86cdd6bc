"""Everyday use, second pass: MSAA floats, texgen's one limit, the messages a new user meets,
compare's rows as they finish, export's hint, and what `make render` installs.  Each test is a
user's report that failed before the fix (the API by name, did-you-mean and one-scene folders
are tests/test_scene_api.py, the viewer's title tests/test_view.py)."""

from __future__ import annotations

import errno
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import run_cli
from PIL import Image

import a4wgpu
from a4wgpu.cli import main
from a4wgpu.errors import A4Error

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
PHONG = SCENES / "TestScenePhong.xml"


# --- item 4: --samples 4 --save-float -----------------------------------------------------------


def test_msaa_float_image_has_the_pngs_samples(capsys, gpu, tmp_path):
    png, npy = tmp_path / "p.png", tmp_path / "p.npy"
    code, out, err = run_cli(capsys, "render", "TestScenePhong", "--size", "48x36", "--samples",
                             "4", "-o", str(png), "--save-float", str(npy))  # fmt: skip
    assert code == 0, err
    assert f", rgba16float in {npy}," in out
    floats = np.load(npy)
    scene = a4wgpu.load_scene("TestScenePhong")
    msaa = a4wgpu.render(scene, (48, 36), target_format="rgba16float", sample_count=4)
    np.testing.assert_array_equal(floats, msaa)
    np.testing.assert_array_equal(np.asarray(Image.open(png)), a4wgpu.render(scene, (48, 36),
                                  sample_count=4))  # fmt: skip
    # (The 8-bit target clamps each sample before the resolve, the float one after: at
    # silhouettes against the bright markers they differ by design, so no pixel bound here.)
    single = a4wgpu.render(scene, (48, 36), target_format="rgba32float")
    assert np.abs(single - floats).max() > 0.1  # silhouettes: what the old .npy lacked


# --- item 5: texgen's cube size is the scenes' limit ------------------------------------------


def test_texgen_refuses_a_cube_the_scenes_refuse_before_any_work(capsys, tmp_path):
    out = tmp_path / "sky.png"
    code, _, err = run_cli(capsys, "texgen", "CubeGenSky", "--size", "4097", "-o", str(out))
    assert code == 2
    assert err == "a4wgpu: error: --size 4097: size of CubeGenSky must be at most 4096, got 4097\n"
    assert not out.exists()
    code, listed, _ = run_cli(capsys, "texgen", "--list")
    sky = listed.split("CubeGenSky", 1)[1]
    assert "size (integer, default 256, 1..4096)" in sky.splitlines()[1]
    # The scene file takes exactly the same range.
    text = (SCENES / "TestSceneReflection.xml").read_text()
    for size, ok in ((4096, True), (4097, False)):
        path = tmp_path / f"r{size}.xml"
        path.write_text(text.replace('type="CubeGenSky"/>', f'type="CubeGenSky"><size>{size}'
                                     "</size></generator>"))  # fmt: skip
        if ok:
            a4wgpu.load_scene(path)
        else:
            with pytest.raises(A4Error, match="must be at most 4096, got 4097"):
                a4wgpu.load_scene(path)


# --- item 6: messages ---------------------------------------------------------------------------


def test_a_virtual_file_system_is_named_not_no_such_file(capsys):
    code, _, err = run_cli(capsys, "render", "TestScenePhong", "-o", "/proc/x.png")
    assert code == 2
    assert err.startswith(
        "a4wgpu: error: /proc/x.png: cannot write the output (/proc is on a virtual file system "
        "that takes no new files, such as /proc); choose another -o\n"
    )


def test_a_read_only_file_system_is_named_not_permission_denied(capsys, tmp_path, monkeypatch):
    """No read-only mount can be made in a test: the file system's answer (EROFS) is given to
    the same check, where a real one would answer it."""
    from a4wgpu.io import files

    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(files.tempfile, "mkstemp", read_only)
    code, _, err = run_cli(capsys, "render", "TestScenePhong", "-o", str(tmp_path / "x.png"))
    assert code == 2
    assert err.startswith(
        f"a4wgpu: error: {tmp_path / 'x.png'}: cannot write the output ({tmp_path} is on a "
        "read-only file system); choose another -o\n"
    )


def test_api_size_errors_name_the_api_argument_too(gpu):
    with pytest.raises(A4Error) as info:
        a4wgpu.render("TestScenePhong", (16385, 1))
    assert str(info.value).endswith("choose a smaller size (--size; size= in Python)")


def test_a_glsl_user_shader_on_wgsl_points_compare_at_glsl_dir(capsys, tmp_path):
    for suffix in (".vert", ".frag"):
        shutil.copy(ROOT / "glsl_ref" / f"Phong{suffix}", tmp_path)
    code, _, err = run_cli(capsys, "compare", "TestScenePhong", "--backends", "glsl,wgsl",
                           "--shader-dir", str(tmp_path), "--size", "8x8")  # fmt: skip
    assert code == 2
    assert (
        "which the wgsl backend cannot run; render it with --backend glsl, compare it with the "
        f"built-in WGSL through --backends glsl:{tmp_path},wgsl, or write a .wgsl twin\n"
    ) in err


def test_a_float_to_int_conversion_suggests_no_swizzle(capsys, tmp_path):
    frag = (ROOT / "glsl_ref" / "Ambient.frag").read_text()
    assert "void main() {\n" in frag
    (tmp_path / "Mine.frag").write_text(
        frag.replace("void main() {\n", "void main() {\n  int k = 2.5;\n")
    )
    code, _, err = run_cli(capsys, "translate", str(tmp_path / "Mine.frag"))
    assert code == 2
    assert re.search(r"Mine\.frag:\d+:\d+: cannot convert float to int; GLSL 1\.20 converts only "
                     r"int to float by itself; write int\(\.\.\.\)\n", err), err  # fmt: skip
    vec = frag.replace("void main() {\n", "void main() {\n    vec2 q = vec3(1.0);\n")
    (tmp_path / "Mine.frag").write_text(vec)
    code, _, err = run_cli(capsys, "translate", str(tmp_path / "Mine.frag"))
    assert err.endswith(
        "cannot convert vec3 to vec2; GLSL 1.20 converts only int to float by itself; write "
        "vec2(...) or pick the components you mean with a swizzle\n"
    )


def test_plan_glsl_plans_the_glsl_backend(capsys):
    code, out, _ = run_cli(capsys, "plan", "TestScenePhong", "--glsl")
    assert code == 0
    assert out.startswith(f"scene {PHONG} (backend glsl, 800x600, --lod declared)\n")
    assert "Phong/glsl [" in out
    code, out, _ = run_cli(capsys, "plan", "TestScenePhong")
    assert out.startswith(f"scene {PHONG} (backend wgsl, 800x600, --lod declared)\n")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["render", "--size", "3"], "a4wgpu render: error: argument --size: expected WIDTHxHEIGHT "
         "such as 800x600, got '3'; see 'a4wgpu render --help'"),
        (["rendr"], "a4wgpu: error: argument COMMAND: invalid choice 'rendr' (did you mean "
         "render?); choose from render, plan, view, compare, translate, stress, texgen, probe, "
         "report, export, check-wgsl, grade, scenes; see 'a4wgpu --help'"),
        (["render", "--backend", "wgls"], "a4wgpu render: error: argument --backend: invalid "
         "choice 'wgls' (did you mean wgsl?); choose from wgsl, glsl, numpy, oracle; see 'a4wgpu "
         "render --help'"),
        (["plan"], "a4wgpu plan: error: the following arguments are required: SCENE; see "
         "'a4wgpu plan --help'"),
    ],
)  # fmt: skip
def test_argparse_errors_are_one_paragraph(capsys, argv, message):
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2
    assert capsys.readouterr().err == message + "\n"


def test_plain_a4wgpu_prints_the_help(capsys):
    code, out, err = run_cli(capsys)
    assert (code, err) == (0, "")
    assert out.startswith("usage: a4wgpu [-h] [--version] COMMAND ...\n")
    assert "    render" in out and "    compare" in out


# --- item 7: compare's rows, export's hint, .gitignore -------------------------------------------


def test_compare_prints_each_row_before_the_next_scene_renders(capsys, monkeypatch):
    from a4wgpu.commands import compare as compare_cmd

    seen_before = []
    real = compare_cmd.render_specs

    def spy(path, args, render_fn):
        seen_before.append(capsys.readouterr().out)  # what was printed before this scene
        return real(path, args, render_fn)

    monkeypatch.setattr(compare_cmd, "render_specs", spy)
    code = main(["compare", "TestScenePhong", "TwoSpheresPhong", "--backends", "wgsl,numpy",
                 "--size", "8x8", "--tolerance", "1"])  # fmt: skip
    assert code == 0
    assert "TestScenePhong" not in seen_before[0].split("-\n")[-1]
    assert re.search(r"^TestScenePhong +wgsl vs numpy ", seen_before[1], re.M)
    assert "TwoSpheresPhong" not in seen_before[1]


def test_compare_columns_fit_long_backend_names(capsys, tmp_path):
    folder = tmp_path / ("a-long-folder-name-of-shaders" * 2)
    folder.mkdir()
    for suffix in (".vert", ".frag"):  # the package's own Phong, under a long name
        shutil.copy(ROOT / "glsl_ref" / f"Phong{suffix}", folder)
    spec = f"glsl:{folder}"
    code, out, _ = run_cli(capsys, "compare", "TestScenePhong", "TwoSpheresPhong", "--backends",
                           f"{spec},wgsl", "--size", "8x8", "--tolerance", "1")  # fmt: skip
    assert code == 0
    lines = out.splitlines()
    header = next(i for i, line in enumerate(lines) if line.startswith("scene "))
    column = lines[header].index("max abs") + len("max abs")  # right-aligned: ends line up
    rows = [line for line in lines[header + 2 :] if f"{spec} vs wgsl" in line]
    assert len(rows) == 2
    for row in rows:
        assert row[column - 4 : column] == "/255", row


@pytest.mark.usefixtures("commands_share_the_browser")
def test_single_file_export_gives_its_url_and_no_server(capsys, tmp_path):
    page = tmp_path / "p.html"
    code, out, _ = run_cli(capsys, "export", "TestScenePhong", "-o", str(page), "--size", "8x8")
    assert code == 0
    assert out.endswith(f"open it in a WebGPU browser: {page.as_uri()} (one file: no server "
                        "needed)\n")  # fmt: skip
    code, out, _ = run_cli(capsys, "export", "TestScenePhong", "-o", str(tmp_path / "d"),
                           "--size", "8x8")  # fmt: skip
    assert out.endswith(f"python3 -m http.server -d {tmp_path / 'd'} and open "
                        "http://localhost:8000/\n")  # fmt: skip


def test_gitignore_ignores_no_tracked_file():
    ignored = subprocess.run(
        ["git", "ls-files", "--cached", "--ignored", "--exclude-standard"],
        cwd=ROOT, capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    assert ignored == ""


# --- item 8: make render installs what rendering needs -------------------------------------------


def _setup_in(tmp_path: Path, *args: str) -> list[str]:
    """Run scripts/setup.sh in a copy of the repository's set-up files, with a .venv whose
    python records what it is asked to do; returns those calls."""
    if not (tmp_path / "pyproject.toml").exists():  # once: a newer one means "reinstall"
        (tmp_path / "scripts").mkdir()
        shutil.copy(ROOT / "scripts" / "setup.sh", tmp_path / "scripts")
        shutil.copy(ROOT / "pyproject.toml", tmp_path)
    naga = tmp_path / "node_modules" / "naga-wasm" / "dist"
    naga.mkdir(parents=True, exist_ok=True)
    (naga / "node.js").write_text("")
    log = tmp_path / "calls"
    python = tmp_path / ".venv" / "bin" / "python"
    python.parent.mkdir(parents=True, exist_ok=True)
    python.write_text(f'#!/bin/sh\necho "$*" >> {log}\n')
    python.chmod(0o755)
    log.unlink(missing_ok=True)
    done = subprocess.run(["sh", "scripts/setup.sh", *args], cwd=tmp_path, capture_output=True,
                          text=True)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return log.read_text().splitlines() if log.exists() else []


def test_make_render_installs_only_what_rendering_needs(tmp_path):
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    test_only = {re.split(r"[<>=\[ ]", d)[0] for d in project["optional-dependencies"]["test"]}
    base = {re.split(r"[<>=\[ ]", d)[0] for d in project["dependencies"]}
    assert {"pytest", "ruff", "dask", "matplotlib"} <= test_only and not test_only & base

    install = "-m pip install -q --disable-pip-version-check"
    assert _setup_in(tmp_path) == [f"{install} -e ."]  # make render: the package's own
    assert _setup_in(tmp_path) == []  # installed once
    assert _setup_in(tmp_path, "--test") == [f"{install} -e .[test]"]  # make test: the rest
    assert _setup_in(tmp_path) == []  # the test set holds the render set
    stamp = (tmp_path / ".venv" / ".a4wgpu-installed").stat().st_mtime
    os.utime(tmp_path / "pyproject.toml", (stamp + 10, stamp + 10))  # changed: installed again
    assert _setup_in(tmp_path) == [f"{install} -e ."]
