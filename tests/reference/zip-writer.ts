import { deflateRawSync } from 'node:zlib';

/**
 * A minimal ZIP writer for tests, laid out from PKWARE's APPNOTE (4.3.7 local header, 4.3.12
 * central directory, 4.3.16 end record), with Node's zlib for the deflate stream: the archives it
 * writes are read by the app's own reader (src/load/unzip.ts), which it shares no code with.
 * The CRC is left 0 (the reader, like a browser's, does not check it).
 */
export function zipOf(entries: { name: string | Uint8Array; data: Uint8Array; store?: boolean; utf8?: boolean; extra?: Buffer }[]): Buffer {
  const parts: Buffer[] = [];
  const dir: Buffer[] = [];
  let offset = 0;
  for (const e of entries) {
    // a name given as bytes is written as they are; bit 11 (UTF-8 names) is set unless utf8 is false
    const name = typeof e.name === 'string' ? Buffer.from(e.name, 'utf8') : Buffer.from(e.name);
    const flags = e.utf8 === false ? 0 : 0x800;
    const extra = e.extra ?? Buffer.alloc(0);
    const body = e.store ? Buffer.from(e.data) : deflateRawSync(e.data);
    const method = e.store ? 0 : 8;
    const local = Buffer.alloc(30);
    local.writeUInt32LE(0x04034b50, 0);
    local.writeUInt16LE(20, 4);
    local.writeUInt16LE(flags, 6);
    local.writeUInt16LE(method, 8);
    local.writeUInt32LE(body.length, 18);
    local.writeUInt32LE(e.data.length, 22);
    local.writeUInt16LE(name.length, 26);
    local.writeUInt16LE(extra.length, 28);
    const central = Buffer.alloc(46);
    central.writeUInt32LE(0x02014b50, 0);
    central.writeUInt16LE(20, 4);
    central.writeUInt16LE(20, 6);
    central.writeUInt16LE(flags, 8);
    central.writeUInt16LE(method, 10);
    central.writeUInt32LE(body.length, 20);
    central.writeUInt32LE(e.data.length, 24);
    central.writeUInt16LE(name.length, 28);
    central.writeUInt16LE(extra.length, 30);
    central.writeUInt32LE(offset, 42);
    parts.push(local, name, extra, body);
    dir.push(central, name, extra);
    offset += local.length + name.length + extra.length + body.length;
  }
  const size = dir.reduce((n, b) => n + b.length, 0);
  const end = Buffer.alloc(22);
  end.writeUInt32LE(0x06054b50, 0);
  end.writeUInt16LE(entries.length, 8);
  end.writeUInt16LE(entries.length, 10);
  end.writeUInt32LE(size, 12);
  end.writeUInt32LE(offset, 16);
  return Buffer.concat([...parts, ...dir, end]);
}
