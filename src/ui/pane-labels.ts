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
      // the name, then the rest, which a narrow viewer hides (viewer.css): the text is the label
      // either way (made again only when it changes: this runs every frame)
      if (el.textContent !== p.label) {
        const rest = p.label.slice(p.name.length);
        el.replaceChildren(p.name, ...(rest ? [Object.assign(document.createElement('span'), { className: 'sl-pane-more', textContent: rest })] : []));
      }
      el.style.left = `${(p.x / width) * 100}%`;
      el.style.top = `${((height - p.y - p.h) / height) * 100}%`;
    });
  }
}
