import { SHORTCUTS } from './keys';

/** The `?` overlay: which gesture and which key does what. It lives inside the viewer, so embeds have it too. */
export class HelpOverlay {
  readonly el: HTMLElement;
  readonly button: HTMLButtonElement;

  constructor(parent: HTMLElement) {
    this.el = document.createElement('div');
    this.el.className = 'sl-help';
    this.el.hidden = true;
    const rows: [string, string][] = [
      ['drag', 'move the light (the dot shows where it comes from)'],
      ['right-drag, Shift/Ctrl/Alt + drag, two fingers', 'orbit the camera'],
      ['wheel, pinch', 'zoom'],
      ...SHORTCUTS.map((s): [string, string] => [s.keys.join(' '), s.label]),
    ];
    const h = document.createElement('h2');
    h.textContent = 'Controls';
    const dl = document.createElement('dl');
    for (const [k, v] of rows) {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = v;
      dl.append(dt, dd);
    }
    const note = document.createElement('p');
    note.textContent = 'Keys work while the view has focus (click it or Tab to it).';
    this.el.append(h, dl, note);
    this.el.addEventListener('click', () => this.toggle(false));
    this.button = document.createElement('button');
    this.button.type = 'button';
    this.button.className = 'sl-help-button';
    this.button.textContent = '?';
    this.button.setAttribute('aria-label', 'Controls help');
    this.button.addEventListener('click', () => this.toggle());
    parent.append(this.el, this.button);
  }

  toggle(on = this.el.hidden): void {
    this.el.hidden = !on;
  }
}
