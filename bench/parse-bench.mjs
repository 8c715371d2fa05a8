// Parser figures, in Node, side by side in one run: parseOff (the full spec) against a minimal byte
// scanner, the split-based reader, and Online3DViewer's OFF importer.
import { readFileSync } from 'node:fs';
import { minimalScan, splitParse } from './minimal-scanner.mjs';

export async function o3dvImporter() {
  const { ImporterOff } = await import('online-3d-viewer/source/engine/import/importeroff.js');
  const { RGBColor } = await import('online-3d-viewer/source/engine/model/color.js');
  return (bytes) => {
    const imp = new ImporterOff();
    let ok = false;
    imp.Import('bench.off', 'off', bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length), {
      getDefaultLineMaterialColor: () => new RGBColor(0, 0, 0),
      getDefaultMaterialColor: () => new RGBColor(200, 200, 200),
      onSuccess: () => (ok = true),
      onError: () => {},
      onComplete: () => {},
    });
    if (!ok) throw new Error('Online3DViewer failed: ' + imp.GetErrorMessage?.());
    return imp.model;
  };
}

/** Median, min and max of `rounds` timed runs after `warmup` untimed ones (ms). */
export function time(fn, rounds, warmup = 1) {
  for (let i = 0; i < warmup; i++) fn();
  const t = [];
  for (let i = 0; i < rounds; i++) {
    globalThis.gc?.();
    const t0 = performance.now();
    fn();
    t.push(performance.now() - t0);
  }
  t.sort((a, b) => a - b);
  return { median: t[t.length >> 1], min: t[0], max: t[t.length - 1] };
}

export async function parseFigures(files, parseOff) {
  const o3dv = await o3dvImporter();
  const rows = [];
  for (const [name, path, rounds, peers] of [
    ['100k', files.ico100k, 7, true],
    ['1M', files.ico1m, 5, true],
    ['4M', files.ico4m, 3, false],
    ['1M quads (torus)', files.torus1m, 3, false],
  ]) {
    const bytes = new Uint8Array(readFileSync(path));
    const mb = bytes.length / 1e6;
    const ours = time(() => parseOff(bytes), rounds);
    const minimal = name.includes('quads') ? null : time(() => minimalScan(bytes), rounds);
    const split = peers ? time(() => splitParse(bytes), Math.min(rounds, 3)) : null;
    const peer = peers ? time(() => o3dv(bytes), Math.min(rounds, 3)) : null;
    rows.push({ name, mb, ours, minimal, split, peer });
    console.log(`  parsed ${name} (${mb.toFixed(1)} MB)`);
  }
  return rows;
}
