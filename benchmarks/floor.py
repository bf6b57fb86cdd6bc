"""The raw floor: what a clear plus read-back of a W×H rgba8 target costs through plain wgpu-py.

One texture and one read-back buffer made once; each frame records a cleared render pass and a
copy into the buffer, submits, maps the buffer once, copies the rows into a numpy array and
unmaps — the least any renderer that returns pixels must do.  The other benchmarks print their
times as ratios to this, measured in the same run.

    .venv/bin/python benchmarks/floor.py [--size 800x600] [--frames 100]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


class RawClear:
    """Clear + read-back of a ``width``×``height`` rgba8unorm target, the least a frame costs."""

    def __init__(self, device, width: int, height: int):
        import wgpu

        self.device, self.width, self.height = device, width, height
        self.texture = device.create_texture(
            size=(width, height, 1),
            format="rgba8unorm",
            usage=wgpu.TextureUsage.RENDER_ATTACHMENT | wgpu.TextureUsage.COPY_SRC,
        )
        self.view = self.texture.create_view()
        self.stride = (width * 4 + 255) // 256 * 256
        self.buffer = device.create_buffer(
            size=self.stride * height, usage=wgpu.BufferUsage.COPY_DST | wgpu.BufferUsage.MAP_READ
        )

    def frame(self) -> np.ndarray:
        encoder = self.device.create_command_encoder()
        rpass = encoder.begin_render_pass(
            color_attachments=[
                {"view": self.view, "clear_value": (0.1, 0.2, 0.3, 1), "load_op": "clear",
                 "store_op": "store"}
            ]
        )  # fmt: skip
        rpass.end()
        encoder.copy_texture_to_buffer(
            {"texture": self.texture},
            {"buffer": self.buffer, "bytes_per_row": self.stride, "rows_per_image": self.height},
            (self.width, self.height, 1),
        )
        self.device.queue.submit([encoder.finish()])
        self.buffer.map_sync("READ")
        rows = np.frombuffer(self.buffer.read_mapped(copy=False), np.uint8)
        image = rows.reshape(self.height, self.stride)[:, : self.width * 4].copy()
        self.buffer.unmap()
        return image.reshape(self.height, self.width, 4)


def median_time(fn, frames: int, warmup: int = 3) -> float:
    """Median seconds of ``fn()`` over ``frames`` calls after ``warmup`` calls."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def floor_time(width: int, height: int, frames: int = 100) -> float:
    """Median seconds of a raw clear + read-back frame on the process's device."""
    from a4wgpu.backends.device import get_device

    return median_time(RawClear(get_device(), width, height).frame, frames)


def main() -> None:
    from a4wgpu.commands import parse_size

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--size", type=parse_size, default=(800, 600))
    parser.add_argument("--frames", type=int, default=100)
    args = parser.parse_args()
    t = floor_time(*args.size, args.frames)
    print(f"raw clear + read-back {args.size[0]}x{args.size[1]}: {t * 1e3:.3f} ms")


if __name__ == "__main__":
    main()
