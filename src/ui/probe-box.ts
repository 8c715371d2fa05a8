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

/** The probe's box (top left of the view) and its marker on the point. */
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
   * from the top left. `labelled`: the panes have labels at their top left, which the box goes below.
   */
  show(state: null | 'hint' | { text: string; x: number; y: number }, labelled = false): void {
    this.box.hidden = state === null;
    this.box.classList.toggle('sl-probe-low', labelled);
    this.dot.hidden = state === null || state === 'hint';
    if (state === null) return;
    if (state === 'hint') {
      this.box.textContent = 'probe: click or drag on the model to see the formula at a point (key p ends it)';
      return;
    }
    this.box.textContent = state.text;
    this.dot.style.left = `${state.x}px`;
    this.dot.style.top = `${state.y}px`;
  }

  get text(): string {
    return this.box.hidden ? '' : this.box.textContent ?? '';
  }
}
