import viewerCss from './ui/viewer.css?inline';
import { isSettingKey, parseSetting, SETTING_KEYS, unknownSetting, type Settings } from './settings';
import { Viewer, type ViewerStats } from './viewer';
import { Panel } from './ui/panel';
import type { MeshSource } from './load/load-mesh';

/** Attributes: every settings key (same names and values as the URL hash), `src` for the model, `controls`. */
const ATTRIBUTES = [...SETTING_KEYS.filter((k) => k !== 'model'), 'src', 'controls'];

/** The attributes any element may carry (HTML's global ones, and width and height, which pages put on embeds). */
const PAGE_ATTRIBUTES = /^(id|class|style|title|lang|dir|hidden|tabindex|slot|part|role|is|inert|autofocus|accesskey|draggable|translate|spellcheck|contenteditable|enterkeyhint|inputmode|popover|nonce|width|height|name|data-.*|aria-.*|on.*)$/;

let sheet: CSSStyleSheet | null = null;

/**
 * HTMLElement, or a stand-in where there is none: the library's file also runs as its own mesh
 * worker (lib.ts), where the element's class is defined and never used.
 */
const ElementBase: typeof HTMLElement = typeof HTMLElement === 'undefined' ? (class {} as typeof HTMLElement) : HTMLElement;

/**
 * `<shading-viewer src="models/bunny.off" shading="phong" specular="blinn" toon="3">`: one viewer in
 * a shadow root. The app page uses this same element. Events (from the element): `load`, `error`
 * (detail: the LoadError with file and line, or a ShaderCompileError), `change` (detail: settings).
 * It takes a WebGL context only once it is on screen; off-screen, it gives it back (browsers keep
 * about 16 alive) and restores it when scrolled back into view.
 */
export class ShadingViewerElement extends ElementBase {
  static observedAttributes = ATTRIBUTES;
  private viewerImpl: Viewer | null = null;
  private visibility: IntersectionObserver | null = null;
  /** Watches the attributes no setting observes, for mistyped names (see checkName). */
  private unknownNames: MutationObserver | null = null;
  private pending: Partial<Settings> = {};
  /** Each attribute whose value is not one its setting takes, and why (shown by the viewer's note). */
  private readonly badAttributes = new Map<string, string>();
  private hideTimer = 0;

  /** Set by the app page before the element is connected: its panel copies links to the app (see Panel). */
  appPage = false;
  /**
   * Set by the app page, shown alone (not in an iframe's `?embed`), before the element is connected:
   * the view is the page, and takes the wheel and every swipe; elsewhere it shares a page that
   * scrolls (Viewer's `sharesPage`).
   */
  ownsPage = false;

  /** The viewer behind the element (created when the element is connected). */
  get viewer(): Viewer | null {
    return this.viewerImpl;
  }

  connectedCallback(): void {
    if (this.viewerImpl) return;
    const root = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    sheet ??= makeSheet();
    root.adoptedStyleSheets = [sheet];
    const host = document.createElement('div');
    host.className = 'sl-host';
    root.append(host);
    // a mistyped attribute (shadng="phong") would be silently ignored: it is told, as a mistyped
    // link's key is, whether it is there from the start or set later (the browser reports changes
    // of the observed attributes alone: the others are watched)
    for (const { name } of this.attributes) this.checkName(name);
    this.unknownNames = new MutationObserver((records) => {
      let changed = false;
      for (const { attributeName } of records) if (attributeName && this.checkName(attributeName)) changed = true;
      if (changed) this.viewerImpl?.notice([...this.badAttributes.values()]);
    });
    this.unknownNames.observe(this, { attributes: true });
    const initial: Partial<Settings> = { ...this.fromAttributes(), ...this.pending };
    this.pending = {};
    const v = (this.viewerImpl = new Viewer(host, initial, { sharesPage: !this.ownsPage }));
    if (this.badAttributes.size) v.notice([...this.badAttributes.values()]);
    for (const type of ['load', 'error', 'change']) {
      v.addEventListener(type, (e) => this.dispatchEvent(new CustomEvent(type, { detail: (e as CustomEvent).detail })));
    }
    v.addEventListener('frame', () => (this.dataset.frame = String(v.frame)));
    if (this.hasAttribute('controls')) new Panel(host, v, (f) => void v.load(f), this.appPage ? 'app' : 'element'); // it lives as long as the viewer
    // no WebGL context before the element is seen (browsers keep about 16): the first observation
    // resumes it at once if it is on screen; the model loads meanwhile either way
    v.suspendUntilSeen();
    this.visibility = new IntersectionObserver((entries) => {
      const on = entries[entries.length - 1].isIntersecting;
      clearTimeout(this.hideTimer);
      if (on) v.resume();
      else {
        v.visibilityKnown();
        this.hideTimer = window.setTimeout(() => v.suspend(), 500);
      }
    });
    this.visibility.observe(this);
  }

  /**
   * Keeps `name` in the bad attributes' list while it is set and is no attribute of this element
   * (with the one it most likely meant: a setting's name, or `src` for the model); true if the list changed.
   */
  private checkName(name: string): boolean {
    if (ATTRIBUTES.includes(name) || PAGE_ATTRIBUTES.test(name)) return false;
    const before = this.badAttributes.get(name);
    if (this.hasAttribute(name)) this.badAttributes.set(name, unknownSetting(name, 'an attribute of shading-viewer', (k) => (k === 'model' ? 'src' : k)));
    else this.badAttributes.delete(name);
    return this.badAttributes.get(name) !== before;
  }

  disconnectedCallback(): void {
    // removed from the page: release the GPU objects, the context and every listener
    this.dispose();
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    if (name === 'controls') return;
    const key = name === 'src' ? 'model' : name;
    if (!isSettingKey(key)) return;
    const before = this.badAttributes.get(name);
    const v = value === null ? undefined : this.parseAttribute(name, key, value);
    if (value === null) this.badAttributes.delete(name);
    // the note is the bad attributes' list again only when this one's verdict changed: a good value
    // after a good one leaves a note from a script or a drop in place
    if (this.badAttributes.get(name) !== before) this.viewerImpl?.notice([...this.badAttributes.values()]);
    if (v === undefined) return;
    if (this.viewerImpl) this.viewerImpl.set({ [key]: v });
    else this.pending = { ...this.pending, [key]: v };
  }

  private fromAttributes(): Partial<Settings> {
    const out: Partial<Record<keyof Settings, unknown>> = {};
    for (const name of ATTRIBUTES) {
      const value = this.getAttribute(name);
      const key = name === 'src' ? 'model' : name;
      if (value === null || !isSettingKey(key)) continue;
      const v = this.parseAttribute(name, key, value);
      if (v !== undefined) out[key] = v;
    }
    return out as Partial<Settings>;
  }

  /** An attribute's value as its setting, or undefined with the reason kept for the viewer's note. */
  private parseAttribute<K extends keyof Settings>(name: string, key: K, value: string): Settings[K] | undefined {
    const problems: string[] = [];
    const v = parseSetting(key, value, problems);
    if (problems.length) this.badAttributes.set(name, problems[0].replace(/^model:/, 'src:'));
    else this.badAttributes.delete(name);
    return v;
  }

  /** The current settings (a copy); assigning a partial object updates those keys. */
  get settings(): Settings {
    return this.viewerImpl?.settings ?? ({ ...this.pending } as Settings);
  }
  set settings(partial: Partial<Settings>) {
    if (this.viewerImpl) this.viewerImpl.set(partial);
    else this.pending = { ...this.pending, ...partial };
  }

  /** Resolves when the frame showing the current model and settings is drawn. */
  get ready(): Promise<void> {
    return this.viewerImpl ? this.viewerImpl.ready() : Promise.reject(new Error('shading-viewer: not connected'));
  }

  get stats(): ViewerStats | null {
    return this.viewerImpl?.stats ?? null;
  }

  /** Loads a URL, a File or an ArrayBuffer (the previous mesh stays if it fails). */
  load(source: MeshSource, name?: string): Promise<void> {
    if (!this.viewerImpl) return Promise.reject(new Error('shading-viewer: not connected'));
    return this.viewerImpl.load(source, name);
  }

  /** A PNG of the current view, at 1x, 2x or 4x the canvas size. */
  toBlob(scale = 1): Promise<Blob> {
    if (!this.viewerImpl) return Promise.reject(new Error('shading-viewer: not connected'));
    return this.viewerImpl.toBlob(scale);
  }

  /** Releases everything (also done when the element leaves the page). */
  dispose(): void {
    clearTimeout(this.hideTimer);
    this.visibility?.disconnect();
    this.visibility = null;
    this.unknownNames?.disconnect();
    this.unknownNames = null;
    this.viewerImpl?.dispose();
    this.viewerImpl = null;
    this.shadowRoot?.replaceChildren();
  }
}

function makeSheet(): CSSStyleSheet {
  const s = new CSSStyleSheet();
  s.replaceSync(viewerCss);
  return s;
}

/** Registers `<shading-viewer>` once. */
export function defineShadingViewer(): void {
  if (!customElements.get('shading-viewer')) customElements.define('shading-viewer', ShadingViewerElement);
}

/** For pages that prefer a function: appends a viewer to `container`; call `dispose()` (or remove it) to release it. */
export function createViewer(container: HTMLElement, settings: Partial<Settings> = {}, opts: { controls?: boolean } = {}): ShadingViewerElement {
  defineShadingViewer();
  const el = document.createElement('shading-viewer') as ShadingViewerElement;
  if (opts.controls) el.setAttribute('controls', '');
  el.settings = settings;
  container.append(el);
  return el;
}
