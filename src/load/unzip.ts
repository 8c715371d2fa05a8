/**
 * ZIP archives (`bunny.zip`, as course pages and model sites hand out models): the load takes the
 * first `.off` (or `.off.gz`) file inside and reads it as if it had been given alone. Entries that
 * are stored or deflated (what every zip tool writes by default) are read, the latter with the
 * platform's DecompressionStream('deflate-raw'), ZIP64 included; an encrypted entry, or one
 * compressed another way, gets a message that says to extract it first. Pure but for that stream:
 * runs in workers, pages and Node.
 */

import { firstModel } from './archive-entry';

const EOCD = 0x06054b50;
const ZIP64_LOCATOR = 0x07064b50;
const ZIP64_EOCD = 0x06064b50;
const CENTRAL = 0x02014b50;
const LOCAL = 0x04034b50;

/** One file of the archive, as its central directory describes it. */
export interface ZipEntry {
  name: string;
  method: number;
  encrypted: boolean;
  compressedSize: number;
  size: number;
  localOffset: number;
}

/** The archive's files, in the central directory's order (folders left out). Throws an Error with a plain message. */
export function zipEntries(bytes: Uint8Array): ZipEntry[] {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const end = findEnd(v);
  let count = v.getUint16(end + 10, true);
  let dirOffset = v.getUint32(end + 16, true);
  if (count === 0xffff || dirOffset === 0xffffffff) {
    const loc = end - 20;
    if (loc < 0 || v.getUint32(loc, true) !== ZIP64_LOCATOR) throw damaged('its ZIP64 end record is missing');
    const z = u64(v, loc + 8);
    if (z + 56 > bytes.length || v.getUint32(z, true) !== ZIP64_EOCD) throw damaged('its ZIP64 end record is not where it says');
    count = u64(v, z + 32);
    dirOffset = u64(v, z + 48);
  }
  const entries: ZipEntry[] = [];
  let p = dirOffset;
  for (let i = 0; i < count; i++) {
    if (p + 46 > bytes.length || v.getUint32(p, true) !== CENTRAL) throw damaged('its list of files is cut short');
    const flags = v.getUint16(p + 8, true);
    const nameLen = v.getUint16(p + 28, true), extraLen = v.getUint16(p + 30, true), commentLen = v.getUint16(p + 32, true);
    const e: ZipEntry = {
      name: entryName(v, bytes.subarray(p + 46, p + 46 + nameLen), flags, p + 46 + nameLen, extraLen),
      method: v.getUint16(p + 10, true),
      encrypted: (flags & 1) !== 0,
      compressedSize: v.getUint32(p + 20, true),
      size: v.getUint32(p + 24, true),
      localOffset: v.getUint32(p + 42, true),
    };
    zip64Sizes(v, p + 46 + nameLen, extraLen, e);
    if (!e.name.endsWith('/')) entries.push(e);
    p += 46 + nameLen + extraLen + commentLen;
  }
  return entries;
}

/** The first `.off` file in the archive (see firstModel), unpacked: its bytes, its name, and how many `.off` files the archive holds. */
export async function unzipOff(bytes: Uint8Array): Promise<{ bytes: ArrayBuffer; name: string; offFiles: number }> {
  const { entry: e, offFiles } = firstModel('ZIP', zipEntries(bytes));
  if (e.encrypted) throw new Error(`${e.name} in the ZIP archive is encrypted: extract it with its password, then open the .off`);
  if (e.method !== 0 && e.method !== 8) throw new Error(`${e.name} in the ZIP archive is compressed with method ${e.method} (${METHODS[e.method] ?? 'not deflate'}), which a browser cannot read: extract it first, then open the .off`);
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const h = e.localOffset;
  if (h + 30 > bytes.length || v.getUint32(h, true) !== LOCAL) throw damaged(`${e.name} is not where its list of files says`);
  const start = h + 30 + v.getUint16(h + 26, true) + v.getUint16(h + 28, true);
  if (start + e.compressedSize > bytes.length) throw damaged(`${e.name} is cut short`);
  const data = bytes.subarray(start, start + e.compressedSize);
  const out = e.method === 0 ? data.slice().buffer : await inflateRaw(data, e.name);
  if (out.byteLength !== e.size) throw damaged(`${e.name} unpacks to ${out.byteLength} bytes, not the ${e.size} its list of files says`);
  return { bytes: out, name: e.name, offFiles };
}

const METHODS: Record<number, string> = { 9: 'Deflate64', 12: 'bzip2', 14: 'LZMA', 93: 'Zstandard', 95: 'XZ', 99: 'AES encryption' };

function damaged(why: string): Error {
  return new Error(`the ZIP archive is damaged or cut short: ${why}`);
}

/** The end of central directory record: the last 22 bytes, unless the archive has a comment (at most 65535 bytes). */
function findEnd(v: DataView): number {
  for (let p = v.byteLength - 22; p >= Math.max(0, v.byteLength - 22 - 0xffff); p--) {
    if (v.getUint32(p, true) === EOCD) return p;
  }
  throw damaged('its end record is missing');
}

/** ZIP64's extra field (tag 1) holds, in this order, the sizes and offset whose 32-bit fields are all ones. */
function zip64Sizes(v: DataView, p: number, len: number, e: ZipEntry): void {
  for (const end = p + len; p + 4 <= end; ) {
    const tag = v.getUint16(p, true), size = v.getUint16(p + 2, true);
    if (tag === 1) {
      let q = p + 4;
      if (e.size === 0xffffffff) { e.size = u64(v, q); q += 8; }
      if (e.compressedSize === 0xffffffff) { e.compressedSize = u64(v, q); q += 8; }
      if (e.localOffset === 0xffffffff) e.localOffset = u64(v, q);
      return;
    }
    p += 4 + size;
  }
}

/** IBM code page 437's characters 0x80 to 0xFF (its first half is ASCII). */
const CP437 = 'ÇüéâäàåçêëèïîìÄÅÉæÆôöòûùÿÖÜ¢£¥₧ƒáíóúñÑªº¿⌐¬½¼¡«»░▒▓│┤╡╢╖╕╣║╗╝╜╛┐└┴┬├─┼╞╟╚╔╩╦╠═╬╧╨╤╥╙╘╒╓╫╪┘┌█▄▌▐▀αßΓπΣσµτΦΘΩδ∞φε∩≡±≥≤⌠⌡÷≈°∙·√ⁿ²■ ';

const utf8 = new TextDecoder('utf-8', { fatal: true });
/** For names said to be UTF-8: a broken byte shows as U+FFFD. */
const utf8Said = new TextDecoder();

/**
 * An entry's name. APPNOTE 4.4.4: UTF-8 when general-purpose bit 11 says so, else IBM code page 437,
 * unless Info-ZIP's Unicode path field (0x7075) holds it in UTF-8. Many writers (macOS's Archive
 * Utility among them) put UTF-8 there without the bit (the Unicode field's CRC of the name it
 * replaces is not checked: a name is shown, nothing is read by it): a name that reads as UTF-8 is taken as such
 * (code page 437 text seldom does: its accented letters are single bytes above 0x7F), as 7-Zip and
 * libarchive do; the rest is read as code page 437.
 */
function entryName(v: DataView, raw: Uint8Array, flags: number, extra: number, extraLen: number): string {
  if (flags & 0x800) return utf8Said.decode(raw);
  for (let q = extra, end = extra + extraLen; q + 4 <= end; q += 4 + v.getUint16(q + 2, true)) {
    const size = v.getUint16(q + 2, true);
    // tag, size, version 1, the CRC-32 of the name it replaces, the UTF-8 name
    if (v.getUint16(q, true) === 0x7075 && size > 5 && v.getUint8(q + 4) === 1 && q + 4 + size <= end) {
      return utf8Said.decode(new Uint8Array(v.buffer, v.byteOffset + q + 9, size - 5));
    }
  }
  try {
    return utf8.decode(raw);
  } catch {
    let s = '';
    for (const b of raw) s += b < 0x80 ? String.fromCharCode(b) : CP437[b - 0x80];
    return s;
  }
}

function u64(v: DataView, p: number): number {
  return v.getUint32(p, true) + v.getUint32(p + 4, true) * 2 ** 32;
}

async function inflateRaw(data: Uint8Array, name: string): Promise<ArrayBuffer> {
  if (typeof DecompressionStream === 'undefined') throw new Error(`${name} is in a ZIP archive, and this browser cannot unpack it: extract it first`);
  try {
    const stream = new Blob([data as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new DecompressionStream('deflate-raw'));
    return await new Response(stream).arrayBuffer();
  } catch (e) {
    throw damaged(`${name} could not be unpacked (${(e as Error).message || e})`);
  }
}
