"""Rendering on a Ray cluster: one render cut into sample ranges (one task each, merged exactly by dacrt-merge),
a frame sequence with every frame a task, or a `dacrt compare` scene set with every job a task. Needs the `ray`
extra (pip install 'dacrt[ray]') on the driver and on every node, with dacrt-render on each node and dacrt-merge
on the driver.

    from dacrt.distributed import connected, render
    with connected("auto"):                         # or a cluster's HOST:PORT / ray://HOST:10001
        done = render("bunny.glb", dacrt.RenderJob(scene_id="bunny.glb", spp=64), Path("b.exr"), tasks=8)
"""

from ._cluster import ClusterInfo, DistributedError, cluster_info, connected
from ._compare import RayRunner
from ._frames import DistributedFrames, check_range, frame_path, render_frames
from ._merge import MergeError, find_merge_program, merge_parts
from ._render import DEFAULT_SPP, DistributedRender, PartTiming, TaskOptions, render, sample_ranges
from ._scene import BUILTIN_SCENES, SceneError, ScenePackage, package_scene
from ._tasks import NodeInfo, RenderTaskError, render_arguments

__all__ = [
    "BUILTIN_SCENES",
    "DEFAULT_SPP",
    "ClusterInfo",
    "DistributedError",
    "DistributedFrames",
    "DistributedRender",
    "MergeError",
    "NodeInfo",
    "PartTiming",
    "RayRunner",
    "RenderTaskError",
    "SceneError",
    "ScenePackage",
    "TaskOptions",
    "check_range",
    "cluster_info",
    "connected",
    "find_merge_program",
    "frame_path",
    "merge_parts",
    "package_scene",
    "render",
    "render_arguments",
    "render_frames",
    "sample_ranges",
]
