"""The one wgpu device of the process, on the Vulkan lavapipe adapter (SPEC §8)."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from functools import cache
from typing import Any

from ..errors import DeviceError

INSTALL_HINT = (
    "install Mesa's lavapipe Vulkan driver: on Debian/Ubuntu run "
    "'sudo apt-get install -y mesa-vulkan-drivers' (or run 'make render', which installs it)"
)


def _private_runtime_dir() -> None:
    # Vulkan warns "XDG_RUNTIME_DIR is invalid or not set" without a private 0700 folder.
    current = os.environ.get("XDG_RUNTIME_DIR")
    if current and os.path.isdir(current):
        return
    os.environ["XDG_RUNTIME_DIR"] = tempfile.mkdtemp(prefix="a4wgpu-xdg-")


@cache
def get_device() -> Any:
    """The process's ``wgpu.GPUDevice`` on the Vulkan adapter; raises ``DeviceError`` if none.

    Vulkan is forced because without it wgpu silently falls back to OpenGL (llvmpipe), where
    rgba32float targets and window presentation fail.
    """
    _private_runtime_dir()
    import wgpu
    from wgpu.backends.wgpu_native._ffi import ffi
    from wgpu.backends.wgpu_native.extras import set_instance_extras

    from .cffi_types import install

    install(ffi)  # ~0.9 s less for a fresh process's first frame (see cffi_types.py)

    # Fails only when the instance exists already (an adapter was requested before us).
    with contextlib.suppress(Exception):
        set_instance_extras(backends=["Vulkan"])
    try:
        adapter = wgpu.gpu.request_adapter_sync(power_preference="high-performance")
    except Exception as exc:
        reason = " ".join(str(exc).split())  # wgpu's text spans lines: keep one paragraph
        raise DeviceError(f"no Vulkan adapter found ({reason}); {INSTALL_HINT}") from None
    if adapter is None:
        raise DeviceError(f"no Vulkan adapter found; {INSTALL_HINT}")
    backend = adapter.info.get("backend_type", "")
    if backend != "Vulkan":
        raise DeviceError(
            f"the only adapter found runs on {backend or 'an unknown backend'} "
            f"({adapter.info.get('device', '?')}), not Vulkan; a4wgpu needs Vulkan (wgpu's GL "
            f"fallback lacks rgba32float targets and windows); {INSTALL_HINT}"
        )
    return adapter.request_device_sync(required_limits={})


def adapter_description() -> str:
    """One line naming the adapter, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)'."""
    info = get_device().adapter.info
    return f"{info.get('device', '?')} ({info.get('backend_type', '?')})"


LOST_HINT = (
    "the Vulkan driver crashed or was reset (out of memory, a watchdog timeout, a driver "
    "update); run the command again, and if it keeps happening try a smaller --size"
)


@contextlib.contextmanager
def device_errors() -> Iterator[None]:
    """Turn what wgpu raises for a lost device or exhausted GPU memory into a ``DeviceError``.

    wgpu-py logs "The WGPU device was lost" from its callback and then fails every later call
    with a ``GPUValidationError`` whose text says "device is lost"; out-of-memory comes as
    ``GPUOutOfMemoryError``.  Any other wgpu error is a bug of ours and passes through.
    """
    import wgpu

    try:
        yield
    except wgpu.GPUOutOfMemoryError as exc:
        raise DeviceError(
            f"the GPU ran out of memory ({' '.join(str(exc).split())}); try a smaller --size, "
            "fewer or smaller textures, or --samples 1"
        ) from None
    except wgpu.GPUError as exc:
        text = " ".join(str(exc).split())
        if "lost" not in text.lower():
            raise
        raise DeviceError(f"the GPU device was lost mid-run ({text}); {LOST_HINT}") from None
