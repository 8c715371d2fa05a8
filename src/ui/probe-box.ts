import type { Settings } from '../settings';
import type { Evaluation, ProbeValues, V3 } from '../shading/probe';

const f2 = (x: number) => (Math.abs(x) < 0.005 ? 0 : x).toFixed(2);
const vec = (v: V3) => `(${v.map((x) => f2(x).padStart(5)).join(' ')})`;
const rgb = (v: V3) => `rgb(${v.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255)).join(', ')})`;

const HOW: Record<ProbeValues['how'], string> = {
  fragment: 'per fragment',
  interpolated: 'Gouraud: the corners\' Lf interpolated',
  provoking: 'flat: the last corner\'s Lf',
  unlit: 'unlit: the albedo alone',
};

/** The terms of one evaluation, a line each, as the lab writes the formula, their values in one column. */
function terms(e: Evaluation, s: Pick<Settings, 'specular' | 'shininess' | 'toon'>): string[] {
  const lobe = s.specular === 'blinn' ? 'n·h' : 'r·e';
  const rows: [string, V3, string][] = [
    ['ρa·La', e.ambient, ''],
    [`ρd·Ld·max(−n·l, 0)       −n·l = ${f2(e.cosLight).padStart(5)}`, e.diffuse, s.toon > 0 ? ` (toon: ${s.toon} bands)` : ''],
    [`ρs·Ls·max(${lobe}, 0)^${s.shininess}`.padEnd(25) + `${lobe} = ${f2(e.cosLobe).padStart(5)}`, e.specular, e.cosLight <= 0 ? ' (no light reaches it)' : ''],
    ['Lf', e.total, ''],
  ];
  const width = Math.max(...rows.map((r) => r[0].length));
  return rows.map(([left, v, note]) => `${left.padEnd(width)} = ${vec(v)}${note}`);
}

/** What the probe box says: the point, the vectors, the terms, and what the pixel shows (pure: tested in Node). */
export function probeText(v: ProbeValues, s: Pick<Settings, 'shading' | 'specular' | 'shininess' | 'toon' | 'debug'>, pane = '', translucent = false): string {
  const h = v.here;
  const white = h.albedo.every((c) => c === 1);
  const lines = [
    `probe${pane ? ` (${pane})` : ''} at ${vec(v.position)}${v.behind ? ', seen from behind' : ''}`,
    `n  = ${vec(h.n)}  the normal${s.shading === 'facet' ? ' of the face' : ', interpolated'} (cyan)`,
    `−l = ${vec(h.toLight)}  towards the light (yellow)`,
    `e  = ${vec(h.e)}  towards the eye (at you: not drawn)`,
    s.specular === 'blinn' ? `h  = ${vec(h.mirror)}  half vector of −l and e (pink)` : `r  = ${vec(h.mirror)}  reflect(l, n) (pink)`,
    ...(white ? [] : [`albedo ${vec(h.albedo)} tints ρa and ρd`]),
    ...terms(h, s),
  ];
  if (v.corners) lines.push(...v.corners.map((c, k) => `corner ${k + 1}: Lf = ${vec(c.total)}`));
  lines.push(`pixel: ${HOW[v.how]} → ${rgb(v.shown)}`);
  if (s.debug !== 'none') lines.push('(the debug view shows a vector, not this colour)');
  else if (translucent) lines.push('(translucent: the pixel blends this with what lies behind it)');
  return lines.join('\n');
}

/** A rectangle in CSS pixels from the view's top left. */
export interface CssRect {
  x: number;
  y: number;
  w: number;
  h: number;
}

const MARGIN = 8; // CSS px from the view's sides
const LABELLED_TOP = 36; // below the panes' labels
const BOTTOM = 40; // above the help button (bottom right) and the messages (bottom left)

/**
 * Where the probe's box goes: the first of the view's corners (top left, top right, bottom right,
 * bottom left) where it covers none of the pane probed, so that pane stays in sight beside its
 * numbers; in the single view (every corner over the pane), the first where it covers none of what
 * the probe draws: the points given (its point and its vectors' tips), with the marker's room.
 */
export function probeBoxCorner(view: { w: number; h: number }, box: { w: number; h: number }, pane: CssRect, drawn: readonly { x: number; y: number }[], labelled: boolean): { x: number; y: number } {
  const top = labelled ? LABELLED_TOP : MARGIN;
  const right = Math.max(MARGIN, view.w - MARGIN - box.w);
  const bottom = Math.max(top, view.h - BOTTOM - box.h);
  const corners = [{ x: MARGIN, y: top }, { x: right, y: top }, { x: right, y: bottom }, { x: MARGIN, y: bottom }];
  const covers = (c: { x: number; y: number }, r: CssRect) => c.x < r.x + r.w && c.x + box.w > r.x && c.y < r.y + r.h && c.y + box.h > r.y;
  // what the probe draws, with the marker's room round it
  const xs = drawn.map((p) => p.x), ys = drawn.map((p) => p.y);
  const near: CssRect = { x: Math.min(...xs) - 12, y: Math.min(...ys) - 12, w: Math.max(...xs) - Math.min(...xs) + 24, h: Math.max(...ys) - Math.min(...ys) + 24 };
  return corners.find((c) => !covers(c, pane)) ?? corners.find((c) => !covers(c, near)) ?? corners[0];
}

/** The probe's box (in a corner of the view: see probeBoxCorner) and its marker on the point. */
export class ProbeBox {
  private readonly box: HTMLElement;
  private readonly dot: HTMLElement;

  constructor(parent: HTMLElement) {
    this.box = document.createElement('pre');
    this.box.className = 'sl-probe';
    this.box.hidden = true;
    this.dot = document.createElement('div');
    this.dot.className = 'sl-probe-dot';
    this.dot.hidden = true;
    parent.append(this.box, this.dot);
  }

  /**
   * Hidden (probe off), a hint (no point yet), or the values at a point shown at (x, y) CSS pixels
   * from the top left, in `pane`, its vectors' tips at `tips` (CSS pixels too). `labelled`: the
   * panes have labels at their top left, which the box goes below.
   */
  show(state: null | 'hint' | { text: string; x: number; y: number; pane: CssRect; tips: { x: number; y: number }[] }, labelled = false): void {
    this.box.hidden = state === null;
    this.box.classList.toggle('sl-probe-low', labelled);
    this.dot.hidden = state === null || state === 'hint';
    this.box.style.left = this.box.style.top = ''; // the stylesheet's top left, for the hint
    if (state === null) return;
    if (state === 'hint') {
      this.box.textContent = 'probe: click or drag on the model to see the formula at a point (key p ends it)';
      return;
    }
    this.box.textContent = state.text;
    this.dot.style.left = `${state.x}px`;
    this.dot.style.top = `${state.y}px`;
    const view = this.box.parentElement!;
    const at = probeBoxCorner({ w: view.clientWidth, h: view.clientHeight }, { w: this.box.offsetWidth, h: this.box.offsetHeight }, state.pane, [state, ...state.tips], labelled);
    this.box.style.left = `${at.x}px`;
    this.box.style.top = `${at.y}px`;
  }

  /** Where the box is, in CSS pixels from the view's top left (for tests). */
  get rect(): CssRect {
    return { x: this.box.offsetLeft, y: this.box.offsetTop, w: this.box.offsetWidth, h: this.box.offsetHeight };
  }

  get text(): string {
    return this.box.hidden ? '' : this.box.textContent ?? '';
  }
}
