/** A progress bar with a Cancel button for long loads (a 50 MB OFF takes a while to fetch and parse). */
export class ProgressBox {
  private readonly el: HTMLElement;
  private readonly bar: HTMLProgressElement;
  private readonly label: HTMLElement;
  private onCancel: (() => void) | null = null;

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

  /** fraction: 0..1, or null while the size is unknown (an indeterminate bar). */
  show(text: string, fraction: number | null, onCancel: () => void): void {
    this.label.textContent = text;
    if (fraction === null) this.bar.removeAttribute('value');
    else this.bar.value = fraction;
    this.onCancel = onCancel;
    this.el.hidden = false;
  }

  hide(): void {
    this.el.hidden = true;
    this.onCancel = null;
  }
}
