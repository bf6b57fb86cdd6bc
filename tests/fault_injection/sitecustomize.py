"""Fault injection for tests/test_grade.py, on PYTHONPATH:

* with A4WGPU_TEST_CRASH set, a shader whose text names that identifier takes its process down
  with SIGSEGV while naga compiles it, as a compiler or driver fault would.  Nothing in the
  package crashes on purpose any more, so the grading sandbox's crash handling is tested with
  this real signal;
* with A4WGPU_TEST_BLOCK set, a shader whose text names that identifier blocks its process
  while naga compiles it, until the process is killed: an interruption test then knows which
  renders are done when it sends its signal (no race with the clock); Ctrl-C then acts as
  it does from a terminal even in a test run started in the background (a non-interactive
  shell's ``&`` hands its children SIGINT ignored, and Python installs no KeyboardInterrupt
  handler then: the interruption test's signal would do nothing)."""

import os

MARKER = os.environ.get("A4WGPU_TEST_CRASH")
BLOCK = os.environ.get("A4WGPU_TEST_BLOCK")

if MARKER or BLOCK:
    import signal
    import threading

    if BLOCK and signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)

    from a4wgpu.backends import glsl

    _compile_stage = glsl.compile_stage

    def compile_stage(device, tr, variant=None):
        if MARKER and MARKER in tr.text:
            os.kill(os.getpid(), signal.SIGSEGV)
        if BLOCK and BLOCK in tr.text:
            threading.Event().wait()  # until the grader kills this sandbox
        return _compile_stage(device, tr, variant)

    glsl.compile_stage = compile_stage
