"""Where the command's output and errors are rendered, once: human tables or JSON, error lines and exit codes."""

from __future__ import annotations

import contextlib
import json
import os
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import typer
from pydantic import BaseModel

from .._errors import APIConnectionError, APIStatusError, DacrtError, JobError

#: Exit statuses: 0 done, 1 the request was refused or failed, 2 a bad argument (Typer's usage errors too),
#: 3 a compare gate failed, 130 interrupted.
EXIT_REFUSED = 1
EXIT_USAGE = 2
EXIT_GATE = 3
EXIT_INTERRUPTED = 130


@dataclass
class Output:
    json: bool = False

    @property
    def progress(self) -> bool:
        """Bars only for people: not with --json, not with DACRT_NO_PROGRESS, not when stderr is no terminal."""
        return not self.json and not os.environ.get("DACRT_NO_PROGRESS") and sys.stderr.isatty()

    def data(self, value: Any) -> None:
        """One JSON document on stdout (models in their proto3 JSON form)."""
        typer.echo(json.dumps(to_plain(value), indent=2, sort_keys=False))

    def line(self, value: Any) -> None:
        """One JSON document on one line (JSON Lines, for streams)."""
        typer.echo(json.dumps(to_plain(value), separators=(",", ":")))

    def info(self, text: str) -> None:
        """A human message on stderr (so that stdout stays what a script reads)."""
        typer.echo(text, err=True)

    def table(self, headers: Sequence[str], rows: Sequence[Sequence[Any]]) -> None:
        cells = [[str(c) for c in row] for row in rows]
        widths = [max([len(h)] + [len(r[i]) for r in cells]) for i, h in enumerate(headers)]
        typer.echo("  ".join(h.upper().ljust(w) for h, w in zip(headers, widths, strict=True)).rstrip())
        for row in cells:
            typer.echo("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip())


def to_plain(value: Any) -> Any:
    if isinstance(value, BaseModel):
        if hasattr(value, "to_json_dict"):
            return value.to_json_dict()
        return value.model_dump(mode="json")
    if isinstance(value, dict):
        return {k: to_plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_plain(v) for v in value]
    return value


def error_line(error: BaseException) -> str:
    """One line naming the problem: the server's field and message where it sent them."""
    if isinstance(error, APIStatusError):
        field = f"{error.field}: " if error.field and not error.message.startswith(error.field) else ""
        return f"dacrt: error: {field}{error.message} ({error.status} {error.code})"
    if isinstance(error, APIConnectionError):
        return f"dacrt: error: {error.message}"
    return f"dacrt: error: {error}"


def fail(message: str, code: int = EXIT_REFUSED) -> typer.Exit:
    typer.echo(f"dacrt: error: {message}", err=True)
    return typer.Exit(code)


@contextlib.contextmanager
def handled() -> Iterator[None]:
    """Turns the library's errors into one line on stderr and exit status 1; tracebacks only with DACRT_DEBUG."""
    try:
        yield
    except (DacrtError, JobError) as error:
        if os.environ.get("DACRT_DEBUG"):
            raise
        typer.echo(error_line(error), err=True)
        raise typer.Exit(EXIT_REFUSED) from None
    except (FileNotFoundError, IsADirectoryError, ValueError) as error:
        if os.environ.get("DACRT_DEBUG"):
            raise
        typer.echo(f"dacrt: error: {error}", err=True)
        raise typer.Exit(EXIT_USAGE) from None
