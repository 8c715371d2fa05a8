import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { parseOff } from '../../src/off/parse-off';
import { OffParseError } from '../../src/off/off-error';
import type { OffMesh } from '../../src/off/off-mesh';
import { copyFaces, facesOf, findEdges, prepareMesh } from '../../src/mesh/mesh-data';
import { BINARY_HEAD, binaryFile, lineCount, mutate, rng } from '../reference/mutate';

/**
 * Broken files as a student's editor, a truncated download or a bad exporter makes them: the corpus's
 * small files (and binary ones made here) with bytes changed, spans cut or doubled, tokens put in
 * and the end cut off. Whatever comes in, `parseOff` returns a mesh that holds together (and that
 * `prepareMesh` turns into finite GPU data) or throws an OffParseError with a line inside the file:
 * never a TypeError, a RangeError or an index past the vertices. Seeded, so a failure repeats.
 */
const CORPUS = join(__dirname, '../../../shared/off/corpus');
const MUTANTS_PER_FILE = Number(process.env.FUZZ_N ?? 120);
const SEED = Number(process.env.FUZZ_SEED ?? 0x9e3779b9);

/** What every parsed mesh must hold, whatever the file was. */
function checkMesh(m: OffMesh): void {
  const nv = m.vertexCount;
  expect(m.positions.length).toBe(nv * 3);
  for (let i = 0; i < m.positions.length; i++) if (!Number.isFinite(m.positions[i])) throw new Error(`position ${i} is ${m.positions[i]}`);
  expect(m.origin.every(Number.isFinite)).toBe(true);
  expect(m.faceStarts.length).toBe(m.faceCount + 1);
  expect(m.faceStarts[0]).toBe(0);
  expect(m.faceStarts[m.faceCount]).toBe(m.faceIndices.length);
  for (let f = 0; f < m.faceCount; f++) if (m.faceStarts[f + 1] - m.faceStarts[f] < 3) throw new Error(`face ${f} has ${m.faceStarts[f + 1] - m.faceStarts[f]} corners`);
  for (let i = 0; i < m.faceIndices.length; i++) if (m.faceIndices[i] >= nv) throw new Error(`corner ${i} is vertex ${m.faceIndices[i]} of ${nv}`);
  if (m.vertexColors) expect(m.vertexColors.length).toBe(nv * 4);
  if (m.faceColors) expect(m.faceColors.length).toBe(m.faceCount * 4);
  for (const c of [m.vertexColors, m.faceColors]) if (c) for (let i = 0; i < c.length; i++) if (!(c[i] >= 0 && c[i] <= 1)) throw new Error(`colour ${i} is ${c[i]}`);
  if (m.vertexNormals) expect(m.vertexNormals.length).toBe(nv * 3);

  const d = prepareMesh(m);
  const n = d.positions.length / 3;
  expect(d.normals.length).toBe(d.positions.length);
  for (let i = 0; i < d.normals.length; i++) if (!Number.isFinite(d.normals[i])) throw new Error(`normal ${i} is ${d.normals[i]}`);
  expect(d.indices.length % 3).toBe(0);
  for (let i = 0; i < d.indices.length; i++) if (d.indices[i] >= n) throw new Error(`index ${i} is ${d.indices[i]} of ${n}`);
  for (let i = 0; i < d.edges.length; i++) if (d.edges[i] >= n) throw new Error(`edge end ${i} is ${d.edges[i]} of ${n}`);
  expect(d.sideFlags.length).toBe(d.indices.length / 3);
  if (d.fileColors) expect(d.fileColors.length).toBe(n * 4);
  // the worker's way to the same edges: a copy of the face lists written over a spent buffer
  const w = findEdges(copyFaces(facesOf(m), new ArrayBuffer(m.faceIndices.length * 8 + 64)));
  expect([Array.from(w.edges), Array.from(w.boundaryEdges), w.sealed]).toEqual([Array.from(d.edges), Array.from(d.boundaryEdges), d.sealed]);
  expect(Number.isFinite(d.radius) && d.radius >= 0).toBe(true);
  expect(d.center.every(Number.isFinite)).toBe(true);
}

const files: [string, Uint8Array][] = readdirSync(CORPUS)
  .filter((f) => f.endsWith('.off') && statSync(join(CORPUS, f)).size < Number(process.env.FUZZ_MAX_BYTES ?? 60_000))
  .sort()
  .map((f) => [f, new Uint8Array(readFileSync(join(CORPUS, f)))]);
files.push(['binary big-endian', binaryFile(false, true)], ['binary little-endian', binaryFile(true, false)]);

describe('broken files: a mesh that holds together, or an error with its line', () => {
  it('takes the corpus files it mutates (small ones) and two binary files', () => expect(files.length).toBeGreaterThan(20));
  files.forEach(([name, bytes], fi) => {
    it(name, () => {
      const r = rng(SEED ^ (fi * 7919 + 1));
      let parsed = 0;
      let errors = 0;
      for (let k = 0; k < MUTANTS_PER_FILE; k++) {
        const b = mutate(bytes, r, name.startsWith('binary') ? BINARY_HEAD.length : -1);
        let m: OffMesh;
        try {
          m = parseOff(b);
        } catch (e) {
          if (!(e instanceof OffParseError)) throw new Error(`mutant ${k}: ${String(e)}\n${new TextDecoder('latin1').decode(b).slice(0, 400)}`);
          expect(e.line).toBeGreaterThanOrEqual(1);
          expect(e.line).toBeLessThanOrEqual(lineCount(b) + 1);
          expect(e.detail.length).toBeGreaterThan(5);
          errors++;
          continue;
        }
        try {
          checkMesh(m);
        } catch (e) {
          throw new Error(`mutant ${k}: ${String(e)}\n${new TextDecoder('latin1').decode(b).slice(0, 400)}`);
        }
        parsed++;
      }
      // both outcomes happen: the mutations neither break every file nor leave every file whole
      expect(parsed + errors).toBe(MUTANTS_PER_FILE);
      if (name !== 'assimp_empty.off') expect(errors).toBeGreaterThan(0);
    });
  });
});
