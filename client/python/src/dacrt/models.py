"""The service's messages as pydantic v2 models, following the proto3 JSON mapping of proto/dacrt/v1/render.proto.

Field names are snake_case in Python and lowerCamelCase on the wire (``model.model_dump(by_alias=True)``); 64-bit
integers are Python ints, read from the strings the server sends and written back as strings; enums are their
names. Unknown fields are kept (``extra="allow"``) so that a newer server does not break an older client.
tests/test_models_openapi.py fails when these models and proto/openapi.yaml drift apart.
"""

from __future__ import annotations

import enum
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, PlainSerializer
from pydantic.alias_generators import to_camel

__all__ = [
    "Bounds",
    "Camera",
    "CameraPose",
    "Effect",
    "Environment",
    "ErrorBody",
    "ErrorDetail",
    "FinishedFrame",
    "FrameRange",
    "Job",
    "JobProgress",
    "JobState",
    "ListJobsResponse",
    "ListMethodsResponse",
    "ListScenesResponse",
    "Method",
    "MethodName",
    "MethodParameter",
    "Radiance",
    "RenderJob",
    "Scene",
    "StateChange",
    "Statistics",
    "StatsReport",
    "Timings",
    "Vec3",
]

#: A 64-bit unsigned integer: a string on the wire (proto3 JSON), an int in Python.
UInt64 = Annotated[int, Field(ge=0, le=2**64 - 1), PlainSerializer(lambda v: str(v), return_type=str, when_used="json")]

MethodName = Literal["afra", "ours", "embree"]
Phase = Literal["queued", "load", "build", "trace", "shade", "write", "done"]
ErrorCode = Literal[
    "invalid_argument",
    "unauthenticated",
    "not_found",
    "method_not_allowed",
    "conflict",
    "not_ready",
    "failed_precondition",
    "payload_too_large",
    "unsupported_media_type",
    "resource_exhausted",
    "unavailable",
    "internal",
]


class _Model(BaseModel):
    model_config = ConfigDict(alias_generator=to_camel, populate_by_name=True, extra="allow")

    def to_json_dict(self) -> dict[str, Any]:
        """The proto3 JSON form: camelCase names, unset optional fields left out."""
        return self.model_dump(mode="json", by_alias=True, exclude_none=True)


class JobState(enum.StrEnum):
    UNSPECIFIED = "JOB_STATE_UNSPECIFIED"
    QUEUED = "JOB_STATE_QUEUED"
    RUNNING = "JOB_STATE_RUNNING"
    SUCCEEDED = "JOB_STATE_SUCCEEDED"
    FAILED = "JOB_STATE_FAILED"
    CANCELLED = "JOB_STATE_CANCELLED"
    CANCELLING = "JOB_STATE_CANCELLING"

    @property
    def is_final(self) -> bool:
        """SUCCEEDED, FAILED and CANCELLED are final; CANCELLING is not (it becomes CANCELLED)."""
        return self in (JobState.SUCCEEDED, JobState.FAILED, JobState.CANCELLED)

    @property
    def short(self) -> str:
        """``running`` for JOB_STATE_RUNNING (the form ``GET /v1/jobs?state=`` also takes)."""
        return self.value.removeprefix("JOB_STATE_").lower()

    @classmethod
    def parse(cls, text: str) -> JobState:
        """``running``, ``RUNNING`` or ``JOB_STATE_RUNNING``."""
        name = text.strip().upper().removeprefix("JOB_STATE_")
        try:
            return cls(f"JOB_STATE_{name}")
        except ValueError:
            choices = ", ".join(s.short for s in cls if s is not cls.UNSPECIFIED)
            raise ValueError(f"unknown job state {text!r} (one of {choices})") from None


# --- scenes ---------------------------------------------------------------------------------------------------


class Vec3(_Model):
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0


class Radiance(Vec3):
    """Linear RGB radiance (x, y, z are red, green, blue), each in [0, 1e6]."""


class Bounds(_Model):
    min: Vec3 = Field(default_factory=Vec3)
    max: Vec3 = Field(default_factory=Vec3)


class Effect(_Model):
    name: str = ""
    enabled: bool = False
    reason: str = ""


class Scene(_Model):
    id: str = ""
    name: str = ""
    file: str = ""
    builtin: bool = False
    triangles: UInt64 = 0
    bounds: Bounds = Field(default_factory=Bounds)
    effects: list[Effect] = Field(default_factory=list)
    materials: int = 0
    lights: int = 0
    cameras: int = 0
    textures: int = 0
    size_bytes: UInt64 = 0
    warnings: list[str] = Field(default_factory=list)
    created_at: str = ""


class ListScenesResponse(_Model):
    scenes: list[Scene] = Field(default_factory=list)


# --- jobs -----------------------------------------------------------------------------------------------------


class CameraPose(_Model):
    eye: Vec3
    target: Vec3
    up: Vec3 | None = None
    fov_y_degrees: float | None = None


class Camera(_Model):
    """One of ``index`` (a camera of the scene) or ``pose``; neither: the scene's first camera or a framing."""

    index: int | None = None
    pose: CameraPose | None = None


class Environment(_Model):
    radiance: Radiance | None = None
    auto: bool | None = None


class FrameRange(_Model):
    """A sequence of the scene's animation: frames ``start``, ``start + step``, ... ``end`` (inclusive), frame n at
    n / fps seconds, as ``dacrt-render --frames A-B:STEP --fps F --animation X``. Unset fields take the server's
    defaults (step 1, fps 24, the scene's first animation)."""

    start: int = 0
    end: int = 0
    step: int | None = None
    fps: float | None = None
    animation: str | None = None  # a name or an index

    @property
    def frames(self) -> list[int]:
        """The frame numbers of the range."""
        return list(range(self.start, self.end + 1, self.step or 1))

    @classmethod
    def parse(cls, text: str, fps: float | None = None, animation: str | None = None) -> FrameRange:
        """``A-B`` or ``A-B:STEP`` (dacrt-render's --frames); the checks are the server's."""
        head, _, step = text.strip().partition(":")
        first, sep, last = head.partition("-")
        try:
            return cls(start=int(first), end=int(last if sep else first), step=int(step) if step else None,
                       fps=fps, animation=animation)
        except ValueError:
            raise ValueError(f"expected A-B or A-B:STEP (frame numbers from 0), got {text!r}") from None


class RenderJob(_Model):
    """What to render. Fields left as None take the server's defaults (``GET /v1/methods``)."""

    scene_id: str
    width: int | None = None
    height: int | None = None
    spp: int | None = None
    bounces: int | None = None
    method: MethodName | None = None
    seed: UInt64 | None = None
    threads: int | None = None
    camera: Camera | None = None
    environment: Environment | None = None
    aovs: bool | None = None
    client_token: str | None = None
    name: str | None = None
    labels: dict[str, str] | None = None
    priority: int | None = None
    # A succeeded job of the same size: the error against its image goes into statistics.vs_reference.
    reference_job_id: str | None = None
    # A sequence of the scene's animation instead of one image; per-frame outputs at /v1/jobs/{id}/frames/{n}/.
    frames: FrameRange | None = None


class StateChange(_Model):
    state: JobState = JobState.UNSPECIFIED
    reason: str = ""
    at: str = ""


class JobProgress(_Model):
    fraction: float = 0.0
    phase: Phase = "queued"
    bounce: int = 0
    eta_seconds: float | None = None
    # A frame job: frames finished (this and earlier runs) of all, and the frame rendering now.
    frames_done: int = 0
    frames_total: int = 0
    frame: int | None = None


class FinishedFrame(_Model):
    """A frame of a frame job whose files are on disk; a resumed job never renders it again."""

    frame: int = 0
    attempt: int = 0
    finished_at: str = ""
    render_ms: float = 0.0
    animation_time: float = 0.0


class Timings(_Model):
    queued_ms: float = 0.0
    load_ms: float = 0.0
    render_ms: float = 0.0
    build_ms: float = 0.0
    trace_ms: float = 0.0
    shade_ms: float = 0.0
    write_ms: float = 0.0


class ImageDifference(_Model):
    """The error of a job's image against its reference job's over RGB (psnr_db is inf for identical images)."""

    job_id: str = ""
    rmse: float = 0.0
    relative_mse: float = 0.0
    psnr_db: float = 0.0


class Statistics(_Model):
    rays: UInt64 = 0
    rays_per_second: float = 0.0
    peak_rss_bytes: UInt64 = 0
    nonfinite_pixels: UInt64 = 0
    max_depth: int = 0
    waves: UInt64 = 0
    effects: list[Effect] = Field(default_factory=list)
    report_json: str | None = None  # only in gRPC GetStatistics; over HTTP stats.json is the report
    vs_reference: ImageDifference | None = None  # with RenderJob.reference_job_id



class Job(_Model):
    id: str = ""
    spec: RenderJob | None = None
    state: JobState = JobState.UNSPECIFIED
    progress: JobProgress = Field(default_factory=JobProgress)
    history: list[StateChange] = Field(default_factory=list)
    error: str = ""
    timings: Timings | None = None
    statistics: Statistics | None = None
    created_at: str = ""
    attempts: int = 0
    queued_at: str = ""
    warnings: list[str] = Field(default_factory=list)
    finished_frames: list[FinishedFrame] = Field(default_factory=list)


class ListJobsResponse(_Model):
    jobs: list[Job] = Field(default_factory=list)
    next_page_token: str = ""


# --- discovery ------------------------------------------------------------------------------------------------


class MethodParameter(_Model):
    name: str = ""
    type: str = ""
    default_value: str = ""
    minimum: str = ""
    maximum: str = ""
    description: str = ""


class Method(_Model):
    name: str = ""
    description: str = ""
    paper: str = ""
    parameters: list[MethodParameter] = Field(default_factory=list)


class ListMethodsResponse(_Model):
    methods: list[Method] = Field(default_factory=list)


# --- errors ---------------------------------------------------------------------------------------------------


class ErrorDetail(_Model):
    code: ErrorCode
    message: str = ""
    field: str = ""


class ErrorBody(_Model):
    error: ErrorDetail


# --- the statistics report (stats.json, the file dacrt-render --stats writes) --------------------------------


class _Report(BaseModel):
    """stats.json keeps dacrt-render's snake_case names; unknown keys are kept."""

    model_config = ConfigDict(extra="allow")


class TraceCounters(_Report):
    rays: int = 0
    ray_box_tests: int = 0
    ray_triangle_tests: int = 0
    nodes: int = 0
    leaves: int = 0
    trace_ms: float = 0.0


class BounceReport(_Report):
    bounce: int = 0
    rays: int = 0
    ray_box_tests: int = 0
    ray_triangle_tests: int = 0
    trace_ms: float = 0.0
    shade_ms: float = 0.0


class TotalsReport(_Report):
    primary_rays: int = 0
    secondary_rays: int = 0
    shadow_rays: int = 0
    rays: int = 0
    ray_box_tests: int = 0
    ray_triangle_tests: int = 0
    nodes: int = 0
    closest: TraceCounters | None = None
    shadow: TraceCounters | None = None
    total_ms: float = 0.0
    trace_ms: float = 0.0
    shade_ms: float = 0.0


class StatsReport(_Report):
    """The full statistics of a render (``GET /v1/jobs/{id}/stats.json``), schema ``dacrt-render-statistics``."""

    format: str = ""
    schema_version: int = 0
    dacrt_version: str = ""
    job: dict[str, Any] = Field(default_factory=dict)
    dacrt: dict[str, Any] | None = None  # the DACRT settings; null for embree
    scene: dict[str, Any] = Field(default_factory=dict)
    bounces: list[BounceReport] = Field(default_factory=list)
    totals: TotalsReport = Field(default_factory=TotalsReport)
    lit_by_auto_environment: bool = False
    warnings: list[str] = Field(default_factory=list)
