"""The fast cffi type-string parse (a4wgpu/backends/cffi_types.py) equals cffi's own parse."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from a4wgpu.backends import cffi_types


def _wgpu_type_strings(ffi) -> set[str]:
    """Every string literal in wgpu-py's native backend that names a C type (its ffi.new,
    ffi.cast, ffi.callback, new_struct, new_array arguments), as it is passed to cffi."""
    import wgpu.backends.wgpu_native as native

    typedefs = {k[8:] for k in ffi._parser._declarations if k.startswith("typedef ")}
    c_words = {"void", "char", "int", "float", "double", "intptr_t", "uintptr_t", "size_t"}
    c_words |= {f"{s}int{n}_t" for s in ("", "u") for n in (8, 16, 32, 64)}
    found = set()
    for path in Path(native.__file__).parent.glob("*.py"):
        for text in re.findall(r'"([^"\n]+)"', path.read_text()):
            first = re.match(r"\s*(?:const\s+)?([A-Za-z_]\w*)", text)
            if not first or first.group(1) not in typedefs | c_words:
                continue
            if not re.fullmatch(r"[\w\s*\[\]]*|void\s*\([\w\s*,]*\)", text):
                continue
            found.add(text)
            if first.group(1) in typedefs and re.fullmatch(r"\w+", text.strip()):
                found.add(text + " *")  # new_struct("X") asks cffi for "X *"
    return found


def test_fast_parse_installed_and_equal_to_cffi_for_every_wgpu_type(gpu, scenes_dir):
    from wgpu.backends.wgpu_native._ffi import ffi

    from a4wgpu.scene.parser import load_scene

    # exercise wgpu-py: SEEN records what it parses
    gpu.prepare(load_scene(scenes_dir / "TestScenePhong.xml"), 16, 12).render()
    assert cffi_types.STATE == "installed"
    strings = sorted(_wgpu_type_strings(ffi) | cffi_types.SEEN)
    assert len(strings) > 150  # the scan found wgpu-py's type strings (about 190 today)
    assert "WGPURenderPipelineDescriptor *" in strings and "WGPUBindGroupEntry[]" in strings
    parser = ffi._parser
    fast = [cffi_types.fast_parse_type_and_quals(parser, s) for s in strings]
    slow = cffi_types.cffi_parse_many(parser, strings)
    different = [s for s, f, c in zip(strings, fast, slow, strict=True) if f != c]
    assert different == []
    # the same cffi type objects come out, e.g. for ffi.new()
    with ffi._lock:  # cffi's cache of C types expects its lock held
        for (f, _), (c, _) in zip(fast, slow, strict=True):
            if f.is_raw_function:  # as ffi.callback() turns them (cffi's _typeof_locked)
                f, c = f.as_function_pointer(), c.as_function_pointer()
            assert ffi._get_cached_btype(f) is ffi._get_cached_btype(c)


def test_fast_parse_errors_as_cffi(gpu):
    from cffi import CDefError
    from wgpu.backends.wgpu_native._ffi import ffi

    with pytest.raises(CDefError, match="unknown identifier 'NotAType'"):
        cffi_types.fast_parse_type_and_quals(ffi._parser, "NotAType")
    with pytest.raises(CDefError):
        cffi_types.fast_parse_type_and_quals(ffi._parser, "WGPUColor * *)")


def test_install_falls_back_when_cffi_internals_differ():
    class Parser:  # a cffi whose parser lacks the declarations the fast path reads
        pass

    class FFI:
        _parser = Parser()

    before = cffi_types.STATE
    try:
        state = cffi_types.install(FFI())
        assert state.startswith("not installed: AttributeError")
        assert "parse_type_and_quals" not in vars(FFI._parser)
    finally:
        cffi_types.STATE = before
