"""The bad-input corpus: every file in tests/corpus/ through the real CLI.

Each case is run as ``a4wgpu render CASE -o OUT/out.png`` in-process and must give exactly the
expected one-paragraph message (file, line where there is one, what is wrong, how to fix it),
exit code 2, no traceback, and leave nothing in OUT: no PNG, no stray ``.tmp``.  Mesh, image and
cube-folder cases are wrapped in a generated one-object scene that draws them.  The large files
(10⁶-face OBJ, decompression bombs, an image wider than the device allows) are made by
``tests/corpus/make_corpus.py`` once into a cached temporary folder, never committed.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import shutil
import tempfile
from pathlib import Path

import pytest
from cli_helpers import run_cli

CORPUS = Path(__file__).resolve().parent / "corpus"
CAMERA = '<object><name>Cam</name><data type="SceneCamera"><translation>0 0 3</translation></data></object>'  # noqa: E501

# What draws a mesh, image or cube folder given by absolute path ({}).
WRAPPERS = {
    "obj": "<mesh><name>M</name><data><file>{}</file></data></mesh>"
    "<object><name>O</name><data><mesh>M</mesh></data></object>",
    "texture": "<texture><name>T</name><data><file>{}</file></data></texture>"
    "<material><name>Mat</name><data><type>Phong</type><diffuse><texture>T</texture>"
    "</diffuse></data></material>"
    "<object><name>O</name><data><mesh>Sphere</mesh><material>Mat</material></data></object>",
    "cube": "<cubemap><name>C</name><data><file>{}</file></data></cubemap>"
    "<material><name>Mat</name><data><type>ReflectionMap</type></data></material>"
    "<object><name>O</name><data><mesh>Sphere</mesh><material>Mat</material></data></object>",
}

PNG_OR_JPG = "re-export or re-download the file"
NOT_FINITE = "is not a finite number"
RANGE = "(or -1..-3 counting back from this line)"
NO_FACES = "no faces ('f' lines) found; an OBJ mesh needs at least one face of 3+ vertices"
LONG = "x" * 300  # a name the OS refuses (ENAMETOOLONG), not merely one that is absent
ENTITIES = (
    "2: refused: the file has a DTD (<!DOCTYPE …>); scene files must not declare entities or "
    "DTDs — remove the <!DOCTYPE> block"
)

# case → (kind, file under the corpus ("@" = the large-file folder), expected message after
# "a4wgpu: error: FILE").  The message starts with ":LINE: " or ": " as the CLI prints it.
CASES: dict[str, tuple[str, str, str]] = {
    # -- XML
    "malformed": ("scene", "scenes/malformed.xml",
                  ":4: malformed XML (mismatched tag); fix the markup there"),
    "truncated": ("scene", "scenes/truncated.xml",
                  ":3: malformed XML (no element found: the file ends before its elements are "
                  "closed — is it cut short?); fix the markup there"),
    "binary": ("scene", "scenes/binary.xml",
               ":1: malformed XML (not well-formed (invalid token): a stray '<' or '&' (write "
               "&lt; and &amp;), or not a text file); fix the markup there"),
    "unknown encoding": ("scene", "scenes/unknown_encoding.xml",
                         ":1: the XML declaration names an encoding Python does not know "
                         "(unknown encoding: U-F-8); save the file as UTF-8 with <?xml "
                         'version="1.0" encoding="UTF-8"?>'),
    "wrong encoding": ("scene", "scenes/wrong_encoding.xml",
                       ":1: malformed XML (encoding specified in XML declaration is incorrect); "
                       "fix the markup there"),
    "empty (0 bytes)": ("scene", "scenes/empty.xml",
                        ": the scene file is empty; it must hold a <scene> element"),
    "blank": ("scene", "scenes/blank.xml",
              ": the scene file is empty; it must hold a <scene> element"),
    "scene is a folder": ("scene", "cubes/mixed_sizes",
                          ": a folder with no scene files (*.xml) in it; name scene files or "
                          "a folder that holds some"),
    "wrong root": ("scene", "scenes/wrong_root.xml",
                   ":2: the root element is <world>, expected <scene>"),
    "entity expansion": ("scene", "scenes/entity_expansion.xml", ":" + ENTITIES),
    "external entity": ("scene", "scenes/external_entity.xml", ":" + ENTITIES),
    "undefined entity": ("scene", "scenes/undefined_entity.xml",
                         ":2: malformed XML (undefined entity); fix the markup there"),
    "duplicate material": ("scene", "scenes/duplicate_material.xml",
                           ":3: duplicate material name 'Red' (first declared at line 2); give "
                           "each material its own name"),
    "duplicate object": ("scene", "scenes/duplicate_object.xml",
                         ":4: duplicate object name 'Ball'; give each object its own name"),
    "parent cycle": ("scene", "scenes/parent_cycle.xml",
                     ":4: <parent> chain forms a cycle (A → C → B → A); an object cannot be its "
                     "own ancestor"),
    "parent self": ("scene", "scenes/parent_self.xml",
                    ":3: <parent> chain forms a cycle (A → A); an object cannot be its own "
                    "ancestor"),
    "parent missing": ("scene", "scenes/parent_missing.xml",
                       ":3: object 'A' names parent 'Nobody', but no object has that name"),
    "unknown element": ("scene", "scenes/unknown_element.xml",
                        ":3: unknown element <light> in <scene>; expected one of <texture>, "
                        "<cubemap>, <mesh>, <material>, <object>, <background>, <renderOrigin>"),
    "unknown shader": ("scene", "scenes/unknown_shader.xml",
                       ":2: unknown shader type 'Glass'; built-in shaders: Ambient, Phong, "
                       "CookTorrance, ReflectionMap, Environment, NormalMapped, DispMapped; or "
                       "put Glass.wgsl or Glass.vert + Glass.frag in the shader directory "
                       f"({CORPUS}/scenes, set with --shader-dir; names compare "
                       "case-insensitively)"),
    "unknown generator": ("scene", "scenes/unknown_generator.xml",
                          ":2: unknown mesh generator type 'MeshGenTorus'; known types: "
                          "MeshGenCube, MeshGenCylinder, MeshGenPlane, MeshGenSkyBox, "
                          "MeshGenSphere, MeshGenTeapot (short names, or prefixed with "
                          "cs4620.…)"),
    "unknown object type": ("scene", "scenes/unknown_object_type.xml",
                            ":3: unknown object type 'SceneSpotLight' for object 'Spot'; "
                            "expected SceneObject, SceneCamera, SceneLight"),
    "unknown parameter": ("scene", "scenes/unknown_param.xml",
                          ":2: unknown parameter <radius> for MeshGenSphere in mesh 'Ball'; its "
                          "parameters are: <divLatitude>, <divLongitude>"),
    "arity": ("scene", "scenes/arity.xml", ":3: <translation> needs 3 numbers, got 2 ('0 0')"),
    "colour arity": ("scene", "scenes/color_arity.xml",
                     ":3: <color> needs 3 or 4 numbers, got 2 ('255 0')"),
    "non-numeric": ("scene", "scenes/non_numeric.xml", ":3: <translation>: 'ten' is not a number"),
    "non-numeric parameter": ("scene", "scenes/non_numeric_param.xml",
                              ":3: <divLatitude> of MeshGenSphere in mesh 'Ball': expected an "
                              "integer, got 'many'"),
    "NaN": ("scene", "scenes/nan.xml", f":4: <scale>: 'NaN' {NOT_FINITE}"),
    "Inf": ("scene", "scenes/inf.xml", f":4: <translation>: 'inf' {NOT_FINITE}"),
    "1e400": ("scene", "scenes/overflow.xml", f":4: <translation>: '1e400' {NOT_FINITE}"),
    "beyond float32": ("scene", "scenes/huge_float32.xml",
                       ":4: <scale>: '1e39' is beyond the float32 range (±3.4e38) the shaders "
                       "compute in"),
    "float32 overflow along parents": ("scene", "scenes/huge_product.xml",
                                       ":4: the world transform of object 'Ball' (its own times "
                                       "its parents') has entries beyond the float32 range "
                                       "(±3.4e38) the shaders compute in; use smaller "
                                       "<scale>/<translation>/<matrix> values along its <parent> "
                                       "chain"),
    "1e400 integer parameter": ("scene", "scenes/huge_int_param.xml",
                                ":3: <divLatitude> of MeshGenSphere in mesh 'Ball': expected an "
                                "integer, got '1e400'"),
    "gigantic generated mesh": ("scene", "scenes/gigantic_mesh.xml",
                                ":2: mesh 'Ball': MeshGenSphere with divLatitude 4096 × "
                                "divLongitude 4096 would make 16,785,409 vertices and 33,554,432 "
                                "triangles, over the limit of 4,194,304 vertices and 8,388,608 "
                                "triangles; use fewer divisions (the product of the two must "
                                "stay under about 4 million)"),
    "file name too long": ("scene", "scenes/long_file_name.xml",
                           f":2: file '{LONG}.png' not found (looked in: {CORPUS}/scenes); fix "
                           "the path or add its folder to the asset path (--asset-path or "
                           "A4WGPU_ASSET_PATH)"),
    "shader name too long": ("scene", "scenes/long_shader_name.xml",
                             f":2: unknown shader type '{LONG}'; built-in shaders: Ambient, "
                             "Phong, CookTorrance, ReflectionMap, Environment, NormalMapped, "
                             f"DispMapped; or put {LONG}.wgsl or {LONG}.vert + {LONG}.frag in "
                             f"the shader directory ({CORPUS}/scenes, set with --shader-dir; "
                             "names compare case-insensitively)"),
    "singular camera": ("scene", "scenes/singular_camera.xml",
                        ":2: the transform of camera 'Cam' (its own times its parents') cannot "
                        "be inverted into a view matrix: a zero or near-zero <scale> or a "
                        "degenerate <matrix>; give the camera and its parents a non-zero scale"),
    "generator refuses a value": ("scene", "scenes/generator_bad_value.xml",
                                  ":2: TexGenNormalFromHeight: unknown space 'sideways'; choose "
                                  "one of sphere, tangent"),
    "no camera": ("scene", "scenes/no_camera.xml",
                  ': the scene has no camera; add <object><name>Camera</name><data '
                  'type="SceneCamera"><translation>0 0 10</translation></data></object>'),
    # -- OBJ
    "OBJ out of range": ("obj", "meshes/out_of_range.obj",
                         f":4: vertex index 4 is out of range: valid indices are 1..3 {RANGE}; "
                         "fix the face or add the missing 'v' lines"),
    "OBJ uv out of range": ("obj", "meshes/out_of_range_uv.obj",
                            ":5: texture coordinate index 2 is out of range: valid indices are "
                            "1..1 (or -1..-1 counting back from this line); fix the face or add "
                            "the missing 'vt' lines"),
    "OBJ zero index": ("obj", "meshes/zero_index.obj",
                       ":4: vertex index 0 is out of range: OBJ indices start at 1; valid "
                       f"indices are 1..3 {RANGE}; fix the face"),
    "OBJ negative index": ("obj", "meshes/negative_index.obj",
                           f":4: vertex index -4 is out of range: valid indices are 1..3 {RANGE}; "
                           "fix the face or add the missing 'v' lines"),
    "OBJ 1-vertex face": ("obj", "meshes/face_1.obj",
                          ":4: face has 1 vertices, but a face needs at least 3; remove the line "
                          "or add vertices"),
    "OBJ 2-vertex face": ("obj", "meshes/face_2.obj",
                          ":4: face has 2 vertices, but a face needs at least 3; remove the line "
                          "or add vertices"),
    "OBJ NaN": ("obj", "meshes/nan.obj",
                ":2: 'v' has a number that is not finite ('nan 0 0'); replace NaN/Inf with a "
                "real value"),
    "OBJ Inf": ("obj", "meshes/inf.obj",
                ":3: 'v' has a number that is not finite ('0 inf 0'); replace NaN/Inf with a "
                "real value"),
    "OBJ NaN normal": ("obj", "meshes/nan_normal.obj",
                       ":4: 'vn' has a number that is not finite ('0 0 nan'); replace NaN/Inf "
                       "with a real value"),
    "OBJ beyond float32": ("obj", "meshes/huge_coord.obj",
                           ":2: 'v' has a number beyond the float32 range (±3.4e38) the GPU "
                           "computes in ('1e39 0 0'); scale the model down"),
    "OBJ short vertex": ("obj", "meshes/short_vertex.obj",
                         ":1: 'v' needs 3 numbers (x y z), got '0 0'"),
    "OBJ malformed face": ("obj", "meshes/malformed_face.obj",
                           ":4: malformed face vertex '1/a': expected v, v/vt, v//vn or v/vt/vn "
                           "with integer indices"),
    "OBJ no faces": ("obj", "meshes/no_faces.obj", ": " + NO_FACES),
    "OBJ empty": ("obj", "meshes/empty.obj", ": " + NO_FACES),
    "OBJ binary": ("obj", "meshes/binary.obj", ": " + NO_FACES),
    "OBJ 10⁶ faces, last bad": ("obj", "@/faces_1e6_bad.obj",
                                ":1501503: vertex index 501502 is out of range: valid indices "
                                "are 1..501501 (or -1..-501501 counting back from this line); "
                                "fix the face or add the missing 'v' lines"),
    # -- images
    "image 0 bytes": ("texture", "images/empty.png",
                      ": the image file is empty (0 bytes); re-export or re-download it"),
    "not an image": ("texture", "images/not_an_image.png",
                     ": not an image Pillow can read (expected PNG or JPEG); re-export it as "
                     ".png or .jpg"),
    "truncated PNG": ("texture", "images/truncated.png",
                      f": image data is truncated or corrupt; {PNG_OR_JPG}"),
    "PNG header only": ("texture", "images/header_only.png",
                        f": image data is truncated or corrupt; {PNG_OR_JPG}"),
    "truncated JPEG": ("texture", "images/truncated.jpg",
                       f": image data is truncated or corrupt; {PNG_OR_JPG}"),
    "decompression bomb": ("texture", "@/bomb.png",
                           ": image is too large to decode safely (Image size (900000000 "
                           "pixels) exceeds limit of 178956970 pixels, could be decompression "
                           "bomb DOS attack.); shrink the image, or raise "
                           "PIL.Image.MAX_IMAGE_PIXELS (now 89478485) if you trust the file"),
    "bomb under 2× the limit": ("texture", "@/bomb_warning.png",
                                ": image is too large to decode safely (Image size (100000000 "
                                "pixels) exceeds limit of 89478485 pixels, could be "
                                "decompression bomb DOS attack.); shrink the image, or raise "
                                "PIL.Image.MAX_IMAGE_PIXELS (now 89478485) if you trust the "
                                "file"),
    "wider than the device": ("texture", "@/wide.png",
                              ": texture 'T' is 16400x2 pixels, but a texture may have at most "
                              "16384 per side (the device's limit); shrink the image to 16384 "
                              "pixels or fewer per side"),
    # -- cube folders
    "cube mixed sizes": ("cube", "cubes/mixed_sizes",
                         ": cube map faces differ in size: +X (posx.png) is 8x8 but -Z "
                         "(negz.png) is 4x4 pixels; all six faces must be the same size"),
    "cube not square": ("cube", "cubes/not_square",
                        "/negy.png: cube map face -Y is not square (8x6 pixels); all six faces "
                        "must be square and the same size"),
    "cube missing face": ("cube", "cubes/missing_face",
                          ": missing cube map face -Z (negz with .jpg, .jpeg or .png); found: "
                          "negx.png, negy.png, posx.png, posy.png, posz.png; a cube map folder "
                          "needs posx negx posy negy posz negz"),
    "cube truncated face": ("cube", "cubes/truncated_face",
                            "/posz.png: cube map face +Z: image data is truncated or corrupt; "
                            f"{PNG_OR_JPG}"),
}  # fmt: skip


def _load_make_corpus():
    spec = importlib.util.spec_from_file_location("make_corpus", CORPUS / "make_corpus.py")
    module = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="session")
def large_dir() -> Path:
    """The large corpus files, made once per version of make_corpus.py into a cached folder."""
    digest = hashlib.sha256((CORPUS / "make_corpus.py").read_bytes()).hexdigest()[:12]
    folder = Path(tempfile.gettempdir()) / f"a4wgpu-corpus-{digest}"
    if not (folder / "done").exists():
        tmp = folder.with_name(folder.name + f".{os.getpid()}")
        _load_make_corpus().make_large(tmp)
        (tmp / "done").write_text("ok\n")
        try:
            tmp.rename(folder)
        except OSError:  # another session made it first
            shutil.rmtree(tmp, ignore_errors=True)
    return folder


def wrap(kind: str, target: Path, where: Path) -> Path:
    scene = where / f"wrap_{kind}.xml"
    scene.write_text(f"<scene>\n{WRAPPERS[kind].format(target)}\n{CAMERA}\n</scene>\n")
    return scene


def assert_nothing_written(folder: Path) -> None:
    left = sorted(p.name for p in folder.iterdir())
    assert left == [], f"partial output left behind: {left}"


def render_case(capsys, tmp_path: Path, scene: Path) -> tuple[int, str]:
    out = tmp_path / "out"
    out.mkdir(exist_ok=True)
    code, stdout, err = run_cli(
        capsys, "render", str(scene), "-o", str(out / "out.png"), "--size", "16x16"
    )
    assert "Traceback" not in err + stdout
    assert_nothing_written(out)
    return code, err


@pytest.mark.parametrize("case", list(CASES))
def test_corpus_case(case, capsys, tmp_path, request, monkeypatch):
    monkeypatch.chdir(CORPUS / "scenes")  # the last place relative files are looked for
    monkeypatch.delenv("A4WGPU_ASSET_PATH", raising=False)
    kind, name, expected = CASES[case]
    if name.startswith("@/"):
        target = request.getfixturevalue("large_dir") / name[2:]
    else:
        target = CORPUS / name
    assert target.exists(), target
    scene = target if kind == "scene" else wrap(kind, target, tmp_path)
    code, err = render_case(capsys, tmp_path, scene)
    assert err == f"a4wgpu: error: {target}{expected}\na4wgpu: 1 of 1 scenes failed\n"
    assert code == 2


def test_every_corpus_file_has_a_case():
    """No corpus file is left out of the table (the good ones are rendered below)."""
    named = {name for _, name, _ in CASES.values() if not name.startswith("@/")}
    named |= {f"images/{n}" for n in GOOD_IMAGES} | {f"cubes/{n}" for n in GOOD_CUBES}
    files = {str(p.relative_to(CORPUS)) for p in CORPUS.glob("*/*") if p.parent.parent == CORPUS}
    assert files - named == set()


GOOD_IMAGES = ("one_pixel.png", "good.png", "good.jpg")
GOOD_CUBES = ("mixed_channels",)


@pytest.mark.parametrize(
    "name, simulate",
    [("scene", "unreadable.xml"), ("obj", "unreadable.obj"), ("texture", "unreadable.png")],
)
def test_unreadable_file(name, simulate, capsys, tmp_path, monkeypatch):
    """A file without read permission (simulated where the tests run as root)."""
    import builtins
    import pathlib

    target = tmp_path / simulate
    target.write_bytes((CORPUS / "images/good.png").read_bytes() if name == "texture" else b"x")
    target.chmod(0)
    if os.geteuid() == 0:  # root reads anything: refuse this one path, as the kernel would
        real_open, real_read = builtins.open, pathlib.Path.read_bytes

        def refuse(path):
            if isinstance(path, str | os.PathLike) and Path(path) == target:
                raise PermissionError(13, "Permission denied", str(path))

        monkeypatch.setattr(builtins, "open", lambda f, *a, **k: refuse(f) or real_open(f, *a, **k))
        monkeypatch.setattr(pathlib.Path, "read_bytes", lambda p: refuse(p) or real_read(p))
    scene = target if name == "scene" else wrap(name, target, tmp_path)
    code, err = render_case(capsys, tmp_path, scene)
    expected = {
        "scene": "cannot read the scene file (Permission denied); check that it is a file you "
        "may read",
        "obj": "cannot read mesh file (Permission denied); check that it is a file you may read",
        "texture": "cannot read the image file: permission denied; check its permissions",
    }[name]
    assert err == f"a4wgpu: error: {target}: {expected}\na4wgpu: 1 of 1 scenes failed\n"
    assert code == 2


def test_missing_files(capsys, tmp_path, monkeypatch):
    """A scene that does not exist, and a scene naming a texture that does not."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("A4WGPU_ASSET_PATH", raising=False)
    code, err = render_case(capsys, tmp_path, tmp_path / "nowhere.xml")
    assert err == (
        f"a4wgpu: error: {tmp_path}/nowhere.xml: scene file not found; check the path\n"
        "a4wgpu: 1 of 1 scenes failed\n"
    )
    scene = wrap("texture", Path("earth.png"), tmp_path)
    code, err = render_case(capsys, tmp_path, scene)
    assert err == (
        f"a4wgpu: error: {scene}:2: file 'earth.png' not found (looked in: {tmp_path}); fix "
        "the path or add its folder to the asset path (--asset-path or A4WGPU_ASSET_PATH)\n"
        "a4wgpu: 1 of 1 scenes failed\n"
    )
    assert code == 2


def test_good_and_bad_together(capsys, tmp_path):
    """Several scenes, one bad: every good one is rendered, the bad one reported, exit 2.

    The good ones are corpus edge cases that must load: a 1×1 texture, an 8×8 PNG and a JPEG,
    and a cube folder whose faces mix RGB, RGBA, L and LA."""
    scenes = []
    for i, name in enumerate(GOOD_IMAGES):
        scenes.append(
            wrap("texture", CORPUS / "images" / name, tmp_path).rename(tmp_path / f"t{i}.xml")
        )
    scenes.append(wrap("cube", CORPUS / "cubes" / GOOD_CUBES[0], tmp_path))
    scenes.insert(2, CORPUS / "scenes/arity.xml")
    out = tmp_path / "out"
    code, _, err = run_cli(capsys, "render", *map(str, scenes), "-o", f"{out}/", "--size", "8x8")
    assert code == 2
    assert "Traceback" not in err
    assert err == (
        f"a4wgpu: error: {CORPUS}/scenes/arity.xml:3: <translation> needs 3 numbers, got 2 "
        "('0 0')\na4wgpu: 1 of 5 scenes failed\n"
    )
    assert sorted(p.name for p in out.iterdir()) == ["t0.png", "t1.png", "t2.png", "wrap_cube.png"]
