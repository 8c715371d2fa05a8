/** How long the hint stays after the last wheel turn that called it (ms). */
const SHOWN_MS = 1500;

/**
 * A short line in the middle of the view for a moment, that says how to do what a gesture did
 * not do: over a view that shares its page, the wheel scrolls the page until the view has focus.
 */
export class PassingHint {
  private readonly el: HTMLElement;
  private timer = 0;

  constructor(parent: HTMLElement) {
    this.el = document.createElement('div');
    this.el.className = 'sl-passing-hint';
    this.el.hidden = true;
    this.el.setAttribute('aria-hidden', 'true'); // a hint for the wheel: from the keyboard the view has focus, and Page Up / Down zoom
    parent.append(this.el);
  }

  show(text: string): void {
    this.el.textContent = text;
    this.el.hidden = false;
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => (this.el.hidden = true), SHOWN_MS);
  }

  dispose(): void {
    clearTimeout(this.timer);
  }
}
