"""Tests that need a server of their own: a restart under a watch, tokens, a full queue (429)."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest

import dacrt
from dacrt import JobState, LocalServer

from .conftest import long_job, tiny_job


def test_watch_resumes_across_a_kill_and_restart(server_binary: Path, tmp_path: Path) -> None:
    server = LocalServer(server_binary, data_dir=tmp_path / "data").start()
    try:
        client = dacrt.Client(server.url)
        job = client.submit(tiny_job(width=256, height=256, spp=16, bounces=3, name="restarted"))
        seen: list[dacrt.Job] = []
        killed = threading.Event()
        for update in client.watch(job.id, reconnect_for=60):
            seen.append(update)
            if update.state is JobState.RUNNING and not killed.is_set():
                server.kill()  # kill -9 mid-render, then the same data folder on the same port
                killed.set()
                threading.Timer(0.5, server.start).start()
        assert killed.is_set()
        final = seen[-1]
        history = [(c.state.short, c.reason) for c in final.history]
        assert final.state is JobState.SUCCEEDED, history
        # queued again by the restart and run to the end (attempt 2, or 1 when the kill came before the server
        # had recorded the first run's start)
        assert any("restart" in reason for _, reason in history), history
        assert final.attempts in (1, 2), history
        assert len(seen) > seen.index(next(j for j in seen if j.state is JobState.RUNNING)) + 1
        assert client.image(job.id).width == 256
    finally:
        server.close()


def test_tokens(server_binary: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DACRT_TOKEN", raising=False)
    with LocalServer(server_binary, data_dir=tmp_path / "data", token="s3cret-token") as server:
        with dacrt.Client(server.url) as anonymous, pytest.raises(dacrt.AuthenticationError) as caught:
            anonymous.scenes()
        assert caught.value.status == 401 and caught.value.code == "unauthenticated"
        with dacrt.Client(server.url, token="wrong") as wrong, pytest.raises(dacrt.AuthenticationError):
            wrong.methods()
        with dacrt.Client(server.url, token="s3cret-token") as right:
            assert "cornell" in {s.id for s in right.scenes()}
            assert right.health()
            job = right.submit(tiny_job())
            assert [j.state for j in right.watch(job.id)][-1] is JobState.SUCCEEDED
            assert "s3cret" not in repr(right)
        monkeypatch.setenv("DACRT_TOKEN", "s3cret-token")
        with dacrt.Client(server.url) as from_env:
            assert from_env.job(job.id).state is JobState.SUCCEEDED
        assert "s3cret" not in str(caught.value) and "s3cret" not in repr(caught.value)


def test_a_full_queue_is_retried_after_retry_after(server_binary: Path, tmp_path: Path) -> None:
    extra = ["--max-queued-jobs", "1", "--workers", "1"]
    with LocalServer(server_binary, data_dir=tmp_path / "data", extra_args=extra) as server, \
            dacrt.Client(server.url) as client:
        running = client.submit(long_job(name="runs"))
        for update in client.watch(running.id):
            if update.state is JobState.RUNNING:
                break
        waiting = client.submit(tiny_job(name="waits"))  # the one place in the queue
        with dacrt.Client(server.url, max_retries=0) as impatient, pytest.raises(dacrt.RateLimitError) as full:
            impatient.submit(tiny_job(name="refused"))
        assert full.value.status == 429 and full.value.code == "resource_exhausted"
        assert full.value.retry_after is not None and full.value.retry_after >= 1

        # The queue frees up while the client waits out Retry-After: its retry is accepted.
        threading.Timer(0.3, lambda: client.cancel(waiting.id)).start()
        started = time.monotonic()
        accepted = client.submit(tiny_job(name="retried"))
        assert time.monotonic() - started >= min(full.value.retry_after, 60) * 0.9
        assert accepted.state is JobState.QUEUED
        client.cancel(running.id)
        assert client.wait(accepted.id, progress=False).state is JobState.SUCCEEDED
