import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { LatestEvery } from '../../src/ui/latest-every';

describe('LatestEvery (the progress box repaints at most every interval)', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());
  const make = (ms: number) => {
    const applied: [number, number][] = [];
    const l = new LatestEvery<number>(ms, (v) => applied.push([Date.now(), v]), () => Date.now());
    return { l, applied };
  };

  it('applies the first value at once, then the latest at most once an interval, ending on the last', () => {
    const { l, applied } = make(200);
    const t0 = Date.now();
    // a download's progress: 100 values over a second, one every 10 ms
    for (let i = 1; i <= 100; i++) {
      l.push(i);
      vi.advanceTimersByTime(10);
    }
    vi.advanceTimersByTime(1000);
    expect(applied[0]).toEqual([t0, 1]);
    expect(applied.at(-1)![1]).toBe(100);
    for (let k = 1; k < applied.length; k++) expect(applied[k][0] - applied[k - 1][0]).toBeGreaterThanOrEqual(200);
    expect(applied.length).toBeLessThanOrEqual(6); // 1000 ms / 200, plus the first
    expect(applied.length).toBeGreaterThanOrEqual(5); // and not fewer: the bar does move
    // each value applied is the newest pushed before that moment (value i is pushed at 10(i − 1) ms)
    for (const [t, v] of applied) expect(v).toBe(Math.max(1, Math.min(100, Math.ceil((t - t0) / 10))));
  });

  it('applies a value pushed after a quiet interval at once', () => {
    const { l, applied } = make(200);
    l.push(1);
    vi.advanceTimersByTime(500);
    l.push(2);
    expect(applied.map(([, v]) => v)).toEqual([1, 2]);
  });

  it('applyNow applies at once, in place of a value waiting, and the interval restarts', () => {
    const { l, applied } = make(200);
    l.push(1);
    l.push(2); // waits
    vi.advanceTimersByTime(50);
    l.applyNow(3);
    vi.advanceTimersByTime(1000);
    expect(applied.map(([, v]) => v)).toEqual([1, 3]); // 2 never lands over 3
    l.push(4);
    expect(applied.map(([, v]) => v)).toEqual([1, 3, 4]);
    l.applyNow(5);
    l.push(6);
    vi.advanceTimersByTime(199);
    expect(applied.map(([, v]) => v)).toEqual([1, 3, 4, 5]);
    vi.advanceTimersByTime(1);
    expect(applied.map(([, v]) => v)).toEqual([1, 3, 4, 5, 6]);
  });

  it('cancel drops the value waiting', () => {
    const { l, applied } = make(200);
    l.push(1);
    l.push(2);
    l.cancel();
    vi.advanceTimersByTime(1000);
    expect(applied.map(([, v]) => v)).toEqual([1]);
  });
});
