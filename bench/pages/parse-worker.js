// The parser figure in the browser, where the app parses (Chromium's V8, newer than Node's): in a
// worker, as the app's loads do, parseOff against the minimal scanner on the same bytes, rounds
// interleaved. The bytes are fetched once; each run gets its own copy, made before the clock starts.
import { parseOff } from '../generated/lib/parse-off.mjs';
import { minimalScan } from '../minimal-scanner.mjs';

self.onmessage = async ({ data: { url, rounds } }) => {
  const bytes = await (await fetch(url)).arrayBuffer();
  const run = { ours: (b) => parseOff(b), minimal: (b) => minimalScan(new Uint8Array(b)) };
  const times = { ours: [], minimal: [] };
  for (let r = -1; r < rounds; r++) {
    for (const k of Object.keys(run)) {
      const copy = bytes.slice(0);
      const t0 = performance.now();
      run[k](copy);
      if (r >= 0) times[k].push(performance.now() - t0); // round -1: warm-up
    }
  }
  self.postMessage(times);
};
