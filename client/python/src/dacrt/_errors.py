"""One error tree: every failure the client raises is a DacrtError.

DacrtError
├── APIConnectionError          the server could not be reached (or the connection dropped)
│   └── APITimeoutError         a connect, read or write timed out
├── APIStatusError              the server answered 4xx/5xx; .status, .code, .message, .field, .retry_after
│   ├── ClientError             4xx: BadRequestError 400, AuthenticationError 401, NotFoundError 404,
│   │                           MethodNotAllowedError 405, ConflictError 409 (NotReadyError, FailedPreconditionError),
│   │                           PayloadTooLargeError 413, UnsupportedMediaTypeError 415, RateLimitError 429
│   └── ServerError             5xx: UnavailableError 503
└── JobError                    wait() saw the job end badly; .job
    ├── JobFailedError
    └── JobCancelledError
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import httpx

    from .models import Job


class DacrtError(Exception):
    """Base class of every error this package raises."""


class APIConnectionError(DacrtError):
    def __init__(self, message: str, *, url: str = "") -> None:
        super().__init__(message)
        self.message = message
        self.url = url


class APITimeoutError(APIConnectionError):
    pass


class APIStatusError(DacrtError):
    """The server refused the request: its status, and the error body's code, message and field."""

    status: int
    code: str
    message: str
    field: str

    def __init__(
        self,
        status: int,
        code: str,
        message: str,
        field: str = "",
        *,
        retry_after: float | None = None,
        body: Any = None,
        method: str = "",
        url: str = "",
    ) -> None:
        self.status = status
        self.code = code
        self.message = message
        self.field = field
        self.retry_after = retry_after
        self.body = body
        self.method = method
        self.url = url
        super().__init__(str(self))

    def __str__(self) -> str:
        where = f" (field {self.field})" if self.field else ""
        return f"{self.status} {self.code}: {self.message}{where}"


class ClientError(APIStatusError):
    """A 4xx answer."""


class BadRequestError(ClientError):
    pass


class AuthenticationError(ClientError):
    pass


class NotFoundError(ClientError):
    pass


class MethodNotAllowedError(ClientError):
    pass


class ConflictError(ClientError):
    pass


class NotReadyError(ConflictError):
    """409 not_ready: the job's outputs are not there until it has succeeded."""


class FailedPreconditionError(ConflictError):
    pass


class PayloadTooLargeError(ClientError):
    pass


class UnsupportedMediaTypeError(ClientError):
    pass


class RateLimitError(ClientError):
    """429: the queue is full; .retry_after says when to try again."""


class ServerError(APIStatusError):
    """A 5xx answer."""


class UnavailableError(ServerError):
    pass


class JobError(DacrtError):
    def __init__(self, job: Job) -> None:
        self.job = job
        detail = f": {job.error}" if job.error else ""
        super().__init__(f"job {job.id} ended {job.state.short}{detail}")


class JobFailedError(JobError):
    pass


class JobCancelledError(JobError):
    pass


_BY_STATUS: dict[int, type[APIStatusError]] = {
    400: BadRequestError,
    401: AuthenticationError,
    404: NotFoundError,
    405: MethodNotAllowedError,
    409: ConflictError,
    413: PayloadTooLargeError,
    415: UnsupportedMediaTypeError,
    429: RateLimitError,
    503: UnavailableError,
}
_BY_CODE: dict[str, type[APIStatusError]] = {
    "not_ready": NotReadyError,
    "failed_precondition": FailedPreconditionError,
}


def parse_retry_after(value: str | None) -> float | None:
    """Retry-After in seconds (the service sends delta-seconds); None when absent or not a number."""
    if value is None:
        return None
    try:
        seconds = float(value.strip())
    except ValueError:
        return None
    return seconds if seconds >= 0 else None


def error_from_response(response: httpx.Response) -> APIStatusError:
    """The exception for a 4xx/5xx answer, from its {"error": {code, message, field}} body where it has one."""
    status = response.status_code
    body: Any = None
    code, message, field = "", "", ""
    try:
        body = json.loads(response.content)
        detail = body.get("error", {}) if isinstance(body, dict) else {}
        if isinstance(detail, dict):
            code = str(detail.get("code", ""))
            message = str(detail.get("message", ""))
            field = str(detail.get("field", ""))
    except (ValueError, UnicodeDecodeError):
        body = response.text
    if not message:
        message = response.reason_phrase or "error"
    if not code:
        code = "internal" if status >= 500 else "unknown"
    cls = _BY_CODE.get(code) or _BY_STATUS.get(status) or (ServerError if status >= 500 else ClientError)
    try:
        request: httpx.Request | None = response.request
    except RuntimeError:
        request = None
    return cls(
        status,
        code,
        message,
        field,
        retry_after=parse_retry_after(response.headers.get("Retry-After")),
        body=body,
        method=request.method if request is not None else "",
        url=str(request.url) if request is not None else "",
    )
