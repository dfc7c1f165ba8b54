"""Reading the service's EXR: one numpy array per channel plus the header's dacrt/* attributes."""

from __future__ import annotations

import hashlib
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

FloatImage = npt.NDArray[np.float32]


@dataclass
class Image:
    """An EXR as arrays: ``channels["R"]`` is a (height, width) float32 array; ``attributes`` holds the header's
    ``dacrt/*`` entries (method, spp, bounces, seed, sceneHash, renderTimeSeconds, version) by their full names."""

    channels: dict[str, FloatImage]
    attributes: dict[str, Any]
    header: dict[str, Any] = field(default_factory=dict)
    data: bytes = b""

    @property
    def width(self) -> int:
        return int(next(iter(self.channels.values())).shape[1])

    @property
    def height(self) -> int:
        return int(next(iter(self.channels.values())).shape[0])

    def rgb(self) -> FloatImage:
        """(height, width, 3) float32: R, G, B stacked."""
        return np.stack([self.channels[c] for c in ("R", "G", "B")], axis=-1)

    def pixel_checksum(self) -> str:
        """SHA-256 of the pixels only (channels in name order): equal for bit-identical images, whatever the
        header says (render time, date)."""
        digest = hashlib.sha256()
        for name in sorted(self.channels):
            digest.update(name.encode())
            digest.update(np.ascontiguousarray(self.channels[name], dtype=np.float32).tobytes())
        return "sha256:" + digest.hexdigest()


def _plain(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, bytes):
        return value.decode(errors="replace")
    return value


def read_exr(source: bytes | str | Path) -> Image:
    """Decodes an EXR given as its bytes or a path (the OpenEXR wheel)."""
    import OpenEXR

    if isinstance(source, (str, Path)):
        data = Path(source).read_bytes()
        path = str(source)
        temporary = None
    else:
        data = source
        handle, temporary = tempfile.mkstemp(suffix=".exr")
        with os.fdopen(handle, "wb") as out:
            out.write(data)
        path = temporary
    try:
        with OpenEXR.File(path, separate_channels=True) as exr:
            header = dict(exr.header())
            channels = {
                str(name): np.asarray(channel.pixels, dtype=np.float32).copy()
                for name, channel in exr.channels().items()
            }
    finally:
        if temporary is not None:
            os.unlink(temporary)
    attributes = {k: _plain(v) for k, v in header.items() if k.startswith("dacrt/")}
    return Image(channels=channels, attributes=attributes, header=header, data=data)


def rmse(a: FloatImage, b: FloatImage) -> float:
    return float(np.sqrt(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)))


def relative_mse(image: FloatImage, reference: FloatImage, epsilon: float = 1e-2) -> float:
    """Mean of (x - ref)^2 / (ref^2 + eps), the usual relMSE of rendering papers."""
    x = image.astype(np.float64)
    r = reference.astype(np.float64)
    return float(np.mean((x - r) ** 2 / (r * r + epsilon)))
