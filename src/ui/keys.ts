import { defaultSettings, type Settings } from '../settings';

/** One keyboard shortcut: the key, what it does, and the settings change it makes. */
export interface Shortcut {
  keys: string[];
  label: string;
  apply?: (s: Settings) => Partial<Settings>;
}

const SHADINGS: Settings['shading'][] = ['gouraud', 'phong', 'flat', 'facet', 'unlit'];
const WIRES: Settings['wire'][] = ['off', 'overlay', 'only'];
const next = <T>(list: T[], v: T): T => list[(list.indexOf(v) + 1) % list.length];

export const SHORTCUTS: Shortcut[] = [
  { keys: ['+', '='], label: 'shininess up (smaller highlight)', apply: (s) => ({ shininess: Math.min(1024, Math.round(s.shininess * 1.25 + 1)) }) },
  { keys: ['-', '_'], label: 'shininess down (larger highlight)', apply: (s) => ({ shininess: Math.max(1, Math.round((s.shininess - 1) / 1.25)) }) },
  { keys: ['s'], label: 'next shading: Gouraud, Phong, flat, facet, unlit', apply: (s) => ({ shading: next(SHADINGS, s.shading) }) },
  { keys: ['b'], label: 'Phong / Blinn-Phong specular', apply: (s) => ({ specular: s.specular === 'phong' ? 'blinn' : 'phong' }) },
  { keys: ['w'], label: 'wireframe: off, overlay, edges only', apply: (s) => ({ wire: next(WIRES, s.wire) }) },
  { keys: ['h'], label: 'headlight on/off', apply: (s) => ({ headlight: !s.headlight }) },
  { keys: ['t'], label: 'two-sided lighting on/off', apply: (s) => ({ twoside: !s.twoside }) },
  { keys: ['p'], label: 'probe on/off: click or drag on the model for the formula\'s numbers at a point', apply: (s) => ({ probe: !s.probe }) },
  { keys: ['c'], label: 'crease angle 30° / off (180°): sharp edges shade sharp', apply: (s) => ({ crease: s.crease < 180 ? 180 : 30 }) },
  { keys: ['n'], label: 'vertex normals as lines on/off', apply: (s) => ({ normallines: !s.normallines }) },
  { keys: ['a'], label: 'transparency (the file\'s alpha) on/off', apply: (s) => ({ alpha: !s.alpha }) },
  { keys: ['r'], label: 'reset camera and light', apply: () => ({ cam: defaultSettings().cam, light: defaultSettings().light }) },
  { keys: ['?'], label: 'this help' },
];

/** The settings change for a key, or null when the key is not a shortcut (or is '?'). */
export function shortcutFor(key: string, s: Settings): Partial<Settings> | null {
  const sc = SHORTCUTS.find((k) => k.keys.includes(key));
  return sc?.apply ? sc.apply(s) : null;
}
