import { test } from "node:test";
import assert from "node:assert/strict";
import type { Method } from "../src/api";
import { fieldForError, formFields, jobBody } from "../src/form";

const p = (name: string, type: string, defaultValue = "", minimum = "", maximum = "") =>
  ({ name, type, defaultValue, minimum, maximum, description: `${name} help` });
const methods: Method[] = [{ name: "ours", description: "", paper: "", parameters: [
  p("sceneId", "string"), p("width", "int32", "512", "1", "8192"), p("height", "int32", "512", "1", "8192"),
  p("spp", "int32", "16", "1", "65536"), p("bounces", "int32", "4", "0", "32"), p("method", "string", "ours"),
  p("seed", "uint64", "1", "0", "18446744073709551615"), p("camera", "Camera"),
  p("environment", "Environment", '{"radiance":{"x":0,"y":0,"z":0}}', "0", "1000000"), p("aovs", "bool", "false"),
  p("labels", "map<string, string>", "{}"), p("referenceJobId", "string"),
] }];

test("the form has the server's fields, defaults and bounds, in the server's order", () => {
  const fields = formFields(methods);
  assert.deepEqual(fields.map((f) => f.name),
    ["sceneId", "method", "width", "height", "spp", "bounces", "environment", "seed", "aovs", "referenceJobId"]);
  const width = fields.find((f) => f.name === "width")!;
  assert.deepEqual([width.kind, width.defaultValue, width.min, width.max], ["number", "512", "1", "8192"]);
  const environment = fields.find((f) => f.name === "environment")!;
  assert.deepEqual([environment.kind, environment.defaultValue, environment.max], ["number", "0", "1000000"]);
  assert.equal(fields.find((f) => f.name === "aovs")!.kind, "checkbox");
  assert.equal(fields.find((f) => f.name === "sceneId")!.kind, "select");
  assert.equal(fields.find((f) => f.name === "sceneId")!.min, undefined);
  assert.equal(width.help, "1–8192");
  assert.equal(fields.find((f) => f.name === "method")!.help, "method help");
  assert.deepEqual(fields.filter((f) => f.advanced).map((f) => f.name), ["seed", "aovs", "referenceJobId"]);
});

test("the body leaves empty fields out and sends bad numbers as typed, for the server to name", () => {
  const body = jobBody({ sceneId: "cornell", width: "64", height: "", spp: "abc", method: "afra", seed: "7",
                         aovs: "true", environment: "0.5", referenceJobId: "" }, false);
  assert.deepEqual(body, { sceneId: "cornell", width: 64, spp: "abc", method: "afra", seed: "7", aovs: true,
                           environment: { radiance: { x: 0.5, y: 0.5, z: 0.5 } } });
  assert.deepEqual(jobBody({ sceneId: "cornell", environment: "0" }, true), { sceneId: "cornell", environment: { auto: true } });
  assert.deepEqual(jobBody({ sceneId: "cornell", environment: "0", width: "-5" }, false), { sceneId: "cornell", width: -5 });
});

test("a refusal's field finds its input, nested paths included", () => {
  const names = ["sceneId", "width", "environment"];
  assert.equal(fieldForError("width", names), "width");
  assert.equal(fieldForError("environment.radiance.x", names), "environment");
  assert.equal(fieldForError("labels", names), "");
  assert.equal(fieldForError("", names), "");
});
