"""The models and proto/openapi.yaml may not drift apart: every schema field on both sides, same types and enums."""

from __future__ import annotations

import enum
import types
import typing
from typing import Any

import pytest
import yaml
from pydantic import BaseModel

from dacrt import models

from .conftest import OPENAPI

# openapi schema name -> the model that restates it
MODELS: dict[str, type[BaseModel]] = {
    "Error": models.ErrorBody,
    "Vec3": models.Vec3,
    "Radiance": models.Radiance,
    "Bounds": models.Bounds,
    "Effect": models.Effect,
    "Scene": models.Scene,
    "ListScenesResponse": models.ListScenesResponse,
    "CameraPose": models.CameraPose,
    "Camera": models.Camera,
    "Environment": models.Environment,
    "RenderJob": models.RenderJob,
    "FrameRange": models.FrameRange,
    "FinishedFrame": models.FinishedFrame,
    "StateChange": models.StateChange,
    "JobProgress": models.JobProgress,
    "Timings": models.Timings,
    "Statistics": models.Statistics,
    "ImageDifference": models.ImageDifference,
    "Job": models.Job,
    "ListJobsResponse": models.ListJobsResponse,
    "MethodParameter": models.MethodParameter,
    "Method": models.Method,
    "ListMethodsResponse": models.ListMethodsResponse,
}
# schemas that are not objects of their own
SCALARS = {"UInt64", "JobState"}
NESTED = {"ErrorDetail": models.ErrorDetail}


@pytest.fixture(scope="module")
def schemas() -> dict[str, Any]:
    if not OPENAPI.is_file():
        pytest.skip(f"{OPENAPI} is absent (the package is not inside its repository)")
    document = yaml.safe_load(OPENAPI.read_text())
    return typing.cast(dict[str, Any], document["components"]["schemas"])


def openapi_type(schema: dict[str, Any], schemas: dict[str, Any]) -> str:
    """A schema as a type word: str, int, float, bool, uint64, JobState, list[X], dict[str, X], or a model name;
    enums as enum[a|b|c]."""
    if "$ref" in schema:
        name = schema["$ref"].rsplit("/", 1)[1]
        if name == "JobState":
            return "enum[" + "|".join(schemas["JobState"]["enum"]) + "]"
        return "uint64" if name == "UInt64" else name
    if "oneOf" in schema and all(("$ref" in s and s["$ref"].endswith("UInt64")) or s.get("type") == "integer"
                                 for s in schema["oneOf"]):
        return "uint64"
    if "oneOf" in schema and {s.get("type") for s in schema["oneOf"]} == {"number", "string"} and all(
            s.get("enum", ["Infinity"]) == ["Infinity"] for s in schema["oneOf"]):
        return "float"  # a double that may be infinite: proto3 JSON writes +inf as "Infinity"
    if "enum" in schema:
        return "enum[" + "|".join(str(v) for v in schema["enum"]) + "]"
    kind = schema.get("type")
    if kind == "array":
        return f"list[{openapi_type(schema['items'], schemas)}]"
    if kind == "object" and isinstance(schema.get("additionalProperties"), dict):
        return f"dict[str, {openapi_type(schema['additionalProperties'], schemas)}]"
    if kind == "object" and "properties" in schema:
        return "object"
    return {"string": "str", "integer": "int", "number": "float", "boolean": "bool"}[kind]


def python_type(annotation: Any) -> str:
    """The same type word for a model field's annotation (Optional stripped: absent and default are one)."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        base, *extra = typing.get_args(annotation)
        if base is int and any("PlainSerializer" in type(e).__name__ for e in extra):
            return "uint64"
        return python_type(base)
    if origin in (typing.Union, types.UnionType):
        inner = [a for a in typing.get_args(annotation) if a is not type(None)]
        assert len(inner) == 1, annotation
        return python_type(inner[0])
    if origin is typing.Literal:
        return "enum[" + "|".join(str(v) for v in typing.get_args(annotation)) + "]"
    if origin is list:
        return f"list[{python_type(typing.get_args(annotation)[0])}]"
    if origin is dict:
        return f"dict[str, {python_type(typing.get_args(annotation)[1])}]"
    if isinstance(annotation, type) and issubclass(annotation, enum.Enum):
        return "enum[" + "|".join(str(m.value) for m in annotation) + "]"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return {"Radiance": "Radiance"}.get(annotation.__name__, annotation.__name__)
    return {str: "str", int: "int", float: "float", bool: "bool"}[annotation]


def model_fields(model: type[BaseModel]) -> dict[str, str]:
    hints = typing.get_type_hints(model, include_extras=True)
    return {info.alias or name: python_type(hints[name]) for name, info in model.model_fields.items()}


def schema_fields(schema: dict[str, Any], schemas: dict[str, Any]) -> dict[str, str]:
    return {name: openapi_type(sub, schemas) for name, sub in schema.get("properties", {}).items()}


def test_every_object_schema_has_a_model(schemas: dict[str, Any]) -> None:
    missing = sorted(set(schemas) - set(MODELS) - SCALARS)
    assert not missing, f"openapi.yaml schemas without a model in dacrt.models: {missing}"


@pytest.mark.parametrize("name", sorted(MODELS))
def test_model_matches_schema(name: str, schemas: dict[str, Any]) -> None:
    schema = schemas[name]
    model = MODELS[name]
    expected = schema_fields(schema, schemas)
    actual = model_fields(model)
    if name == "Error":  # the nested error object is a model of its own
        assert expected == {"error": "object"}
        assert actual == {"error": "ErrorDetail"}
        expected = schema_fields(schema["properties"]["error"], schemas)
        actual = model_fields(NESTED["ErrorDetail"])
    only_schema = sorted(set(expected) - set(actual))
    only_model = sorted(set(actual) - set(expected))
    assert not only_schema, f"{name}: in openapi.yaml, not in the model: {only_schema}"
    assert not only_model, f"{name}: in the model, not in openapi.yaml: {only_model}"
    differing = {f: (expected[f], actual[f]) for f in expected if expected[f] != actual[f]}
    assert not differing, f"{name}: (openapi.yaml, model) types differ: {differing}"


@pytest.mark.parametrize("name", ["RenderJob", "Error"])
def test_required_fields_are_required(name: str, schemas: dict[str, Any]) -> None:
    schema = schemas[name] if name != "Error" else schemas[name]["properties"]["error"]
    model = MODELS[name] if name != "Error" else NESTED["ErrorDetail"]
    by_alias = {info.alias or n: info for n, info in model.model_fields.items()}
    for field in schema.get("required", []):
        if field in ("message", "field"):  # the server always sends them; the model tolerates their absence
            continue
        assert by_alias[field].is_required(), f"{name}.{field} is required in openapi.yaml"


def test_the_drift_check_sees_a_drift(schemas: dict[str, Any]) -> None:
    """The comparison itself: a schema with an extra field, or another type, is told apart."""
    changed = {**schemas["Timings"], "properties": {**schemas["Timings"]["properties"], "newMs": {"type": "number"}}}
    assert set(schema_fields(changed, schemas)) - set(model_fields(models.Timings)) == {"newMs"}
    retyped = {"properties": {**schemas["Effect"]["properties"], "enabled": {"type": "string"}}}
    assert schema_fields(retyped, schemas) != model_fields(models.Effect)


def test_proto3_json_round_trip() -> None:
    job = models.RenderJob(scene_id="cornell", width=16, seed=2**64 - 1, labels={"show": "tide"})
    wire = job.to_json_dict()
    assert wire == {"sceneId": "cornell", "width": 16, "seed": "18446744073709551615", "labels": {"show": "tide"}}
    assert models.RenderJob.model_validate(wire) == job
    parsed = models.Job.model_validate({"id": "x", "state": "JOB_STATE_RUNNING", "statistics": {"rays": "12"},
                                        "someFutureField": 1})
    assert parsed.state is models.JobState.RUNNING and parsed.statistics is not None
    assert parsed.statistics.rays == 12
    assert models.JobState.parse("cancelling") is models.JobState.CANCELLING
    assert not models.JobState.CANCELLING.is_final and models.JobState.CANCELLED.is_final
