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
const GAP = 4; // CSS px between the box and what floats over the view beside it

const overlap = (a: CssRect, b: CssRect) =>
  Math.max(0, Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x)) * Math.max(0, Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y));

/**
 * Where the probe's box goes: the first of the view's corners (top left, top right, bottom right,
 * bottom left) where it covers none of the pane probed, so that pane stays in sight beside its
 * numbers; in the single view (every corner over the pane), the first where it covers none of what
 * the probe draws: the points given (its point and its vectors' tips), with the marker's room; where
 * each corner covers some of that, the one that covers least. `over`: what floats over the view
 * (a narrow viewer's panel, or its button): a corner under one moves down below it (a top
 * corner) or up above it (a bottom one), and one that cannot is not taken while another can.
 */
export function probeBoxCorner(view: { w: number; h: number }, box: { w: number; h: number }, pane: CssRect, drawn: readonly { x: number; y: number }[], labelled: boolean, over: readonly CssRect[] = []): { x: number; y: number } {
  const { x, y } = probeBoxPlace(view, box, pane, drawn, labelled, over);
  return { x, y };
}

/** probeBoxCorner's corner, and whether the box there hides some of what the probe draws. */
export function probeBoxPlace(view: { w: number; h: number }, box: { w: number; h: number }, pane: CssRect, drawn: readonly { x: number; y: number }[], labelled: boolean, over: readonly CssRect[] = []): { x: number; y: number; hides: boolean } {
  const top = labelled ? LABELLED_TOP : MARGIN;
  const right = Math.max(MARGIN, view.w - MARGIN - box.w);
  const bottom = Math.max(top, view.h - BOTTOM - box.h);
  const at = (c: { x: number; y: number }): CssRect => ({ x: c.x, y: c.y, w: box.w, h: box.h });
  const clear = (c: { x: number; y: number }) => over.every((r) => overlap(at(c), r) === 0);
  // each corner moved out of what floats over the view, down from the top or up from the bottom
  const moved = (c: { x: number; y: number }, down: boolean) => {
    let y = c.y;
    for (let pass = 0; pass < over.length; pass++) {
      const under = over.find((r) => overlap(at({ x: c.x, y }), r) > 0);
      if (!under) break;
      y = down ? under.y + under.h + GAP : under.y - GAP - box.h;
    }
    return { x: c.x, y };
  };
  const corners = [{ x: MARGIN, y: top }, { x: right, y: top }, { x: right, y: bottom }, { x: MARGIN, y: bottom }];
  const inView = corners.map((c, k) => moved(c, k < 2)).filter((c) => clear(c) && c.y >= 0 && c.y + box.h <= view.h);
  // (where no corner can clear what floats over the view, as a narrow viewer's open panel, the corners as they are)
  const choices = inView.length ? inView : corners;
  // what the probe draws, with the marker's room round it
  const xs = drawn.map((p) => p.x), ys = drawn.map((p) => p.y);
  const near: CssRect = { x: Math.min(...xs) - 12, y: Math.min(...ys) - 12, w: Math.max(...xs) - Math.min(...xs) + 24, h: Math.max(...ys) - Math.min(...ys) + 24 };
  const least = choices.reduce((best, c) => (overlap(at(c), near) < overlap(at(best), near) ? c : best));
  const c = choices.find((c) => overlap(at(c), pane) === 0) ?? choices.find((c) => overlap(at(c), near) === 0);
  return c ? { ...c, hides: false } : { ...least, hides: true };
}

/** The font size (CSS px) at which a box `natural` px wide at `font` px fits `room` px (never below `least`). */
export function fittedFont(natural: number, font: number, room: number, least: number): number {
  return natural <= room ? font : Math.max(least, Math.floor((font * room) / natural * 4) / 4);
}

const LEAST_FONT = 7; // CSS px: the smallest the box's font gets to fit a narrow view

/**
 * What floats over the view, in CSS px from its top left: its host's other children that overlap
 * it (a narrow viewer's panel, or the panel's button alone: viewer.css), not the panel beside it.
 */
function floatingOver(view: HTMLElement): CssRect[] {
  const v = view.getBoundingClientRect();
  const over: CssRect[] = [];
  for (const el of view.parentElement?.children ?? []) {
    if (el === view) continue;
    const r = el.getBoundingClientRect();
    const rect = { x: r.left - v.left, y: r.top - v.top, w: r.width, h: r.height };
    if (overlap(rect, { x: 0, y: 0, w: v.width, h: v.height }) > 0) over.push(rect);
  }
  return over;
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
    this.box.classList.toggle('sl-probe-hint', state === 'hint');
    this.dot.hidden = state === null || state === 'hint';
    this.box.style.left = this.box.style.top = this.box.style.fontSize = '';
    this.box.classList.remove('sl-probe-wrap');
    if (state === null) return;
    const view = this.box.parentElement!;
    const size = { w: view.clientWidth, h: view.clientHeight };
    const over = floatingOver(view);
    if (state === 'hint') {
      this.box.textContent = 'probe: click or drag on the model to see the formula at a point (key p ends it)';
      // (it wraps to the view's width: see viewer.css) the top left, below the panes' labels, or
      // below what floats there: no pane is probed yet, nor any point drawn to leave in sight
      const at = probeBoxCorner(size, { w: this.box.offsetWidth, h: this.box.offsetHeight }, { x: 0, y: 0, w: 0, h: 0 }, [{ x: -99, y: -99 }], labelled, over);
      this.box.style.left = `${at.x}px`;
      this.box.style.top = `${at.y}px`;
      return;
    }
    this.box.textContent = state.text;
    // its columns line up in a fixed-width font, so a view too narrow for its lines gets a smaller
    // font rather than lines cut off or wrapped (a phone held upright: about 9 px), and wraps only
    // below the smallest
    const room = size.w - 2 * MARGIN;
    const natural = this.box.scrollWidth + (this.box.offsetWidth - this.box.clientWidth);
    let font = parseFloat(getComputedStyle(this.box).fontSize);
    if (natural > room) {
      font = fittedFont(natural, font, room, LEAST_FONT);
      this.box.style.fontSize = `${font}px`;
      if (this.box.scrollWidth > this.box.clientWidth) this.box.classList.add('sl-probe-wrap');
    }
    this.dot.style.left = `${state.x}px`;
    this.dot.style.top = `${state.y}px`;
    const place = () => probeBoxPlace(size, { w: this.box.offsetWidth, h: this.box.offsetHeight }, state.pane, [state, ...state.tips], labelled, over);
    // a small view (an embedded viewer 300 px high) where the box hides the point from every
    // corner: a smaller font, down to the smallest, until a corner leaves it in sight
    let at = place();
    while (at.hides && font > LEAST_FONT && !this.box.classList.contains('sl-probe-wrap')) {
      font = Math.max(LEAST_FONT, font - 1);
      this.box.style.fontSize = `${font}px`;
      at = place();
    }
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
