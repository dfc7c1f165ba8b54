"""The schemathesis findings that are the server's documented, deliberate answers, and nothing else.

schemathesis's positive_data_acceptance check (ST202) expects 2xx for every request that the OpenAPI document
allows. Some rules of the server cannot be written in the document's schema language, so a request can be
schema-valid and still be refused, rightly, with 400:

- POST /v1/scenes: the body is `format: binary`; only a parser can tell a glTF, GLB or archive from other bytes.
  And the scene's name may come as ?name= or as the form field `name`, not as both.
- GET /v1/jobs: `pageToken` is a string the server itself made (a page's nextPageToken); a made-up one is refused.
- POST /v1/jobs: a `clientToken` in the body and an `Idempotency-Key` header must be equal when both are sent;
  and width x height x spp, bounces and threads must be within the limits of this server (--max-pixel-samples,
  --max-bounces, its hardware threads; GET /v1/methods lists them), which a static document cannot know;
  and a camera pose must be a camera: eye != target, up neither zero nor parallel to the view (CameraPose's
  description says so; JSON Schema cannot compare two fields); and a `referenceJobId` must name a job of this
  server that has succeeded, with the same width and height (a document cannot list the jobs); and a `frames`
  range must be one the scene's animation can play: a scene with an animation (not the built-in cornell), an
  `animation` it has, an `end` not past the animation's end at `fps` and not before `start`, at most 10,000
  frames (a document can neither list a scene's animations nor compare two fields).
- GET /v1/jobs/{id}/preview.png: an AOV `layer` exists only for a job rendered with aovs: true.

Each filter below drops exactly that finding: the operation, the status, the error's code and its field. Any other
finding, on these operations too, still fails the run (tests/api_fuzz/fuzz_http_api.sh).
"""

from __future__ import annotations

import json
from typing import Any

import schemathesis

POSITIVE_DATA_ACCEPTANCE = "ST202"

SERVER_LIMIT = "this server's limit"

# (operation, error code, the fields the error may name, words its message must hold, why)
DELIBERATE: list[tuple[str, str, set[str], str, str]] = [
    ("POST /v1/scenes", "invalid_argument", {"*file*"}, "", "bytes that are not a scene"),
    ("POST /v1/scenes", "invalid_argument", {"name"}, "given both as ?name= and as the form field", "name twice"),
    ("GET /v1/jobs", "invalid_argument", {"pageToken"}, "", "a page token the server did not make"),
    ("POST /v1/jobs", "invalid_argument", {"clientToken", "Idempotency-Key"}, "", "clientToken != Idempotency-Key"),
    ("POST /v1/jobs", "invalid_argument", {"width", "height", "spp", "bounces", "threads"}, SERVER_LIMIT, "limits"),
    ("POST /v1/jobs", "invalid_argument", {"camera.pose.target"}, "must differ from camera.pose.eye", "eye == target"),
    ("POST /v1/jobs", "invalid_argument", {"camera.pose.up"}, "camera.pose.up", "up zero or along the view"),
    ("POST /v1/jobs", "invalid_argument", {"referenceJobId"}, "referenceJobId", "not a succeeded job of this size"),
    ("POST /v1/jobs", "invalid_argument", {"frames", "frames.end", "frames.animation"}, "frames",
     "a range the scene's animations cannot play"),
    ("GET /v1/jobs/{id}/preview.png", "invalid_argument", {"layer"}, "aovs: true", "an AOV layer of a job without"),
    ("GET /v1/jobs/{id}/frames/{frame}/preview.png", "invalid_argument", {"layer"}, "aovs: true",
     "an AOV layer of a frame of a job without"),
]


def _error_of(response: Any) -> tuple[str, str, str]:
    try:
        error = json.loads(response.content)["error"]
        return str(error.get("code", "")), str(error.get("field", "")), str(error.get("message", ""))
    except (ValueError, KeyError, TypeError):
        return "", "", ""


def _names_a_file(field: str) -> bool:
    # An upload's content errors name the file at fault ("scene.glb", "textures/a.png", a part's file name) or
    # none; "name" (the scene's name, a parameter the document describes) is never one of them.
    return field != "name"


@schemathesis.hook
def filter_failure(context: Any, failure: Any, case: Any, response: Any) -> bool:
    """False (drop) for the deliberate refusals above; True (keep) for every other finding."""
    if failure.code != POSITIVE_DATA_ACCEPTANCE or response is None or response.status_code != 400:
        return True
    operation = f"{case.operation.method.upper()} {case.operation.path}"
    code, field, message = _error_of(response)
    for where, expected_code, fields, words, _why in DELIBERATE:
        if operation != where or code != expected_code or words not in message:
            continue
        if field in fields or ("*file*" in fields and _names_a_file(field)):
            return False
    return True
