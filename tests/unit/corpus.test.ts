import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { parseOff } from '../../src/off/parse-off';
import { OffParseError } from '../../src/off/off-error';

/** ../shared/off/corpus: real files written by others, each checked against its MANIFEST.tsv row. */
const CORPUS = join(__dirname, '../../../shared/off/corpus');

interface Row {
  file: string;
  vertices: string;
  faces: string;
  features: string;
}

function manifest(): Row[] {
  const lines = readFileSync(join(CORPUS, 'MANIFEST.tsv'), 'utf8').trim().split('\n').slice(1);
  return lines.map((l) => {
    const c = l.split('\t');
    return { file: c[0], vertices: c[4], faces: c[5], features: c[6] };
  });
}

/** Face colour and vertex colour counts the manifest states ("face colors: 3 comps x12"). */
function colourCount(features: string, kind: 'face' | 'vertex'): number {
  const m = new RegExp(`${kind} colors: \\d comps x(\\d+)`).exec(features);
  return m ? Number(m[1]) : 0;
}

describe('corpus', () => {
  const rows = manifest();
  it('lists every file in the folder', () => {
    const files = readdirSync(CORPUS).filter((f) => f.endsWith('.off')).sort();
    expect(rows.map((r) => r.file).sort()).toEqual(files);
  });
  for (const row of rows) {
    it(row.file, () => {
      const bytes = readFileSync(join(CORPUS, row.file));
      const malformed = /MALFORMED: (absurd|empty|EOF)/.test(row.features);
      if (malformed) {
        let err: unknown;
        try {
          parseOff(bytes);
        } catch (e) {
          err = e;
        }
        expect(err).toBeInstanceOf(OffParseError);
        const e = err as OffParseError;
        expect(e.line).toBeGreaterThanOrEqual(1);
        if (/absurd/.test(row.features)) expect(e.message).toMatch(/cannot fit|too large/);
        if (/empty/.test(row.features)) expect(e.message).toMatch(/empty file/);
        if (/EOF/.test(row.features)) expect(e.message).toMatch(/cannot fit|end of file|out of range/);
        return;
      }
      const mesh = parseOff(bytes);
      expect(mesh.vertexCount).toBe(Number(row.vertices));
      expect(mesh.positions.length).toBe(3 * Number(row.vertices));
      expect(mesh.faceCount).toBe(Number(row.faces));
      expect(mesh.faceStarts.length).toBe(mesh.faceCount + 1);
      expect(mesh.faceStarts[mesh.faceCount]).toBe(mesh.faceIndices.length);
      // polygon sizes as the manifest counts them ("faces: 3-gon x1,4-gon x10")
      const gons = /faces: ([^;]*)/.exec(row.features)?.[1] ?? '';
      for (const m of gons.matchAll(/(\d+)-gon x(\d+)/g)) {
        let n = 0;
        for (let f = 0; f < mesh.faceCount; f++) if (mesh.faceStarts[f + 1] - mesh.faceStarts[f] === Number(m[1])) n++;
        expect(n, `${m[1]}-gons`).toBe(Number(m[2]));
      }
      const fc = colourCount(row.features, 'face');
      if (fc) expect(mesh.faceColors?.length).toBe(4 * mesh.faceCount);
      else expect(mesh.faceColors).toBeUndefined();
      const vc = colourCount(row.features, 'vertex') || (/vertex colors present/.test(row.features) ? 1 : 0);
      if (vc) expect(mesh.vertexColors?.length).toBe(4 * mesh.vertexCount);
      else expect(mesh.vertexColors).toBeUndefined();
      for (const v of mesh.positions) expect(Number.isFinite(v)).toBe(true);
      if (/NEdges missing/.test(row.features)) expect(mesh.warnings.join('\n')).toMatch(/NEdges missing/);
      if (/extra vertex tokens w\/o C/.test(row.features)) expect(mesh.warnings.join('\n')).toMatch(/no C/);
    });
  }
});
