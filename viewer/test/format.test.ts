import { test } from "node:test";
import assert from "node:assert/strict";
import { formatCount, formatMs, formatPercent, formatPsnr, formatRatio, stateName } from "../src/format";

test("times carry their unit and switch to seconds and minutes", () => {
  assert.equal(formatMs(0.5), "0.50 ms");
  assert.equal(formatMs(850), "850 ms");
  assert.equal(formatMs(12.5), "12.5 ms");
  assert.equal(formatMs(1234), "1.23 s");
  assert.equal(formatMs(125000), "2 min 5 s");
  assert.equal(formatMs(undefined), "–");
  assert.equal(formatMs(NaN), "–");
});

test("counts get SI prefixes; 64-bit counts arrive as strings", () => {
  assert.equal(formatCount(950), "950");
  assert.equal(formatCount(12345, "rays"), "12.3 krays");
  assert.equal(formatCount("4567890", "rays/s"), "4.57 Mrays/s");
  assert.equal(formatCount(1.2e9), "1.20 G");
  assert.equal(formatCount(7, "tests"), "7 tests");
  assert.equal(formatCount(undefined), "–");
});

test("ratios, percentages, PSNR and state names", () => {
  assert.equal(formatRatio(1.234), "1.23×");
  assert.equal(formatRatio(12.34), "12.3×");
  assert.equal(formatRatio(Infinity), "–");
  assert.equal(formatPercent(0.456), "46 %");
  assert.equal(formatPercent(1.2), "100 %");
  assert.equal(formatPsnr("Infinity"), "∞ dB (identical)");
  assert.equal(formatPsnr(31.234), "31.23 dB");
  assert.equal(formatPsnr(null), "–");
  assert.equal(stateName("JOB_STATE_CANCELLING"), "cancelling");
});
