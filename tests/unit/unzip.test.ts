import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { unzipOff, zipEntries } from '../../src/load/unzip';
import { packedKind } from '../../src/off/packed';
import { unpack } from '../../src/load/unpack';
import { parseOff } from '../../src/off/parse-off';
import { zipOf } from '../reference/zip-writer';

// The archives in tests/fixtures/zip were written by CPython's zipfile module (not by this
// project's code): deflated and stored entries, folders, macOS's __MACOSX/ and ._ copies, bzip2,
// an .off.gz inside, and ZIP64 fields (its limits lowered, so that a small file has them).
const fixture = (name: string) => new Uint8Array(readFileSync(new URL(`../fixtures/zip/${name}`, import.meta.url)));
const CUBE = new Uint8Array(readFileSync(new URL('../../public/models/cube.off', import.meta.url)));
const TETRA = new Uint8Array(readFileSync('../shared/off/corpus/geomview_tetra.off'));
const same = (a: ArrayBuffer, b: Uint8Array) => expect(Buffer.from(a).equals(Buffer.from(b))).toBe(true);

describe('ZIP archives: the first .off file inside is read', () => {
  it('knows an archive by its first bytes, and nothing else for one', () => {
    expect(packedKind(fixture('cube-deflated.zip'))).toBe('ZIP');
    expect(packedKind(new Uint8Array([0x50, 0x4b, 5, 6, ...new Array(18).fill(0)]))).toBe('ZIP'); // an empty archive
    expect(packedKind(CUBE)).toBeNull();
    expect(packedKind(new Uint8Array([0x50, 0x4b]))).toBeNull();
  });

  it('a deflated entry, after a folder, a readme and macOS copies of it, unpacks to the file as it was', async () => {
    const z = fixture('cube-deflated.zip');
    expect(zipEntries(z).map((e) => [e.name, e.method])).toEqual([
      ['__MACOSX/models/._cube.off', 8], ['models/._cube.off', 8], ['README.txt', 8], ['models/cube.off', 8],
    ]);
    const r = await unzipOff(z);
    expect(r.name).toBe('models/cube.off');
    expect(r.offFiles).toBe(1);
    same(r.bytes, CUBE);
  });

  it('stored entries: of two .off files the first is taken, and the load says so', async () => {
    const r = await unzipOff(fixture('two-stored.zip'));
    expect([r.name, r.offFiles]).toEqual(['tetra.off', 2]);
    same(r.bytes, TETRA);
    const u = await unpack(fixture('two-stored.zip').slice().buffer);
    same(u.bytes, TETRA);
    expect(u.notes).toEqual(['the ZIP archive holds 2 .off files: showing the first, tetra.off']);
    expect(parseOff(u.bytes).positions.length).toBe(12);
  });

  it('an .off.gz inside is decompressed too', async () => {
    const u = await unpack(fixture('cube-gz-inside.zip').slice().buffer);
    same(u.bytes, CUBE);
    expect(u.notes).toEqual([]);
  });

  it("ZIP64 fields: the entries' sizes from the extra field, and the end record's ZIP64 copy where the classic one says -1", async () => {
    const z = fixture('cube-zip64.zip');
    const entries = zipEntries(z);
    expect(entries.map((e) => [e.name, e.size])).toEqual([['README.txt', 150], ['cube.off', CUBE.length]]);
    same((await unzipOff(z)).bytes, CUBE);
    // APPNOTE 4.4.1.4: a field too small for its value is all ones, and the ZIP64 record holds it
    const m = z.slice();
    const end = Buffer.from(m).lastIndexOf(Buffer.from([0x50, 0x4b, 5, 6])); // before the comment
    expect(new DataView(m.buffer).getUint16(end + 20, true)).toBe(m.length - end - 22);
    m.fill(0xff, end + 8, end + 12); // the entry counts
    m.fill(0xff, end + 16, end + 20); // the directory's offset
    same((await unzipOff(m)).bytes, CUBE);
  });

  it('what cannot be read says what to do: no .off inside, another compression, encryption, an archive cut short', async () => {
    await expect(unzipOff(fixture('no-off.zip'))).rejects.toThrow('the ZIP archive holds no .off file (it holds bunny.obj, bunny.mtl, README.md, LICENSE, a.txt, and 2 more)');
    await expect(unzipOff(fixture('cube-bzip2.zip'))).rejects.toThrow('cube.off in the ZIP archive is compressed with method 12 (bzip2), which a browser cannot read: extract it first');
    const locked = fixture('two-stored.zip');
    // the encryption flag (bit 0 of the central directory's flags) of the first entry
    const dir = Buffer.from(locked).indexOf(Buffer.from([0x50, 0x4b, 1, 2]));
    locked[dir + 8] |= 1;
    await expect(unzipOff(locked)).rejects.toThrow('tetra.off in the ZIP archive is encrypted');
    const z = fixture('cube-deflated.zip');
    await expect(unzipOff(z.subarray(0, z.length - 30))).rejects.toThrow(/the ZIP archive is damaged or cut short: its end record is missing/);
    // the data cut short but the directory kept (a damaged download stitched back by a tool)
    const gap = z.slice();
    const at = Buffer.from(gap).lastIndexOf(Buffer.from([0x50, 0x4b, 3, 4]));
    gap.fill(0, at + 40, at + 60);
    await expect(unzipOff(gap)).rejects.toThrow(/damaged or cut short: models\/cube.off (could not be unpacked|unpacks to \d+ bytes, not the 188)/);
    await expect(unzipOff(new Uint8Array([0x50, 0x4b, 5, 6, ...new Array(18).fill(0)]))).rejects.toThrow('the ZIP archive holds no .off file (it holds no file)');
  });

  it('a large deflated file unpacks whole (10 MB of text), in an archive written by the tests\' own writer', async () => {
    const text = new TextEncoder().encode(`OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n${'# padding padding padding\n'.repeat(400000)}`);
    const zip = zipOf([{ name: 'notes.txt', data: new Uint8Array(3), store: true }, { name: 'big.off', data: text }]);
    const r = await unzipOff(new Uint8Array(zip));
    expect(r.name).toBe('big.off');
    same(r.bytes, text);
  });

  it('parseOff, given an archive by a caller that did not unpack it, says what it is', () => {
    expect(() => parseOff(fixture('cube-deflated.zip'))).toThrow('the file is a ZIP archive: extract it first, then open the .off inside');
  });

  it("names: UTF-8 with bit 11; without it, UTF-8 where the bytes read as UTF-8 (macOS writes them so), Info-ZIP's Unicode field where there is one, else code page 437", async () => {
    const cafe = new TextEncoder().encode('café.off'); // é: C3 A9
    const cp437 = Uint8Array.from([...'caf'].map((c) => c.charCodeAt(0)).concat([0x82], [...'.off'].map((c) => c.charCodeAt(0)))); // 0x82: é
    // Info-ZIP's 0x7075 field: version 1, a CRC (not checked), the UTF-8 name
    const unicode = Buffer.concat([Buffer.from([0x75, 0x70, 5 + 9, 0, 1, 0, 0, 0, 0]), Buffer.from('π-cube.off', 'utf8')]);
    unicode.writeUInt16LE(5 + Buffer.byteLength('π-cube.off'), 2);
    const z = zipOf([
      { name: 'café.off', data: CUBE },
      { name: cafe, data: CUBE, utf8: false },
      { name: cp437, data: CUBE, utf8: false },
      { name: 'pi-cube.off', data: CUBE, utf8: false, extra: unicode },
      { name: Uint8Array.from([0x8e, 0x99, 0x9a, 0xe1, 0x2e, 0x6f, 0x66, 0x66]), data: CUBE, utf8: false }, // ÄÖÜß.off
    ]);
    expect(zipEntries(z).map((e) => e.name)).toEqual(['café.off', 'café.off', 'café.off', 'π-cube.off', 'ÄÖÜß.off']);
    expect((await unzipOff(z)).name).toBe('café.off');
  });
});
