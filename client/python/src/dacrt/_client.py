"""Client and AsyncClient: the service's HTTP API on httpx, with retries, timeouts and typed answers."""

from __future__ import annotations

import asyncio
import os
import time
from collections.abc import AsyncIterator, Iterator, Mapping
from pathlib import Path
from typing import Any, Literal, NoReturn, TypeVar

import httpx
from httpx_sse import ServerSentEvent, aconnect_sse, connect_sse
from pydantic import BaseModel

from . import _errors as errors
from ._images import Image, read_exr
from ._retry import RetryPolicy, retry_delay, should_retry_status
from ._uploads import build_upload
from .models import (
    FinishedFrame,
    Job,
    JobState,
    ListJobsResponse,
    ListMethodsResponse,
    ListScenesResponse,
    Method,
    RenderJob,
    Scene,
    StatsReport,
)

__all__ = ["DEFAULT_SERVER", "AsyncClient", "Client"]

DEFAULT_SERVER = "http://127.0.0.1:8080"
DEFAULT_TIMEOUT = 30.0
#: A watch waits this long for an event: the server sends a keep-alive comment every 15 s.
WATCH_READ_TIMEOUT = 60.0
#: How long watch() keeps reconnecting after the stream dropped before it gives up (APIConnectionError).
WATCH_RECONNECT_FOR = 120.0

M = TypeVar("M", bound=BaseModel)
JobLike = RenderJob | Mapping[str, Any]
#: The files of one frame of a frame job (``GET /v1/jobs/{id}/frames/{n}/<file>``).
FrameFile = Literal["image.exr", "preview.png", "stats.json"]


def _user_agent() -> str:
    from . import __version__

    return f"dacrt-python/{__version__}"


def _job_body(job: JobLike) -> dict[str, Any]:
    if isinstance(job, RenderJob):
        return job.to_json_dict()
    return RenderJob.model_validate(dict(job)).to_json_dict()


def _jobs_params(
    state: JobState | str | None, name: str | None, labels: Mapping[str, str] | None, page_size: int | None
) -> list[tuple[str, str]]:
    params: list[tuple[str, str]] = []
    if state is not None:
        params.append(("state", (state if isinstance(state, JobState) else JobState.parse(state)).value))
    if name is not None:
        params.append(("name", name))
    for key, value in (labels or {}).items():
        params.append(("label", f"{key}={value}"))
    if page_size is not None:
        params.append(("pageSize", str(page_size)))
    return params


def _preview_params(view: str | None, exposure: float | None, layer: str | None = None) -> dict[str, str]:
    params: dict[str, str] = {}
    if view is not None:
        params["view"] = view
    if exposure is not None:
        params["exposure"] = repr(float(exposure))
    if layer is not None:
        params["layer"] = layer
    return params


def _check_job_id(job_id: str) -> str:
    if not job_id or "/" in job_id:
        raise ValueError(f"not a job id: {job_id!r}")
    return job_id


def _frame_path(job_id: str, frame: int, file: FrameFile) -> str:
    if frame < 0:
        raise ValueError(f"not a frame number: {frame}")
    return f"/v1/jobs/{_check_job_id(job_id)}/frames/{int(frame)}/{file}"


def _end_of_wait(job: Job, raise_on_failure: bool) -> Job:
    if raise_on_failure and job.state is JobState.FAILED:
        raise errors.JobFailedError(job)
    if raise_on_failure and job.state is JobState.CANCELLED:
        raise errors.JobCancelledError(job)
    return job


def _progress_bar(job_id: str, enabled: bool) -> Any:
    from tqdm import tqdm

    # disable=None: no bar when stderr is not a terminal (a CI log), as tqdm has it.
    return tqdm(
        total=1.0,
        desc=f"job {job_id[:8]}",
        unit="",
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {elapsed}<{remaining}{postfix}",
        disable=None if enabled else True,
        leave=True,
    )


def _update_bar(bar: Any, job: Job) -> None:
    progress = job.progress
    bar.n = min(1.0, max(0.0, progress.fraction))
    phase: str = progress.phase
    if phase in ("trace", "shade"):
        phase = f"{phase} bounce {progress.bounce}"
    eta = f", eta {progress.eta_seconds:.1f}s" if progress.eta_seconds is not None else ""
    bar.set_postfix_str(f"{job.state.short}: {phase}{eta}", refresh=False)
    bar.refresh()


class _WatchedStream:
    """What watch() keeps between reconnections of one job's event stream, for Client and AsyncClient alike:
    the last event id (sent as Last-Event-ID) and since when the stream has been down."""

    def __init__(self, job_id: str, base_url: str, reconnect_for: float) -> None:
        self.job_id = job_id
        self.path = f"/v1/jobs/{_check_job_id(job_id)}/events"
        self.url = base_url + self.path
        self.reconnect_for = reconnect_for
        self.last_event_id: str | None = None
        self.dropped_at: float | None = None
        self.retries = 0
        self.policy = RetryPolicy(max_retries=1_000_000, initial=0.25, maximum=4.0)

    def headers(self, base: dict[str, str]) -> dict[str, str]:
        headers = {**base, "Accept": "text/event-stream"}
        if self.last_event_id:
            headers["Last-Event-ID"] = self.last_event_id
        return headers

    def refuse(self, response: httpx.Response) -> NoReturn:
        """A stream answered with an error (its body read): raised as it is, or as a drop when worth retrying."""
        failure = errors.error_from_response(response)
        if not should_retry_status(response.status_code):
            raise failure
        raise httpx.RemoteProtocolError(str(failure))

    def job_of(self, event: ServerSentEvent) -> Job | None:
        """The Job an event carries (None for other events); a job event means the stream is up."""
        job = Client._event_job(event)
        if job is not None:
            self.last_event_id = event.id or self.last_event_id
            self.dropped_at, self.retries = None, 0
        return job

    def delay_after_drop(self, reason: Exception) -> float:
        """Seconds to wait before reconnecting; APIConnectionError once the stream has been down too long."""
        now = time.monotonic()
        self.dropped_at = self.dropped_at or now
        if now - self.dropped_at > self.reconnect_for:
            raise errors.APIConnectionError(
                f"lost the event stream of job {self.job_id} for {self.reconnect_for:.0f} s: {reason}",
                url=self.url,
            ) from reason
        delay = retry_delay(self.policy, self.retries, None) or self.policy.maximum
        self.retries += 1
        return delay


class _Base:
    """What Client and AsyncClient share: configuration and how a request is described."""

    def __init__(
        self,
        base_url: str | None,
        token: str | None,
        timeout: float | httpx.Timeout | None,
        max_retries: int,
        retry_policy: RetryPolicy | None,
    ) -> None:
        self.base_url = (base_url or os.environ.get("DACRT_SERVER") or DEFAULT_SERVER).rstrip("/")
        self._token = token if token is not None else os.environ.get("DACRT_TOKEN") or None
        self.timeout = timeout if isinstance(timeout, httpx.Timeout) else httpx.Timeout(timeout)
        self.retry_policy = retry_policy or RetryPolicy(max_retries=max_retries)

    def __repr__(self) -> str:  # never the token
        token = ", token=***" if self._token else ""
        return f"{type(self).__name__}({self.base_url!r}{token})"

    def _headers(self) -> dict[str, str]:
        headers = {"User-Agent": _user_agent(), "Accept": "application/json"}
        if self._token:
            headers["Authorization"] = f"Bearer {self._token}"
        return headers

    def _watch_timeout(self) -> httpx.Timeout:
        return httpx.Timeout(self.timeout.connect, read=max(self.timeout.read or 0, WATCH_READ_TIMEOUT))

    @staticmethod
    def _may_retry_transport(method: str, idempotent: bool | None) -> bool:
        # A dropped connection may have let a POST through: retry it only when it is idempotent.
        return idempotent if idempotent is not None else method in ("GET", "HEAD", "DELETE", "PUT")

    @staticmethod
    def _transport_error(error: httpx.TransportError, url: str) -> errors.APIConnectionError:
        if isinstance(error, httpx.TimeoutException):
            return errors.APITimeoutError(f"timed out: {url} ({type(error).__name__})", url=url)
        return errors.APIConnectionError(f"cannot reach {url}: {error}", url=url)


class Client(_Base):
    """A synchronous client of dacrt-server's HTTP API.

    ``Client()`` talks to ``$DACRT_SERVER`` (else http://127.0.0.1:8080) with the token ``$DACRT_TOKEN`` when
    none is given. Every call has a timeout (``timeout`` seconds, default 30); 429 and 503 answers (and 408,
    502, 504, and dropped connections for calls that are safe to repeat) are retried ``max_retries`` times,
    waiting what ``Retry-After`` says or backing off exponentially. Refusals raise an
    :class:`~dacrt.APIStatusError` subclass carrying the server's code, message and field.
    """

    def __init__(
        self,
        base_url: str | None = None,
        *,
        token: str | None = None,
        timeout: float | httpx.Timeout | None = DEFAULT_TIMEOUT,
        max_retries: int = 3,
        retry_policy: RetryPolicy | None = None,
        transport: httpx.BaseTransport | None = None,
    ) -> None:
        super().__init__(base_url, token, timeout, max_retries, retry_policy)
        self._http = httpx.Client(base_url=self.base_url, timeout=self.timeout, transport=transport)
        self._sleep = time.sleep

    def close(self) -> None:
        self._http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- transport -------------------------------------------------------------------------------------------

    def _request(
        self,
        method: str,
        path: str,
        *,
        idempotent: bool | None = None,
        headers: Mapping[str, str] | None = None,
        **kwargs: Any,
    ) -> httpx.Response:
        retries = 0
        all_headers = {**self._headers(), **(headers or {})}
        while True:
            try:
                response = self._http.request(method, path, headers=all_headers, **kwargs)
            except httpx.TransportError as error:
                delay = retry_delay(self.retry_policy, retries, None)
                if delay is None or not self._may_retry_transport(method, idempotent):
                    raise self._transport_error(error, self.base_url + path) from error
            else:
                if response.is_success:
                    return response
                failure = errors.error_from_response(response)
                delay = retry_delay(self.retry_policy, retries, failure.retry_after)
                if delay is None or not should_retry_status(response.status_code):
                    raise failure
            retries += 1
            self._sleep(delay)

    def _get_model(self, path: str, model: type[M], **kwargs: Any) -> M:
        return model.model_validate_json(self._request("GET", path, **kwargs).content)

    # -- scenes ----------------------------------------------------------------------------------------------

    def upload_scene(self, path: str | Path, *, name: str | None = None) -> Scene:
        """Uploads a .glb (as the body), a .gltf (multipart, with every buffer and image it names from next to
        it, under their relative paths) or an archive of a model folder; answers the stored Scene (the same
        content uploaded again answers the scene already stored)."""
        upload = build_upload(path, name)
        response = self._request(
            "POST",
            "/v1/scenes",
            idempotent=True,  # content-addressed
            params=upload.params,
            headers=upload.headers,
            content=upload.content,
            files=upload.files or None,
        )
        return Scene.model_validate_json(response.content)

    def scenes(self) -> list[Scene]:
        return self._get_model("/v1/scenes", ListScenesResponse).scenes

    def scene(self, scene_id: str) -> Scene:
        return self._get_model(f"/v1/scenes/{scene_id}", Scene)

    def delete_scene(self, scene_id: str) -> None:
        self._request("DELETE", f"/v1/scenes/{scene_id}")

    # -- jobs ------------------------------------------------------------------------------------------------

    def submit(self, job: JobLike, *, idempotency_key: str | None = None) -> Job:
        """Queues a RenderJob (a model or a dict of its fields, snake_case or camelCase). With an
        ``idempotency_key`` the same key returns the same job, so the call is retried on a dropped
        connection too."""
        headers = {"Idempotency-Key": idempotency_key} if idempotency_key else {}
        response = self._request(
            "POST", "/v1/jobs", json=_job_body(job), headers=headers, idempotent=idempotency_key is not None
        )
        return Job.model_validate_json(response.content)

    def job(self, job_id: str) -> Job:
        return self._get_model(f"/v1/jobs/{_check_job_id(job_id)}", Job)

    def iter_jobs(
        self,
        state: JobState | str | None = None,
        *,
        name: str | None = None,
        labels: Mapping[str, str] | None = None,
        page_size: int | None = None,
    ) -> Iterator[Job]:
        """Every job matching the filters, newest first, fetching page after page."""
        params = _jobs_params(state, name, labels, page_size)
        token = ""
        while True:
            page_params = [*params, ("pageToken", token)] if token else params
            page = self._get_model("/v1/jobs", ListJobsResponse, params=page_params)
            yield from page.jobs
            token = page.next_page_token
            if not token:
                return

    def jobs(
        self,
        state: JobState | str | None = None,
        limit: int | None = None,
        *,
        name: str | None = None,
        labels: Mapping[str, str] | None = None,
    ) -> list[Job]:
        """Jobs, newest first: at most ``limit`` (None: all of them, page after page)."""
        page_size = min(limit, 1000) if limit is not None else None
        found: list[Job] = []
        if limit is not None and limit <= 0:
            return found
        for job in self.iter_jobs(state, name=name, labels=labels, page_size=page_size):
            found.append(job)
            if limit is not None and len(found) >= limit:
                break
        return found

    def cancel(self, job_id: str) -> Job:
        """Cancels a queued (answered CANCELLED) or running job (answered CANCELLING, then CANCELLED)."""
        return Job.model_validate_json(
            self._request("POST", f"/v1/jobs/{_check_job_id(job_id)}:cancel", idempotent=True).content
        )

    def requeue(self, job_id: str) -> Job:
        return Job.model_validate_json(self._request("POST", f"/v1/jobs/{_check_job_id(job_id)}:requeue").content)

    def delete_job(self, job_id: str) -> None:
        """Removes a finished job with its files. One that is not finished raises FailedPreconditionError
        (cancel it first)."""
        self._request("DELETE", f"/v1/jobs/{_check_job_id(job_id)}")

    def watch(self, job_id: str, *, reconnect_for: float = WATCH_RECONNECT_FOR) -> Iterator[Job]:
        """The job now and after every change (server-sent events), ending after a final state. When the
        stream drops while the job is not finished (a restart of the server), it reconnects with backoff
        (sending Last-Event-ID) for up to ``reconnect_for`` seconds, then raises APIConnectionError."""
        stream = _WatchedStream(job_id, self.base_url, reconnect_for)
        while True:
            try:
                with connect_sse(
                    self._http, "GET", stream.path, headers=stream.headers(self._headers()),
                    timeout=self._watch_timeout(),
                ) as source:
                    if not source.response.is_success:
                        source.response.read()
                        stream.refuse(source.response)
                    for event in source.iter_sse():
                        job = stream.job_of(event)
                        if job is None:
                            continue
                        yield job
                        if job.state.is_final:
                            return
            except httpx.TransportError as error:
                reason: Exception = error
            else:
                reason = httpx.RemoteProtocolError("the event stream ended before the job did")
            self._sleep(stream.delay_after_drop(reason))

    @staticmethod
    def _event_job(event: ServerSentEvent) -> Job | None:
        if event.event != "job" or not event.data:
            return None
        return Job.model_validate_json(event.data)

    def wait(
        self,
        job_id: str,
        *,
        progress: bool = True,
        raise_on_failure: bool = True,
        reconnect_for: float = WATCH_RECONNECT_FOR,
    ) -> Job:
        """Follows the job to its end and answers it; with ``progress`` a tqdm bar (phase, bounce, fraction,
        elapsed and remaining time) on stderr when it is a terminal. A job that failed or was cancelled
        raises JobFailedError / JobCancelledError unless ``raise_on_failure`` is False."""
        bar = _progress_bar(job_id, progress)
        last: Job | None = None
        try:
            for job in self.watch(job_id, reconnect_for=reconnect_for):
                last = job
                _update_bar(bar, job)
        finally:
            bar.close()
        assert last is not None
        return _end_of_wait(last, raise_on_failure)

    # -- outputs ---------------------------------------------------------------------------------------------

    def image_bytes(self, job_id: str) -> bytes:
        return self._request("GET", f"/v1/jobs/{_check_job_id(job_id)}/image.exr").content

    def image(self, job_id: str) -> Image:
        """The job's EXR as numpy arrays per channel (``img.channels["R"]``) with its dacrt/* attributes."""
        return read_exr(self.image_bytes(job_id))

    def save_image(self, job_id: str, path: str | Path) -> Path:
        """Writes the job's EXR to ``path`` as the server sent it (written to a temporary name, then renamed)."""
        return _write_atomically(Path(path), self.image_bytes(job_id))

    def preview(
        self, job_id: str, *, view: str | None = None, exposure: float | None = None, layer: str | None = None
    ) -> bytes:
        """The PNG preview (``view`` standard | filmic | reinhard, ``exposure`` in stops: made again; ``layer``
        albedo | normal | depth: an AOV layer of a job rendered with ``aovs=True``)."""
        params = _preview_params(view, exposure, layer)
        return self._request("GET", f"/v1/jobs/{_check_job_id(job_id)}/preview.png", params=params).content

    def statistics_json(self, job_id: str) -> bytes:
        return self._request("GET", f"/v1/jobs/{_check_job_id(job_id)}/stats.json").content

    def statistics(self, job_id: str) -> StatsReport:
        """The full statistics report (stats.json, the file dacrt-render --stats writes) as a model."""
        return StatsReport.model_validate_json(self.statistics_json(job_id))

    # -- a frame job's frames ----------------------------------------------------------------------------------

    def frames(self, job_id: str) -> list[FinishedFrame]:
        """A frame job's finished frames (in frame order): their files can be downloaded in any state, also
        while the job runs and after it was cancelled."""
        return self.job(job_id).finished_frames

    def frame_bytes(self, job_id: str, frame: int, file: FrameFile = "image.exr") -> bytes:
        """One file of a finished frame, as the server wrote it; a frame the job lacks or has not finished raises
        NotFoundError."""
        return self._request("GET", _frame_path(job_id, frame, file)).content

    def frame_image(self, job_id: str, frame: int) -> Image:
        """A frame's EXR as numpy arrays, with dacrt/frame, dacrt/animationTime and dacrt/animation."""
        return read_exr(self.frame_bytes(job_id, frame))

    def save_frame(self, job_id: str, frame: int, path: str | Path, file: FrameFile = "image.exr") -> Path:
        """Writes one file of a finished frame to ``path`` (a temporary name, then renamed)."""
        return _write_atomically(Path(path), self.frame_bytes(job_id, frame, file))

    # -- discovery -------------------------------------------------------------------------------------------

    def methods(self) -> list[Method]:
        return self._get_model("/v1/methods", ListMethodsResponse).methods

    def health(self) -> bool:
        try:
            return self._request("GET", "/healthz").is_success
        except errors.DacrtError:
            return False


def _write_atomically(path: Path, data: bytes) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.part")
    temporary.write_bytes(data)
    temporary.replace(path)
    return path


class AsyncClient(_Base):
    """The asyncio twin of :class:`Client`: the same calls, each a coroutine (``watch`` an async iterator)."""

    def __init__(
        self,
        base_url: str | None = None,
        *,
        token: str | None = None,
        timeout: float | httpx.Timeout | None = DEFAULT_TIMEOUT,
        max_retries: int = 3,
        retry_policy: RetryPolicy | None = None,
        transport: httpx.AsyncBaseTransport | None = None,
    ) -> None:
        super().__init__(base_url, token, timeout, max_retries, retry_policy)
        self._http = httpx.AsyncClient(base_url=self.base_url, timeout=self.timeout, transport=transport)
        self._sleep = asyncio.sleep

    async def aclose(self) -> None:
        await self._http.aclose()

    async def __aenter__(self) -> AsyncClient:
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def _request(
        self,
        method: str,
        path: str,
        *,
        idempotent: bool | None = None,
        headers: Mapping[str, str] | None = None,
        **kwargs: Any,
    ) -> httpx.Response:
        retries = 0
        all_headers = {**self._headers(), **(headers or {})}
        while True:
            try:
                response = await self._http.request(method, path, headers=all_headers, **kwargs)
            except httpx.TransportError as error:
                delay = retry_delay(self.retry_policy, retries, None)
                if delay is None or not self._may_retry_transport(method, idempotent):
                    raise self._transport_error(error, self.base_url + path) from error
            else:
                if response.is_success:
                    return response
                failure = errors.error_from_response(response)
                delay = retry_delay(self.retry_policy, retries, failure.retry_after)
                if delay is None or not should_retry_status(response.status_code):
                    raise failure
            retries += 1
            await self._sleep(delay)

    async def _get_model(self, path: str, model: type[M], **kwargs: Any) -> M:
        return model.model_validate_json((await self._request("GET", path, **kwargs)).content)

    async def upload_scene(self, path: str | Path, *, name: str | None = None) -> Scene:
        upload = build_upload(path, name)
        response = await self._request(
            "POST",
            "/v1/scenes",
            idempotent=True,
            params=upload.params,
            headers=upload.headers,
            content=upload.content,
            files=upload.files or None,
        )
        return Scene.model_validate_json(response.content)

    async def scenes(self) -> list[Scene]:
        return (await self._get_model("/v1/scenes", ListScenesResponse)).scenes

    async def scene(self, scene_id: str) -> Scene:
        return await self._get_model(f"/v1/scenes/{scene_id}", Scene)

    async def delete_scene(self, scene_id: str) -> None:
        await self._request("DELETE", f"/v1/scenes/{scene_id}")

    async def submit(self, job: JobLike, *, idempotency_key: str | None = None) -> Job:
        headers = {"Idempotency-Key": idempotency_key} if idempotency_key else {}
        response = await self._request(
            "POST", "/v1/jobs", json=_job_body(job), headers=headers, idempotent=idempotency_key is not None
        )
        return Job.model_validate_json(response.content)

    async def job(self, job_id: str) -> Job:
        return await self._get_model(f"/v1/jobs/{_check_job_id(job_id)}", Job)

    async def iter_jobs(
        self,
        state: JobState | str | None = None,
        *,
        name: str | None = None,
        labels: Mapping[str, str] | None = None,
        page_size: int | None = None,
    ) -> AsyncIterator[Job]:
        params = _jobs_params(state, name, labels, page_size)
        token = ""
        while True:
            page_params = [*params, ("pageToken", token)] if token else params
            page = await self._get_model("/v1/jobs", ListJobsResponse, params=page_params)
            for job in page.jobs:
                yield job
            token = page.next_page_token
            if not token:
                return

    async def jobs(
        self,
        state: JobState | str | None = None,
        limit: int | None = None,
        *,
        name: str | None = None,
        labels: Mapping[str, str] | None = None,
    ) -> list[Job]:
        page_size = min(limit, 1000) if limit is not None else None
        found: list[Job] = []
        if limit is not None and limit <= 0:
            return found
        async for job in self.iter_jobs(state, name=name, labels=labels, page_size=page_size):
            found.append(job)
            if limit is not None and len(found) >= limit:
                break
        return found

    async def cancel(self, job_id: str) -> Job:
        response = await self._request("POST", f"/v1/jobs/{_check_job_id(job_id)}:cancel", idempotent=True)
        return Job.model_validate_json(response.content)

    async def requeue(self, job_id: str) -> Job:
        response = await self._request("POST", f"/v1/jobs/{_check_job_id(job_id)}:requeue")
        return Job.model_validate_json(response.content)

    async def delete_job(self, job_id: str) -> None:
        await self._request("DELETE", f"/v1/jobs/{_check_job_id(job_id)}")

    async def watch(self, job_id: str, *, reconnect_for: float = WATCH_RECONNECT_FOR) -> AsyncIterator[Job]:
        stream = _WatchedStream(job_id, self.base_url, reconnect_for)
        while True:
            try:
                async with aconnect_sse(
                    self._http, "GET", stream.path, headers=stream.headers(self._headers()),
                    timeout=self._watch_timeout(),
                ) as source:
                    if not source.response.is_success:
                        await source.response.aread()
                        stream.refuse(source.response)
                    async for event in source.aiter_sse():
                        job = stream.job_of(event)
                        if job is None:
                            continue
                        yield job
                        if job.state.is_final:
                            return
            except httpx.TransportError as error:
                reason: Exception = error
            else:
                reason = httpx.RemoteProtocolError("the event stream ended before the job did")
            await self._sleep(stream.delay_after_drop(reason))

    async def wait(
        self,
        job_id: str,
        *,
        progress: bool = True,
        raise_on_failure: bool = True,
        reconnect_for: float = WATCH_RECONNECT_FOR,
    ) -> Job:
        bar = _progress_bar(job_id, progress)
        last: Job | None = None
        try:
            async for job in self.watch(job_id, reconnect_for=reconnect_for):
                last = job
                _update_bar(bar, job)
        finally:
            bar.close()
        assert last is not None
        return _end_of_wait(last, raise_on_failure)

    async def image_bytes(self, job_id: str) -> bytes:
        return (await self._request("GET", f"/v1/jobs/{_check_job_id(job_id)}/image.exr")).content

    async def image(self, job_id: str) -> Image:
        return read_exr(await self.image_bytes(job_id))

    async def save_image(self, job_id: str, path: str | Path) -> Path:
        return _write_atomically(Path(path), await self.image_bytes(job_id))

    async def preview(
        self, job_id: str, *, view: str | None = None, exposure: float | None = None, layer: str | None = None
    ) -> bytes:
        params = _preview_params(view, exposure, layer)
        response = await self._request("GET", f"/v1/jobs/{_check_job_id(job_id)}/preview.png", params=params)
        return response.content

    async def statistics_json(self, job_id: str) -> bytes:
        return (await self._request("GET", f"/v1/jobs/{_check_job_id(job_id)}/stats.json")).content

    async def statistics(self, job_id: str) -> StatsReport:
        return StatsReport.model_validate_json(await self.statistics_json(job_id))

    async def frames(self, job_id: str) -> list[FinishedFrame]:
        return (await self.job(job_id)).finished_frames

    async def frame_bytes(self, job_id: str, frame: int, file: FrameFile = "image.exr") -> bytes:
        return (await self._request("GET", _frame_path(job_id, frame, file))).content

    async def frame_image(self, job_id: str, frame: int) -> Image:
        return read_exr(await self.frame_bytes(job_id, frame))

    async def save_frame(self, job_id: str, frame: int, path: str | Path, file: FrameFile = "image.exr") -> Path:
        return _write_atomically(Path(path), await self.frame_bytes(job_id, frame, file))

    async def methods(self) -> list[Method]:
        return (await self._get_model("/v1/methods", ListMethodsResponse)).methods

    async def health(self) -> bool:
        try:
            return (await self._request("GET", "/healthz")).is_success
        except errors.DacrtError:
            return False
