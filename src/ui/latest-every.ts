/**
 * Hands `apply` the latest of the values pushed, at most once every `ms`: the first at once, the
 * ones that come sooner after it folded into one call when the interval is up (so the last value
 * pushed is always applied). For displays fed faster than they are worth repainting.
 */
export class LatestEvery<T> {
  private last = -Infinity;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: { value: T } | null = null;

  constructor(
    private readonly ms: number,
    private readonly apply: (value: T) => void,
    private readonly now: () => number = () => performance.now(),
  ) {}

  push(value: T): void {
    this.pending = { value };
    if (this.timer !== null) return;
    const wait = this.last + this.ms - this.now();
    if (wait <= 0) this.flush();
    else this.timer = setTimeout(() => this.flush(), wait);
  }

  /** Applies `value` now, in place of any value not applied yet (the interval counts from now). */
  applyNow(value: T): void {
    this.pending = { value };
    this.cancelTimer();
    this.flush();
  }

  /** Drops a value not applied yet. */
  cancel(): void {
    this.cancelTimer();
    this.pending = null;
  }

  private cancelTimer(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  private flush(): void {
    this.timer = null;
    const p = this.pending;
    if (!p) return;
    this.pending = null;
    this.last = this.now();
    this.apply(p.value);
  }
}
