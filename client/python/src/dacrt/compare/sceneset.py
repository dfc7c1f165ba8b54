"""The scene-set file of `dacrt compare` (TOML): which scenes to render, at which sizes, with which settings.

    [defaults]                 # every entry's settings unless it sets its own
    width = 96
    height = 96
    spp = 4
    bounces = 3
    seed = 1

    [[scenes]]
    name = "cornell"
    scene = "cornell"          # a built-in scene id, or a scene file's path relative to this file
    reference_spp = 64         # accuracy vs time: a reference at 64 spp, then spp 1, 2, 4, ... per method
    accuracy_spp = [1, 2, 4, 8, 16]   # (default: powers of two up to reference_spp / 4)

    [[scenes]]
    name = "bunny"
    scene = "../../../../shared/scenes/bunny.glb"
    optional = true            # skipped, with a line in the report, when the file is absent
    environment = [1.0, 1.0, 1.0]     # or "auto", or one grey value
    camera = { eye = [0, 0.1, 0.4], target = [0, 0.1, 0], up = [0, 1, 0], fov = 45 }   # or an index: camera = 0
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..models import Camera, CameraPose, Environment, Radiance, RenderJob, Vec3

_SETTINGS = ("width", "height", "spp", "bounces", "seed", "environment", "camera", "threads")
_KEYS = {"name", "scene", "optional", "reference_spp", "accuracy_spp", *_SETTINGS}


class SceneSetError(ValueError):
    """A scene-set file that cannot be used; the message names the file and the entry."""


@dataclass
class SceneEntry:
    name: str
    scene: str  # a built-in id or an absolute path
    is_file: bool
    optional: bool
    settings: dict[str, Any]
    reference_spp: int | None = None
    accuracy_spp: list[int] = field(default_factory=list)

    def job(self, scene_id: str, method: str, spp: int | None = None) -> RenderJob:
        """The RenderJob of this entry for one method (and another spp for the accuracy series)."""
        s = self.settings
        return RenderJob(
            scene_id=scene_id,
            width=s.get("width"),
            height=s.get("height"),
            spp=spp if spp is not None else s.get("spp"),
            bounces=s.get("bounces"),
            seed=s.get("seed"),
            threads=s.get("threads"),
            method=method,
            environment=_environment(s.get("environment"), self.name),
            camera=_camera(s.get("camera"), self.name),
            name=f"compare:{self.name}",
            labels={"dacrt-compare": _label(self.name), "method": method},
        )

    def describe(self) -> str:
        s = self.settings
        parts = [f"{s.get('width', 512)}×{s.get('height', 512)}", f"{s.get('spp', 16)} spp",
                 f"{s.get('bounces', 4)} bounces"]  # fmt: skip
        if s.get("environment") is not None:
            parts.append(f"environment {s['environment']}")
        return ", ".join(parts)


@dataclass
class SceneSet:
    path: Path
    entries: list[SceneEntry]


def _label(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "-" for c in name)[:63]


def _vec(value: Any, where: str) -> Vec3:
    if not (isinstance(value, list) and len(value) == 3 and all(isinstance(v, (int, float)) for v in value)):
        raise SceneSetError(f"{where}: give three numbers [x, y, z]")
    return Vec3(x=float(value[0]), y=float(value[1]), z=float(value[2]))


def _environment(value: Any, name: str) -> Environment | None:
    if value is None:
        return None
    if value == "auto":
        return Environment(auto=True)
    if isinstance(value, (int, float)):
        value = [value] * 3
    v = _vec(value, f"scene {name}: environment")
    return Environment(radiance=Radiance(x=v.x, y=v.y, z=v.z))


def _camera(value: Any, name: str) -> Camera | None:
    if value is None:
        return None
    if isinstance(value, int):
        return Camera(index=value)
    if not isinstance(value, dict) or "eye" not in value or "target" not in value:
        raise SceneSetError(f"scene {name}: camera is an index or a table with eye and target (up, fov)")
    return Camera(pose=CameraPose(
        eye=_vec(value["eye"], f"scene {name}: camera.eye"),
        target=_vec(value["target"], f"scene {name}: camera.target"),
        up=_vec(value["up"], f"scene {name}: camera.up") if "up" in value else None,
        fov_y_degrees=float(value["fov"]) if "fov" in value else None,
    ))  # fmt: skip


def load_scene_set(path: str | Path) -> SceneSet:
    path = Path(path)
    try:
        document = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise SceneSetError(f"{path}: no such file") from None
    except tomllib.TOMLDecodeError as error:
        raise SceneSetError(f"{path}: {error}") from None
    defaults = document.get("defaults", {})
    unknown_defaults = set(defaults) - set(_SETTINGS)
    if unknown_defaults:
        raise SceneSetError(f"{path}: [defaults] has unknown keys {sorted(unknown_defaults)}")
    raw = document.get("scenes")
    if not isinstance(raw, list) or not raw:
        raise SceneSetError(f"{path}: no [[scenes]] entries")
    entries: list[SceneEntry] = []
    names: set[str] = set()
    for number, item in enumerate(raw, 1):
        if not isinstance(item, dict) or "scene" not in item:
            raise SceneSetError(f"{path}: scene entry {number} has no `scene`")
        unknown = set(item) - _KEYS
        if unknown:
            raise SceneSetError(f"{path}: scene entry {number} has unknown keys {sorted(unknown)}")
        scene = str(item["scene"])
        name = str(item.get("name", Path(scene).stem))
        if name in names:
            raise SceneSetError(f"{path}: two entries are named {name!r}")
        names.add(name)
        looks_like_file = "/" in scene or "." in scene
        scene_path = (path.parent / scene).resolve() if looks_like_file else None
        settings = {**defaults, **{k: item[k] for k in _SETTINGS if k in item}}
        reference = item.get("reference_spp")
        accuracy = item.get("accuracy_spp")
        if reference is not None:
            reference = int(reference)
            if accuracy is None:
                accuracy, spp = [], 1
                while spp <= max(1, reference // 4):
                    accuracy.append(spp)
                    spp *= 2
            accuracy = [int(v) for v in accuracy]
            if any(v <= 0 or v >= reference for v in accuracy):
                raise SceneSetError(f"{path}: scene {name}: accuracy_spp must be in 1..reference_spp-1")
        entries.append(SceneEntry(
            name=name,
            scene=str(scene_path) if scene_path is not None else scene,
            is_file=scene_path is not None,
            optional=bool(item.get("optional", False)),
            settings=settings,
            reference_spp=reference,
            accuracy_spp=list(accuracy or []),
        ))  # fmt: skip
    return SceneSet(path=path, entries=entries)
