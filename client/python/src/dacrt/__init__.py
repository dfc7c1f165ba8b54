"""dacrt: a Python client for the dacrt render service (dacrt-server).

    import dacrt
    with dacrt.Client("http://127.0.0.1:8080") as client:
        scene = client.upload_scene("bunny.glb")
        job = client.submit(dacrt.RenderJob(scene_id=scene.id, width=256, height=256, spp=8, method="ours"))
        job = client.wait(job.id)                 # a progress bar; raises JobFailedError if it failed
        image = client.image(job.id)              # image.channels["R"], image.attributes["dacrt/method"]
"""

from ._client import DEFAULT_SERVER, AsyncClient, Client
from ._errors import (
    APIConnectionError,
    APIStatusError,
    APITimeoutError,
    AuthenticationError,
    BadRequestError,
    ClientError,
    ConflictError,
    DacrtError,
    FailedPreconditionError,
    JobCancelledError,
    JobError,
    JobFailedError,
    MethodNotAllowedError,
    NotFoundError,
    NotReadyError,
    PayloadTooLargeError,
    RateLimitError,
    ServerError,
    UnavailableError,
    UnsupportedMediaTypeError,
)
from ._images import Image, read_exr
from ._retry import RetryPolicy, retry_delay
from ._server import LocalServer, find_server_binary
from .models import (
    Bounds,
    Camera,
    CameraPose,
    Effect,
    Environment,
    FinishedFrame,
    FrameRange,
    ImageDifference,
    Job,
    JobProgress,
    JobState,
    Method,
    MethodParameter,
    Radiance,
    RenderJob,
    Scene,
    StateChange,
    Statistics,
    StatsReport,
    Timings,
    Vec3,
)

__version__ = "0.1.0"

__all__ = [
    "DEFAULT_SERVER",
    "APIConnectionError",
    "APIStatusError",
    "APITimeoutError",
    "AsyncClient",
    "AuthenticationError",
    "BadRequestError",
    "Bounds",
    "Camera",
    "CameraPose",
    "Client",
    "ClientError",
    "ConflictError",
    "DacrtError",
    "Effect",
    "Environment",
    "FailedPreconditionError",
    "FinishedFrame",
    "FrameRange",
    "Image",
    "ImageDifference",
    "Job",
    "JobCancelledError",
    "JobError",
    "JobFailedError",
    "JobProgress",
    "JobState",
    "LocalServer",
    "Method",
    "MethodNotAllowedError",
    "MethodParameter",
    "NotFoundError",
    "NotReadyError",
    "PayloadTooLargeError",
    "Radiance",
    "RateLimitError",
    "RenderJob",
    "RetryPolicy",
    "Scene",
    "ServerError",
    "StateChange",
    "Statistics",
    "StatsReport",
    "Timings",
    "UnavailableError",
    "UnsupportedMediaTypeError",
    "Vec3",
    "find_server_binary",
    "read_exr",
    "retry_delay",
]
