const SVG = 'http://www.w3.org/2000/svg';

/**
 * The view's full-screen button (and the `f` key's target): the viewer's box, its panel with it,
 * fills the screen, for a class shown it on a projector. Hidden where the page cannot give it
 * (an iframe without `allowfullscreen`).
 */
export class FullscreenButton {
  readonly button: HTMLButtonElement;

  constructor(parent: HTMLElement, private readonly target: HTMLElement, private readonly onError: (message: string) => void) {
    const b = (this.button = document.createElement('button'));
    b.type = 'button';
    b.className = 'sl-fullscreen-button';
    b.title = 'Full screen (f)';
    b.setAttribute('aria-label', 'Full screen');
    b.setAttribute('aria-pressed', 'false');
    b.hidden = !document.fullscreenEnabled;
    // four corners, drawn (no icon font, nothing to fetch)
    const svg = document.createElementNS(SVG, 'svg');
    svg.setAttribute('viewBox', '0 0 12 12');
    svg.setAttribute('aria-hidden', 'true');
    const path = document.createElementNS(SVG, 'path');
    path.setAttribute('d', 'M1 4V1h3M8 1h3v3M11 8v3H8M4 11H1V8');
    svg.append(path);
    b.append(svg);
    b.addEventListener('click', () => this.toggle());
    document.addEventListener('fullscreenchange', this.changed);
    parent.append(b);
  }

  /** Whether the viewer's box is the element shown full screen. */
  get on(): boolean {
    return (this.target.getRootNode() as Document | ShadowRoot).fullscreenElement === this.target;
  }

  /** Leaves full screen (whatever is shown so), or asks for it; a refusal is said (`onError`). */
  toggle(): void {
    if (document.fullscreenElement) void document.exitFullscreen().catch(() => {});
    else if (document.fullscreenEnabled) this.target.requestFullscreen().catch((e: Error) => this.onError(`Full screen was refused: ${e.message}`));
  }

  private readonly changed = (): void => {
    this.button.setAttribute('aria-pressed', String(this.on));
  };

  dispose(): void {
    document.removeEventListener('fullscreenchange', this.changed);
  }
}
