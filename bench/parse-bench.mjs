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

/** Median, min and max of some times. */
function summary(times) {
  const t = [...times].sort((a, b) => a - b);
  return { median: t[t.length >> 1], min: t[0], max: t[t.length - 1] };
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
  return summary(t);
}

/**
 * Several functions timed round by round, interleaved (a slow spell of the machine hits them all):
 * median, min and max of each, and `ratio`, the median of the first one's per-round time over the
 * second's.
 */
export function timeTogether(fns, rounds, warmup = 1) {
  const names = Object.keys(fns);
  for (let i = 0; i < warmup; i++) for (const k of names) fns[k]();
  const t = Object.fromEntries(names.map((k) => [k, []]));
  for (let i = 0; i < rounds; i++) {
    for (const k of names) {
      globalThis.gc?.();
      const t0 = performance.now();
      fns[k]();
      t[k].push(performance.now() - t0);
    }
  }
  const out = Object.fromEntries(names.map((k) => [k, summary(t[k])]));
  out.ratio = summary(t[names[0]].map((x, i) => x / t[names[1]][i])).median;
  return out;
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
    // ours and the minimal scanner in alternate rounds; their ratio is the median of the rounds'
    const both = name.includes('quads') ? null : timeTogether({ ours: () => parseOff(bytes), minimal: () => minimalScan(bytes) }, rounds);
    const ours = both ? both.ours : time(() => parseOff(bytes), rounds);
    const minimal = both ? both.minimal : null;
    const split = peers ? time(() => splitParse(bytes), Math.min(rounds, 3)) : null;
    const peer = peers ? time(() => o3dv(bytes), Math.min(rounds, 3)) : null;
    rows.push({ name, mb, ours, minimal, ratio: both?.ratio, split, peer });
    console.log(`  parsed ${name} (${mb.toFixed(1)} MB)`);
  }
  return rows;
}
