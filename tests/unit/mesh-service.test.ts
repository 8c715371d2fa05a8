import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import type { WorkerReply, WorkerRequest } from '../../src/load/worker-protocol';
import { sphereFaces, triangleOff } from './random-off';

// The mesh worker's work (src/load/mesh-service.ts), run here on a stand-in for a worker's scope:
// a large triangle mesh's sealed verdict comes at once after the mesh, and the rest of its edges
// only once the page says the mesh is shown (`edgesNow`), or 1.5 s after the verdict without it.

/** A closed sphere of 8·4^levels triangles; at 7, 131,072: enough corners (393,216) for its edges to be found in WebAssembly. */
function sphereFile(levels: number): ArrayBuffer {
  const { v, faces } = sphereFaces(levels);
  return new TextEncoder().encode(triangleOff(v, faces)).buffer as ArrayBuffer;
}
const file = sphereFile(7);

interface Scope {
  replies: WorkerReply[];
  send: (req: WorkerRequest) => void;
  /** The kinds of the replies so far, in order (`sealed true` with its verdict). */
  kinds: () => string[];
}

/** A fresh mesh-service (its module state too) on a fake worker scope. */
async function worker(): Promise<Scope> {
  vi.resetModules();
  const replies: WorkerReply[] = [];
  const scope = { postMessage: (m: WorkerReply) => replies.push(m), onmessage: null as null | ((ev: { data: WorkerRequest }) => void) };
  vi.stubGlobal('self', scope);
  const { serveMeshRequests } = await import('../../src/load/mesh-service');
  serveMeshRequests();
  return {
    replies,
    send: (req) => scope.onmessage!({ data: req }),
    kinds: () => replies.map((r) => ('sealed' in r ? `sealed ${r.sealed}` : 'edges' in r ? 'edges' : 'mesh' in r ? 'mesh' : 'progress' in r ? 'progress' : 'other')).filter((k) => k !== 'progress'),
  };
}

/** Until `ok()` holds, at most `ms` (real or fake time, as the test has it). */
async function until(ok: () => boolean, ms = 10_000): Promise<void> {
  for (let t = 0; !ok() && t < ms; t += 5) await vi.advanceTimersByTimeAsync(5);
}

describe('a large triangle mesh\'s edges wait for the page\'s word that it is shown', () => {
  beforeEach(() => {
    vi.useFakeTimers();
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it('the mesh and its verdict at once, the edges once `edgesNow` comes', async () => {
    const w = await worker();
    w.send({ bytes: file.slice(0) });
    await until(() => w.kinds().includes('sealed true'));
    expect(w.kinds()).toEqual(['mesh', 'sealed true']);
    // no word yet: nothing more, however long the page takes to draw (short of the 1.5 s)
    await vi.advanceTimersByTimeAsync(1400);
    expect(w.kinds()).toEqual(['mesh', 'sealed true']);
    w.send({ edgesNow: true });
    await until(() => w.kinds().includes('edges'), 100);
    expect(w.kinds()).toEqual(['mesh', 'sealed true', 'edges']);
    const e = w.replies.find((r) => 'edges' in r) as Extract<WorkerReply, { edges: unknown }>;
    // a closed sphere: every edge has two faces, so edges = 3/2 of the triangles, none on a boundary
    expect(e.edges).toMatchObject({ sealed: true, flippedEdges: 0, repeatedFaces: 0 });
    expect(e.edges.edges.length / 2).toBe((131072 * 3) / 2);
    expect(e.edges.boundaryEdges.length).toBe(0);
  });

  it('a word that comes before the verdict (a GPU that drew the mesh at once) lets the edges follow it at once', async () => {
    const w = await worker();
    w.send({ bytes: file.slice(0) });
    w.send({ edgesNow: true }); // (handled after the mesh's request, as a worker's messages are)
    await until(() => w.kinds().includes('edges'), 100);
    expect(w.kinds()).toEqual(['mesh', 'sealed true', 'edges']);
  });

  it('without the word, the edges come 1.5 s after the verdict', async () => {
    const w = await worker();
    w.send({ bytes: file.slice(0) });
    await until(() => w.kinds().includes('sealed true'));
    await vi.advanceTimersByTimeAsync(1490);
    expect(w.kinds()).toEqual(['mesh', 'sealed true']);
    await vi.advanceTimersByTimeAsync(20);
    expect(w.kinds()).toEqual(['mesh', 'sealed true', 'edges']);
  });

  it('a mesh too small for the kernel sends its edges at once, with no word', async () => {
    const w = await worker();
    w.send({ bytes: sphereFile(3) });
    await until(() => w.kinds().includes('edges'), 100);
    expect(w.kinds()).toEqual(['mesh', 'sealed true', 'edges']);
  });
});
