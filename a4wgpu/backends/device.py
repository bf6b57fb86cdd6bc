"""The wgpu device of the process: on the Vulkan lavapipe adapter by default, or on a
hardware Vulkan adapter chosen with ``--adapter gpu|NAME`` (``set_adapter``); and, for
``report --adapters``, one device per further adapter beside it (``device_for``)."""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Iterator
from functools import cache
from typing import Any

from ..errors import A4Error, DeviceError

#: ``--adapter`` values besides a device name: the CPU rasteriser, or the first hardware GPU.
ADAPTER_CHOICES = ("lavapipe", "gpu")
_adapter_choice = os.environ.get("A4WGPU_ADAPTER", "lavapipe")


def set_adapter(choice: str) -> None:
    """Choose the adapter before the device exists: ``lavapipe`` (default, the CPU rasteriser
    the suite and the stated bounds are measured on), ``gpu`` (the first hardware Vulkan
    adapter) or a name (a case-insensitive part of the adapter's device name, e.g. ``H100``)."""
    global _adapter_choice
    choice = choice.strip()
    if not choice:
        raise A4Error("--adapter needs lavapipe, gpu or part of an adapter's name")
    if get_device.cache_info().currsize and choice != _adapter_choice:
        raise A4Error(
            f"the GPU device was created on --adapter {_adapter_choice} already; choose the "
            "adapter before the first render"
        )
    _adapter_choice = choice


INSTALL_HINT = (
    "install Mesa's lavapipe Vulkan driver: on Debian/Ubuntu run "
    "'sudo apt-get install -y mesa-vulkan-drivers' (or run 'make render', which installs it)"
)


def _runtime_dir() -> str:
    """One private folder per user, reused by every process (never one per run): made 0700,
    and trusted only if it is a real folder of ours with no access for anyone else."""
    path = os.path.join(tempfile.gettempdir(), f"a4wgpu-xdg-{os.getuid()}")
    with contextlib.suppress(FileExistsError):
        os.mkdir(path, 0o700)
    st = os.lstat(path)
    if not stat.S_ISDIR(st.st_mode) or st.st_uid != os.getuid() or st.st_mode & 0o077:
        raise DeviceError(
            f"{path} exists but is not a private folder of this user (mode 0700); remove it, "
            "or set XDG_RUNTIME_DIR to one"
        )
    return path


@contextlib.contextmanager
def _runtime_dir_for_vulkan() -> Iterator[None]:
    # Vulkan warns "XDG_RUNTIME_DIR is invalid or not set" at instance creation without a
    # private 0700 folder.  It is set only while the adapter is requested, then restored, so
    # the process and its children see the environment they were given.
    current = os.environ.get("XDG_RUNTIME_DIR")
    if current and os.path.isdir(current):
        yield
        return
    os.environ["XDG_RUNTIME_DIR"] = _runtime_dir()
    try:
        yield
    finally:
        if current is None:
            os.environ.pop("XDG_RUNTIME_DIR", None)
        else:
            os.environ["XDG_RUNTIME_DIR"] = current


@cache
def get_device() -> Any:
    """The process's ``wgpu.GPUDevice`` on the Vulkan adapter; raises ``DeviceError`` if none.

    Vulkan is forced because without it wgpu silently falls back to OpenGL (llvmpipe), where
    rgba32float targets and window presentation fail.
    """
    with _runtime_dir_for_vulkan():
        return _request_device(_adapter_choice)


_DEVICES: dict[str, Any] = {}  # device_for's, but the process's own (get_device's cache)


def device_for(choice: str, option: str = "--adapter") -> Any:
    """A ``wgpu.GPUDevice`` on the adapter ``choice`` (what ``--adapter`` takes: lavapipe, gpu
    or part of a name), one per choice in the process, the process's own device among them:
    wgpu holds devices of several adapters side by side, so ``a4wgpu report --adapters``
    measures them in one process.  ``option`` names the option in the error for a missing
    adapter."""
    if choice == _adapter_choice:
        return get_device()
    if choice not in _DEVICES:
        with _runtime_dir_for_vulkan():
            _DEVICES[choice] = _request_device(choice, option)
    return _DEVICES[choice]


def _request_device(choice: str, option: str = "--adapter") -> Any:
    import wgpu
    from wgpu.backends.wgpu_native._ffi import ffi
    from wgpu.backends.wgpu_native.extras import set_instance_extras

    from .cffi_types import install

    install(ffi)  # ~0.9 s less for a fresh process's first frame (see cffi_types.py)

    # Fails only when the instance exists already (an adapter was requested before us).
    with contextlib.suppress(Exception):
        set_instance_extras(backends=["Vulkan"])
    adapter = _choose_adapter(wgpu, choice, option)
    backend = adapter.info.get("backend_type", "")
    if backend != "Vulkan":
        raise DeviceError(
            f"the only adapter found runs on {backend or 'an unknown backend'} "
            f"({adapter.info.get('device', '?')}), not Vulkan; a4wgpu needs Vulkan (wgpu's GL "
            f"fallback lacks rgba32float targets and windows); {INSTALL_HINT}"
        )
    return adapter.request_device_sync(required_limits={})


def _choose_adapter(wgpu: Any, choice: str, option: str = "--adapter") -> Any:
    try:
        if choice == "lavapipe":  # wgpu's fallback adapter is the CPU one
            adapter = wgpu.gpu.request_adapter_sync(
                power_preference="low-power", force_fallback_adapter=True
            )
        elif choice == "gpu":
            adapter = wgpu.gpu.request_adapter_sync(power_preference="high-performance")
        else:
            adapter = None
    except Exception as exc:
        reason = " ".join(str(exc).split())  # wgpu's text spans lines: keep one paragraph
        raise DeviceError(f"no Vulkan adapter found ({reason}); {INSTALL_HINT}") from None
    if choice == "lavapipe":
        if adapter is None:
            raise DeviceError(f"no Vulkan adapter found; {INSTALL_HINT}")
        return adapter
    if choice == "gpu":
        if adapter is not None and adapter.info.get("adapter_type") != "CPU":
            return adapter
        raise DeviceError(
            f"{option} gpu: no hardware Vulkan adapter found (adapters: {_names(wgpu)}); "
            f"install the GPU's Vulkan driver, or use {option} lavapipe"
        )
    for candidate in wgpu.gpu.enumerate_adapters_sync():
        info = candidate.info
        text = f"{info.get('device', '')} {info.get('description', '')} {info.get('vendor', '')}"
        if choice.lower() in text.lower() and info.get("backend_type") == "Vulkan":
            return candidate
    raise DeviceError(
        f"{option} {choice}: no Vulkan adapter's name contains {choice!r} (adapters: "
        f"{_names(wgpu)}); use lavapipe, gpu or part of one of these names"
    )


def _names(wgpu: Any) -> str:
    found = [
        f"{a.info.get('device', '?')} [{a.info.get('backend_type', '?')}]"
        for a in wgpu.gpu.enumerate_adapters_sync()
    ]
    return "; ".join(found) or "none"


def adapter_description(device: Any | None = None) -> str:
    """One line naming the adapter of ``device`` (default: the process's), e.g. 'llvmpipe
    (LLVM 15.0.6, 256 bits) (Vulkan)'."""
    info = (device or get_device()).adapter.info
    return f"{info.get('device', '?')} ({info.get('backend_type', '?')})"


LOST_HINT = (
    "the Vulkan driver crashed or was reset (out of memory, a watchdog timeout, a driver "
    "update); run the command again, and if it keeps happening try a smaller size (--size; "
    "size= in Python)"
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
            f"the GPU ran out of memory ({' '.join(str(exc).split())}); try a smaller size "
            "(--size; size= in Python), fewer or smaller textures, or --samples 1 "
            "(sample_count=1)"
        ) from None
    except wgpu.GPUError as exc:
        text = " ".join(str(exc).split())
        if "lost" not in text.lower():
            raise
        raise DeviceError(f"the GPU device was lost mid-run ({text}); {LOST_HINT}") from None
