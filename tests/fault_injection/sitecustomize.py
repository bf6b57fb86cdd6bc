"""Fault injection for tests/test_grade.py: on PYTHONPATH (with A4WGPU_TEST_CRASH set), a shader
whose text names the identifier in A4WGPU_TEST_CRASH takes its process down with SIGSEGV while
naga compiles it, as a compiler or driver fault would.  Nothing in the package crashes on purpose
any more, so the grading sandbox's crash handling is tested with this real signal."""

import os

MARKER = os.environ.get("A4WGPU_TEST_CRASH")

if MARKER:
    import signal

    from a4wgpu.backends import glsl

    _compile_stage = glsl.compile_stage

    def compile_stage(device, tr, variant=None):
        if MARKER in tr.text:
            os.kill(os.getpid(), signal.SIGSEGV)
        return _compile_stage(device, tr, variant)

    glsl.compile_stage = compile_stage
