// A random-access view of a file for @mcap/core's McapIndexedReader (its IReadable interface),
// shared by the MCAP checks in this folder. A short read is an error, never a silently truncated
// record.
export class FileReadable {
  constructor(handle, size) {
    this.handle = handle;
    this.fileSize = size;
  }
  async size() {
    return BigInt(this.fileSize);
  }
  async read(offset, length) {
    const n = Number(length);
    const buffer = new Uint8Array(n);
    const { bytesRead } = await this.handle.read(buffer, 0, n, Number(offset));
    if (bytesRead !== n) throw new Error(`short read: ${bytesRead} of ${n} bytes at offset ${offset}`);
    return buffer;
  }
}
