import { SHORTCUTS } from './keys';

const GESTURES: [string, string][] = [
  ['drag', 'move the light (the dot shows where it comes from)'],
  ['right-drag, Shift/Ctrl/Alt + drag, two fingers', 'orbit the camera'],
  ['wheel, pinch', 'zoom'],
];

/** A view that shares a page that scrolls leaves it the wheel until it has focus, and a finger's vertical swipe (PointerControls). */
const SHARED_PAGE_GESTURES: [string, string][] = [
  ['drag (a finger: start sideways)', 'move the light (the dot shows where it comes from); a swipe up or down scrolls the page'],
  ['right-drag, Shift/Ctrl/Alt + drag, two fingers', 'orbit the camera'],
  ['wheel after a click on the view, Ctrl + wheel, pinch', 'zoom (before that click the wheel scrolls the page)'],
];

function row(gesture: string, what: string): [HTMLElement, HTMLElement] {
  const dt = document.createElement('dt');
  dt.textContent = gesture;
  const dd = document.createElement('dd');
  dd.textContent = what;
  return [dt, dd];
}

/** The `?` overlay: which gesture and which key does what. It lives inside the viewer, so embeds have it too. */
export class HelpOverlay {
  readonly el: HTMLElement;
  readonly button: HTMLButtonElement;
  private readonly list: HTMLDListElement;
  private gestures = 0;

  constructor(parent: HTMLElement, sharesPage = false) {
    this.el = document.createElement('div');
    this.el.className = 'sl-help';
    this.el.hidden = true;
    const h = document.createElement('h2');
    h.textContent = 'Controls';
    const dl = (this.list = document.createElement('dl'));
    for (const [k, v] of sharesPage ? SHARED_PAGE_GESTURES : GESTURES) this.addGesture(k, v);
    for (const s of SHORTCUTS) dl.append(...row(s.shown ?? s.keys.join(' '), s.label));
    const note = document.createElement('p');
    note.textContent = 'Keys work while the view has focus: click it (that click leaves the light where it is) or Tab to it.';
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

  /** A gesture row after the others, before the keys: the app page adds its drop, which an embedded viewer does not take. */
  addGesture(gesture: string, what: string): void {
    const before = this.list.children[this.gestures * 2] ?? null;
    for (const e of row(gesture, what)) this.list.insertBefore(e, before);
    this.gestures++;
  }

  toggle(on = this.el.hidden): void {
    this.el.hidden = !on;
  }
}
