// The WebAssembly decode and encode agree with the native CLI on every
// reference vector (tests/data/reference_dev.jsonl), byte for byte, in both
// pack modes; and the encode of the CLI's JSON decodes back to it.
//
//   RIDX_BIN=target/debug/ridx RIDX_WEB_NODE=target/web-node node --test web/tests/vectors.test.mjs
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { execFileSync } from "node:child_process";
import { createRequire } from "node:module";
import path from "node:path";

const root = path.resolve(import.meta.dirname, "../..");
const bin = path.resolve(root, process.env.RIDX_BIN || "target/debug/ridx");
const nodeBuild = path.resolve(root, process.env.RIDX_WEB_NODE || "target/web-node");
const wasm = createRequire(import.meta.url)(path.join(nodeBuild, "ridx_web.js"));

const vectors = readFileSync(path.join(root, "tests/data/reference_dev.jsonl"), "utf8")
  .split("\n").filter((l) => l.trim()).map((l) => JSON.parse(l));
const withHex = vectors.filter((v) => typeof v.hex === "string");

function native(args, lines) {
  // One process per mode; exit status 1 when some line failed (those print an error line).
  let out;
  try {
    out = execFileSync(bin, args, { input: lines.join("\n") + "\n", maxBuffer: 64 << 20 });
  } catch (e) {
    if (e.status !== 1 || !e.stdout) throw e;
    out = e.stdout;
  }
  const result = out.toString("utf8").split("\n");
  if (result.at(-1) === "") result.pop();
  assert.equal(result.length, lines.length, `${args.join(" ")}: one line per input`);
  return result;
}

test("the vectors are all there", () => {
  assert.equal(vectors.length, 1448);
  assert.equal(withHex.length, 1260);
});

for (const strict of [false, true]) {
  const mode = strict ? "strict" : "lenient";
  test(`wasm decode == ridx decode on every vector (${mode})`, () => {
    const hexes = withHex.map((v) => v.hex);
    const expected = native(strict ? ["decode", "--strict"] : ["decode"], hexes);
    let failures = 0, decoded = 0;
    hexes.forEach((hex, i) => {
      const got = wasm.decode_line(hex, strict);
      assert.equal(got, expected[i], `vector ${i} (${withHex[i].name}, ${hex})`);
      if (got.startsWith('{"error"')) failures++; else decoded++;
    });
    // Both outcomes are exercised (the decode-only vectors hold refusals).
    assert.ok(decoded > 1000 && failures > 0, `${decoded} decoded, ${failures} refused`);
  });
}

test("wasm encode of the CLI's JSON == ridx encode, and decodes back to that JSON", () => {
  const roundtrip = withHex.filter((v) => v.kind === "roundtrip");
  const lines = native(["decode"], roundtrip.map((v) => v.hex));
  const encoded = native(["encode"], lines);
  roundtrip.forEach((v, i) => {
    const got = wasm.encode_line(lines[i], false);
    assert.equal(got, encoded[i], `vector ${i} (${v.name})`);
    // decode → encode → decode is a fixed point (the re-encode may differ
    // from the reference's bytes in reserved bits the JSON does not carry).
    assert.equal(wasm.decode_line(got, false), lines[i], `vector ${i} (${v.name}): decodes back`);
  });
});

test("the page's decode wraps the same line, for hex with separators too", () => {
  const v = withHex.find((x) => x.name === "MessagePack");
  const spaced = v.hex.match(/../g).join(" ");
  const [item] = JSON.parse(wasm.decode(spaced, false));
  assert.equal(item.hex, v.hex);
  assert.deepEqual(item.decoded, JSON.parse(native(["decode"], [v.hex])[0]));
});
