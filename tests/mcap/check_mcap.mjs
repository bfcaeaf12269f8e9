// Reads an MCAP file written by `swiftlet export --mcap` with readers that are not swiftlet's:
// the MCAP reference implementation (@mcap/core: the indexed reader through the summary and the
// chunk indexes, the stream reader record by record with every CRC checked) and Foxglove's OMG
// IDL libraries (@foxglove/omgidl-parser, @foxglove/omgidl-serialization), which decode every
// message of every CDR channel from the schema text in the file. With a CSV folder (`swiftlet
// export --csv` of the same run), every decoded message is compared with the CSV export: every
// topic, every column, every row.
//
// usage: node check_mcap.mjs FILE.mcap [CSV_DIR] [--writers TOPIC=N ...] [--layout LAYOUT.json]
//   --writers TOPIC=N: the channel's "writers" metadata names N writers (a failover run)
//   --layout FILE: every message path of the Foxglove layout resolves to a field of the file's
//     schemas (or of its user script's output), and the user script runs on the decoded messages
// Prints one summary line; exits 1 with the first differences when anything disagrees.

import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { crc32 } from "@foxglove/crc";
import fs from "node:fs";
import path from "node:path";

const args = process.argv.slice(2);
const wantWriters = new Map();
for (let i = args.indexOf("--writers"); i >= 0; i = args.indexOf("--writers")) {
  const [topic, n] = args[i + 1].split("=");
  wantWriters.set(topic, Number(n));
  args.splice(i, 2);
}
let layoutFile = null;
if (args.indexOf("--layout") >= 0) {
  layoutFile = args[args.indexOf("--layout") + 1];
  args.splice(args.indexOf("--layout"), 2);
}
const [file, csvDir] = args;
if (!file) {
  console.error("usage: node check_mcap.mjs FILE.mcap [CSV_DIR]");
  process.exit(2);
}

const failures = [];
function fail(what) {
  failures.push(what);
}
function finish(summary) {
  if (failures.length) {
    console.error(`check_mcap: ${file}: ${failures.length} problems; the first ones:`);
    for (const f of failures.slice(0, 20)) console.error("  " + f);
    process.exit(1);
  }
  console.log(`check_mcap: ${summary}`);
  process.exit(0);
}

const bytes = new Uint8Array(fs.readFileSync(file));
const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);

// 1. The stream reader: every record from the magic to the footer, CRCs validated.
const stream = new McapStreamReader({ validateCrcs: true, noMagicPrefix: false });
stream.append(bytes);
const records = [];
for (;;) {
  let r;
  try {
    r = stream.nextRecord();
  } catch (e) {
    fail(`stream reader: ${e.message}`);
    finish("");
  }
  if (!r) break;
  records.push(r);
}
if (!stream.done()) fail("stream reader: the file does not end with a footer and the magic");
const count = (type) => records.filter((r) => r.type === type).length;
const dataEnd = records.find((r) => r.type === "DataEnd");
if (!dataEnd) fail("no Data End record");

// The CRCs once more, computed here over the byte ranges the specification names.
{
  const footerAt = bytes.length - 8 - 29;
  const summaryStart = Number(view.getBigUint64(footerAt + 9, true));
  const summaryCrc = view.getUint32(footerAt + 25, true);
  if (summaryStart === 0) fail("the footer has no summary section");
  else if (crc32(bytes.subarray(summaryStart, footerAt + 25)) !== summaryCrc) fail("summary CRC differs");
  // The Data End record is the last record before the summary: 1 + 8 + 4 bytes.
  const dataEndAt = summaryStart - 13;
  if (bytes[dataEndAt] !== 0x0f) fail("no Data End record right before the summary");
  else if (crc32(bytes.subarray(0, dataEndAt)) !== view.getUint32(dataEndAt + 9, true)) fail("data section CRC differs");
  if (dataEnd && dataEnd.dataSectionCrc === 0) fail("data section CRC not written");
}

// 2. The indexed reader: summary, chunk indexes, statistics, attachments, metadata.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
let indexed;
try {
  indexed = await McapIndexedReader.Initialize({ readable });
} catch (e) {
  fail(`indexed reader: ${e.message}`);
  finish("");
}
if (indexed.chunkIndexes.length === 0) fail("no chunk indexes");
const stats = indexed.statistics;
if (!stats) fail("no Statistics record");
else if (indexed.chunkIndexes.length !== stats.chunkCount) fail("chunk indexes and Statistics.chunk_count differ");
const indexedCounts = new Map();
let lastTime = -1n;
for await (const m of indexed.readMessages()) {
  indexedCounts.set(m.channelId, (indexedCounts.get(m.channelId) ?? 0) + 1);
  if (m.logTime < lastTime) fail("indexed reader: messages out of log_time order");
  lastTime = m.logTime;
}
const streamMessages = records.filter((r) => r.type === "Message");
if (stats && BigInt(streamMessages.length) !== stats.messageCount) fail("Statistics.message_count differs from the messages");
for (const [id, channel] of indexed.channelsById) {
  const n = streamMessages.filter((m) => m.channelId === id).length;
  if ((indexedCounts.get(id) ?? 0) !== n) fail(`${channel.topic}: the index finds ${indexedCounts.get(id) ?? 0} messages, the file has ${n}`);
  if (stats && stats.channelMessageCounts.get(id) !== BigInt(n)) fail(`${channel.topic}: Statistics count differs`);
}
const attachments = [];
for await (const a of indexed.readAttachments()) attachments.push(a);
const metadata = [];
for await (const m of indexed.readMetadata()) metadata.push(m);
if (attachments.length !== count("Attachment")) fail("attachment indexes and attachments differ in number");
for (const a of attachments) {
  if (a.name === "metadata.json" || a.mediaType === "application/json") {
    try {
      JSON.parse(new TextDecoder().decode(a.data));
    } catch (e) {
      fail(`attachment ${a.name}: not JSON (${e.message})`);
    }
  }
}

for (const [topic, n] of wantWriters) {
  const c = [...indexed.channelsById.values()].find((x) => x.topic === topic);
  const w = c?.metadata.get("writers") ?? "";
  if (w.split(",").filter(Boolean).length !== n) fail(`${topic}: writers "${w}" in the channel metadata, wanted ${n}`);
  else console.log(`check_mcap: ${topic}: writers ${w}, qos_profile ${c.metadata.get("qos_profile")}`);
}

// 3. Every message of every channel decoded from its schema.
const decoded = new Map(); // topic -> {channel, schema, definitions, messages: [object]}
let decodedCount = 0;
for (const [id, channel] of indexed.channelsById) {
  const schema = indexed.schemasById.get(channel.schemaId);
  if (!schema) {
    fail(`${channel.topic}: no schema`);
    continue;
  }
  const messages = streamMessages.filter((m) => m.channelId === id);
  const text = new TextDecoder().decode(schema.data);
  if (channel.messageEncoding === "json") {
    if (schema.encoding !== "jsonschema") fail(`${channel.topic}: json channel without a jsonschema schema`);
    for (const m of messages) {
      try {
        JSON.parse(new TextDecoder().decode(m.data));
        ++decodedCount;
      } catch (e) {
        fail(`${channel.topic}: message ${m.sequence} is not JSON`);
      }
    }
    continue;
  }
  if (channel.messageEncoding !== "cdr" || schema.encoding !== "omgidl") {
    fail(`${channel.topic}: encodings ${channel.messageEncoding} / ${schema.encoding}, wanted cdr / omgidl`);
    continue;
  }
  let definitions, reader;
  try {
    definitions = parseIDL(text);
    reader = new MessageReader(schema.name, definitions);
  } catch (e) {
    fail(`${channel.topic}: schema ${schema.name} does not parse: ${e.message}`);
    continue;
  }
  const objects = [];
  let bad = 0;
  for (const m of messages) {
    try {
      objects.push(reader.readMessage(m.data));
      ++decodedCount;
    } catch (e) {
      if (bad++ === 0) fail(`${channel.topic}: message ${m.sequence} does not decode: ${e.message}`);
    }
  }
  if (bad) fail(`${channel.topic}: ${bad} of ${messages.length} messages do not decode`);
  if (!channel.metadata.get("qos_profile") && !channel.topic.startsWith("param/")) fail(`${channel.topic}: no qos_profile in the channel metadata`);
  decoded.set(channel.topic, { channel, schema, definitions, objects, logTimes: messages.map((m) => m.logTime) });
  // log_time is the sample's stamp_ns.
  messages.forEach((m, i) => {
    if (objects[i] && objects[i].stamp_ns !== undefined && BigInt(objects[i].stamp_ns) !== m.logTime) {
      if (i === 0 || failures.length < 5) fail(`${channel.topic}: log_time ${m.logTime} is not stamp_ns ${objects[i].stamp_ns}`);
    }
  });
}


// 3b. The Foxglove layout against this file.
let layoutSummary = "";
if (layoutFile) {
  const layout = JSON.parse(fs.readFileSync(layoutFile, "utf8"));
  const channelByTopic = new Map([...indexed.channelsById.values()].map((c) => [c.topic, c]));
  // User scripts: inputs must be channels; the output's fields come from its Output type.
  const scripts = new Map(); // output topic -> {fields: Map(name -> type), run}
  for (const node of Object.values(layout.userNodes ?? {})) {
    const src = node.sourceCode;
    const outType = /type Output = \{([^}]*)\}/.exec(src);
    if (!outType) { fail(`user script ${node.name}: no "type Output = {...}"`); continue; }
    const fields = new Map(outType[1].split(";").map((x) => x.trim()).filter(Boolean).map((x) => {
      const [n, t] = x.split(":").map((y) => y.trim());
      return [n, { name: n, type: t === "number" ? "float64" : t, isComplex: false }];
    }));
    const js = src.replace(/^type .*$/gm, "").replace(/^export const /gm, "const ")
      .replace(/export default function script\(event: \w+\): \w+ \{/, "function script(event) {");
    let mod;
    try {
      mod = new Function(`${js}\nreturn { inputs, output, script };`)();
    } catch (e) {
      fail(`user script ${node.name} does not run as JavaScript once its types are removed: ${e.message}`);
      continue;
    }
    let n = 0, maxPitch = 0;
    for (const t of mod.inputs) {
      const d = decoded.get(t);
      if (!d) { fail(`user script ${node.name}: input ${t} is not a channel of the file`); continue; }
      for (const message of d.objects) {
        const out = mod.script({ topic: t, message });
        for (const [k, f] of fields) {
          if (f.type === "float64" && !Number.isFinite(out[k])) { fail(`user script ${node.name}: ${k} is ${out[k]} for a ${t} message`); break; }
        }
        maxPitch = Math.max(maxPitch, Math.abs(out.pitch_deg ?? 0));
        n++;
      }
    }
    if (maxPitch < 1) fail(`user script ${node.name}: the pitch never exceeds 1 deg (${maxPitch})`);
    scripts.set(mod.output, { fields });
    layoutSummary += `; user script ${node.name} ran on ${n} messages (largest |pitch| ${maxPitch.toFixed(1)} deg)`;
  }
  const resolve = (p, where) => {
    const m = /^((?:\/?[A-Za-z0-9_-]+)(?:\/[A-Za-z0-9_-]*)*)(.*)$/.exec(p);
    if (!m) return fail(`${where}: path ${p} has no topic`);
    const [, topic, rest] = m;
    let fieldsOf;
    if (scripts.has(topic)) {
      const f = scripts.get(topic).fields;
      fieldsOf = (struct) => (struct === null ? [...f.values()] : null);
    } else {
      const d = decoded.get(topic);
      if (!d) return fail(`${where}: topic ${topic} of ${p} is not a decoded channel of the file`);
      const defs = new Map(d.definitions.map((x) => [x.name, x]));
      fieldsOf = (struct) => defs.get(struct ?? d.schema.name)?.definitions;
    }
    let struct = null, field = null;
    const parts = rest.match(/\.@[A-Za-z]+|\.[A-Za-z0-9_]+|\[\d+\]|\{[^}]*\}/g) ?? [];
    if (parts.join("") !== rest) return fail(`${where}: path ${p} is not of the message path syntax this check knows`);
    for (const part of parts) {
      if (part.startsWith(".@")) continue;
      if (part.startsWith("{")) {
        const fm = /^\{([A-Za-z0-9_]+)==("[^"]*"|\d+)\}$/.exec(part);
        if (!fm || !(fieldsOf(struct) ?? []).some((x) => x.name === fm[1])) return fail(`${where}: filter ${part} of ${p} names no field`);
        continue;
      }
      if (part.startsWith("[")) {
        const i = Number(part.slice(1, -1));
        if (!field?.isArray || (field.arrayLengths && i >= field.arrayLengths[0])) return fail(`${where}: ${part} of ${p} is out of the field's bounds`);
        continue;
      }
      field = (fieldsOf(struct) ?? []).find((x) => x.name === part.slice(1));
      if (!field) return fail(`${where}: ${p}: no field ${part.slice(1)}`);
      struct = field.isComplex ? field.type : null;
    }
    return true;
  };
  let paths = 0;
  for (const [id, c] of Object.entries(layout.configById)) {
    if (id.startsWith("Plot!")) {
      for (const s of c.paths) { paths++; resolve(s.value, id); }
      if (c.xAxisVal === "custom") { paths++; resolve(c.xAxisPath.value, id); }
    } else if (id.startsWith("RosOut!")) {
      const ch = channelByTopic.get(c.topicToRender);
      const sc = ch && indexed.schemasById.get(ch.schemaId);
      if (!sc || sc.name !== "foxglove.Log") fail(`${id}: ${c.topicToRender} is not a foxglove.Log channel`);
    }
  }
  // Every panel of the mosaic has a config, and every config is in the mosaic.
  const inMosaic = [];
  const walk = (n) => (typeof n === "string" ? inMosaic.push(n) : (walk(n.first), walk(n.second)));
  walk(layout.layout);
  for (const id of inMosaic) if (!(id in layout.configById)) fail(`layout: panel ${id} has no config`);
  for (const id of Object.keys(layout.configById)) if (!inMosaic.includes(id)) fail(`layout: panel ${id} is not placed`);
  layoutSummary = `; layout ${path.basename(layoutFile)}: ${inMosaic.length} panels, ${paths} message paths resolve` + layoutSummary;
}

if (!csvDir) {
  finish(`${file}: ${indexed.channelsById.size} channels, ${decodedCount} of ${streamMessages.length} messages decoded, ` +
    `${indexed.chunkIndexes.length} chunks, ${attachments.length} attachments, ${metadata.length} metadata records` + layoutSummary);
}

// 4. The CSV export of the same run, cell by cell.

function parseCsv(text) {
  const rows = [];
  let row = [], cell = "", quoted = false, i = 0, any = false;
  while (i < text.length) {
    const ch = text[i];
    if (quoted) {
      if (ch === '"' && text[i + 1] === '"') { cell += '"'; i += 2; continue; }
      if (ch === '"') { quoted = false; i++; continue; }
      cell += ch; i++; continue;
    }
    if (ch === '"') { quoted = true; any = true; i++; continue; }
    if (ch === ",") { row.push(cell); cell = ""; any = true; i++; continue; }
    if (ch === "\n") { row.push(cell); rows.push(row); row = []; cell = ""; any = false; i++; continue; }
    cell += ch; any = true; i++;
  }
  if (any || cell) { row.push(cell); rows.push(row); }
  return rows;
}

function readTable(name) {
  const p = path.join(csvDir, name);
  if (!fs.existsSync(p)) return null;
  const [header, ...rows] = parseCsv(fs.readFileSync(p, "utf8"));
  return { header, rows };
}

const stem = (topic) => topic.replaceAll("/", "_");

// A decoded value and a CSV cell, by the rules of tools/report/csv_export.hpp.
function equal(field, value, cell, enums) {
  if (field.enumType) {
    const name = enums.get(field.enumType)?.get(Number(value)) ?? `UNKNOWN(${value})`;
    return name === cell;
  }
  switch (field.type) {
    case "bool":
      return (value ? "1" : "0") === cell;
    case "float64":
    case "float32": {
      const x = cell === "nan" ? NaN : cell === "inf" ? Infinity : cell === "-inf" ? -Infinity : Number(cell);
      return (Number.isNaN(x) && Number.isNaN(value)) || x === value;
    }
    case "uint8":
    case "char":
      if (field.name === "saturated_axis" || field.type === "char") return (value === 0 ? "" : String.fromCharCode(value)) === cell;
      return String(value) === cell;
    case "string":
      return value === cell;
    default:
      return String(value) === cell; // integers, bigint for 64-bit
  }
}

// One message as CSV columns: [name, field, value]; nested sequences into children[field].
function flatten(obj, structName, defsByName, prefixRow, children, parentKey) {
  const out = [];
  const def = defsByName.get(structName);
  for (const f of def.definitions) {
    if (f.isConstant) continue;
    const v = obj[f.name];
    if (f.isComplex && f.isArray) {
      out.push([`${f.name}_count`, { type: "uint64", name: `${f.name}_count` }, BigInt(v.length)]);
      v.forEach((element, i) => {
        const row = [
          ["parent_seq", { type: "uint64" }, parentKey.seq],
          ["parent_stamp_ns", { type: "uint64" }, parentKey.stamp],
          ["index", { type: "uint64" }, BigInt(i)],
          ...flatten(element, f.type, defsByName, "", null, parentKey),
        ];
        (children[f.name] ??= []).push(row);
      });
    } else if (f.isArray) {
      if (f.arrayLengths) {
        Array.from(v).forEach((x, i) => out.push([`${f.name}_${i}`, f, x]));
      } else {
        // A sequence of strings or numbers: a count, and a child table with one "value" column.
        out.push([`${f.name}_count`, { type: "uint64", name: `${f.name}_count` }, BigInt(v.length)]);
        Array.from(v).forEach((x, i) => {
          (children[f.name] ??= []).push([
            ["parent_seq", { type: "uint64" }, parentKey.seq],
            ["parent_stamp_ns", { type: "uint64" }, parentKey.stamp],
            ["index", { type: "uint64" }, BigInt(i)],
            ["value", f, x],
          ]);
        });
      }
    } else if (f.isComplex) {
      out.push(...flatten(v, f.type, defsByName, "", children, parentKey).map(([n, ff, x]) => [`${f.name}_${n}`, ff, x]));
    } else {
      out.push([f.name, f, v]);
    }
  }
  return out;
}

// Columns of a message that the CSV export leaves out by design: solve_time_ns in a lockstep
// recording (wall time; the MCAP export writes it as 0 there).
function leftOutByDesign(name, field, value, header) {
  if (name === "solve_time_ns" && header.includes("recv_ns")) return BigInt(value) === 0n ? true : "solve_time_ns is not 0 in a lockstep export";
  return false;
}

// CSV rows in the MCAP's order: by stamp_ns, recording order among equal stamps.
function sortedRows(table, stampColumn) {
  const k = table.header.indexOf(stampColumn);
  return table.rows.map((r, i) => [r, i]).sort((a, b) => {
    const x = BigInt(a[0][k]), y = BigInt(b[0][k]);
    return x < y ? -1 : x > y ? 1 : a[1] - b[1];
  }).map(([r]) => r);
}

let compared = 0, cells = 0, tables = 0;
const csvFiles = new Set(fs.readdirSync(csvDir).filter((f) => f.endsWith(".csv")));
function compareTable(tableName, table, rows, topic) {
  tables++;
  csvFiles.delete(tableName);
  const sorted = sortedRows(table, table.header.includes("stamp_ns") ? "stamp_ns" : "parent_stamp_ns");
  if (sorted.length !== rows.length) {
    fail(`${tableName}: ${sorted.length} CSV rows, ${rows.length} messages in the MCAP file`);
    return;
  }
  const enums = enumsOf(decoded.get(topic).definitions);
  const skip = new Set(["recv_ns"]); // the recorder's receive time: not part of the sample
  for (let i = 0; i < rows.length; i++) {
    const byName = new Map(rows[i].map(([n, f, v]) => [n, [f, v]]));
    for (let c = 0; c < table.header.length; c++) {
      const col = table.header[c];
      if (skip.has(col)) continue;
      const got = byName.get(col);
      if (!got) {
        fail(`${tableName}: column ${col} is not a field of the decoded message`);
        return;
      }
      cells++;
      if (!equal(got[0], got[1], sorted[i][c], enums)) {
        fail(`${tableName} row ${i + 1}: ${col} is ${sorted[i][c]} in the CSV, ${String(got[1])} decoded`);
      }
    }
    for (const [n, [f, v]] of byName) {
      if (table.header.includes(n)) continue;
      const why = leftOutByDesign(n, f, v, table.header);
      if (why === true) continue;
      fail(`${tableName}: field ${n} of the decoded message is not in the CSV${why ? ": " + why : ""}`);
      return;
    }
    compared++;
  }
}

function enumsOf(definitions) {
  const m = new Map();
  for (const d of definitions) {
    if (d.aggregatedKind === "module" && d.definitions.every((x) => x.isConstant)) {
      m.set(d.name, new Map(d.definitions.map((x) => [Number(x.value), x.name])));
    }
  }
  return m;
}

let topicsCompared = 0;
for (const [topic, d] of decoded) {
  const main = readTable(`${stem(topic)}.csv`);
  if (!main) {
    if (!topic.startsWith("param/")) fail(`${topic}: no ${stem(topic)}.csv in ${csvDir}`);
    continue; // the CSV export has no flattener for the parameter service's types
  }
  topicsCompared++;
  const defsByName = new Map(d.definitions.map((x) => [x.name, x]));
  const children = {};
  const rows = d.objects.map((o) => flatten(o, d.schema.name, defsByName, "", children, { seq: BigInt(o.seq), stamp: BigInt(o.stamp_ns) }));
  compareTable(`${stem(topic)}.csv`, main, rows, topic);
  // Child tables: every nested sequence has one, header row even when empty.
  const def = defsByName.get(d.schema.name);
  for (const f of def.definitions) {
    if (!f.isArray || f.arrayLengths) continue;
    const name = `${stem(topic)}_${f.name}.csv`;
    const t = readTable(name);
    if (!t) {
      fail(`${topic}: no ${name}`);
      continue;
    }
    compareTable(name, t, children[f.name] ?? [], topic);
  }
}
for (const f of csvFiles) fail(`${f}: a CSV file without a channel in the MCAP file`);

finish(`${file}: ${indexed.channelsById.size} channels, ${decodedCount} of ${streamMessages.length} messages decoded; ` +
  `${topicsCompared} topics (${tables} CSV files) agree with ${csvDir}: ${compared} rows, ${cells} cells` + layoutSummary);
