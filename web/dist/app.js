// The ridx page: the panels over the WebAssembly module (pkg/ridx_web.js).
// A classic script (see index.html); everything it defines lives in this closure.
(function () {
  "use strict";
  const $ = (id) => document.getElementById(id);
  let ridx = null; // the module's exports once loaded
  let lastCapture = null; // the answer of read_capture (or of the live stream)

  // Units of the fields `ridx decode` prints (spec/ and the crate docs).
  const UNITS = {
    direction: "° from true north", speed_horizontal: "m/s", speed_vertical: "m/s (up)",
    latitude: "°", longitude: "°", operator_latitude: "°", operator_longitude: "°",
    altitude_baro: "m (WGS-84 pressure)", altitude_geo: "m (WGS-84 HAE)", height: "m", operator_altitude_geo: "m",
    area_radius: "m", area_ceiling: "m", area_floor: "m",
    airframe_size: "m", horizontal_error: "m", vertical_error: "m", interval: "s",
  };
  function unitOf(path, key, messageType) {
    if (key === "timestamp") {
      if (messageType === "location") return "s after the hour";
      if (messageType === "system" || messageType === "authentication") return "s since 2019-01-01 00:00 UTC";
    }
    return UNITS[key] || "";
  }

  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === undefined || v === null) continue;
      if (k === "class") e.className = v; else if (k === "text") e.textContent = v; else e.setAttribute(k, v);
    }
    for (const c of children) if (c !== null && c !== undefined) e.append(c);
    return e;
  }
  function show(value) {
    if (value === null) return "null";
    if (typeof value === "object") return JSON.stringify(value);
    return String(value);
  }
  function fmt(x, digits) {
    return typeof x === "number" && isFinite(x) ? x.toFixed(digits) : (x === null || x === undefined ? "–" : String(x));
  }
  function wrapTable(table) { return el("div", { class: "table-wrap" }, table); }
  function headRow(names) { return el("thead", {}, el("tr", {}, ...names.map((n) => el("th", { scope: "col", text: n })))); }

  // ---------------------------------------------------------------- decode
  function errorBox(error, prefix) {
    const e = error || {};
    const parts = [];
    if (e.kind) parts.push(`kind ${e.kind}`);
    if (e.field) parts.push(`field ${e.field}`);
    if (e.value !== undefined) parts.push(`value ${show(e.value)}`);
    if (e.min !== undefined || e.max !== undefined) parts.push(`allowed ${show(e.min)}–${show(e.max)}`);
    if (e.index !== undefined) parts.push(`index ${show(e.index)}`);
    return el("p", { class: "error", role: "alert", "data-error-kind": e.kind || "", "data-error-field": e.field || "" },
      `${prefix || "Error"}: ${e.message || "unknown"}${parts.length ? " (" + parts.join(", ") + ")" : ""}`);
  }

  // Rows (path, key, value, message type) of a decoded message, nested objects flattened with dots.
  function flatten(value, prefix, messageType, rows) {
    for (const [k, v] of Object.entries(value)) {
      const path = prefix ? `${prefix}.${k}` : k;
      if (v && typeof v === "object" && !Array.isArray(v)) flatten(v, path, messageType, rows);
      else rows.push([path, k, v, messageType]);
    }
    return rows;
  }

  function fieldTable(message, caption, pathPrefix) {
    const type = message.message_type;
    const table = el("table", { class: "fields", "data-message-type": String(type) });
    table.append(el("caption", { text: caption }));
    table.append(headRow(["field", "value", "unit"]));
    const body = el("tbody");
    for (const [path, key, v] of flatten(message, "", type, [])) {
      const full = pathPrefix ? `${pathPrefix}.${path}` : path;
      const valueCell = el("td", { "data-value": JSON.stringify(v), class: typeof v === "number" ? "num" : null },
        typeof v === "string" && /^[0-9a-f]{8,}$/.test(v) ? el("code", { text: v }) : show(v));
      if (key === "message_type" && typeof v === "number") valueCell.append(" (reserved message type)");
      body.append(el("tr", { "data-path": full }, el("th", { scope: "row", text: path }), valueCell,
        el("td", { text: unitOf(path, key, type) })));
    }
    table.append(body);
    return wrapTable(table);
  }

  function renderDecoded(out, item, index) {
    const box = el("div", { class: "decoded", "data-index": String(index) });
    box.append(el("h3", { text: `Input ${index + 1}` }));
    if (item.hex) box.append(el("p", {}, "hex ", el("code", { class: "hex", "data-hex": item.hex, text: item.hex })));
    const d = item.decoded;
    if (!item.ok || (d && d.error)) {
      box.append(errorBox(d && d.error, "Not decoded"));
    } else if (d.message_type === "message_pack") {
      box.append(el("p", { text: `Message pack, protocol version ${d.protocol_version}, ${d.messages.length} messages` +
        (d.truncated ? ` (truncated: declared ${d.truncated.declared}, held ${d.truncated.held})` : "") +
        (d.trailing_bytes ? `, ${d.trailing_bytes} trailing bytes` : "") }));
      d.messages.forEach((m, i) => {
        if (m.error) box.append(errorBox(m.error, `messages[${i}] not decoded`));
        else box.append(fieldTable(m, `messages[${i}]: ${m.message_type}`, `messages[${i}]`));
      });
    } else {
      box.append(fieldTable(d, String(d.message_type), ""));
    }
    out.append(box);
  }

  function doDecode() {
    const out = $("decode-out");
    out.replaceChildren();
    const text = $("paste").value;
    if (!text.trim()) { out.append(el("p", { class: "hint", text: "Paste hex or JSON first." })); return; }
    const items = JSON.parse(ridx.decode(text, $("strict").checked));
    items.forEach((item, i) => renderDecoded(out, item, i));
  }

  function doEncode() {
    const out = $("decode-out");
    out.replaceChildren();
    const items = JSON.parse(ridx.encode($("paste").value, $("strict").checked));
    const list = el("ol", { class: "encoded" });
    for (const item of items) {
      list.append(el("li", {}, item.ok ? el("code", { class: "hex", "data-hex": item.hex, text: item.hex })
        : errorBox(item.error, "Not encoded")));
    }
    out.append(el("h3", { text: "Hex" }), list);
  }

  // --------------------------------------------------------------- capture
  function verdictCell(trust) {
    const v = trust ? trust.verdict : "–";
    return el("td", { class: `verdict verdict-${v}`, "data-verdict": v, text: v });
  }
  function uasIds(a) {
    return (a.basic_ids || []).map((b) => b.uas_id).join(", ") || "–";
  }

  function renderCapture(answer) {
    lastCapture = answer;
    const out = $("capture-out");
    out.replaceChildren();
    if (answer.error) { out.append(errorBox(answer.error, "Capture not read")); $("capture-summary").textContent = ""; drawMap(); return; }
    const conflicts = conflictPairs(answer, $("profile").value);
    $("capture-summary").textContent = `${answer.format || "live"}: ${answer.frame_count} Remote ID frames, ` +
      `${answer.aircraft.length} aircraft, ${conflicts.length} ${conflicts.length === 1 ? "pair" : "pairs"} in conflict (${$("profile").value})`;
    $("capture-summary").dataset.aircraft = String(answer.aircraft.length);
    $("capture-summary").dataset.frames = String(answer.frame_count);
    for (const e of answer.errors || []) out.append(el("p", { class: "error", text: e }));
    // The scene's judgement (across aircraft): alarms, shared transmitters.
    const scene = answer.scene || {};
    const alarms = (scene.alarms || []).map((a) => `${a.alarm} ×${a.count}: aircraft ${a.aircraft.map((x) => "#" + x).join(", ")}`);
    out.append(el("p", { id: "scene-alarms", "data-alarms": (scene.alarms || []).map((a) => a.alarm).join(",") },
      alarms.length ? `Scene alarms: ${alarms.join("; ")}` : "Scene: no alarm"));
    if (answer.alerts) {
      const list = el("ul", { id: "live-alerts", "aria-label": "Live conflict alerts" });
      for (const a of answer.alerts) list.append(el("li", { "data-pair": `${a.aircraft[0]}-${a.aircraft[1]}`,
        text: `t=${fmt(a.time, 1)} #${a.aircraft[0]} – #${a.aircraft[1]}: ${fmt(a.distance_m, 1)} m, radius ${fmt(a.radius_m, 1)} m (${a.profile}, ${a.policy})` }));
      out.append(el("h3", { text: `Live conflict alerts (${answer.alerts.length})` }), list);
    }

    // Aircraft.
    const at = el("table", { id: "aircraft-table" });
    at.append(el("caption", { text: "Aircraft (the tracker's summary)" }));
    at.append(headRow(["#", "UAS ID", "latitude °", "longitude °", "alt geo m", "first–last seen s", "transmitters", "duplicates", "extension"]));
    const ab = el("tbody");
    for (const a of answer.aircraft) {
      const p = a.position || {};
      const ext = a.extension ? Object.entries(a.extension.message).filter(([k]) => !["message_type", "protocol_version"].includes(k))
        .map(([k, v]) => `${k} ${show(v)}`).join(", ") + (a.extension.paired ? " (paired)" : " (unpaired)") : "–";
      ab.append(el("tr", { "data-aircraft": String(a.aircraft) },
        el("td", { class: "num", text: String(a.aircraft) }), el("td", { text: uasIds(a) }),
        el("td", { class: "num", text: fmt(p.latitude, 7) }), el("td", { class: "num", text: fmt(p.longitude, 7) }),
        el("td", { class: "num", text: fmt(p.altitude_geo, 1) }),
        el("td", { class: "num", text: `${fmt(a.first_seen, 2)}–${fmt(a.last_seen, 2)}` }),
        el("td", { text: a.transmitters.map((t) => `${t.transport} ${t.address}`).join(", ") }),
        el("td", { class: "num", text: String(a.duplicates) }), el("td", { text: ext })));
    }
    at.append(ab);
    out.append(wrapTable(at));

    // Verdicts.
    const vt = el("table", { id: "verdict-table" });
    vt.append(el("caption", { text: `Trust verdicts (policy ${answer.policy})` }));
    vt.append(headRow(["#", "verdict", "reasons", "findings (check, severity: worst value / limit ×count)", "overridden inputs"]));
    const vb = el("tbody");
    for (const a of answer.aircraft) {
      const t = a.trust || {};
      const findings = (t.findings || []).map((f) => `${f.check}, ${f.severity}: ${fmt(f.value, 3)} / ${fmt(f.limit, 3)} ×${f.count}`);
      const overrides = (t.overrides || []).map((o) => `${o.input}: ${fmt(o.claimed, 2)} → ${fmt(o.used, 2)} (${o.reason})`);
      vb.append(el("tr", { "data-aircraft": String(a.aircraft) }, el("td", { class: "num", text: String(a.aircraft) }),
        verdictCell(t), el("td", { "data-reasons": (t.reasons || []).join(","), text: (t.reasons || []).join(", ") || "–" }),
        el("td", { text: findings.join("; ") || "–" }), el("td", { text: overrides.join("; ") || "–" })));
    }
    vt.append(vb);
    out.append(wrapTable(vt));

    // Observed intervals and counts.
    const types = ["basic_id", "location", "authentication", "self_id", "system", "operator_id", "unmac_extension"];
    const it = el("table", { id: "interval-table" });
    it.append(el("caption", { text: "Observed broadcast intervals, ms (count)" }));
    it.append(headRow(["#", ...types]));
    const ib = el("tbody");
    for (const a of answer.aircraft) {
      ib.append(el("tr", { "data-aircraft": String(a.aircraft) }, el("td", { class: "num", text: String(a.aircraft) }),
        ...types.map((k) => el("td", { class: "num", "data-type": k },
          `${fmt(a.intervals_ms[k], 0)} (${a.counts[k]})`))));
    }
    it.append(ib);
    out.append(wrapTable(it));

    // Frames.
    if (answer.frames && answer.frames.length) {
      const det = el("details", { id: "frames" });
      det.append(el("summary", { text: `Frames (${answer.frames.length}${answer.frames.length < answer.frame_count ? " of " + answer.frame_count : ""})` }));
      const ft = el("table");
      ft.append(headRow(["frame", "time s", "transport", "address", "counter", "crc", "message"]));
      const fb = el("tbody");
      for (const f of answer.frames.slice(0, 2000)) {
        const m = f.message || {};
        const what = m.error ? `error: ${m.error.message}` : m.message_type === "message_pack"
          ? `pack: ${m.messages.map((x) => x.message_type || "error").join(", ")}` : String(m.message_type);
        fb.append(el("tr", {}, el("td", { class: "num", text: String(f.frame) }), el("td", { class: "num", text: fmt(f.time, 3) }),
          el("td", { text: f.transport }), el("td", { text: f.address }), el("td", { class: "num", text: String(f.counter) }),
          el("td", { text: show(f.crc_ok) }), el("td", { text: what })));
      }
      ft.append(fb);
      det.append(wrapTable(ft));
      out.append(det);
    }
    drawMap();
  }

  async function readFile(file) {
    $("capture-summary").textContent = `Reading ${file.name}…`;
    const bytes = new Uint8Array(await file.arrayBuffer());
    renderCapture(JSON.parse(ridx.read_capture(bytes, $("policy").value)));
    lastBytes = bytes;
  }
  let lastBytes = null;

  // ------------------------------------------------------------------- map
  function conflictPairs(answer, profile) {
    return (answer.pairs || []).filter((p) => p.profiles[profile] && p.profiles[profile].violated);
  }
  const COLOURS = ["#0b57d0", "#7b1fa2", "#00695c", "#c2185b", "#5d4037", "#283593", "#2e7d32", "#ad1457"];
  const R_EARTH = 6378137;
  // Web Mercator, in metres at the equator (so tiles line up).
  function merc(lat, lon) {
    const x = R_EARTH * lon * Math.PI / 180;
    const y = R_EARTH * Math.log(Math.tan(Math.PI / 4 + lat * Math.PI / 360));
    return [x, y];
  }
  function niceLength(m) {
    const p = Math.pow(10, Math.floor(Math.log10(m)));
    for (const k of [5, 2, 1]) if (k * p <= m) return k * p;
    return p;
  }
  const SVGNS = "http://www.w3.org/2000/svg";
  function s(tag, attrs, text) {
    const e = document.createElementNS(SVGNS, tag);
    for (const [k, v] of Object.entries(attrs || {})) if (v !== undefined && v !== null) e.setAttribute(k, String(v));
    if (text !== undefined) e.textContent = text;
    return e;
  }

  function drawMap() {
    const wrap = $("map-wrap");
    const answer = lastCapture;
    const conflictsOut = $("conflicts");
    conflictsOut.replaceChildren();
    if (!answer || !answer.aircraft || !answer.aircraft.length) {
      wrap.replaceChildren(el("p", { class: "hint", text: "Drop a capture to see its aircraft here." }));
      return;
    }
    const profile = $("profile").value;
    const ids = answer.aircraft.map((a) => String(a.aircraft));
    const colour = (id) => COLOURS[ids.indexOf(String(id)) % COLOURS.length];
    // Everything to fit: track points, positions and their circles, operators.
    const pts = [];
    const pos = {};
    let latSum = 0, n = 0;
    for (const a of answer.aircraft) {
      const id = String(a.aircraft);
      for (const t of answer.tracks[id] || []) for (const [lat, lon] of t.points) { pts.push(merc(lat, lon)); latSum += lat; n++; }
      if (a.position && Math.abs(a.position.latitude) <= 90) {
        pos[id] = merc(a.position.latitude, a.position.longitude);
        latSum += a.position.latitude; n++;
      }
      const op = (answer.operators || {})[id];
      if (op) pts.push(merc(op[0], op[1]));
    }
    if (!n) { wrap.replaceChildren(el("p", { class: "hint", text: "No aircraft has a position." })); return; }
    const cosLat = Math.cos((latSum / n) * Math.PI / 180); // metres on the ground per Mercator metre
    const share = (id) => ((answer.shares || {})[id] || {})[profile];
    let [minX, minY, maxX, maxY] = [Infinity, Infinity, -Infinity, -Infinity];
    const grow = ([x, y], r) => { minX = Math.min(minX, x - r); maxX = Math.max(maxX, x + r); minY = Math.min(minY, y - r); maxY = Math.max(maxY, y + r); };
    pts.forEach((p) => grow(p, 0));
    for (const [id, p] of Object.entries(pos)) grow(p, (share(id) || 0) / cosLat);
    const W = 800, H = 560, PAD = 40;
    const spanX = Math.max(maxX - minX, 50 / cosLat), spanY = Math.max(maxY - minY, 50 / cosLat);
    const k = Math.min((W - 2 * PAD) / spanX, (H - 2 * PAD) / spanY); // px per Mercator metre
    const cx = (minX + maxX) / 2, cy = (minY + maxY) / 2;
    const X = (x) => W / 2 + (x - cx) * k;
    const Y = (y) => H / 2 - (y - cy) * k;
    const conflicts = conflictPairs(answer, profile);
    const inConflict = new Set(conflicts.flatMap((p) => [String(p.a), String(p.b)]));

    const svg = s("svg", { viewBox: `0 0 ${W} ${H}`, role: "img", "aria-labelledby": "map-title map-desc", id: "map" });
    svg.append(s("title", { id: "map-title" }, "Map of the aircraft"));
    svg.append(s("desc", { id: "map-desc" }, `${answer.aircraft.length} aircraft; ${conflicts.length} pairs in conflict under ${profile}; ` +
      `circles: each aircraft's share of the pair radius (two circles overlap where a pair is in conflict)`));
    svg.append(s("rect", { x: 0, y: 0, width: W, height: H, fill: "#fbfbf8" }));

    if ($("tiles").checked) {
      // OpenStreetMap tiles, only on request: zoom from the scale.
      const world = 2 * Math.PI * R_EARTH;
      const z = Math.max(0, Math.min(19, Math.round(Math.log2(k * world / 256))));
      const tileM = world / Math.pow(2, z);
      const g = s("g", { id: "tiles-layer", opacity: 0.6 });
      const x0 = Math.floor((cx - W / 2 / k + world / 2) / tileM), x1 = Math.floor((cx + W / 2 / k + world / 2) / tileM);
      const y0 = Math.floor((world / 2 - (cy + H / 2 / k)) / tileM), y1 = Math.floor((world / 2 - (cy - H / 2 / k)) / tileM);
      for (let tx = x0; tx <= x1 && tx - x0 < 12; tx++) for (let ty = y0; ty <= y1 && ty - y0 < 12; ty++) {
        const left = tx * tileM - world / 2, top = world / 2 - ty * tileM;
        g.append(s("image", { href: `https://tile.openstreetmap.org/${z}/${tx}/${ty}.png`, x: X(left), y: Y(top), width: tileM * k, height: tileM * k }));
      }
      svg.append(g);
      svg.append(s("text", { x: W - 8, y: H - 8, "text-anchor": "end", "font-size": 11, fill: "#333" }, "© OpenStreetMap contributors"));
    }

    // Share circles.
    for (const [id, p] of Object.entries(pos)) {
      const r = share(id);
      if (!(r > 0)) continue;
      const bad = inConflict.has(id);
      svg.append(s("circle", { cx: X(p[0]), cy: Y(p[1]), r: Math.max(2, (r / cosLat) * k), fill: bad ? "#b3261e" : colour(id),
        "fill-opacity": 0.08, stroke: bad ? "#b3261e" : colour(id), "stroke-width": bad ? 2.5 : 1.5, "stroke-dasharray": bad ? null : "6 4",
        class: "share", "data-aircraft": id, "data-radius-m": r.toFixed(2) }));
    }
    // Tracks.
    for (const a of answer.aircraft) {
      const id = String(a.aircraft);
      for (const t of answer.tracks[id] || []) {
        if (!t.points.length) continue;
        const d = t.points.map(([lat, lon], i) => { const [x, y] = merc(lat, lon); return `${i ? "L" : "M"}${X(x).toFixed(1)},${Y(y).toFixed(1)}`; }).join("");
        svg.append(s("path", { d, fill: "none", stroke: colour(id), "stroke-width": 2.5, "stroke-linecap": "round", "stroke-linejoin": "round",
          class: "track", "data-aircraft": id, "data-address": t.address }));
        // The first point of each transmitter's track, hollow.
        const [fx, fy] = merc(t.points[0][0], t.points[0][1]);
        svg.append(s("circle", { cx: X(fx), cy: Y(fy), r: 3, fill: "#fff", stroke: colour(id), "stroke-width": 1.5 }));
      }
    }
    // Operators, linked to their aircraft.
    for (const [id, op] of Object.entries(answer.operators || {})) {
      const [ox, oy] = merc(op[0], op[1]);
      if (pos[id]) svg.append(s("line", { x1: X(ox), y1: Y(oy), x2: X(pos[id][0]), y2: Y(pos[id][1]), stroke: colour(id), "stroke-width": 1, "stroke-dasharray": "2 3" }));
      svg.append(s("rect", { x: X(ox) - 5, y: Y(oy) - 5, width: 10, height: 10, fill: "#fff", stroke: colour(id), "stroke-width": 2, class: "operator", "data-aircraft": id }));
    }
    // Conflict lines (their labels go below them, after the markers).
    const conflictLabels = [];
    for (const c of conflicts) {
      const pa = pos[String(c.a)], pb = pos[String(c.b)];
      if (!pa || !pb) continue;
      const r = c.profiles[profile];
      svg.append(s("line", { x1: X(pa[0]), y1: Y(pa[1]), x2: X(pb[0]), y2: Y(pb[1]), stroke: "#b3261e", "stroke-width": 3,
        class: "conflict", "data-pair": `${c.a}-${c.b}` }));
      conflictLabels.push([(X(pa[0]) + X(pb[0])) / 2, (Y(pa[1]) + Y(pb[1])) / 2, `${c.distance_m.toFixed(0)} m < ${r.radius_m.toFixed(0)} m`]);
    }
    // Aircraft markers and labels; a label that would sit on an earlier one moves down a line.
    const placed = [];
    const labelY = (x, y, step) => {
      let ly = y;
      for (let i = 0; i < 20 && placed.some(([px, py]) => Math.abs(px - x) < 190 && Math.abs(py - ly) < 16); i++) ly += step;
      placed.push([x, ly]);
      return ly;
    };
    for (const [mx, my, text] of conflictLabels) {
      const ly = labelY(mx - 40, my + 24, 16);
      svg.append(s("text", { x: mx, y: ly, "text-anchor": "middle", "font-size": 13, fill: "#b3261e", "font-weight": 700,
        stroke: "#fff", "stroke-width": 3, "paint-order": "stroke", class: "conflict-label" }, text));
    }
    for (const a of answer.aircraft) {
      const id = String(a.aircraft);
      const p = pos[id];
      if (!p) continue;
      const bad = inConflict.has(id);
      svg.append(s("circle", { cx: X(p[0]), cy: Y(p[1]), r: 6, fill: bad ? "#b3261e" : colour(id), stroke: "#fff", "stroke-width": 2,
        class: "aircraft" + (bad ? " in-conflict" : ""), "data-aircraft": id }));
      // Above right of the marker, clear of a track through it; further up when taken.
      const lx = X(p[0]) + 8, ly = labelY(lx, Y(p[1]) - 10, -16);
      if (ly !== Y(p[1]) - 10) svg.append(s("line", { x1: X(p[0]), y1: Y(p[1]), x2: lx, y2: ly + 3, stroke: "#555", "stroke-width": 0.75 }));
      svg.append(s("text", { x: lx, y: ly, "font-size": 13, fill: "#111", stroke: "#fff", "stroke-width": 3,
        "paint-order": "stroke", class: "label" }, `#${id} ${uasIds(a)}`));
    }
    // Scale bar (ground metres) and north arrow.
    const pxPerGroundM = k / cosLat;
    const len = niceLength(160 / pxPerGroundM);
    const barPx = len * pxPerGroundM;
    const g = s("g", { id: "scale-bar", transform: `translate(${PAD - 20},${H - 24})` });
    g.append(s("rect", { x: -6, y: -20, width: barPx + 12, height: 30, fill: "#fff", "fill-opacity": 0.85 }));
    g.append(s("path", { d: `M0,-6V0H${barPx.toFixed(1)}V-6`, fill: "none", stroke: "#111", "stroke-width": 2 }));
    g.append(s("text", { x: barPx / 2, y: -8, "text-anchor": "middle", "font-size": 12, fill: "#111" }, len >= 1000 ? `${len / 1000} km` : `${len} m`));
    svg.append(g);
    const na = s("g", { id: "north-arrow", transform: `translate(${W - 30},40)` });
    na.append(s("path", { d: "M0,-22L8,6L0,0L-8,6Z", fill: "#111" }));
    na.append(s("text", { x: 0, y: 22, "text-anchor": "middle", "font-size": 14, "font-weight": 700, fill: "#111" }, "N"));
    svg.append(na);
    wrap.replaceChildren(svg, el("p", { class: "legend", text: "● aircraft (red: in conflict), line: track, ▢ operator, circle: the aircraft's share of a pair radius " +
      "(half its airframe + its localization + its speed × Δt) under the profile; a red line joins a pair closer than its radius." }));

    // The conflict list beside the map, for screen readers and tests.
    const ct = el("table", { id: "conflict-table" });
    ct.append(el("caption", { text: `Pairs under ${profile} (${conflicts.length} in conflict)` }));
    ct.append(headRow(["pair", "distance m", "radius m", "airframe m", "localization m", "mobility m", "conflict"]));
    const cb = el("tbody");
    for (const p of answer.pairs || []) {
      const r = p.profiles[profile];
      if (!r) continue;
      cb.append(el("tr", { "data-pair": `${p.a}-${p.b}`, "data-violated": String(r.violated) },
        el("td", { text: `#${p.a} – #${p.b}` }), el("td", { class: "num", text: fmt(p.distance_m, 1) }),
        el("td", { class: "num", text: fmt(r.radius_m, 1) }), el("td", { class: "num", text: fmt(r.airframe_m, 1) }),
        el("td", { class: "num", text: fmt(r.localization_m, 1) }), el("td", { class: "num", text: fmt(r.mobility_m, 1) }),
        el("td", { class: r.violated ? "error" : null, text: r.violated ? "yes" : "no" })));
    }
    ct.append(cb);
    conflictsOut.append(wrapTable(ct));
  }

  // ----------------------------------------------------------------- sizes
  function doSizes() {
    const out = $("sizes-out");
    out.replaceChildren();
    const answer = JSON.parse(ridx.sizes($("intervals").value));
    if (answer.error) { out.append(errorBox(answer.error, "Not computed")); return; }
    const t = el("table", { id: "sizes-table" });
    t.append(el("caption", { text: "Payload and air time per transport, format and Δt (ridx sizes)" }));
    t.append(headRow(["Δt s", "transport", "format", "messages", "frames/set", "frame bytes", "event bytes", "frames/s", "bytes/s", "air time µs/frame", "air time µs/s", "duty cycle"]));
    const b = el("tbody");
    for (const r of answer.budgets) {
      b.append(el("tr", {}, el("td", { class: "num", text: String(r.interval_s) }), el("td", { text: String(r.transport) }), el("td", { text: String(r.format) }),
        el("td", { class: "num", text: String(r.messages) }), el("td", { class: "num", text: String(r.frames_per_set) }),
        el("td", { class: "num", text: String(r.frame_bytes) }), el("td", { class: "num", text: String(r.event_bytes) }),
        el("td", { class: "num", text: fmt(r.frames_per_second, 1) }), el("td", { class: "num", text: fmt(r.bytes_per_second, 0) }),
        el("td", { class: "num", text: show(r.airtime_us_per_frame) }), el("td", { class: "num", text: fmt(r.airtime_us_per_second, 0) }),
        el("td", { class: "num", text: r.duty_cycle === null ? "–" : (100 * r.duty_cycle).toFixed(2) + " %" })));
    }
    t.append(b);
    out.append(wrapTable(t));
    const tt = el("table", { id: "technologies-table" });
    tt.append(el("caption", { text: "Which technologies sustain each interval" }));
    const formats = answer.technologies.length ? Object.keys(answer.technologies[0].sustains[0]).filter((k) => k !== "interval_s") : [];
    tt.append(headRow(["technology", "range m", "min interval s", "Δt s", ...formats]));
    const tb = el("tbody");
    for (const tech of answer.technologies) for (const row of tech.sustains) {
      tb.append(el("tr", {}, el("td", { text: tech.name }), el("td", { class: "num", text: show(tech.range_m) }),
        el("td", { class: "num", text: show(tech.min_interval_s) }), el("td", { class: "num", text: String(row.interval_s) }),
        ...formats.map((f) => el("td", { text: row[f] ? "yes" : "no" }))));
    }
    tt.append(tb);
    out.append(wrapTable(tt));
  }

  // ------------------------------------------------------------ calculator
  function doCalc() {
    const out = $("calc-out");
    out.replaceChildren();
    const dt = parseFloat($("calc-interval").value);
    const answer = JSON.parse(ridx.unmac($("calc-a").value, $("calc-b").value, isFinite(dt) ? dt : 0));
    if (answer.error) { out.append(errorBox(answer.error, "Not computed")); return; }
    out.append(el("p", { id: "calc-distance", text: `Distance ${answer.distance_m.toFixed(2)} m; extension A: ${answer.extension.a}, B: ${answer.extension.b}` }));
    const t = el("table", { id: "calc-table" });
    t.append(el("caption", { text: "Radius per profile = airframe + localization + mobility" }));
    t.append(headRow(["profile", "radius m", "airframe m", "localization m", "mobility m", "violated"]));
    const b = el("tbody");
    for (const [name, r] of Object.entries(answer.profiles)) {
      b.append(el("tr", { "data-profile": name }, el("th", { scope: "row", text: name }), el("td", { class: "num", text: r.radius_m.toFixed(2) }),
        el("td", { class: "num", text: r.airframe_m.toFixed(2) }), el("td", { class: "num", text: r.localization_m.toFixed(2) }),
        el("td", { class: "num", text: r.mobility_m.toFixed(2) }), el("td", { class: r.violated ? "error" : null, text: r.violated ? "yes" : "no" })));
    }
    t.append(b);
    out.append(wrapTable(t));
  }

  // Example inputs: the CLI demo's pack, and two aircraft 20 m apart.
  const EXAMPLE_PACK = "f219040212313539364633413743324438344530420000000000000012205732ffae24511ecc3bca02b1080c098f084b54a647010042050810511e70f5c90201000000000000134c08fbb2e60e00520042454c2d4f502d3030343258595a000000000000000000";
  // ------------------------------------------------------------------ live
  // Served by `ridx serve`, the page finds the event stream next to it and
  // switches to live mode; opened from a folder, it stays in file mode.
  function tryLive() {
    if (!/^https?:$/.test(location.protocol) || typeof EventSource === "undefined") return;
    fetch("api/status", { cache: "no-store" }).then((r) => (r.ok ? r.json() : null)).then((status) => {
      if (!status || status.service !== "ridx serve") return;
      const source = new EventSource("api/events");
      let views = 0;
      source.addEventListener("scene", (e) => {
        const view = JSON.parse(e.data);
        views++;
        setMode("live", `Live: ${status.source === "-" ? "standard input" : status.source}${view.ended ? " (ended)" : ""} · ${view.frame_count} frames`);
        document.body.dataset.liveViews = String(views);
        renderCapture(view);
      });
      source.onerror = () => setMode("live-lost", "Live stream lost; retrying…");
    }).catch(() => {});
  }

  function setMode(mode, text) { const m = $("mode"); m.dataset.mode = mode; m.textContent = text; }

  async function start() {
    try {
      if (typeof wasm_bindgen === "undefined" || typeof RIDX_WASM_BASE64 === "undefined") throw new Error("pkg/ is missing: run web/build.sh");
      const raw = atob(RIDX_WASM_BASE64);
      const bytes = new Uint8Array(raw.length);
      for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
      await wasm_bindgen({ module_or_path: bytes });
      ridx = wasm_bindgen;
    } catch (e) {
      setMode("error", `The decoder did not load: ${e.message}`);
      return;
    }
    setMode("file", `File mode · ridx ${ridx.version()}`);
    for (const p of JSON.parse(ridx.profiles())) $("profile").append(el("option", { value: p, text: p }));
    $("profile").value = "remote_id";
    $("decode-btn").addEventListener("click", doDecode);
    $("encode-btn").addEventListener("click", doEncode);
    $("example-btn").addEventListener("click", () => { $("paste").value = EXAMPLE_PACK; doDecode(); });
    $("paste").addEventListener("keydown", (e) => { if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) doDecode(); });
    $("file").addEventListener("change", (e) => { if (e.target.files[0]) readFile(e.target.files[0]); });
    const drop = $("drop");
    drop.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
    drop.addEventListener("dragleave", () => drop.classList.remove("over"));
    drop.addEventListener("drop", (e) => { e.preventDefault(); drop.classList.remove("over"); if (e.dataTransfer.files[0]) readFile(e.dataTransfer.files[0]); });
    drop.addEventListener("keydown", (e) => { if (e.key === "Enter" || e.key === " ") { e.preventDefault(); $("file").click(); } });
    $("policy").addEventListener("change", () => { if (lastBytes) renderCapture(JSON.parse(ridx.read_capture(lastBytes, $("policy").value))); });
    $("profile").addEventListener("change", () => { if (lastCapture) renderCapture(lastCapture); });
    $("tiles").addEventListener("change", drawMap);
    $("sizes-btn").addEventListener("click", doSizes);
    $("calc-btn").addEventListener("click", doCalc);
    $("calc-example").addEventListener("click", () => {
      $("calc-a").value = EXAMPLE_PACK;
      $("calc-b").value = JSON.stringify(JSON.parse(ridx.decode(EXAMPLE_PACK, false))[0].decoded.messages[1]).replace("50.8634286", "50.8636");
      doCalc();
    });
    doSizes();
    document.body.dataset.ready = "true";
    tryLive();
  }
  start();
})();
