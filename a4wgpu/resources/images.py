"""Image files as RGBA arrays: decoded whole, every failure an ``A4Error`` naming the file.

``read_rgba`` keeps the file's row order (row 0 = top; cube-map faces want it); ``load_image``
flips it for a 2D texture, whose row 0 is v = 0 (see ``textures.py``).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from ..errors import A4Error


def read_rgba(path: Path | str) -> np.ndarray:
    """Decode an image file to ``uint8 (H, W, 4)`` RGBA in **file order** (row 0 = top).

    Grayscale, palette (with transparency), CMYK and 1-bit images are converted by Pillow;
    16-bit and 32-bit integer grayscale are scaled from 0..65535 to 0..255 (Pillow's own
    conversion would clip them), float grayscale is taken as 0..1.  Every failure is an
    :class:`A4Error` naming the file and saying how to fix it; the whole file is decoded here
    (``img.load()``) so a truncated file fails now, not at upload.
    """
    path = Path(path)
    if not path.exists():
        raise A4Error("image file not found; check the file name and folder", file=path)
    if path.is_dir():
        raise A4Error(
            "expected an image file but this is a folder; name a .png or .jpg file", file=path
        )
    if path.stat().st_size == 0:
        raise A4Error("the image file is empty (0 bytes); re-export or re-download it", file=path)
    limit = Image.MAX_IMAGE_PIXELS
    try:
        with warnings.catch_warnings():
            # Pillow warns between MAX_IMAGE_PIXELS and twice that, and raises above: treat
            # both as refusals, so the limit a user sets is the limit that applies.
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(path) as img:
                img.load()
                rgba = _to_rgba(img)
    except (Image.DecompressionBombError, Image.DecompressionBombWarning) as exc:
        raise A4Error(
            f"image is too large to decode safely ({exc}); shrink the image, or raise "
            f"PIL.Image.MAX_IMAGE_PIXELS (now {limit}) if you trust the file",
            file=path,
        ) from None
    except UnidentifiedImageError:
        if _image_signature(path):  # a PNG/JPEG cut short before its first image data
            raise A4Error(
                "image data is truncated or corrupt; re-export or re-download the file", file=path
            ) from None
        raise A4Error(
            "not an image Pillow can read (expected PNG or JPEG); re-export it as .png or .jpg",
            file=path,
        ) from None
    except PermissionError:
        raise A4Error(
            "cannot read the image file: permission denied; check its permissions", file=path
        ) from None
    except (OSError, SyntaxError, ValueError, EOFError, IndexError):
        # Pillow reports truncated or corrupt data as OSError ("image file is truncated"),
        # SyntaxError ("broken PNG file") or ValueError, depending on the format and the spot;
        # its wording varies between versions, so the message is ours alone.
        raise A4Error(
            "image data is truncated or corrupt; re-export or re-download the file", file=path
        ) from None
    return rgba


def _image_signature(path: Path) -> bool:
    """Whether the file starts like a PNG or a JPEG."""
    try:
        with open(path, "rb") as f:
            head = f.read(8)
    except OSError:
        return False
    return head.startswith((b"\x89PNG\r\n\x1a\n", b"\xff\xd8\xff"))


def _to_rgba(img: Image.Image) -> np.ndarray:
    """Pillow image (already loaded) → uint8 (H, W, 4), no flip."""
    mode = img.mode
    if mode in ("I", "F") or mode.startswith("I;16"):
        grey = np.asarray(img, dtype=np.float64)
        if mode == "F":
            grey = grey * 255.0
        else:
            grey = grey * (255.0 / 65535.0)  # 16-bit range: Pillow would clip at 255
        g8 = np.clip(np.floor(grey + 0.5), 0, 255).astype(np.uint8)
        out = np.empty((*g8.shape, 4), np.uint8)
        out[..., :3] = g8[..., None]
        out[..., 3] = 255
        return out
    if mode != "RGBA":
        img = img.convert("RGBA")
    return np.array(img, dtype=np.uint8).reshape(img.height, img.width, 4)


def load_image(path: Path | str) -> np.ndarray:
    """Load a PNG/JPEG texture as ``uint8 (H, W, 4)`` RGBA, **flipped so row 0 is the bottom**.

    The flip puts v = 0 at row 0, as GL does (docs/design.md §3).  Errors: see :func:`read_rgba`.
    """
    return np.ascontiguousarray(read_rgba(path)[::-1])
