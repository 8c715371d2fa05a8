/**
 * Whether a file's bytes are a compressed file or an archive rather than OFF text: gzip (`1f 8b`),
 * ZIP (a local file header `PK\3\4`, or an empty archive's end record `PK\5\6`) or tar (POSIX's
 * `ustar` magic at offset 257, GNU's too). The loads unpack these (load/unpack.ts); parseOff, handed
 * one, says what it is.
 */
export type PackedKind = 'gzip' | 'ZIP' | 'tar';

export function packedKind(bytes: Uint8Array): PackedKind | null {
  if (bytes.length >= 2 && bytes[0] === 0x1f && bytes[1] === 0x8b) return 'gzip';
  if (bytes.length >= 4 && bytes[0] === 0x50 && bytes[1] === 0x4b && ((bytes[2] === 3 && bytes[3] === 4) || (bytes[2] === 5 && bytes[3] === 6))) return 'ZIP';
  if (bytes.length >= 512 && String.fromCharCode(...bytes.subarray(257, 262)) === 'ustar') return 'tar';
  return null;
}
