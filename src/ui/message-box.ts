/**
 * An in-page message (a parse error with its line, a shader error): never a blank page, never an
 * alert(). With `className` 'sl-notice': a note that asks for no action at once (settings ignored),
 * announced politely rather than as an alert.
 */
export class MessageBox {
  private readonly el: HTMLElement;
  private readonly text: HTMLElement;

  constructor(parent: HTMLElement, className: 'sl-message' | 'sl-notice' = 'sl-message') {
    this.el = document.createElement('div');
    this.el.className = className;
    this.el.setAttribute('role', className === 'sl-message' ? 'alert' : 'status');
    this.el.hidden = true;
    this.text = document.createElement('pre');
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = '×';
    close.setAttribute('aria-label', 'Dismiss');
    close.addEventListener('click', () => this.hide());
    this.el.append(this.text, close);
    parent.append(this.el);
  }

  show(message: string, kind: 'error' | 'fatal' | 'notice'): void {
    this.text.textContent = message;
    this.el.dataset.kind = kind;
    this.el.hidden = false;
  }

  hide(): void {
    if (this.el.dataset.kind !== 'fatal') this.el.hidden = true;
  }

  get visible(): string | null {
    return this.el.hidden ? null : this.text.textContent;
  }
}
