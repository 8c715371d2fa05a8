/// <reference lib="webworker" />
// Parses and prepares a mesh off the main thread; the typed arrays are transferred, not copied.
import { parseOff } from '../off/parse-off';
import { OffParseError } from '../off/off-error';
import { prepareMesh } from '../mesh/mesh-data';
import { meshTransferables, type WorkerReply } from './worker-protocol';

self.onmessage = (ev: MessageEvent<{ bytes: ArrayBuffer }>) => {
  let reply: WorkerReply;
  try {
    const t0 = performance.now();
    const off = parseOff(new Uint8Array(ev.data.bytes));
    const t1 = performance.now();
    const mesh = prepareMesh(off);
    reply = { ok: true, mesh, warnings: off.warnings, parseMs: t1 - t0, prepareMs: performance.now() - t1 };
    (self as unknown as Worker).postMessage(reply, meshTransferables(mesh));
  } catch (e) {
    reply = e instanceof OffParseError
      ? { ok: false, line: e.line, column: e.column, detail: e.detail, message: e.message }
      : { ok: false, line: 0, column: 0, detail: String((e as Error)?.message ?? e), message: String((e as Error)?.message ?? e) };
    (self as unknown as Worker).postMessage(reply);
  }
};
