import { afterEach, describe, expect, it } from 'vitest';
import { parseOff } from '../../src/off/parse-off';
import type { OffMesh } from '../../src/off/off-mesh';
import { plainKernelUse } from '../../src/off/plain-kernel';
import { prepareMeshInStages } from '../../src/mesh/mesh-data';
import { prepareKernelUse } from '../../src/mesh/prepare-kernel';
import { clusterBounds } from '../reference/cluster-bounds';
import { lcg, sphereFaces, triangleOff } from './random-off';

// The WebAssembly preparation (src/mesh/wasm/prepare.as.ts) must give what the TypeScript one
// gives, bit for bit: each mesh is prepared with it and without it.

function expectSameWithoutKernel(off: OffMesh): void {
  prepareKernelUse.minTriangles = 0;
  const runs = prepareKernelUse.runs;
  const a = prepareMeshInStages(off).mesh;
  expect(prepareKernelUse.runs).toBe(runs + 1);
  prepareKernelUse.enabled = false;
  let b;
  try {
    b = prepareMeshInStages(off).mesh;
  } finally {
    prepareKernelUse.enabled = true;
  }
  expect(prepareKernelUse.runs).toBe(runs + 1);
  const bytes = (x: ArrayBufferView) => Buffer.from(x.buffer, x.byteOffset, x.byteLength);
  expect(bytes(a.normals).equals(bytes(b.normals))).toBe(true);
  expect(bytes(a.packedNormals).equals(bytes(b.packedNormals))).toBe(true);
  expect(a.volumeSign).toBe(b.volumeSign);
  expect(a.center).toEqual(b.center);
  expect(a.radius).toBe(b.radius);
  expect(a.stats).toEqual(b.stats);
  // the runs' bounds, found beside the normals: what clusterBounds finds (the path without the kernel finds none)
  expect(b.clusters).toBeUndefined();
  expect(bytes(a.clusters!.bounds).equals(bytes(clusterBounds(a.positions, a.indices).bounds))).toBe(true);
  expect(a.clusters!.triangles).toBe(a.indices.length / 3);
}

/** A triangle soup over `nv` vertices with some of everything the normals meet: zero-area triangles, vertices in no triangle, coordinates of every scale. */
function randomTriangles(seed: number, nv: number, nt: number): OffMesh {
  const r = lcg(seed);
  const scale = [1, 1e-30, 1e30, 3e-3, 1e5][seed % 5];
  let text = `OFF\n${nv} ${nt} 0\n`;
  for (let i = 0; i < nv; i++) {
    const c = r() < 0.02 ? [0, 0, 0] : [r() - 0.5, r() - 0.5, r() - 0.5].map((x) => x * scale);
    text += c.map((x) => x.toPrecision(7)).join(' ') + '\n';
  }
  const used = Math.max(3, Math.floor(nv * (r() < 0.5 ? 1 : 0.9)));
  for (let f = 0; f < nt; f++) {
    const a = Math.floor(r() * used);
    const b = r() < 0.03 ? a : Math.floor(r() * used);
    text += `3 ${a} ${b} ${Math.floor(r() * used)}\n`;
  }
  return parseOff(text);
}

afterEach(() => {
  prepareKernelUse.enabled = true;
  prepareKernelUse.minTriangles = 1 << 15;
  plainKernelUse.minBytes = 1 << 18;
});

describe('the WebAssembly preparation gives what the TypeScript one gives', () => {
  it('random triangle soups: zero-area triangles, vertices in no face, tiny and huge coordinates', () => {
    for (let seed = 1; seed <= 60; seed++) expectSameWithoutKernel(randomTriangles(seed, 10 + seed * 40, 20 + seed * 70));
  });

  it('a closed surface either way round, over more triangles than one call takes', () => {
    // an octahedron's faces, split again and again, over 2^15 triangles: volume +1, then inside out -1
    const { v, faces } = sphereFaces(6);
    const sphere = (flip: boolean) => parseOff(triangleOff(v, flip ? faces.map((f) => [...f].reverse()) : faces));
    for (const flip of [false, true]) {
      const off = sphere(flip);
      expect(off.faceCount).toBe(32768);
      expectSameWithoutKernel(off);
      expect(prepareMeshInStages(off).mesh.volumeSign).toBe(flip ? -1 : 1);
    }
  });

  it('in the memory the parse’s kernel leaves (a large file’s bytes, written over)', () => {
    plainKernelUse.minBytes = 0;
    for (let seed = 1; seed <= 5; seed++) expectSameWithoutKernel(randomTriangles(seed, 20000, 40000));
  });
});
