#!/usr/bin/env node
// Writes a known MCAP file with @mcap/core's McapWriter (Foxglove's TypeScript library), so tests
// can check that curvetrack's readers accept another writer's files, CRCs included.
// Usage: node mcap_write_sample.mjs OUT.mcap MESSAGES
// Content: profile "", library "mcap_write_sample"; schema 1 "pkg::msg::A" (omgidl, "struct A {};");
// channels "/a" (metadata {"k": "v"}) and "/b"; message i on "/a" when i % 3 == 0 else "/b",
// sequence i, logTime = publishTime = 1000 + 10 i, data = (i * 7 + k) & 0xff for k < i % 50.
// Uncompressed chunks of 4096 bytes, statistics, summary offsets.
import { open } from "node:fs/promises";
import { McapWriter } from "@mcap/core";

class FileWritable {
  constructor(handle) {
    this.handle = handle;
    this.offset = 0n;
  }
  async write(buffer) {
    await this.handle.write(buffer);
    this.offset += BigInt(buffer.byteLength);
  }
  position() {
    return this.offset;
  }
}

async function main() {
  const [path, countText] = process.argv.slice(2);
  const count = Number(countText);
  if (!path || !Number.isInteger(count) || count < 0) throw new Error("usage: node mcap_write_sample.mjs OUT.mcap MESSAGES");
  const handle = await open(path, "w");
  try {
    const writer = new McapWriter({ writable: new FileWritable(handle), chunkSize: 4096 });
    await writer.start({ profile: "", library: "mcap_write_sample" });
    const schemaId = await writer.registerSchema({
      name: "pkg::msg::A",
      encoding: "omgidl",
      data: new TextEncoder().encode("struct A {};"),
    });
    const a = await writer.registerChannel({ schemaId, topic: "/a", messageEncoding: "cdr", metadata: new Map([["k", "v"]]) });
    const b = await writer.registerChannel({ schemaId, topic: "/b", messageEncoding: "cdr", metadata: new Map() });
    for (let i = 0; i < count; i++) {
      const data = new Uint8Array(i % 50);
      for (let k = 0; k < data.length; k++) data[k] = (i * 7 + k) & 0xff;
      const time = BigInt(1000 + 10 * i);
      await writer.addMessage({ channelId: i % 3 === 0 ? a : b, sequence: i, logTime: time, publishTime: time, data });
    }
    await writer.end();
  } finally {
    await handle.close();
  }
}

main().catch((error) => {
  process.stderr.write(`mcap_write_sample: ${error?.message ?? error}\n`);
  process.exit(1);
});
