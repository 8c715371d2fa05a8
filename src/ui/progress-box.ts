import { LatestEvery } from './latest-every';

/**
 * How often a shown box repaints, at most (ms). A download reports progress every 1%, and under a
 * software compositor (SwiftShader, no GPU) each repaint of the page costs several milliseconds
 * of CPU (about a third of a core at 60 a second) that the load it reports on is waiting for.
 */
const REPAINT_MS = 200;

/** A progress bar with a Cancel button for long loads (a 50 MB OFF takes a while to fetch and parse). */
export class ProgressBox {
  private readonly el: HTMLElement;
  private readonly bar: HTMLProgressElement;
  private readonly label: HTMLElement;
  private onCancel: (() => void) | null = null;
  private readonly updates = new LatestEvery<[string, number | null]>(REPAINT_MS, ([text, fraction]) => this.paint(text, fraction));

  constructor(parent: HTMLElement) {
    this.el = document.createElement('div');
    this.el.className = 'sl-progress';
    this.el.hidden = true;
    this.label = document.createElement('span');
    this.bar = document.createElement('progress');
    this.bar.max = 1;
    const cancel = document.createElement('button');
    cancel.type = 'button';
    cancel.textContent = 'Cancel';
    cancel.addEventListener('click', () => this.onCancel?.());
    this.el.append(this.label, this.bar, cancel);
    parent.append(this.el);
  }

  /**
   * fraction: 0..1, or null while the size is unknown (an indeterminate bar, which animates: for
   * waits that cannot be measured). The box appears at once; while shown, it follows the latest
   * text and fraction at most every REPAINT_MS.
   */
  show(text: string, fraction: number | null, onCancel: () => void): void {
    this.onCancel = onCancel;
    if (!this.el.hidden) return this.updates.push([text, fraction]);
    this.updates.applyNow([text, fraction]);
    this.el.hidden = false;
  }

  hide(): void {
    this.updates.cancel();
    this.el.hidden = true;
    this.onCancel = null;
  }

  private paint(text: string, fraction: number | null): void {
    this.label.textContent = text;
    if (fraction === null) this.bar.removeAttribute('value');
    else this.bar.value = fraction;
  }
}
