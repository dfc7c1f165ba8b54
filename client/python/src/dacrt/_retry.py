"""When to retry and how long to wait: pure functions, tested as tables."""

from __future__ import annotations

import random
from dataclasses import dataclass

#: Statuses worth another try: the server did not act on the request (a full queue, shutting down, a gateway).
RETRY_STATUSES = frozenset({408, 429, 502, 503, 504})


@dataclass(frozen=True)
class RetryPolicy:
    """``max_retries`` further tries after the first, waiting ``initial * 2**n`` (at most ``maximum``) with up to
    25 % jitter, or the server's Retry-After when it sends one (capped at ``max_retry_after``)."""

    max_retries: int = 3
    initial: float = 0.5
    maximum: float = 8.0
    max_retry_after: float = 60.0
    jitter: float = 0.25


def retry_delay(
    policy: RetryPolicy, retries_done: int, retry_after: float | None, *, rand: float | None = None
) -> float | None:
    """Seconds to wait before retry number ``retries_done + 1``, or None when no retry is left.

    A Retry-After the server sent is honoured (capped at ``policy.max_retry_after``); otherwise exponential
    backoff with jitter (``rand`` in [0, 1) replaces the random draw, for tests).
    """
    if retries_done >= policy.max_retries:
        return None
    if retry_after is not None and retry_after >= 0:
        return min(retry_after, policy.max_retry_after)
    base = min(policy.initial * (2.0**retries_done), policy.maximum)
    draw = random.random() if rand is None else rand
    return base * (1.0 - policy.jitter * draw)


def should_retry_status(status: int) -> bool:
    return status in RETRY_STATUSES
