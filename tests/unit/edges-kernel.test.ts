import { afterEach, describe, expect, it } from 'vitest';
import { parseOff } from '../../src/off/parse-off';
import type { OffMesh } from '../../src/off/off-mesh';
import { facesOf, findEdges } from '../../src/mesh/mesh-data';
import { kernelVerdict } from '../../src/mesh/edges-kernel';
import { prepareKernelUse, prepareTriangles, takeTriangles } from '../../src/mesh/prepare-kernel';
import { lcg, sphereFaces, triangleOff } from './random-off';

// The WebAssembly edges (src/mesh/wasm/edges.as.ts) must be findEdges's: the same lists in the
// same order, the same counts and the same sealed verdict, told as early.

afterEach(() => {
  prepareKernelUse.minTriangles = 1 << 15;
});

function expectSameAsFindEdges(off: OffMesh): boolean {
  prepareKernelUse.minTriangles = 0;
  const told: boolean[] = [];
  const expected = findEdges(facesOf(off), (s) => told.push(s));
  expect(prepareTriangles(off.positions, off.faceIndices, true)).toBeDefined();
  const k = takeTriangles()!;
  expect(takeTriangles()).toBeUndefined();
  // the verdict before the lists, as findEdges tells it before it returns them
  const verdict = kernelVerdict(k)!;
  expect([verdict.sealed]).toEqual(told);
  const got = verdict.edges();
  expect(got.sealed).toBe(expected.sealed);
  expect(got.flippedEdges).toBe(expected.flippedEdges);
  expect(got.repeatedFaces).toBe(expected.repeatedFaces);
  expect(Buffer.from(got.edges.buffer).equals(Buffer.from(expected.edges.buffer))).toBe(true);
  expect(Buffer.from(got.boundaryEdges.buffer).equals(Buffer.from(expected.boundaryEdges.buffer))).toBe(true);
  return expected.sealed;
}

function off(v: number[][], faces: number[][]): OffMesh {
  return parseOff(triangleOff(v, faces));
}

describe('the WebAssembly edges are findEdges’s', () => {
  it('a closed surface, sealed, over more vertices and triangles than one call takes; and with each way of breaking the seal', () => {
    const { v, faces } = sphereFaces(6);
    expect(faces.length).toBe(32768);
    expect(expectSameAsFindEdges(off(v, faces))).toBe(true);
    const r = lcg(5);
    const pick = () => Math.floor(r() * faces.length);
    // a hole; a face turned round; a face repeated; a second, separate sphere; a zero-area face
    // (its two sides that are not a point run opposite ways along one new edge: still sealed)
    const variants: number[][][] = [
      faces.filter((_, i) => i !== pick()),
      faces.map((f, i) => (i === 77 ? [...f].reverse() : f)),
      [...faces, faces[pick()]],
      [...faces, ...sphereFaces(2).faces.map((f) => f.map((x) => x + v.length))],
      [...faces, [3, 3, 5]],
    ];
    const extra = sphereFaces(2).v.map((p) => p.map((x) => x * 0.5 + 3));
    const sealed = variants.map((fs, i) => expectSameAsFindEdges(off(i === 3 ? [...v, ...extra] : v, fs)));
    expect(sealed).toEqual([false, false, false, false, true]);
  });

  it('random triangle soups', () => {
    for (let seed = 1; seed <= 30; seed++) {
      const r = lcg(seed);
      const nv = 5 + Math.floor(r() * 3000);
      const v = Array.from({ length: nv }, () => [r(), r(), r()]);
      const faces = Array.from({ length: 10 + Math.floor(r() * 6000) }, () => [0, 0, 0].map(() => Math.floor(r() * (r() < 0.5 ? nv : Math.min(nv, 40)))));
      expectSameAsFindEdges(off(v, faces));
    }
  });
});
