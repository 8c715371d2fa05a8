// The raw page's download and scan moved off the page's thread, as the issue asks of ours: fetch and
// minimal scanner in a worker, the typed arrays transferred (no copies). raw.html#model=…&worker
import { minimalScan } from '../minimal-scanner.mjs';

onmessage = async ({ data: url }) => {
  const bytes = new Uint8Array(await (await fetch(url)).arrayBuffer());
  const { positions, indices } = minimalScan(bytes);
  postMessage({ positions, indices }, [positions.buffer, indices.buffer]);
};
