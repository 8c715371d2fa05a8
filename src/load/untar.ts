/**
 * Tar archives (`models.tar`, or `models.tar.gz` once gunzip has run: how datasets and course
 * folders are often packed): the first `.off` (or `.off.gz`) file inside is read. POSIX ustar, with
 * its name prefix, PAX extended headers and GNU long names (for paths over 100 bytes); every
 * header's checksum is checked, so a damaged or cut archive says so instead of feeding the parse
 * garbage. Pure: runs in workers, pages and Node.
 */

import { firstModel } from './archive-entry';

const BLOCK = 512;
const utf8 = new TextDecoder();

/** One regular file of the archive, with its full name. */
export interface TarEntry {
  name: string;
  start: number;
  size: number;
}

/** The archive's regular files, in order. Throws an Error with a plain message. */
export function tarEntries(bytes: Uint8Array): TarEntry[] {
  const entries: TarEntry[] = [];
  let longName: string | null = null;
  for (let p = 0, n = 0; p + BLOCK <= bytes.length; n++) {
    const h = bytes.subarray(p, p + BLOCK);
    if (h.every((b) => b === 0)) break; // the end: two zero blocks (one is enough to stop)
    if (checksum(h) !== octal(h, 148, 8)) throw damaged(`the header of its file ${n + 1} is damaged`);
    const size = sizeOf(h);
    const type = String.fromCharCode(h[156]);
    const start = p + BLOCK;
    if (start + size > bytes.length) throw damaged(`its file ${n + 1} is cut short`);
    const data = bytes.subarray(start, start + size);
    if (type === 'L') longName = text(data, 0, size); // GNU: the next entry's name
    else if (type === 'x') longName = paxPath(data) ?? longName; // PAX: the next entry's keywords
    else if (type === '0' || type === '\0' || type === '7') {
      const prefix = text(h, 345, 155);
      const name = longName ?? (prefix ? `${prefix}/${text(h, 0, 100)}` : text(h, 0, 100));
      entries.push({ name, start, size });
      longName = null;
    } else if (type !== 'g') longName = null; // folders, links, devices: not files; a global header changes no name
    p = start + Math.ceil(size / BLOCK) * BLOCK;
  }
  return entries;
}

/** The first `.off` file of the archive (see firstModel): its bytes, its name, and how many `.off` files it holds. */
export function untarOff(bytes: Uint8Array): { bytes: ArrayBuffer; name: string; offFiles: number } {
  const { entry: e, offFiles } = firstModel('tar', tarEntries(bytes));
  return { bytes: bytes.slice(e.start, e.start + e.size).buffer, name: e.name, offFiles };
}

function damaged(why: string): Error {
  return new Error(`the tar archive is damaged or cut short: ${why}`);
}

/** A NUL-terminated (or full) field as text. */
function text(b: Uint8Array, at: number, len: number): string {
  let end = at;
  while (end < at + len && end < b.length && b[end] !== 0) end++;
  return utf8.decode(b.subarray(at, end));
}

function octal(b: Uint8Array, at: number, len: number): number {
  const s = text(b, at, len).trim();
  return /^[0-7]+$/.test(s) ? parseInt(s, 8) : -1;
}

/** The size field: octal, or for 8 GiB and more GNU's base-256 (its first byte's top bit set). */
function sizeOf(h: Uint8Array): number {
  if (h[124] & 0x80) {
    let v = h[124] & 0x7f;
    for (let i = 125; i < 136; i++) v = v * 256 + h[i];
    return v;
  }
  return Math.max(0, octal(h, 124, 12));
}

/** The header's bytes summed with its checksum field read as spaces (POSIX). */
function checksum(h: Uint8Array): number {
  let s = 8 * 0x20;
  for (let i = 0; i < BLOCK; i++) if (i < 148 || i >= 156) s += h[i];
  return s;
}

/** The `path` keyword of a PAX extended header: records "LEN key=value\n". */
function paxPath(data: Uint8Array): string | null {
  let path: string | null = null;
  for (let p = 0; p < data.length; ) {
    let q = p;
    while (q < data.length && data[q] !== 0x20) q++;
    const len = parseInt(text(data, p, q - p), 10);
    if (!(len > 0)) break;
    const record = utf8.decode(data.subarray(q + 1, p + len - 1));
    const eq = record.indexOf('=');
    if (record.slice(0, eq) === 'path') path = record.slice(eq + 1);
    p += len;
  }
  return path;
}
