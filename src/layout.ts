import type { Settings } from './settings';

/** A pane name of `panes=`: a shading of the `shading` key, or `blinn` / `toon`. */
export type PaneName = 'gouraud' | 'phong' | 'flat' | 'facet' | 'unlit' | 'blinn' | 'toon';
export const PANE_NAMES: PaneName[] = ['gouraud', 'phong', 'flat', 'facet', 'unlit', 'blinn', 'toon'];

export interface Pane {
  label: string;
  /** The label's first words, what a narrow viewer shows of it (the rest, a formula or a note, is left out there). */
  name: string;
  /** The shared settings with this pane's technique on top (camera and light are the same for all). */
  settings: Settings;
  /** In drawing-buffer pixels, bottom-left origin (gl.viewport's convention). */
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Each pane's label: its name, then what a narrow viewer leaves out. */
const PANE_LABELS: Record<PaneName, [string, string]> = {
  gouraud: ['Gouraud', ''], phong: ['Phong', ''], flat: ['flat', ' (flat qualifier)'], facet: ['facet', ' (face normal)'], unlit: ['unlit', ''], blinn: ['Blinn-Phong', ''], toon: ['toon', ''],
};

/** What a pane changes: only the technique, never the camera, the light or the material. */
function technique(name: PaneName, s: Settings): Partial<Settings> {
  switch (name) {
    case 'gouraud': case 'phong': case 'flat': case 'facet': case 'unlit':
      return { shading: name, specular: 'phong', toon: 0 };
    case 'blinn':
      return { shading: 'phong', specular: 'blinn', toon: 0 };
    case 'toon':
      return { shading: 'phong', toon: s.toon || 3 };
  }
}

/** The lab's Figure 2: the three terms and their sum, each labelled with its part of the formula. */
const TERM_PANES: [Settings['term'], [string, string]][] = [
  ['ambient', ['ambient', ' ρa·La']],
  ['diffuse', ['diffuse', ' ρd·Ld·max(−n·l, 0)']],
  ['specular', ['specular', ' ρs·Ls·max(r·e, 0)^s']],
  ['total', ['total', ' Lf']],
];

/**
 * Splits the drawing buffer into equal panes (whole pixels, so a pane is exactly a single view of
 * that size): up to 3 in a row, then 2 rows; a tall canvas stacks them instead. A last row with
 * fewer panes than the others is centred under them (5 panes: 3 above, 2 below in the middle).
 */
export function paneLayout(s: Settings, width: number, height: number): Pane[] {
  const list: [[string, string], Partial<Settings>][] =
    s.layout === 'terms'
      ? TERM_PANES.map(([term, label]) => [label, { term }])
      : s.layout === 'compare'
        ? s.panes.map((p) => [PANE_LABELS[p], technique(p, s)])
        : [[['', ''], {}]];
  const n = list.length;
  let cols = n <= 3 ? n : Math.ceil(n / 2);
  if (height > width * 1.2) cols = n <= 3 ? 1 : 2;
  const rows = Math.ceil(n / cols);
  const w = Math.floor(width / cols);
  const h = Math.floor(height / rows);
  return list.map(([[name, more], over], i) => {
    const col = i % cols;
    const row = Math.floor(i / cols);
    const inRow = Math.min(cols, n - row * cols);
    const x = Math.floor(((cols - inRow) * w) / 2) + col * w;
    return { label: name + more, name, settings: { ...s, ...over }, x, y: height - (row + 1) * h, w, h };
  });
}
