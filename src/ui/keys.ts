import { defaultSettings, type Settings } from '../settings';
import { wrapDegrees, zoomedDistance } from '../camera/controls';

/**
 * One keyboard shortcut: the keys (KeyboardEvent.key; `Shift+` before an arrow held with Shift),
 * how the help shows them, what it does, and the settings change it makes.
 */
export interface Shortcut {
  keys: string[];
  shown?: string;
  label: string;
  apply?: (s: Settings, key: string) => Partial<Settings>;
}

const SHADINGS: Settings['shading'][] = ['gouraud', 'phong', 'flat', 'facet', 'unlit'];
const WIRES: Settings['wire'][] = ['off', 'overlay', 'only'];
const next = <T>(list: T[], v: T): T => list[(list.indexOf(v) + 1) % list.length];

/** Degrees an arrow key turns the light or the camera. */
const ARROW_STEP = 5;
/** Each arrow's direction: right, up. */
const ARROWS: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
const ARROW_KEYS = Object.keys(ARROWS);
const clamp = (v: number, lo: number, hi: number) => Math.max(lo, Math.min(hi, v));
/** How much nearer or farther Page Up or Page Down takes the camera: a wheel's notch (100 lines of delta). */
const ZOOM_STEP = Math.exp(0.1);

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
  {
    keys: ARROW_KEYS,
    shown: '← → ↑ ↓',
    label: `move the light ${ARROW_STEP}° (round the model, up and down)`,
    apply: (s, key) => {
      const [x, y] = ARROWS[key];
      return { light: [wrapDegrees(s.light[0] + x * ARROW_STEP), clamp(s.light[1] + y * ARROW_STEP, -90, 90)] };
    },
  },
  {
    keys: ARROW_KEYS.map((k) => `Shift+${k}`),
    shown: 'Shift + ← → ↑ ↓',
    label: `orbit the camera ${ARROW_STEP}° (as a drag that way does)`,
    apply: (s, key) => {
      const [x, y] = ARROWS[key.slice('Shift+'.length)];
      return { cam: [wrapDegrees(s.cam[0] - x * ARROW_STEP), clamp(s.cam[1] - y * ARROW_STEP, -89, 89), s.cam[2]] };
    },
  },
  { keys: ['f'], label: 'full screen on / off (the view and its panel; also the corner button, and Esc leaves it)' },
  { keys: [' '], shown: 'Space', label: 'pause / play the wave (anim): paused, it keeps its time, as a link does' },
  { keys: ['PageUp', 'PageDown'], shown: 'Page Up / Page Down', label: 'zoom in / out (as a wheel\'s notch)', apply: (s, key) => ({ cam: [s.cam[0], s.cam[1], zoomedDistance(s.cam[2], key === 'PageUp' ? 1 / ZOOM_STEP : ZOOM_STEP)] }) },
  { keys: ['r'], label: 'reset camera and light', apply: () => ({ cam: defaultSettings().cam, light: defaultSettings().light }) },
  { keys: ['?'], label: 'this help' },
];

/** The settings change for a key (`shift`: held with Shift), or null when the key is not a shortcut (or is '?'). */
export function shortcutFor(key: string, s: Settings, shift = false): Partial<Settings> | null {
  // (Shift is part of the other keys' characters: '+', '?')
  const name = shift && key in ARROWS ? `Shift+${key}` : key;
  const sc = SHORTCUTS.find((k) => k.keys.includes(name));
  return sc?.apply ? sc.apply(s, name) : null;
}
