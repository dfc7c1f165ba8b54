"""Tiny glTF scenes made in the tests: a quad in a .gltf with its buffer in a sub-folder, and its zip."""

from __future__ import annotations

import json
import struct
import zipfile
from pathlib import Path

#: The quad's buffer (4 positions, then 6 indices) and the accessors of both.
_QUAD_DATA = (b"".join(struct.pack("<3f", *p) for p in [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (1.0, 1.0, 0.0),
                                                        (-1.0, 1.0, 0.0)])
              + struct.pack("<6H", 0, 1, 2, 0, 2, 3))  # fmt: skip
_QUAD_ACCESSORS: list[dict[str, object]] = [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [-1.0, -1.0, 0.0], "max": [1.0, 1.0, 0.0]},
    {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
]
_QUAD_VIEWS: list[dict[str, object]] = [
    {"buffer": 0, "byteOffset": 0, "byteLength": 48},
    {"buffer": 0, "byteOffset": 48, "byteLength": 12},
]


def _quad_document(material: dict[str, object], buffer: dict[str, object]) -> dict[str, object]:
    """The quad's glTF document: one node, one mesh of `material`, the buffer `buffer` holding _QUAD_DATA first."""
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [material],
        "buffers": [buffer],
        "bufferViews": list(_QUAD_VIEWS),
        "accessors": list(_QUAD_ACCESSORS),
    }


def write_quad_gltf(folder: Path, *, with_texture: bool = False, buffer_uri: str = "data/quad.bin") -> Path:
    """folder/scene.gltf + folder/<buffer_uri>: an emissive quad facing +z; optionally a texture that is absent."""
    data = _QUAD_DATA
    (folder / buffer_uri).parent.mkdir(parents=True, exist_ok=True)
    (folder / buffer_uri).write_bytes(data)
    material: dict[str, object] = {"emissiveFactor": [1.0, 1.0, 1.0],
                                   "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0]}}
    document = _quad_document(material, {"uri": buffer_uri, "byteLength": len(data)})
    if with_texture:
        document["images"] = [{"uri": "textures/missing.png"}]
        document["textures"] = [{"source": 0}]
        material["pbrMetallicRoughness"] = {"baseColorTexture": {"index": 0}}
    path = folder / "scene.gltf"
    path.write_text(json.dumps(document))
    return path


def zip_folder(folder: Path, archive: Path) -> Path:
    with zipfile.ZipFile(archive, "w") as out:
        for file in sorted(folder.rglob("*")):
            if file.is_file():
                out.write(file, f"{folder.name}/{file.relative_to(folder).as_posix()}")
    return archive


def write_animated_gltf(folder: Path, *, seconds: float = 2.0) -> Path:
    """folder/animated.gltf (its buffer a data: URI): the emissive quad of write_quad_gltf sliding along x over
    [0, seconds] (animation 0 "slide", LINEAR), for frame jobs (frames 0 to seconds x fps)."""
    import base64

    moves = [(-0.5, 0.0, 0.0), (0.5, 0.0, 0.0)]
    data = _QUAD_DATA + struct.pack("<2f", 0.0, seconds) + b"".join(struct.pack("<3f", *m) for m in moves)
    document = _quad_document(
        {"emissiveFactor": [1.0, 1.0, 1.0]},
        {"uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode(), "byteLength": len(data)},
    )
    document["bufferViews"] = [*_QUAD_VIEWS, {"buffer": 0, "byteOffset": 60, "byteLength": 8},
                               {"buffer": 0, "byteOffset": 68, "byteLength": 24}]  # fmt: skip
    document["accessors"] = [
        *_QUAD_ACCESSORS,
        {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0.0], "max": [seconds]},
        {"bufferView": 3, "componentType": 5126, "count": 2, "type": "VEC3"},
    ]
    document["animations"] = [{
        "name": "slide",
        "samplers": [{"input": 2, "output": 3, "interpolation": "LINEAR"}],
        "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
    }]  # fmt: skip
    path = folder / "animated.gltf"
    path.write_text(json.dumps(document))
    return path
