import { describe, expect, it, vi } from 'vitest';

// a stand-in for the mesh worker: it records what it is sent and replies when told
class FakeWorker {
  static made: FakeWorker[] = [];
  static refuse = false; // as a browser without module workers does
  sent: unknown[] = [];
  terminated = false;
  onmessage: ((ev: MessageEvent) => void) | null = null;
  onerror: ((ev: ErrorEvent) => void) | null = null;
  constructor() {
    if (FakeWorker.refuse) throw new TypeError('module workers are not supported');
    FakeWorker.made.push(this);
  }
  postMessage(m: unknown) {
    this.sent.push(m);
  }
  terminate() {
    this.terminated = true;
  }
  reply(data: unknown) {
    this.onmessage?.({ data } as MessageEvent);
  }
  /** The error events sent, and whether the handler kept each from being reported as the page's own. */
  failures: { message: string; defaultPrevented: boolean }[] = [];
  fail(message: string) {
    const ev = { message, defaultPrevented: false, preventDefault: () => void (ev.defaultPrevented = true) };
    this.failures.push(ev);
    this.onerror?.(ev as unknown as ErrorEvent);
  }
}
vi.mock('../../src/load/start-worker', () => ({ startWorker: () => new FakeWorker(), downloadsInWorker: true, noWorkerWhy: null }));
vi.stubGlobal('Worker', FakeWorker); // (workers.ts starts none where the platform has none)

describe('a download started by the page\'s entry, taken over by the load of its URL', async () => {
  const { startEarlyLoad, takeEarlyLoad } = await import('../../src/load/early-load');
  const url = 'http://example.test/m.off';

  it('sends the worker the URL at once; the replies that came before, and those after, reach the load in order', async () => {
    startEarlyLoad(url);
    const w = FakeWorker.made.at(-1)!;
    expect(w.sent).toEqual([{ url }]);
    w.reply(1);
    w.fail('boom');
    w.reply(2);
    const early = takeEarlyLoad(url)!;
    expect(early.worker).toBe(w);
    const got: unknown[] = [];
    early.listen((ev) => got.push(ev.data), (ev) => got.push(`error: ${ev.message}`));
    // what came before is handed on in a microtask, and nothing can come between
    expect(got).toEqual([]);
    await Promise.resolve();
    w.reply(3);
    expect(got).toEqual([1, 'error: boom', 2, 3]);
    // handled when it came (the load says what went wrong), not left to be reported as the page's error
    expect(w.failures).toEqual([{ message: 'boom', defaultPrevented: true, preventDefault: expect.any(Function) }]);
    expect(w.terminated).toBe(false);
    // taken once: a second load of the same URL starts its own
    expect(takeEarlyLoad(url)).toBeNull();
  });

  it('a load of anything else stops it; none is started twice', () => {
    startEarlyLoad(url);
    startEarlyLoad('http://example.test/other.off');
    const w = FakeWorker.made.at(-1)!;
    expect(w.sent).toEqual([{ url }]);
    expect(takeEarlyLoad('http://example.test/other.off')).toBeNull();
    expect(w.terminated).toBe(true);
    startEarlyLoad(url);
    expect(takeEarlyLoad(null)).toBeNull(); // a file
    expect(FakeWorker.made.at(-1)!.terminated).toBe(true);
  });

  it('where no worker can be started, nothing is started and nothing throws: the load does it as before', () => {
    FakeWorker.refuse = true;
    expect(() => startEarlyLoad(url)).not.toThrow();
    FakeWorker.refuse = false;
    expect(takeEarlyLoad(url)).toBeNull();
  });
});
