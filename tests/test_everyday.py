"""Everyday use: output files and their names, the environment, pipes, the library API, bundled
scenes by name, and the exact wording of the messages a new user meets.  Each test is a user's
bug report: it failed before the fix."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import threading
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
from cli_helpers import listing, run_cli

import a4wgpu
from a4wgpu.cli import main
from a4wgpu.errors import A4Error, A4Warning
from a4wgpu.io import files

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
PHONG = SCENES / "TestScenePhong.xml"
BUNDLED = sorted(p.stem for p in SCENES.glob("*.xml"))
FOLDER_HINT = "a folder (an existing one, or a name ending in '/' to create it)"


# --- file modes ---------------------------------------------------------------------------------


def test_new_files_follow_the_umask_and_rewrites_keep_the_mode(tmp_path):
    image = np.zeros((2, 2, 4), np.uint8)
    old = os.umask(0o022)
    try:
        for write, name in ((files.write_png, "a.png"), (files.write_npy, "a.npy")):
            write(tmp_path / name, image)
        files.write_text(tmp_path / "r.md", "x")
        modes = {n: stat.S_IMODE((tmp_path / n).stat().st_mode) for n in listing(tmp_path)}
        assert modes == {"a.npy": 0o644, "a.png": 0o644, "r.md": 0o644}
        os.umask(0o077)
        files.write_png(tmp_path / "private.png", image)
        assert stat.S_IMODE((tmp_path / "private.png").stat().st_mode) == 0o600
        (tmp_path / "a.png").chmod(0o664)  # an existing file keeps its own mode
        files.write_png(tmp_path / "a.png", image)
        assert stat.S_IMODE((tmp_path / "a.png").stat().st_mode) == 0o664
    finally:
        os.umask(old)


def test_rendered_png_is_0644_under_umask_022(capsys, tmp_path):
    old = os.umask(0o022)
    try:
        code, _, err = run_cli(capsys, "render", str(PHONG), "--backend", "numpy", "--size",
                               "8x8", "-o", str(tmp_path / "x.png"))  # fmt: skip
    finally:
        os.umask(old)
    assert code == 0, err
    assert stat.S_IMODE((tmp_path / "x.png").stat().st_mode) == 0o644


# --- names: one rule, no two outputs on one path, checked before rendering ---------------------


def test_two_scenes_with_one_name_are_refused_before_rendering(capsys, tmp_path):
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "TestScenePhong.xml").write_text(PHONG.read_text())
    out = tmp_path / "out"
    a, b = tmp_path / "a" / "TestScenePhong.xml", tmp_path / "b" / "TestScenePhong.xml"
    code, stdout, err = run_cli(capsys, "render", str(a), str(b), "-o", f"{out}/")
    assert code == 2 and stdout == ""
    assert err == (
        f"a4wgpu: error: {a} and {b} would both be written to {out / 'TestScenePhong.png'}; "
        "rename one scene file, or render them in separate runs with different -o folders\n"
    )
    assert not out.exists()
    code, _, err = run_cli(capsys, "compare", str(a), str(b), "--diff", str(out))
    assert code == 2 and "would both be written to" in err and "--diff folders" in err
    assert not out.exists()


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("-o", "x.jpg", "-o {v} is neither a .png file name nor a folder; name a .png file, or "
         + FOLDER_HINT),
        ("--save-float", "x.txt", "--save-float {v} is neither a .npy file name nor a folder; "
         "name a .npy file, or " + FOLDER_HINT),
        ("-o", "existing_file.txt", "-o {v} is an existing file, not a .png file or a folder; "
         "name a .png file, or " + FOLDER_HINT),
    ],
)  # fmt: skip
def test_output_names_one_rule(capsys, tmp_path, option, value, message):
    (tmp_path / "existing_file.txt").write_text("keep")
    v = str(tmp_path / value)
    argv = ["render", str(PHONG), "--size", "8x8", "--backend", "numpy", "-o", str(tmp_path)]
    code, _, err = run_cli(capsys, *argv, option, v)
    assert code == 2
    assert err == f"a4wgpu: error: {message.format(v=v)}\n"
    assert listing(tmp_path) == ["existing_file.txt"]


def test_npy_name_with_two_scenes_and_png_name_with_none(capsys, tmp_path):
    cook = str(SCENES / "TestSceneCookTorrance.xml")
    code, _, err = run_cli(capsys, "render", str(PHONG), cook, "-o", f"{tmp_path}/",
                           "--save-float", str(tmp_path / "one.npy"))  # fmt: skip
    assert code == 2
    assert err == (
        f"a4wgpu: error: --save-float {tmp_path / 'one.npy'} names one .npy file, but 2 scenes "
        "were given; name one SCENE, or give a folder such as out/\n"
    )
    code, _, err = run_cli(capsys, "render", "-o", str(tmp_path / "one.png"))
    assert code == 2
    assert err == (  # once, before rendering, not once per bundled scene
        f"a4wgpu: error: -o {tmp_path / 'one.png'} names one .png file, but no SCENE was "
        f"given, so all {len(BUNDLED)} bundled scenes are rendered; name one SCENE, or give a "
        "folder such as out/\n"
    )
    assert listing(tmp_path) == []


def test_folders_by_trailing_slash_or_existence(capsys, tmp_path):
    code, _, err = run_cli(capsys, "render", str(PHONG), "--size", "8x8", "--backend", "numpy",
                           "-o", f"{tmp_path}/new/", "--save-float", str(tmp_path))  # fmt: skip
    assert code == 0, err
    assert listing(tmp_path / "new") == ["TestScenePhong.png"]
    assert "TestScenePhong.npy" in listing(tmp_path)


def test_unwritable_output_is_found_before_rendering(capsys, tmp_path, monkeypatch):
    """The location is checked first: nothing is rendered, one error, for every scene."""
    from a4wgpu import api

    def must_not_render(*args, **kwargs):
        raise AssertionError("rendered before the output was checked")

    monkeypatch.setattr(api, "render", must_not_render)
    blocker = tmp_path / "file"
    blocker.write_text("")
    out = blocker / "sub"
    code, _, err = run_cli(capsys, "render", "-o", f"{out}/")
    assert code == 2
    assert err == (
        f"a4wgpu: error: {out / BUNDLED[0]}.png: cannot write the output (Not a directory: "
        f"{blocker}); choose another -o\n"
    )
    if os.geteuid() != 0:  # root writes anywhere
        locked = tmp_path / "locked"
        locked.mkdir(mode=0o500)
        code, _, err = run_cli(capsys, "render", str(PHONG), "-o", f"{locked}/")
        assert code == 2 and "(Permission denied" in err
    code, _, err = run_cli(capsys, "compare", str(PHONG), "--diff", str(blocker / "d"))
    assert code == 2 and "Not a directory" in err


# --- no trace in the environment or /tmp --------------------------------------------------------


def test_no_temporary_folder_per_process_and_no_environment_change(tmp_path):
    script = (
        "import os, a4wgpu\n"
        f"a4wgpu.render(a4wgpu.load_scene(r'{PHONG}'), (8, 8))\n"
        "print(os.environ.get('XDG_RUNTIME_DIR'))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "XDG_RUNTIME_DIR"}
    env["TMPDIR"] = str(tmp_path)
    for _ in range(2):
        done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                              text=True, check=True)  # fmt: skip
        assert done.stdout == "None\n"  # the process sees the environment it was given
        assert "XDG_RUNTIME_DIR" not in done.stderr  # and Vulkan did not complain
    private = tmp_path / f"a4wgpu-xdg-{os.getuid()}"
    assert listing(tmp_path) == [private.name]  # one folder, reused
    assert stat.S_IMODE(private.stat().st_mode) == 0o700


# --- pipes ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("argv", [("plan", "TestScenePhong", "--glsl"), ("stress",)])
def test_closed_pipe_exits_quietly(argv, tmp_path):
    proc = subprocess.Popen(
        [sys.executable, "-m", "a4wgpu", *argv], cwd=tmp_path, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )  # fmt: skip
    assert proc.stdout.readline()  # like `| head -1`: read one line, then go away
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141  # 128 + SIGPIPE, as a shell reports `yes | head`
    assert err == ""


# --- the library API ------------------------------------------------------------------------------


def test_render_takes_a_path_and_checks_the_size(gpu):
    from_path = a4wgpu.render(str(PHONG), (16, 12))
    assert np.array_equal(from_path, a4wgpu.render(a4wgpu.load_scene(PHONG), (16, 12)))
    assert np.array_equal(a4wgpu.render(PHONG, (16, 12)), from_path)  # a Path too
    for size in ((0, 0), (16, -1), (1.5, 2)):
        with pytest.raises(A4Error) as info:
            a4wgpu.render(PHONG, size)
        assert str(info.value) == (
            "size must be (width, height) in whole pixels, each at least 1, such as (800, 600); "
            f"got {size!r}"
        )
    with pytest.raises(A4Error, match=r"^render\(\) takes a Scene"):
        a4wgpu.render(42)


def test_scene_warnings_reach_api_users(tmp_path):
    text = PHONG.read_text().replace("</scene>", (
        '<object><name>Cam2</name><data type="SceneCamera"><translation>0 0 9</translation>'
        "</data></object></scene>"))  # fmt: skip
    scene_file = tmp_path / "two_cameras.xml"
    scene_file.write_text(text)
    with pytest.warns(A4Warning) as record:
        scene = a4wgpu.load_scene(scene_file)
    assert [str(w.message) for w in record] == [f"{scene_file}: {scene.warnings[0]}"]
    assert "2 cameras" in scene.warnings[0]


@pytest.mark.parametrize(
    "command",
    [
        ["render", "{scene}", "--size", "8x8", "--backend", "numpy", "-o", "{tmp}/"],
        ["compare", "{scene}", "--size", "8x8", "--backends", "wgsl,glsl,numpy"],  # 3 loads
        ["plan", "{scene}"],
        ["stress", "{scene}", "--size", "8x8", "--backends", "numpy"],
        ["export", "{scene}", "-o", "{tmp}/web/"],
        ["grade", "{tmp}/class", "--scenes", "{scene}", "--size", "8x8", "-o", "{tmp}/g", "-q"],
    ],
    ids=lambda argv: argv[0],
)
def test_scene_warnings_print_once_on_the_command_line(gpu, capsys, tmp_path, command, request):
    if command[0] == "export":
        request.getfixturevalue("commands_share_the_browser")
    text = PHONG.read_text().replace("</scene>", (
        '<object><name>Cam2</name><data type="SceneCamera"><translation>0 0 9</translation>'
        "</data></object></scene>"))  # fmt: skip
    scene_file = tmp_path / "two_cameras.xml"
    scene_file.write_text(text)
    (tmp_path / "class").mkdir()
    argv = [a.format(scene=scene_file, tmp=tmp_path) for a in command]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a warnings.warn escaping the CLI would raise here
        code, _, err = run_cli(capsys, *argv)
    assert code == 0, err
    assert f"a4wgpu: warning: {scene_file}: 2 cameras; using the first, 'Camera'\n" in err
    assert err.count("2 cameras") == 1


def test_render_is_safe_from_two_threads(gpu, monkeypatch):
    """GPU renders from several threads run one at a time (the shared renderer is not
    thread-safe) and each thread gets its own scene's image."""
    from a4wgpu.backends import gpu as gpu_module

    renderer = gpu_module.renderer()
    real_prepare = renderer.prepare
    inside, most = [0], [0]
    lock = threading.Lock()

    def prepare(*args, **kwargs):
        with lock:
            inside[0] += 1
            most[0] = max(most[0], inside[0])
        time.sleep(0.02)  # widen the window two unserialised calls would overlap in
        try:
            return real_prepare(*args, **kwargs)
        finally:
            with lock:
                inside[0] -= 1

    monkeypatch.setattr(renderer, "prepare", prepare)
    scenes = [
        a4wgpu.load_scene(SCENES / f"{n}.xml") for n in ("TestScenePhong", "TestSceneCookTorrance")
    ]
    expected = [real_prepare(s, 24, 16).render() for s in scenes]
    results: dict[int, list] = {0: [], 1: []}

    def work(i):
        for _ in range(4):
            results[i].append(a4wgpu.render(scenes[i], (24, 16)))

    threads = [threading.Thread(target=work, args=(i,)) for i in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert most[0] == 1
    for i in (0, 1):
        assert len(results[i]) == 4
        assert all(np.array_equal(image, expected[i]) for image in results[i])


# --- bundled scenes by name, the listing, --version -----------------------------------------------


def test_bundled_scenes_by_name_from_another_folder(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # in-process: the lookup reads the working folder, not sys.argv
    for name in ("TestScenePhong.xml", "scenes/TestScenePhong.xml", "TestScenePhong"):
        (tmp_path / "x.png").unlink(missing_ok=True)
        code, _, err = run_cli(capsys, "render", name, "--size", "8x8", "--backend", "numpy",
                               "-o", "x.png")  # fmt: skip
        assert code == 0, err
        assert (tmp_path / "x.png").is_file()
    code, out, err = run_cli(capsys, "plan", "TestScenePhong")
    assert code == 0 and "TestScenePhong.xml" in out, err


def test_a_folder_renders_its_scenes(capsys, tmp_path):
    code, _, err = run_cli(capsys, "render", str(SCENES), "--size", "8x8", "--backend",
                             "numpy", "-o", f"{tmp_path}/")  # fmt: skip
    assert code == 0, err
    assert listing(tmp_path) == [f"{n}.png" for n in BUNDLED]
    empty = tmp_path / "empty"
    empty.mkdir()
    code, _, err = run_cli(capsys, "render", str(empty))
    assert code == 2
    assert err == (
        f"a4wgpu: error: {empty}: a folder with no scene files (*.xml) in it; name scene files "
        "or a folder that holds some\na4wgpu: 1 of 1 scenes failed\n"
    )


def test_scene_listing_and_version(capsys):
    for argv in (("scenes",), ("render", "--list")):
        code, out, _ = run_cli(capsys, *argv)
        assert code == 0
        assert [line.split()[0] for line in out.splitlines()] == BUNDLED
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out == f"a4wgpu {a4wgpu.__version__}\n"


# --- messages -------------------------------------------------------------------------------------


def test_size_zero_says_positive(capsys):
    with pytest.raises(SystemExit):
        main(["render", "--size", "0x0"])
    err = capsys.readouterr().err
    assert err == (
        "a4wgpu render: error: argument --size: width and height must be at least 1 pixel, "
        "such as 800x600, got '0x0'; see 'a4wgpu render --help'\n"
    )


def test_misspelt_option_is_reported_by_the_subcommand(capsys):
    with pytest.raises(SystemExit) as info:
        main(["render", str(PHONG), "--szie", "100x100"])
    assert info.value.code == 2
    # One paragraph: the subcommand's name and where its usage is, not the usage itself.
    assert capsys.readouterr().err == (
        "a4wgpu render: error: unrecognized arguments: --szie 100x100 (did you mean --size?); "
        "see 'a4wgpu render --help'\n"
    )


def test_unknown_stress_backend_lists_names_not_a_tuple(capsys):
    code, _, err = run_cli(capsys, "stress", "roughness_0", "--backends", "wgsl,vulkan")
    assert code == 2
    assert err == (
        "a4wgpu: error: unknown backend 'vulkan' in --backends; choose from wgsl, glsl, numpy\n"
    )


def test_translate_of_a_non_shader_file(capsys):
    code, _, err = run_cli(capsys, "translate", str(ROOT / "README.md"))
    assert code == 2
    assert err == (
        f"a4wgpu: error: {ROOT / 'README.md'}: not a GLSL shader file (the suffix .md is "
        "neither .vert nor .frag); give NAME.vert, NAME.frag, or NAME for both\n"
    )


def _with_texture_file(text: str, name: str, file: str, use: bool) -> str:
    decl = f"<texture><name>{name}</name><data><file>{file}</file></data></texture>"
    text = text.replace("<scene>", "<scene>" + decl, 1)
    if use:
        text = text.replace("<texture>EarthTexture</texture></diffuse>",
                            f"<texture>{name}</texture></diffuse>")  # fmt: skip
    return text


def test_missing_texture_lists_each_folder_once(tmp_path, monkeypatch):
    scene_file = tmp_path / "s.xml"
    scene_file.write_text(_with_texture_file(PHONG.read_text(), "T", "gone.png", use=True))
    monkeypatch.chdir(tmp_path)  # the current folder is the scene's folder
    with pytest.raises(A4Error) as info:
        a4wgpu.load_scene("s.xml")
    assert f"(looked in: {tmp_path.resolve()});" in str(info.value)


def test_unused_missing_texture_is_a_warning(tmp_path):
    scene_file = tmp_path / "s.xml"
    scene_file.write_text(_with_texture_file(PHONG.read_text(), "Spare", "gone.png", use=False))
    with pytest.warns(A4Warning):
        scene = a4wgpu.load_scene(scene_file)
    assert scene.warnings == (
        "texture 'Spare' is not used by any drawn material and file 'gone.png' not found; ignored",
    )
    assert "Spare" not in scene.textures
    assert a4wgpu.render(scene, (8, 8), backend="numpy").shape == (8, 8, 4)


def test_texgen_shows_its_time_on_a_terminal_only(capsys, monkeypatch, tmp_path):
    import io

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    for stream, shown in ((Terminal(), True), (io.StringIO(), False)):
        monkeypatch.setattr("sys.stderr", stream)
        code = main(["texgen", "TexGenUVGrid", "--size", "64", "-o", f"{tmp_path}/"])
        assert code == 0
        assert ("texgen TexGenUVGrid: 00:0" in stream.getvalue()) is shown
        assert stream.getvalue() == "" or shown
    assert listing(tmp_path) == ["TexGenUVGrid.png"]  # a folder: the generator's name


def test_stress_cases_of_one_name_are_refused(capsys, tmp_path):
    stress = SCENES / "stress" / "roughness_0.xml"
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "roughness_0.xml").write_text(stress.read_text())
    a, b = tmp_path / "a" / "roughness_0.xml", tmp_path / "b" / "roughness_0.xml"
    code, out, err = run_cli(capsys, "stress", str(a), str(b), "-o", str(tmp_path / "o"))
    assert code == 2 and out == ""
    assert err.startswith(f"a4wgpu: error: {a} and {b} would both be written to ")
