import type { Pane } from '../layout';

/** A label over each pane of a layout (DOM, so it stays sharp and selectable); none for one view. */
export class PaneLabels {
  private readonly els: HTMLElement[] = [];

  constructor(private readonly root: HTMLElement) {}

  /** panes in drawing-buffer pixels (bottom-left origin) of a width × height canvas. */
  place(panes: Pane[], width: number, height: number): void {
    const labels = panes.length > 1 ? panes : [];
    while (this.els.length > labels.length) this.els.pop()!.remove();
    labels.forEach((p, i) => {
      let el = this.els[i];
      if (!el) {
        el = document.createElement('div');
        el.className = 'sl-pane-label';
        this.root.append(el);
        this.els.push(el);
      }
      el.textContent = p.label;
      el.style.left = `${(p.x / width) * 100}%`;
      el.style.top = `${((height - p.y - p.h) / height) * 100}%`;
    });
  }
}
