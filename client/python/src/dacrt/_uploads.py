"""What an upload of a scene file sends: a .glb or an archive as the body, a .gltf as multipart with its files."""

from __future__ import annotations

import json
import mimetypes
import posixpath
import urllib.parse
from dataclasses import dataclass, field
from pathlib import Path

ARCHIVE_TYPES = {
    ".zip": "application/zip",
    ".tar": "application/x-tar",
    ".tar.gz": "application/gzip",
    ".tgz": "application/gzip",
}


@dataclass
class UploadRequest:
    """One POST /v1/scenes: query parameters plus either a body (content) or multipart files."""

    params: dict[str, str]
    headers: dict[str, str] = field(default_factory=dict)
    content: bytes | None = None
    files: list[tuple[str, tuple[str, bytes, str]]] = field(default_factory=list)
    #: files the .gltf names that were not found next to it (images: a warning on the Scene; buffers: a 400)
    missing: list[str] = field(default_factory=list)


def _archive_suffix(path: Path) -> str | None:
    name = path.name.lower()
    for suffix in sorted(ARCHIVE_TYPES, key=len, reverse=True):
        if name.endswith(suffix):
            return suffix
    return None


def gltf_references(document: dict[str, object]) -> list[str]:
    """The relative URIs (decoded, '/'-separated) of a glTF's buffers and images, in order, without data: URIs."""
    uris: list[str] = []
    for key in ("buffers", "images"):
        entries = document.get(key)
        if not isinstance(entries, list):
            continue
        for entry in entries:
            uri = entry.get("uri") if isinstance(entry, dict) else None
            if not isinstance(uri, str) or uri.startswith("data:"):
                continue
            decoded = urllib.parse.unquote(uri)
            if decoded not in uris:
                uris.append(decoded)
    return uris


def build_upload(path: str | Path, name: str | None = None) -> UploadRequest:
    """The request that uploads ``path``: a .glb, a .gltf (with every buffer and image it names, found next to it,
    sent under its relative path), or an archive of a model folder (.zip, .tar, .tar.gz, .tgz)."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such file")
    params: dict[str, str] = {}
    if name is not None:
        params["name"] = name
    lower = path.name.lower()
    archive = _archive_suffix(path)
    if archive is not None:
        params.setdefault("name", path.name)
        return UploadRequest(params, {"Content-Type": ARCHIVE_TYPES[archive]}, content=path.read_bytes())
    if lower.endswith(".glb"):
        params.setdefault("name", path.name)
        return UploadRequest(params, {"Content-Type": "model/gltf-binary"}, content=path.read_bytes())
    if lower.endswith(".gltf"):
        text = path.read_bytes()
        try:
            document = json.loads(text)
        except ValueError as error:
            raise ValueError(f"{path}: not a glTF JSON file ({error})") from None
        request = UploadRequest(params, files=[("scene", (path.name, text, "model/gltf+json"))])
        folder = path.parent
        for uri in gltf_references(document if isinstance(document, dict) else {}):
            # The server checks the path's form (no "..", no absolute path) and names it when it refuses it.
            relative = posixpath.normpath(uri) if not uri.startswith(("/", "..")) else uri
            local = folder / relative
            if not local.is_file():
                request.missing.append(uri)
                continue
            mime = mimetypes.guess_type(local.name)[0] or "application/octet-stream"
            request.files.append(("file", (uri, local.read_bytes(), mime)))
        return request
    raise ValueError(f"{path}: not a scene file (.glb, .gltf, .zip, .tar, .tar.gz or .tgz)")
