/** An in-page message (a parse error with its line, a shader error): never a blank page, never an alert(). */
export class MessageBox {
  private readonly el: HTMLElement;
  private readonly text: HTMLElement;

  constructor(parent: HTMLElement) {
    this.el = document.createElement('div');
    this.el.className = 'sl-message';
    this.el.setAttribute('role', 'alert');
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

  show(message: string, kind: 'error' | 'fatal'): void {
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
