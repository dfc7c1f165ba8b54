"""Starting a dacrt-server binary on a free port, for tests and ``dacrt compare --start-server``."""

from __future__ import annotations

import os
import re
import shutil
import signal
import socket
import subprocess
import tempfile
import threading
import time
from collections.abc import Sequence
from pathlib import Path

_LISTENING = re.compile(r"dacrt-server: listening http=(\S+) grpc=(\S+)")


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listened on a moment ago."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def find_program(
    name: str, build_folder: str, env_var: str, explicit: str | os.PathLike[str] | None = None
) -> Path | None:
    """``explicit``, else ``$env_var``, else build/``build_folder``/``name`` above the current folder or this
    package's checkout, else ``name`` on PATH: the first that is an executable file."""
    candidates: list[Path] = []
    if explicit:
        candidates.append(Path(explicit))
    if os.environ.get(env_var):
        candidates.append(Path(os.environ[env_var]))
    for start in (Path.cwd(), Path(__file__).resolve().parent):
        for folder in (start, *start.parents):
            candidates.append(folder / "build" / build_folder / name)
    on_path = shutil.which(name)
    if on_path:
        candidates.append(Path(on_path))
    for candidate in candidates:
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return candidate.resolve()
    return None


def find_server_binary(explicit: str | os.PathLike[str] | None = None) -> Path | None:
    """``explicit``, else $DACRT_SERVER_EXE, else build/server/dacrt-server above the current folder or this
    package's checkout, else dacrt-server on PATH."""
    return find_program("dacrt-server", "server", "DACRT_SERVER_EXE", explicit)


class LocalServer:
    """A dacrt-server process on 127.0.0.1 with its own data folder (a temporary one unless given).

    ``with LocalServer(path) as server: Client(server.url)``. ``kill()`` is ``kill -9``; ``start()`` again
    runs it on the same data folder and, by default, the same HTTP port.
    """

    def __init__(
        self,
        binary: str | os.PathLike[str],
        *,
        data_dir: str | os.PathLike[str] | None = None,
        port: int | None = None,
        token: str | None = None,
        extra_args: Sequence[str] = (),
        startup_timeout: float = 60.0,
    ) -> None:
        self.binary = Path(binary)
        self._own_folder = data_dir is None
        self.data_dir = Path(data_dir) if data_dir is not None else Path(tempfile.mkdtemp(prefix="dacrt-data-"))
        self.port = port or free_port()
        self.token = token
        self.extra_args = list(extra_args)
        self.startup_timeout = startup_timeout
        self.process: subprocess.Popen[str] | None = None
        self.output: list[str] = []

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def start(self) -> LocalServer:
        args = [
            str(self.binary),
            "--listen", f"127.0.0.1:{self.port}",
            "--grpc-listen", "127.0.0.1:0",
            "--data-dir", str(self.data_dir),
            *self.extra_args,
        ]  # fmt: skip
        if self.token:
            args += ["--token", self.token]
        env = {k: v for k, v in os.environ.items() if k != "DACRT_SERVER_TOKEN"}
        deadline = time.monotonic() + self.startup_timeout
        while True:
            self.process = subprocess.Popen(
                args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env
            )
            ready = threading.Event()
            threading.Thread(target=self._drain, args=(self.process, ready), daemon=True).start()
            while not ready.is_set() and self.process.poll() is None and time.monotonic() < deadline:
                ready.wait(0.05)
            if ready.is_set():
                return self
            code = self.process.poll()
            if code is None:
                self.stop()
                raise RuntimeError(f"dacrt-server did not start in {self.startup_timeout:.0f} s: {self.log()}")
            # The port may still be held a moment after a kill (or the data folder's lock): try again.
            if time.monotonic() >= deadline:
                raise RuntimeError(f"dacrt-server exited with {code}: {self.log()}")
            time.sleep(0.2)

    def _drain(self, process: subprocess.Popen[str], ready: threading.Event) -> None:
        assert process.stdout is not None
        for line in process.stdout:
            self.output.append(line)
            if _LISTENING.search(line):
                ready.set()

    def log(self) -> str:
        return "".join(self.output[-40:])

    def kill(self) -> None:
        """SIGKILL, as a crash: nothing is flushed or closed."""
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL)
            self.process.wait()

    def stop(self, timeout: float = 20.0) -> None:
        if self.process is None:
            return
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout)
            except subprocess.TimeoutExpired:
                self.kill()
        self.process = None

    def close(self) -> None:
        self.stop()
        if self._own_folder:
            shutil.rmtree(self.data_dir, ignore_errors=True)

    def __enter__(self) -> LocalServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()
