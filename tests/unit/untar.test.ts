import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { gunzipSync } from 'node:zlib';
import { tarEntries, untarOff } from '../../src/load/untar';
import { packedKind } from '../../src/off/packed';
import { unpack } from '../../src/load/unpack';
import { parseOff } from '../../src/off/parse-off';

// The archives in tests/fixtures/tar were written by CPython's tarfile module (not by this
// project's code): ustar with a folder (gzip-compressed), PAX and GNU long names, and one without
// an .off file.
const fixture = (name: string) => new Uint8Array(readFileSync(new URL(`../fixtures/tar/${name}`, import.meta.url)));
const CUBE = new Uint8Array(readFileSync(new URL('../../public/models/cube.off', import.meta.url)));
const TETRA = new Uint8Array(readFileSync('../shared/off/corpus/geomview_tetra.off'));
const same = (a: ArrayBuffer, b: Uint8Array) => expect(Buffer.from(a).equals(Buffer.from(b))).toBe(true);
const LONG = 'very-long-folder-name/'.repeat(6);

describe('tar archives: the first .off file inside is read', () => {
  it('knows an archive by its ustar magic (after gunzip for a .tar.gz), and an OFF file is none', () => {
    expect(packedKind(fixture('tp4.tar.gz'))).toBe('gzip');
    expect(packedKind(gunzipSync(fixture('tp4.tar.gz')))).toBe('tar');
    expect(packedKind(fixture('gnu-long-name.tar'))).toBe('tar'); // GNU's "ustar  "
    expect(packedKind(CUBE)).toBeNull();
  });

  it('ustar, gzip-compressed: the folder and the readme are passed over, the first of two models taken, and the load says so', async () => {
    const tar = gunzipSync(fixture('tp4.tar.gz'));
    expect(tarEntries(tar).map((e) => [e.name, e.size])).toEqual([['tp4/README.txt', 16], ['tp4/cube.off', CUBE.length], ['tp4/tetra.off', TETRA.length]]);
    const u = await unpack(fixture('tp4.tar.gz').slice().buffer);
    same(u.bytes, CUBE);
    expect(u.notes).toEqual(['the tar archive holds 2 .off files: showing the first, tp4/cube.off']);
    expect(parseOff(u.bytes).positions.length).toBe(24);
  });

  it('names over 100 bytes: from a PAX extended header, and from a GNU long-name entry', () => {
    const pax = untarOff(fixture('pax-long-name.tar'));
    expect(pax.name).toBe(`a/${LONG}tetra.off`);
    same(pax.bytes, TETRA);
    const gnu = untarOff(fixture('gnu-long-name.tar'));
    expect(gnu.name).toBe(`b/${LONG}cube.off`);
    same(gnu.bytes, CUBE);
  });

  it('what cannot be read says so: no .off inside, a damaged header, an archive cut short', () => {
    expect(() => untarOff(fixture('no-off.tar'))).toThrow('the tar archive holds no .off file (it holds bunny.obj, README)');
    const bad = gunzipSync(fixture('tp4.tar.gz'));
    bad[512 + 10] ^= 0x20; // a letter of the second header's name (tp4/README.txt: the first is the folder's)
    expect(() => untarOff(bad)).toThrow('the tar archive is damaged or cut short: the header of its file 2 is damaged');
    const tar = gunzipSync(fixture('tp4.tar.gz'));
    // blocks: the folder's header, the readme's header and data, the cube's header and data
    expect(() => untarOff(tar.subarray(0, 512 * 4 + 100))).toThrow('the tar archive is damaged or cut short: its file 3 is cut short');
  });

  it('parseOff, given an archive by a caller that did not unpack it, says what it is', () => {
    expect(() => parseOff(fixture('no-off.tar'))).toThrow('the file is a tar archive: extract it first, then open the .off inside');
  });
});
