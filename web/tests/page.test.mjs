// The page in a real headless Chromium (Debian's /usr/bin/chromium, driven by
// playwright-core), opened from the folder (file://) as a user opens it.
// The expected values come from the native CLI (`ridx decode`, `ridx capture
// --aircraft --json`, `ridx sizes --json`, `ridx unmac --json`), from the spoof
// corpus's manifest, and from the geometry the scene generator lays out.
// Screenshots go to target/web-screenshots/.
//
//   RIDX_BIN=target/debug/ridx RIDX_SCENES=target/web-scenes node --test web/tests/page.test.mjs
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

const root = path.resolve(import.meta.dirname, "../..");
const bin = path.resolve(root, process.env.RIDX_BIN || "target/debug/ridx");
const scenes = path.resolve(root, process.env.RIDX_SCENES || "target/web-scenes");
const shots = path.join(root, "target/web-screenshots");
const pageUrl = pathToFileURL(path.join(root, "web/dist/index.html")).href;
mkdirSync(shots, { recursive: true });

export const CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync"];

function ridx(...args) {
  return execFileSync(bin, args, { maxBuffer: 64 << 20, stdio: ["ignore", "pipe", "pipe"] }).toString("utf8");
}
// One input on standard input; a refused input is status 1 with its error line.
function ridxLine(args, input) {
  try {
    return execFileSync(bin, args, { input: input + "\n", stdio: ["pipe", "pipe", "pipe"] }).toString("utf8").trim();
  } catch (e) {
    if (e.status !== 1) throw e;
    return e.stdout.toString("utf8").trim();
  }
}

let context, profileDir;
before(async () => {
  profileDir = mkdtempSync(path.join(tmpdir(), "ridx-web-chromium-"));
  context = await chromium.launchPersistentContext(profileDir, {
    executablePath: "/usr/bin/chromium", headless: true, args: CHROMIUM_ARGS, viewport: { width: 1280, height: 900 },
    // Offline: the page must need nothing but its folder.
    offline: true,
  });
});
after(async () => {
  await context?.close();
  if (profileDir) rmSync(profileDir, { recursive: true, force: true });
});

async function openPage(viewport) {
  const page = await context.newPage();
  if (viewport) await page.setViewportSize(viewport);
  const problems = [];
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console: ${m.text()}`); });
  await page.goto(pageUrl);
  await page.waitForSelector("body[data-ready=true]", { timeout: 20000 });
  assert.match(await page.textContent("#mode"), /File mode/);
  return { page, problems };
}

// The (path, value) pairs of a decoded message or pack, as the page flattens them.
function flatten(value, prefix, out = new Map()) {
  for (const [k, v] of Object.entries(value)) {
    const p = prefix ? `${prefix}.${k}` : k;
    if (v && typeof v === "object" && !Array.isArray(v)) flatten(v, p, out); else out.set(p, v);
  }
  return out;
}
function cliFields(line) {
  const d = JSON.parse(line);
  if (d.message_type !== "message_pack") return flatten(d, "");
  const out = new Map();
  d.messages.forEach((m, i) => flatten(m, `messages[${i}]`, out));
  return out;
}
async function pageFields(page) {
  return new Map(await page.$$eval("#decode-out tr[data-path]", (rows) =>
    rows.map((r) => [r.dataset.path, JSON.parse(r.querySelector("td[data-value]").dataset.value)])));
}

test("a pasted hex pack: the table shows every field the CLI shows, with the same values", async () => {
  const { page, problems } = await openPage();
  const packJson = ridx("demo").split("\n").find((l) => l.includes('"message_pack"'));
  const hex = ridxLine(["encode"], packJson);
  // Pasted with separators, as from a bug report.
  await page.fill("#paste", hex.match(/../g).join(":"));
  await page.click("#decode-btn");
  const got = await pageFields(page);
  const want = cliFields(ridx("decode", hex).trim());
  assert.ok(want.size > 40, `the pack has ${want.size} fields`);
  assert.deepEqual([...got.keys()], [...want.keys()], "the same fields in the same order");
  for (const [p, v] of want) assert.deepEqual(got.get(p), v, p);
  assert.equal(await page.textContent("#decode-out [data-hex]"), hex);
  // Units beside the fields.
  assert.equal(await page.textContent('tr[data-path="messages[1].speed_horizontal"] td:last-child'), "m/s");
  await page.locator("#decode-out table").first().scrollIntoViewIfNeeded();
  await page.screenshot({ path: path.join(shots, "decode.png"), fullPage: false });
  // Encode back: the same hex.
  await page.fill("#paste", ridx("decode", hex).trim());
  await page.click("#encode-btn");
  assert.equal(await page.textContent("#decode-out [data-hex]"), hex);

  // An input the decoder refuses: the error names the field as the CLI does.
  // The Location of the pack with one byte too many.
  const bad = hex.slice(6 + 50, 6 + 100) + "00";
  await page.fill("#paste", bad);
  await page.click("#decode-btn");
  const cliError = JSON.parse(ridxLine(["decode"], bad));
  assert.ok(cliError.error, "the CLI refuses it too");
  const shown = await page.getAttribute("#decode-out [data-error-kind]", "data-error-field");
  assert.equal(shown, cliError.error.field || "");
  assert.match(await page.textContent("#decode-out .error"), new RegExp(cliError.error.message.replace(/[.*+?^${}()|[\]\\]/g, "\\$&")));
  assert.deepEqual(problems, []);
  await page.close();
});

async function dropFile(page, file) {
  const bytes = [...readFileSync(file)];
  const name = path.basename(file);
  // A real drop event with a DataTransfer holding the file.
  await page.evaluate(({ bytes, name }) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(bytes)], name));
    document.getElementById("drop").dispatchEvent(new DragEvent("drop", { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, { bytes, name });
  await page.waitForFunction(() => document.querySelector("#capture-summary")?.dataset.aircraft !== undefined);
}

// `ridx capture --aircraft --json`: one line per aircraft, then the scene's line.
function cliAircraft(file) {
  const lines = ridx("capture", "--aircraft", "--json", file).split("\n").filter((l) => l.trim()).map((l) => JSON.parse(l));
  return { aircraft: lines.filter((l) => "aircraft" in l), scene: lines.find((l) => "scene" in l)?.scene };
}

test("dropped spoof-corpus captures: aircraft count and verdicts as the CLI gives them, and as the manifest says", async () => {
  const { page, problems } = await openPage();
  const manifest = readFileSync(path.join(root, "tests/data/spoof/MANIFEST.tsv"), "utf8").split("\n")
    .filter((l) => l && !l.startsWith("#")).map((l) => l.split("\t"));
  // Columns by the header's names: file, aircraft, verdict, reasons that must be present.
  const names = readFileSync(path.join(root, "tests/data/spoof/MANIFEST.tsv"), "utf8").split("\n")[0].replace(/^# /, "").split("\t");
  const column = (row, name) => (names.indexOf(name) >= 0 ? row[names.indexOf(name)] : undefined);
  for (const [file, verdict, reasons, count] of manifest.map((r) => [r[0], column(r, "verdict"), column(r, "reasons that must be present"), column(r, "aircraft")]).filter(([f]) => ["cloned_id.pcap", "honest_ble_legacy.pcap", "replayed.pcap"].includes(f))) {
    const full = path.join(root, "tests/data/spoof", file);
    await page.evaluate(() => { delete document.querySelector("#capture-summary").dataset.aircraft; });
    await dropFile(page, full);
    const { aircraft: cli, scene } = cliAircraft(full);
    assert.ok(scene, "the CLI's scene line");
    assert.equal(await page.getAttribute("#scene-alarms", "data-alarms"), scene.alarms.map((a) => a.alarm).join(","), file);
    assert.equal(await page.getAttribute("#capture-summary", "data-aircraft"), String(cli.length), file);
    if (count !== undefined) assert.equal(String(cli.length), count, `${file}: the manifest's aircraft count`);
    const verdicts = await page.$$eval("#verdict-table td[data-verdict]", (cells) => cells.map((c) => c.dataset.verdict));
    assert.deepEqual(verdicts, cli.map((a) => a.trust.verdict), file);
    assert.ok(verdicts.includes(verdict), `${file}: the manifest's ${verdict}`);
    const shownReasons = await page.$$eval("#verdict-table td[data-reasons]", (cells) => cells.map((c) => c.dataset.reasons));
    assert.deepEqual(shownReasons, cli.map((a) => a.trust.reasons.join(",")), file);
    if (reasons) assert.ok(shownReasons.some((r) => r.split(",").includes(reasons)), `${file}: ${reasons}`);
    // Observed intervals as the CLI reports them.
    const loc = await page.$$eval('#interval-table td[data-type="location"]', (c) => c.map((x) => x.textContent));
    assert.deepEqual(loc, cli.map((a) => `${a.intervals_ms.location === null ? "–" : a.intervals_ms.location.toFixed(0)} (${a.counts.location})`));
    if (file === "cloned_id.pcap") await page.screenshot({ path: path.join(shots, "capture.png"), fullPage: true });
  }
  assert.deepEqual(problems, []);
  await page.close();
});

test("the generated conflict scene: three aircraft, the one pair in conflict on the map, operators, scale bar, north arrow", async () => {
  const { page, problems } = await openPage();
  await page.setInputFiles("#file", path.join(scenes, "conflict.pcap"));
  await page.waitForSelector("#map .aircraft");
  assert.equal(await page.getAttribute("#capture-summary", "data-aircraft"), "3");
  // Under standard Remote ID (the default profile): A and B, 60 m apart at the end,
  // are inside 7.5 m + 2 × 40 m + (12 + 12) m/s × 1 s; C is 500 m or more away.
  assert.equal(await page.inputValue("#profile"), "remote_id");
  const pairs = await page.$$eval("#conflict-table tr[data-pair]", (rows) =>
    rows.map((r) => [r.dataset.pair, r.dataset.violated, parseFloat(r.cells[1].textContent)]));
  assert.deepEqual(pairs.map(([p, v]) => [p, v]), [["0-1", "true"], ["0-2", "false"], ["1-2", "false"]]);
  assert.ok(Math.abs(pairs[0][2] - 60) < 1.5, `A–B ${pairs[0][2]} m apart`);
  assert.ok(pairs[1][2] > 500 && pairs[2][2] > 500, "C is far from both");
  assert.deepEqual(await page.$$eval("#map line.conflict", (l) => l.map((x) => x.dataset.pair)), ["0-1"]);
  assert.deepEqual(await page.$$eval("#map circle.aircraft.in-conflict", (c) => c.map((x) => x.dataset.aircraft)), ["0", "1"]);
  assert.equal(await page.locator("#map rect.operator").count(), 3);
  assert.equal(await page.locator("#map path.track").count(), 3);
  assert.equal(await page.locator("#map #scale-bar").count(), 1);
  assert.equal(await page.locator("#map #north-arrow").count(), 1);
  // The pair radius as `ridx unmac` computes it from each aircraft's messages is
  // not what the map shows (the map judges under a policy), but the MAC profile
  // (airframes only) has no conflict at 60 m.
  await page.selectOption("#profile", "mac");
  assert.equal(await page.locator("#map line.conflict").count(), 0);
  await page.selectOption("#profile", "remote_id");
  await page.locator("#map-panel").scrollIntoViewIfNeeded();
  await page.locator("#map").screenshot({ path: path.join(shots, "map.png") });
  assert.deepEqual(problems, []);
  await page.close();
});

test("sizes and the uNMAC calculator agree with the CLI", async () => {
  const { page, problems } = await openPage();
  const sizes = JSON.parse(ridx("sizes", "--json"));
  assert.equal(await page.locator("#sizes-table tbody tr").count(), sizes.budgets.length);
  await page.click("#calc-example");
  await page.waitForSelector("#calc-table");
  const a = await page.inputValue("#calc-a");
  const dir = mkdtempSync(path.join(tmpdir(), "ridx-web-calc-"));
  writeFileSync(path.join(dir, "b.json"), await page.inputValue("#calc-b"));
  const cli = JSON.parse(ridx("unmac", a, path.join(dir, "b.json"), "--json"));
  rmSync(dir, { recursive: true, force: true });
  const rows = await page.$$eval("#calc-table tr[data-profile]", (rs) => rs.map((r) => [r.dataset.profile, r.cells[1].textContent, r.cells[2].textContent, r.cells[3].textContent, r.cells[4].textContent]));
  assert.deepEqual(rows.map((r) => r[0]), Object.keys(cli.profiles));
  for (const [name, radius, airframe, localization, mobility] of rows) {
    const r = cli.profiles[name];
    assert.deepEqual([radius, airframe, localization, mobility],
      [r.radius_m, r.airframe_m, r.localization_m, r.mobility_m].map((x) => x.toFixed(2)), name);
  }
  assert.deepEqual(problems, []);
  await page.close();
});

test("accessible and phone-sized: every control labelled, keyboard reaches the drop zone, no sideways scroll at 390 px", async () => {
  const { page, problems } = await openPage({ width: 390, height: 844 });
  const unlabelled = await page.$$eval("input, select, textarea", (els) =>
    els.filter((e) => e.type !== "hidden" && !(e.labels && e.labels.length) && !e.getAttribute("aria-label")).map((e) => e.id));
  assert.deepEqual(unlabelled, []);
  await page.focus("#paste");
  let reached = false;
  for (let i = 0; i < 12 && !reached; i++) {
    await page.keyboard.press("Tab");
    reached = await page.evaluate(() => document.activeElement?.id === "drop");
  }
  assert.ok(reached, "Tab reaches the drop zone");
  await page.setInputFiles("#file", path.join(scenes, "conflict.pcap"));
  await page.waitForSelector("#map .aircraft");
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 0, `${overflow} px wider than the screen`);
  await page.screenshot({ path: path.join(shots, "phone.png"), fullPage: false });
  assert.deepEqual(problems, []);
  await page.close();
});

// A pcap file's global header and its records, so it can be fed in parts.
function pcapParts(file) {
  const bytes = readFileSync(file);
  const header = bytes.subarray(0, 24);
  const records = [];
  for (let at = 24; at + 16 <= bytes.length;) {
    const seconds = bytes.readUInt32LE(at) + bytes.readUInt32LE(at + 4) / 1e6;
    const length = bytes.readUInt32LE(at + 8);
    records.push({ seconds, bytes: bytes.subarray(at, at + 16 + length) });
    at += 16 + length;
  }
  return { header, records };
}

test("ridx serve fed by a pipe: the page switches to live mode and updates without reload", async () => {
  const { spawn } = await import("node:child_process");
  const server = spawn(bin, ["serve", "--bind", "127.0.0.1:0"], { stdio: ["pipe", "ignore", "pipe"] });
  const dir = mkdtempSync(path.join(tmpdir(), "ridx-web-live-"));
  let live;
  try {
    const address = await new Promise((resolve, reject) => {
      let err = "";
      const timer = setTimeout(() => reject(new Error(`ridx serve did not start: ${err}`)), 15000);
      server.stderr.on("data", (d) => {
        err += d;
        const m = err.match(/http:\/\/127\.0\.0\.1:\d+\//);
        if (m) { clearTimeout(timer); resolve(m[0]); }
      });
      server.on("exit", (code) => reject(new Error(`ridx serve exited ${code}: ${err}`)));
    });
    const { header, records } = pcapParts(path.join(scenes, "conflict.pcap"));
    const t0 = records[0].seconds;
    // The first 5 s: three aircraft, A and B still 420 m apart.
    server.stdin.write(header);
    for (const r of records.filter((r) => r.seconds - t0 < 5)) server.stdin.write(r.bytes);

    live = await chromium.launchPersistentContext(dir, { executablePath: "/usr/bin/chromium", headless: true, args: CHROMIUM_ARGS });
    const page = await live.newPage();
    const problems = [];
    page.on("pageerror", (e) => problems.push(e.message));
    await page.goto(address);
    await page.waitForSelector("#mode[data-mode=live]", { timeout: 20000 });
    await page.waitForFunction(() => document.querySelector("#capture-summary")?.dataset.aircraft === "3", null, { timeout: 20000 });
    assert.equal(await page.locator("#map line.conflict").count(), 0, "no conflict yet");
    await page.evaluate(() => { window.notReloaded = true; });

    // The rest: A and B close to 60 m.
    for (const r of records.filter((r) => r.seconds - t0 >= 5)) server.stdin.write(r.bytes);
    await page.waitForSelector('#map line.conflict[data-pair="0-1"]', { state: "attached", timeout: 20000 });
    assert.equal(await page.evaluate(() => window.notReloaded), true, "the same document, updated");
    assert.match(await page.textContent("#mode"), /Live: standard input/);
    // The live receiver's own alert for the pair.
    await page.waitForSelector('#live-alerts li[data-pair="0-1"]', { state: "attached", timeout: 20000 });
    assert.ok(Number(await page.evaluate(() => document.body.dataset.liveViews)) >= 2);
    await page.locator("#map").screenshot({ path: path.join(shots, "live-map.png") });
    // Read only: no write endpoint.
    const post = await page.evaluate(async () => (await fetch("api/events", { method: "POST" })).status);
    assert.equal(post, 405);
    assert.deepEqual(problems, []);
  } finally {
    await live?.close();
    server.stdin.end();
    server.kill();
    rmSync(dir, { recursive: true, force: true });
  }
});
