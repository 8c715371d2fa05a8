import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { finishOff, parseOff, parseOffFaces, parseOffVertices, planFaceSection } from '../../src/off/parse-off';
import type { OffMesh } from '../../src/off/off-mesh';

/**
 * The parse split over two threads (mesh-worker.ts): the face records parsed apart from where
 * planFaceSection puts them, the vertices meanwhile, then joined. It must give exactly what
 * parseOff gives, or the same error, for every file; where the faces do not start where the line
 * count puts them, the faces are read in the ordinary way.
 */
function splitParse(bytes: Uint8Array, used: { split: boolean }): OffMesh {
  const plan = planFaceSection(bytes);
  // (the worker starts the faces first; each half's error is thrown as the worker would report it)
  let faces: ReturnType<typeof parseOffFaces> | Error | undefined;
  if (plan) {
    try {
      faces = parseOffFaces(bytes.slice(plan.start), plan.line, plan.nv, plan.nf);
    } catch (e) {
      faces = e as Error;
    }
  }
  const head = parseOffVertices(bytes, plan);
  if (!head.splitOk) return finishOff(head);
  used.split = true;
  if (faces instanceof Error) throw faces;
  return finishOff(head, faces!);
}

type Outcome = { mesh: OffMesh } | { error: string; line: number; column: number };

function outcome(f: () => OffMesh): Outcome {
  try {
    return { mesh: f() };
  } catch (e) {
    const x = e as Error & { line?: number; column?: number };
    return { error: `${x.name}: ${x.message}`, line: x.line ?? -1, column: x.column ?? -1 };
  }
}

/** Both ways agree; returns whether the faces were parsed apart. */
function agree(src: string | Uint8Array): boolean {
  const bytes = typeof src === 'string' ? new TextEncoder().encode(src) : src;
  const used = { split: false };
  const a = outcome(() => parseOff(bytes));
  const b = outcome(() => splitParse(bytes, used));
  expect(b).toEqual(a);
  return used.split;
}

const TRI = '0 0 0\n1 0 0\n0 1 0\n';
const QUADS = 'OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4\n3 1 2 4\n';

describe('faces parsed apart, vertices meanwhile', () => {
  it('plain files: the faces start where the line count puts them', () => {
    expect(agree(QUADS)).toBe(true);
    expect(agree(`OFF\n3 1 0\n${TRI}3 0 1 2\n`)).toBe(true);
    expect(agree(QUADS.replace(/\n/g, '\r\n'))).toBe(true);
    // comments and blank lines between and inside the sections, a comment after a record
    expect(agree('OFF\n# made by hand\n5 3 0\n\n0 0 0 # first\n1 0 0\n  \n# more\n1 1 0\n0 1 0\n0.5 0.5 1\n\n# faces\n\n4 0 1 2 3\n3 0 1 4\n3 1 2 4\n')).toBe(true);
    // face colours (RGB, RGBA, colormap index), vertex colours
    expect(agree('OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3 3\n')).toBe(true);
    expect(agree('COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n')).toBe(true);
    // faces of fewer than 3 vertices skipped, tokens after the last face: the same warnings, in order
    const m = parseOff(`OFF\n3 3 0\n${TRI}3 0 1 2\n2 0 1\n1 2\n7 7 7\n`);
    expect(m.warnings.length).toBe(2);
    expect(agree(`OFF\n3 3 0\n${TRI}3 0 1 2\n2 0 1\n1 2\n7 7 7\n`)).toBe(true);
  });

  it('errors in the face records: the same line, column and words', () => {
    expect(agree(`OFF\n3 2 0\n${TRI}3 0 1 2\n3 0 1 3\n`)).toBe(true);
    expect(agree(`OFF\n3 2 0\n${TRI}3 0 1 2\n3 0 x 2\n`)).toBe(true);
    expect(agree(`OFF\n3 2 0\n${TRI}\n# only one\n3 0 1 2\n`)).toBe(true);
    expect(agree(`OFF\n3 1 0\n${TRI}3 0 1 2 zz\n`)).toBe(true);
    // an error in the vertices wins, whatever the faces hold
    expect(agree('OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 9\n')).toBe(false);
  });

  it('where the faces do not start where the line count puts them, they are read in the ordinary way', () => {
    // a vertex record split over two lines
    expect(agree('OFF\n3 1 0\n0 0\n0\n1 0 0\n0 1 0\n3 0 1 2\n')).toBe(false);
    // the whole file on one line (records not one per line)
    expect(agree('OFF 4 2 0 0 0 0 1 0 0 1 1 0 0 1 0 3 0 1 2 3 0 2 3')).toBe(false);
    // vertices with nan coordinates drop their faces
    expect(agree('OFF\n4 2 0\n0 0 0\nnan 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n')).toBe(false);
    // old Mac line ends (a lone CR): no line count
    expect(agree(QUADS.replace(/\n/g, '\r'))).toBe(false);
    // two vertex records on one line
    expect(agree('OFF\n3 1 0\n0 0 0 1 0 0\n0 1 0\n3 0 1 2\n')).toBe(false);
  });

  it('comments and blank lines anywhere, line ends of every kind: always the same mesh', () => {
    let seed = 7;
    const rand = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
    const lines = QUADS.trim().split('\n');
    let split = 0;
    for (let k = 0; k < 60; k++) {
      const out: string[] = [];
      for (const [i, l] of lines.entries()) {
        out.push(l + (rand() < 0.2 ? ' # note' : ''));
        if (i > 0 && rand() < 0.25) out.push(rand() < 0.5 ? '# comment' : rand() < 0.5 ? '' : '   ');
      }
      const eol = ['\n', '\r\n', '\n'][k % 3];
      if (agree(out.join(eol) + eol)) split++;
    }
    expect(split).toBeGreaterThan(40);
  });

  it('every corpus file', () => {
    const dir = join(__dirname, '../../../shared/off/corpus');
    let split = 0;
    const files = readdirSync(dir).filter((f) => f.endsWith('.off'));
    for (const f of files) if (agree(new Uint8Array(readFileSync(join(dir, f))))) split++;
    // most are one record a line
    expect(split).toBeGreaterThan(files.length / 2);
  });
});
