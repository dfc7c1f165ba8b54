"""Retries, errors and the token, against httpx.MockTransport (no server): tables of answers -> behaviour."""

from __future__ import annotations

import json

import httpx
import pytest

import dacrt
from dacrt import RetryPolicy, retry_delay
from dacrt._errors import error_from_response, parse_retry_after

POLICY = RetryPolicy(max_retries=3, initial=0.5, maximum=8.0, max_retry_after=60.0, jitter=0.25)


@pytest.mark.parametrize(
    ("retries_done", "retry_after", "rand", "expected"),
    [
        (0, None, 0.0, 0.5),
        (1, None, 0.0, 1.0),
        (2, None, 0.0, 2.0),
        (2, None, 1.0, 1.5),  # 25 % jitter at most
        (0, 3.0, 0.5, 3.0),  # Retry-After wins over backoff
        (0, 0.0, 0.5, 0.0),
        (1, 600.0, 0.0, 60.0),  # capped
        (3, None, 0.0, None),  # no retry left
        (3, 1.0, 0.0, None),
    ],
)
def test_retry_delay_table(retries_done: int, retry_after: float | None, rand: float, expected: float | None) -> None:
    assert retry_delay(POLICY, retries_done, retry_after, rand=rand) == expected


def test_backoff_is_capped() -> None:
    policy = RetryPolicy(max_retries=20)
    assert retry_delay(policy, 10, None, rand=0.0) == policy.maximum


@pytest.mark.parametrize(("header", "seconds"), [("1", 1.0), (" 7 ", 7.0), ("x", None), (None, None), ("-1", None)])
def test_parse_retry_after(header: str | None, seconds: float | None) -> None:
    assert parse_retry_after(header) == seconds


def _error(status: int, code: str, message: str, field: str = "", headers: dict[str, str] | None = None
           ) -> httpx.Response:
    body = {"error": {"code": code, "message": message, "field": field}}
    return httpx.Response(status, json=body, headers=headers or {})


@pytest.mark.parametrize(
    ("status", "code", "cls"),
    [
        (400, "invalid_argument", dacrt.BadRequestError),
        (401, "unauthenticated", dacrt.AuthenticationError),
        (404, "not_found", dacrt.NotFoundError),
        (405, "method_not_allowed", dacrt.MethodNotAllowedError),
        (409, "conflict", dacrt.ConflictError),
        (409, "not_ready", dacrt.NotReadyError),
        (409, "failed_precondition", dacrt.FailedPreconditionError),
        (413, "payload_too_large", dacrt.PayloadTooLargeError),
        (415, "unsupported_media_type", dacrt.UnsupportedMediaTypeError),
        (429, "resource_exhausted", dacrt.RateLimitError),
        (500, "internal", dacrt.ServerError),
        (503, "unavailable", dacrt.UnavailableError),
        (418, "teapot", dacrt.ClientError),
    ],
)
def test_error_classes(status: int, code: str, cls: type[dacrt.APIStatusError]) -> None:
    error = error_from_response(_error(status, code, "width: 0 is outside 1..8192", "width"))
    assert type(error) is cls
    assert (error.status, error.code, error.field) == (status, code, "width")
    assert "width: 0 is outside 1..8192" in str(error) and "field width" in str(error)
    assert isinstance(error, dacrt.ClientError if status < 500 else dacrt.ServerError)


def test_error_without_a_json_body() -> None:
    error = error_from_response(httpx.Response(502, text="<html>bad gateway</html>"))
    assert isinstance(error, dacrt.ServerError) and error.status == 502 and error.message


class Recorder:
    """A MockTransport handler answering from a list, recording each request."""

    def __init__(self, *answers: httpx.Response | Exception) -> None:
        self.answers = list(answers)
        self.requests: list[httpx.Request] = []

    def __call__(self, request: httpx.Request) -> httpx.Response:
        self.requests.append(request)
        answer = self.answers.pop(0)
        if isinstance(answer, Exception):
            raise answer
        return answer


JOB = {"id": "0" * 32, "state": "JOB_STATE_QUEUED"}


def _client(handler: Recorder, **kwargs: object) -> tuple[dacrt.Client, list[float]]:
    client = dacrt.Client("http://dacrt.test", transport=httpx.MockTransport(handler), **kwargs)  # type: ignore[arg-type]
    slept: list[float] = []
    client._sleep = slept.append  # type: ignore[assignment]
    return client, slept


def test_429_and_503_are_retried_honouring_retry_after() -> None:
    handler = Recorder(
        _error(429, "resource_exhausted", "queue full", headers={"Retry-After": "2"}),
        _error(503, "unavailable", "shutting down", headers={"Retry-After": "1"}),
        httpx.Response(202, json=JOB),
    )
    client, slept = _client(handler)
    job = client.submit({"scene_id": "cornell"})
    assert job.state is dacrt.JobState.QUEUED
    assert slept == [2.0, 1.0]
    assert len(handler.requests) == 3
    assert all(json.loads(r.content) == {"sceneId": "cornell"} for r in handler.requests)


def test_retries_are_bounded() -> None:
    answers = [_error(429, "resource_exhausted", "queue full", headers={"Retry-After": "1"}) for _ in range(3)]
    client, slept = _client(Recorder(*answers), max_retries=2)
    with pytest.raises(dacrt.RateLimitError) as caught:
        client.submit({"scene_id": "cornell"})
    assert caught.value.retry_after == 1.0
    assert slept == [1.0, 1.0]


def test_a_refusal_is_not_retried() -> None:
    handler = Recorder(_error(400, "invalid_argument", "width: 0 is outside 1..8192", "width"))
    client, slept = _client(handler)
    with pytest.raises(dacrt.BadRequestError) as caught:
        client.submit({"scene_id": "cornell", "width": 0})
    assert caught.value.field == "width" and slept == []


def test_a_post_is_retried_after_a_dropped_connection_only_with_an_idempotency_key() -> None:
    client, slept = _client(Recorder(httpx.ConnectError("refused")))
    with pytest.raises(dacrt.APIConnectionError):
        client.submit({"scene_id": "cornell"})
    assert slept == []
    handler = Recorder(httpx.ConnectError("refused"), httpx.Response(202, json=JOB))
    client, slept = _client(handler)
    client.submit({"scene_id": "cornell"}, idempotency_key="run-42")
    assert len(slept) == 1
    assert [r.headers["Idempotency-Key"] for r in handler.requests] == ["run-42", "run-42"]


def test_a_get_is_retried_after_a_timeout_then_raises_a_timeout_error() -> None:
    handler = Recorder(*[httpx.ReadTimeout("slow") for _ in range(4)])
    client, slept = _client(handler)
    with pytest.raises(dacrt.APITimeoutError):
        client.job("0" * 32)
    assert len(slept) == 3


def test_the_token_comes_from_the_argument_or_dacrt_token_and_is_never_printed(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    handler = Recorder(_error(401, "unauthenticated", "missing or wrong bearer token"), httpx.Response(200, json={}))
    monkeypatch.setenv("DACRT_TOKEN", "from-env-secret")
    client, _ = _client(handler)
    with pytest.raises(dacrt.AuthenticationError) as caught:
        client.scenes()
    client2, _ = _client(handler, token="from-arg-secret")
    client2.scenes()
    assert handler.requests[0].headers["Authorization"] == "Bearer from-env-secret"
    assert handler.requests[1].headers["Authorization"] == "Bearer from-arg-secret"
    for text in (repr(client), str(client), repr(client2), str(caught.value), repr(caught.value)):
        assert "secret" not in text


def test_sse_watch_reconnects_after_a_stream_that_ends_early() -> None:
    def stream(*states: str) -> httpx.Response:
        text = "retry: 2000\n\n" + "".join(
            f"id: {i}\nevent: job\ndata: {json.dumps({**JOB, 'state': s})}\n\n" for i, s in enumerate(states)
        )
        return httpx.Response(200, text=text, headers={"Content-Type": "text/event-stream"})

    handler = Recorder(stream("JOB_STATE_QUEUED", "JOB_STATE_RUNNING"), httpx.ConnectError("restarting"),
                       stream("JOB_STATE_RUNNING", "JOB_STATE_SUCCEEDED"))
    client, slept = _client(handler)
    states = [job.state.short for job in client.watch("0" * 32)]
    assert states == ["queued", "running", "running", "succeeded"]
    assert len(slept) == 2
    assert handler.requests[2].headers["Last-Event-ID"] == "1"


def test_async_client_retries_too() -> None:
    import asyncio

    handler = Recorder(_error(429, "resource_exhausted", "full", headers={"Retry-After": "0"}),
                       httpx.Response(202, json=JOB))

    async def run() -> dacrt.Job:
        async with dacrt.AsyncClient("http://dacrt.test", transport=httpx.MockTransport(handler)) as client:
            return await client.submit(dacrt.RenderJob(scene_id="cornell"))

    assert asyncio.run(run()).id == JOB["id"]
    assert len(handler.requests) == 2
