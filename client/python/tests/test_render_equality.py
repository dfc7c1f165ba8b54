"""The EXR read back through the client equals what dacrt-render writes for the same job."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np

import dacrt

from .conftest import tiny_job


def test_image_equals_dacrt_render_output(client: dacrt.Client, render_binary: Path, tmp_path: Path) -> None:
    fields = {"width": 24, "height": 16, "spp": 2, "bounces": 3, "seed": 5, "method": "afra"}
    job = client.submit(tiny_job(**fields))
    client.wait(job.id, progress=False)
    served = client.image(job.id)

    out = tmp_path / "direct.exr"
    subprocess.run(
        [str(render_binary), "cornell", "--width", "24", "--height", "16", "--spp", "2", "--bounces", "3",
         "--seed", "5", "--method", "afra", "--out", str(out)],
        check=True, capture_output=True, timeout=120,
    )  # fmt: skip
    direct = dacrt.read_exr(out)
    assert set(served.channels) == set(direct.channels)
    for name in direct.channels:
        np.testing.assert_array_equal(served.channels[name], direct.channels[name], err_msg=name)
    assert served.pixel_checksum() == direct.pixel_checksum()
    for key in ("dacrt/method", "dacrt/spp", "dacrt/bounces", "dacrt/seed", "dacrt/sceneHash"):
        assert served.attributes[key] == direct.attributes[key], key
