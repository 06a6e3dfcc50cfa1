#!/usr/bin/env node
// An independent check of an MCAP file: reads it with @mcap/core (Foxglove's TypeScript library),
// once with McapIndexedReader (summary + chunk index, CRCs checked) and once with McapStreamReader
// (front to back, CRCs checked), and prints one line of JSON:
//
//   {"indexed":{profile, library, channels:[{topic, schemaName, schemaEncoding, messageEncoding,
//     metadata}] (by topic), statisticsMessageCount, statisticsChannelCounts:{topic: n},
//     chunkCount, messages:{topic: {count, payloadCrc}}},
//    "stream":{profile, library, channels:[...], messages:{topic: {count, payloadCrc}}}}
//
// payloadCrc is the CRC-32 of the topic's payloads concatenated in read order (log-time order for
// the indexed reader, file order for the stream reader), so a caller can check payload bytes.
// Keys are emitted in a fixed order so callers may compare the text. On any error: prints
// {"error": "..."} and exits with 1. Usage: node mcap_check.mjs FILE.mcap
import { open } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileReadable } from "./file_readable.mjs";

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let b = 0; b < 256; b++) {
    let c = b;
    for (let k = 0; k < 8; k++) c = c & 1 ? (c >>> 1) ^ 0xedb88320 : c >>> 1;
    t[b] = c >>> 0;
  }
  return t;
})();

// Incremental CRC-32 (zlib polynomial): state starts at 0xffffffff, value = ~state.
function crcUpdate(state, bytes) {
  let c = state;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return c >>> 0;
}

const byKey = (a, b) => (a < b ? -1 : a > b ? 1 : 0);
const sortedObject = (entries) => Object.fromEntries([...entries].sort(([a], [b]) => byKey(a, b)));

function describeChannels(channels, schemas) {
  return [...channels.values()]
    .map((c) => {
      const schema = schemas.get(c.schemaId);
      return {
        topic: c.topic,
        schemaName: schema ? schema.name : "",
        schemaEncoding: schema ? schema.encoding : "",
        messageEncoding: c.messageEncoding,
        metadata: sortedObject(c.metadata.entries()),
      };
    })
    .sort((a, b) => byKey(a.topic, b.topic));
}

// Per-topic message counts and payload CRCs; every channel listed, silent ones with count 0.
class MessageTally {
  constructor() {
    this.byChannel = new Map();
  }
  add(message) {
    const t = this.byChannel.get(message.channelId) ?? { count: 0, crc: 0xffffffff };
    t.count += 1;
    t.crc = crcUpdate(t.crc, message.data);
    this.byChannel.set(message.channelId, t);
  }
  describe(channels) {
    const out = [];
    for (const [id, c] of channels) {
      const t = this.byChannel.get(id);
      out.push([c.topic, { count: t ? t.count : 0, payloadCrc: t ? (~t.crc >>> 0) : 0 }]);
    }
    for (const id of this.byChannel.keys())
      if (!channels.has(id)) throw new Error(`message on channel ${id}, which has no Channel record`);
    return sortedObject(out);
  }
}

async function readIndexed(handle, size) {
  const reader = await McapIndexedReader.Initialize({ readable: new FileReadable(handle, size) });
  const tally = new MessageTally();
  for await (const message of reader.readMessages({ validateCrcs: true })) tally.add(message);
  const topicOf = (id) => reader.channelsById.get(id)?.topic ?? `#${id}`;
  const stats = reader.statistics;
  return {
    profile: reader.header.profile,
    library: reader.header.library,
    channels: describeChannels(reader.channelsById, reader.schemasById),
    statisticsMessageCount: stats ? Number(stats.messageCount) : -1,
    statisticsChannelCounts: stats
      ? sortedObject([...stats.channelMessageCounts].map(([id, n]) => [topicOf(id), Number(n)]))
      : {},
    chunkCount: reader.chunkIndexes.length,
    messages: tally.describe(reader.channelsById),
  };
}

async function readStream(handle, size) {
  const reader = new McapStreamReader({ validateCrcs: true });
  const schemas = new Map();
  const channels = new Map();
  const tally = new MessageTally();
  let header;
  const piece = new Uint8Array(1 << 16);
  for (let offset = 0; offset < size; ) {
    const { bytesRead } = await handle.read(piece, 0, piece.length, offset);
    if (bytesRead === 0) break;
    offset += bytesRead;
    reader.append(piece.slice(0, bytesRead));
    for (let record; (record = reader.nextRecord()); ) {
      if (record.type === "Header") header = record;
      else if (record.type === "Schema") schemas.set(record.id, record);
      else if (record.type === "Channel") channels.set(record.id, record);
      else if (record.type === "Message") tally.add(record);
    }
  }
  if (!reader.done()) throw new Error(`stream reader: the file ended before a complete MCAP (${reader.bytesRemaining()} bytes unparsed)`);
  return {
    profile: header?.profile ?? null,
    library: header?.library ?? null,
    channels: describeChannels(channels, schemas),
    messages: tally.describe(channels),
  };
}

async function main() {
  const path = process.argv[2];
  if (!path) throw new Error("usage: node mcap_check.mjs FILE.mcap");
  const handle = await open(path, "r");
  try {
    const { size } = await handle.stat();
    const indexed = await readIndexed(handle, size);
    const stream = await readStream(handle, size);
    process.stdout.write(JSON.stringify({ indexed, stream }) + "\n");
  } finally {
    await handle.close();
  }
}

main().catch((error) => {
  process.stdout.write(JSON.stringify({ error: String(error?.message ?? error) }) + "\n");
  process.exit(1);
});
