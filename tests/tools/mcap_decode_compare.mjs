#!/usr/bin/env node
// Decodes every message of two MCAP files with Foxglove's schema-driven libraries, each file with
// the library of its schemas' encoding, and compares them topic by topic, message by message
// (log-time order), field for field:
//   ros2msg  @foxglove/rosmsg (the .msg parser, ROS 2 grammar) + @foxglove/rosmsg2-serialization
//   omgidl   @foxglove/omgidl-parser + @foxglove/omgidl-serialization
// Neither shares code with curvetrack's decoder; the schemas come from the files only. Prints one
// line of JSON:
//
//   {"files":[{encodings:[...], profile}, {...}], "topics":{topic: {count, leaves}},
//    "trailingBytes":["file topic #k: n bytes left unread", ...], "differences":["topic #k field: a != b", ...]}
//
// leaves: the number of scalar values compared per message (summed over the topic's messages).
// Exits 0 if both files hold the same topics with the same decoded messages, 1 otherwise (on any
// error: {"error": "..."}). Usage: node mcap_decode_compare.mjs A.mcap B.mcap
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { parse as parseMsg } from "@foxglove/rosmsg";
import { MessageReader as Ros2Reader } from "@foxglove/rosmsg2-serialization";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader as IdlReader } from "@foxglove/omgidl-serialization";
import { FileReadable } from "./file_readable.mjs";

// A decoder for one schema: (payload) -> {value, trailing}.
function decoderFor(schema) {
  const text = new TextDecoder().decode(schema.data);
  if (schema.encoding === "ros2msg") {
    const reader = new Ros2Reader(parseMsg(text, { ros2: true }));
    // Bytes the schema leaves unread, less the padding that ends an RTPS payload on a multiple of
    // 4 bytes: what remains means the schema does not describe the payload whole.
    return (data) => {
      const value = reader.readMessage(data);
      const consumed = reader.lastReadByteLength();
      const padded = Math.ceil(consumed / 4) * 4;
      return { value, trailing: reader.lastReadHadTrailingBytes() && data.byteLength !== padded ? data.byteLength - consumed : 0 };
    };
  }
  if (schema.encoding === "omgidl") {
    const reader = new IdlReader(schema.name, parseIDL(text));
    return (data) => ({ value: reader.readMessage(data), trailing: 0 });
  }
  throw new Error(`schema ${schema.name}: encoding '${schema.encoding}' is neither ros2msg nor omgidl`);
}

// Typed arrays and arrays to plain arrays, so that the two libraries' containers compare.
function plain(v) {
  if (ArrayBuffer.isView(v)) return Array.from(v);
  if (Array.isArray(v)) return v.map(plain);
  if (v !== null && typeof v === "object") return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, plain(x)]));
  return v;
}

const show = (v) => (typeof v === "bigint" ? `${v}n` : JSON.stringify(v));

// Compares a and b; returns the number of leaves, pushing "path: a != b" for each difference.
function compare(a, b, path, out) {
  if (Array.isArray(a) || Array.isArray(b)) {
    if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) {
      out.push(`${path}: ${Array.isArray(a) ? a.length + " items" : show(a)} != ${Array.isArray(b) ? b.length + " items" : show(b)}`);
      return 0;
    }
    return a.reduce((n, x, i) => n + compare(x, b[i], `${path}[${i}]`, out), 0);
  }
  const isObject = (v) => v !== null && typeof v === "object";
  if (isObject(a) || isObject(b)) {
    if (!isObject(a) || !isObject(b)) {
      out.push(`${path}: ${show(a)} != ${show(b)}`);
      return 0;
    }
    const keys = [...Object.keys(a)];
    const bKeys = Object.keys(b);
    if (keys.join(",") !== bKeys.join(",")) out.push(`${path}: fields [${keys}] != [${bKeys}]`);
    return keys.reduce((n, k) => n + (k in b ? compare(a[k], b[k], path ? `${path}.${k}` : k, out) : 0), 0);
  }
  if (!Object.is(a, b)) out.push(`${path}: ${show(a)} != ${show(b)}`);
  return 1;
}

async function decodeFile(path) {
  const handle = await open(path, "r");
  try {
    const { size } = await handle.stat();
    const reader = await McapIndexedReader.Initialize({ readable: new FileReadable(handle, size) });
    const decoders = new Map();
    for (const [id, channel] of reader.channelsById) {
      const schema = reader.schemasById.get(channel.schemaId);
      if (!schema) throw new Error(`${path}: channel ${channel.topic} has no schema`);
      if (channel.messageEncoding !== "cdr") throw new Error(`${path}: channel ${channel.topic} is not cdr`);
      decoders.set(id, { topic: channel.topic, decode: decoderFor(schema) });
    }
    const byTopic = new Map();
    const trailing = [];
    for await (const message of reader.readMessages({ validateCrcs: true })) {
      const d = decoders.get(message.channelId);
      const list = byTopic.get(d.topic) ?? [];
      const { value, trailing: extra } = d.decode(message.data);
      if (extra) trailing.push(`${path} ${d.topic} #${list.length}: ${extra} bytes left unread`);
      list.push(plain(value));
      byTopic.set(d.topic, list);
    }
    for (const d of decoders.values()) if (!byTopic.has(d.topic)) byTopic.set(d.topic, []);
    const encodings = [...new Set([...reader.schemasById.values()].map((s) => s.encoding))].sort();
    return { byTopic, trailing, info: { encodings, profile: reader.header.profile } };
  } finally {
    await handle.close();
  }
}

async function main() {
  const [a, b] = process.argv.slice(2);
  if (!a || !b) throw new Error("usage: node mcap_decode_compare.mjs A.mcap B.mcap");
  const left = await decodeFile(a);
  const right = await decodeFile(b);
  const differences = [];
  const topics = {};
  const names = [...new Set([...left.byTopic.keys(), ...right.byTopic.keys()])].sort();
  for (const topic of names) {
    const x = left.byTopic.get(topic);
    const y = right.byTopic.get(topic);
    if (!x || !y) {
      differences.push(`${topic}: only in ${x ? a : b}`);
      continue;
    }
    if (x.length !== y.length) differences.push(`${topic}: ${x.length} messages != ${y.length}`);
    let leaves = 0;
    for (let k = 0; k < Math.min(x.length, y.length); k++) {
      const found = [];
      leaves += compare(x[k], y[k], "", found);
      differences.push(...found.map((d) => `${topic} #${k} ${d}`));
    }
    topics[topic] = { count: Math.min(x.length, y.length), leaves };
  }
  const trailingBytes = [...left.trailing, ...right.trailing];
  const result = { files: [left.info, right.info], topics, trailingBytes, differences: differences.slice(0, 50) };
  process.stdout.write(JSON.stringify(result) + "\n");
  if (differences.length > 0 || trailingBytes.length > 0) process.exit(1);
}

main().catch((error) => {
  process.stdout.write(JSON.stringify({ error: String(error?.stack ?? error?.message ?? error) }) + "\n");
  process.exit(1);
});
