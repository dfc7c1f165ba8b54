"""A scene as bytes that travel through Ray's object store: a .glb, a .gltf with the files it names, or the name
of a built-in scene (no bytes at all)."""

from __future__ import annotations

import json
import os
import urllib.parse
from dataclasses import dataclass, field
from pathlib import Path

#: The scenes compiled into dacrt-render (`dacrt-render --help`); anything else that is not a file is refused.
BUILTIN_SCENES = ("cornell", "hall", "atrium", "terrain")


class SceneError(ValueError):
    """A scene that cannot be sent to the cluster; the message names the file."""


@dataclass(frozen=True)
class ScenePackage:
    """``main`` is the file dacrt-render opens (relative to the folder the task writes ``files`` into), or a
    built-in scene's name when ``files`` is empty."""

    name: str
    main: str
    files: dict[str, bytes] = field(default_factory=dict)

    @property
    def builtin(self) -> bool:
        return not self.files

    @property
    def size_bytes(self) -> int:
        return sum(len(data) for data in self.files.values())

    def write(self, folder: Path) -> str:
        """Writes the files under ``folder``; answers what to pass to dacrt-render as SCENE."""
        if self.builtin:
            return self.main
        for relative, data in self.files.items():
            target = folder / relative
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
        return str(folder / self.main)


def _gltf_references(path: Path) -> list[Path]:
    """The external files a .gltf names (buffers and images; data: URIs are inside the file)."""
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as error:
        raise SceneError(f"{path}: not a glTF JSON file ({error})") from None
    references: list[Path] = []
    for kind in ("buffers", "images"):
        for item in document.get(kind, []) if isinstance(document, dict) else []:
            uri = item.get("uri") if isinstance(item, dict) else None
            if isinstance(uri, str) and uri and not uri.startswith("data:"):
                references.append((path.parent / urllib.parse.unquote(uri)).resolve())
    return references


def package_scene(scene: str | os.PathLike[str]) -> ScenePackage:
    """A scene file (.glb, or .gltf with the buffers and images it names, folders kept), or a built-in scene's
    name. A file the .gltf names that is absent is left out, so that the task fails or warns as dacrt-render
    does on one machine."""
    path = Path(scene)
    if not path.is_file():
        text = str(scene)
        if text in BUILTIN_SCENES:
            return ScenePackage(name=text, main=text)
        raise SceneError(f"{text}: no such file (and not a built-in scene: {', '.join(BUILTIN_SCENES)})")
    path = path.resolve()
    if path.suffix.lower() != ".gltf":
        return ScenePackage(name=path.name, main=path.name, files={path.name: path.read_bytes()})
    present = [p for p in _gltf_references(path) if p.is_file()]
    root = Path(os.path.commonpath([path.parent, *present]))
    files = {path.relative_to(root).as_posix(): path.read_bytes()}
    for reference in present:
        files.setdefault(reference.relative_to(root).as_posix(), reference.read_bytes())
    return ScenePackage(name=path.name, main=path.relative_to(root).as_posix(), files=files)
