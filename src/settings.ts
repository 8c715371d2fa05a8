/**
 * The Settings object: the single source of truth. The URL hash, element attributes, the panel, the
 * mouse and the keyboard write it; the renderer only reads it. Keys and values are the URL hash's.
 */

import { PANE_NAMES, type PaneName } from './layout';

/**
 * flat: the GLSL `flat` qualifier (provoking vertex); facet: the face normal from derivatives;
 * unlit: the surface colour alone, no lighting (what a mesh looks like before any shading).
 */
export type Shading = 'gouraud' | 'phong' | 'flat' | 'facet' | 'unlit';
export type ColorSource = 'none' | 'file' | 'noise' | 'normal';
export type Term = 'total' | 'ambient' | 'diffuse' | 'specular';
export type DebugView = 'none' | 'normal' | 'light' | 'view';
export type Layout = 'single' | 'compare' | 'terms';


export interface Settings {
  /** A bundled model name (`bunny`) or a URL. */
  model: string;
  shading: Shading;
  /** The specular lobe: max(r·e, 0)^s (Phong) or max(n·h, 0)^s (Blinn-Phong). */
  specular: 'phong' | 'blinn';
  /** Toon shading: 0 (off) or the number of diffuse levels, 2..8. */
  toon: number;
  /** The light direction fixed in view space (a headlight) instead of world space. */
  headlight: boolean;
  /**
   * Two-sided lighting: a face seen from behind is lit with its normal turned round (towards the
   * eye's side), as OpenGL's GL_LIGHT_MODEL_TWO_SIDE does; off, the back of a face is lit by the
   * normal it has, which points away from the eye (a file wound inside out then looks dark).
   */
  twoside: boolean;
  /** One term of the model on its own, or the total (the lab's Figure 2). */
  term: Term;
  /** ρa, ρd, ρs: the coefficients of the ambient, diffuse and specular terms. */
  ka: number;
  kd: number;
  ks: number;
  /** La, Ld, Ls: the term colours, RGB 0..1. */
  la: Rgb;
  ld: Rgb;
  ls: Rgb;
  /** s, the specular exponent. */
  shininess: number;
  cull: boolean;
  /** Direction towards the light: azimuth about +Y from +Z towards +X, elevation towards +Y (degrees). */
  light: [az: number, el: number];
  /** Orbit camera: yaw, pitch (degrees) and distance (model radii). */
  cam: [yaw: number, pitch: number, distance: number];
  /** Model scale, possibly non-uniform (the normal matrix must handle it). */
  scale: [number, number, number];
  /**
   * Crease angle (degrees): at each corner a vertex normal averages only the faces within this
   * angle of the corner's own, so sharper edges stay sharp (a cube's faces flat, a cylinder's side
   * smooth and its caps flat). 180, the default, averages every face around a vertex, as the lab
   * does. A file's own normals are kept whatever it is.
   */
  crease: number;
  /** `naive` uses the model matrix for normals: the artefact the lab warns about. */
  normals: 'correct' | 'naive';
  /** The vertex normals drawn as short lines, turned by the normal matrix `normals` says (a hedgehog). */
  normallines: boolean;
  /** Probe mode: a click or drag on the model shows the formula's numbers at that point (instead of moving the light). */
  probe: boolean;
  colors: ColorSource;
  /**
   * Transparency: the alpha of the file's colours (OFF's RGBA) blends each face over what lies
   * behind it. Off (the default, as the OFF spec's readers do), every face is opaque.
   */
  alpha: boolean;
  /** Wireframe: faces only, edges over the faces, or edges alone. */
  wire: 'off' | 'overlay' | 'only';
  /** Edge width in CSS pixels, 1..4. */
  wirewidth: number;
  wirecolor: Rgb;
  /** In edges-only mode: draw the edges behind the surface too (like glPolygonMode(GL_LINE)). */
  backedges: boolean;
  /** Vertex animation: a wave along the normal. */
  anim: boolean;
  /** Animation time in seconds; -1: the clock runs (a fixed value makes frames deterministic). */
  time: number;
  /** Wave speed (cycles per second) and amplitude (model radii). */
  speed: number;
  amp: number;
  /** A debug view: the normal, the direction towards the light or the view vector e as a colour. */
  debug: DebugView;
  bg: Rgb;
  /**
   * Antialiasing: each pixel covered by 4 samples (multisampling, resolved into the image), so an
   * edge's pixels take the share of each side that covers them. Off, a pixel is all one side, as in
   * the lab and in the pixel tests.
   */
  aa: boolean;
  /** One view, the shadings side by side, or the terms side by side (one camera and light for all). */
  layout: Layout;
  /** The panes of `compare`, 2 to 6. */
  panes: PaneName[];
}

export type Rgb = [number, number, number];

type Key = keyof Settings;

interface Field<T> {
  parse(text: string): T | undefined;
  format(value: T): string;
  /** What it takes, for the message that names a value it does not (after "it takes "). */
  accepts: string;
  /** A value given from script (`el.settings = …`, `viewer.set`): as stored (a number clamped), or undefined. */
  check(value: unknown): T | undefined;
}

const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const clamp = (v: number, min: number, max: number) => Math.min(max, Math.max(min, v));

const num = (min: number, max: number): Field<number> => ({
  parse(t) {
    const v = Number(t);
    return t.trim() !== '' && Number.isFinite(v) ? clamp(v, min, max) : undefined;
  },
  format: (v) => String(round(v)),
  accepts: `a number from ${min} to ${max}`,
  check: (v) => (finite(v) ? clamp(v, min, max) : undefined),
});

const tuple = <N extends number>(n: N, min: number[], max: number[]): Field<number[]> => ({
  parse(t) {
    const parts = t.split(',');
    if (parts.length !== n) return undefined;
    const out = parts.map((p, i) => num(min[i], max[i]).parse(p));
    return out.some((v) => v === undefined) ? undefined : (out as number[]);
  },
  format: (v) => v.map(round).join(','),
  accepts: `${n} numbers separated by commas (${min.map((m, i) => `${m} to ${max[i]}`).join(', ')})`,
  check: (v) => (Array.isArray(v) && v.length === n && v.every(finite) ? v.map((x, i) => clamp(x, min[i], max[i])) : undefined),
});

const oneOf = <T extends string>(...values: T[]): Field<T> => ({
  parse: (t) => (values.includes(t as T) ? (t as T) : undefined),
  format: (v) => v,
  accepts: `one of ${values.join(', ')}`,
  check: (v) => (values.includes(v as T) ? (v as T) : undefined),
});

const bool: Field<boolean> = {
  parse: (t) => (t === '1' || t === 'true' ? true : t === '0' || t === 'false' ? false : undefined),
  format: (v) => (v ? '1' : '0'),
  accepts: '1 or 0 (true or false)',
  check: (v) => (typeof v === 'boolean' ? v : v === 1 ? true : v === 0 ? false : undefined),
};

const hex: Field<Rgb> = {
  parse(t) {
    const m = /^#?([0-9a-f]{6})$/i.exec(t.trim());
    if (!m) return undefined;
    const n = parseInt(m[1], 16);
    return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
  },
  format: (v) => v.map((c) => Math.round(c * 255).toString(16).padStart(2, '0')).join(''),
  accepts: 'a colour as 6 hex digits, like ff8800',
  // from script: [r, g, b] from 0 to 1, as the settings hold it
  check: (v) => (Array.isArray(v) && v.length === 3 && v.every(finite) ? (v.map((c) => clamp(c, 0, 1)) as Rgb) : undefined),
};

const toonLevels: Field<number> = {
  parse(t) {
    const v = Number(t);
    return Number.isInteger(v) && (v === 0 || (v >= 2 && v <= 8)) ? v : undefined;
  },
  format: (v) => String(v),
  accepts: '0 (off) or a whole number of levels from 2 to 8',
  check: (v) => (finite(v) && toonLevels.parse(String(v)) === v ? v : undefined),
};

const paneList: Field<PaneName[]> = {
  parse(t) {
    const list = t.split(',').map((p) => p.trim());
    return list.length >= 2 && list.length <= 6 && list.every((p) => PANE_NAMES.includes(p as PaneName)) ? (list as PaneName[]) : undefined;
  },
  format: (v) => v.join(','),
  accepts: `2 to 6 of ${PANE_NAMES.join(', ')}, separated by commas`,
  check: (v) => (Array.isArray(v) && v.every((p) => typeof p === 'string') ? paneList.parse(v.join(',')) : undefined),
};

const text: Field<string> = {
  parse: (t) => (t.trim() ? t.trim() : undefined),
  format: (v) => v,
  accepts: 'a model name or a URL',
  check: (v) => (typeof v === 'string' ? text.parse(v) : undefined),
};

function round(v: number): number {
  return Math.round(v * 1e4) / 1e4;
}

const FIELDS: { [K in Key]: Field<Settings[K]> } = {
  model: text,
  shading: oneOf('gouraud', 'phong', 'flat', 'facet', 'unlit'),
  specular: oneOf('phong', 'blinn'),
  toon: toonLevels,
  headlight: bool,
  twoside: bool,
  term: oneOf('total', 'ambient', 'diffuse', 'specular'),
  ka: num(0, 1),
  kd: num(0, 1),
  ks: num(0, 1),
  la: hex,
  ld: hex,
  ls: hex,
  shininess: num(1, 1024),
  cull: bool,
  light: tuple(2, [-360, -90], [360, 90]) as unknown as Field<[number, number]>,
  cam: tuple(3, [-3600, -89, 1.05], [3600, 89, 50]) as unknown as Field<[number, number, number]>,
  scale: tuple(3, [0.05, 0.05, 0.05], [20, 20, 20]) as unknown as Field<[number, number, number]>,
  crease: num(0, 180),
  normals: oneOf('correct', 'naive'),
  normallines: bool,
  probe: bool,
  colors: oneOf('none', 'file', 'noise', 'normal'),
  alpha: bool,
  wire: oneOf('off', 'overlay', 'only'),
  wirewidth: num(1, 4),
  wirecolor: hex,
  backedges: bool,
  anim: bool,
  time: num(-1, 1e6),
  speed: num(0, 10),
  amp: num(0, 0.5),
  debug: oneOf('none', 'normal', 'light', 'view'),
  bg: hex,
  aa: bool,
  layout: oneOf('single', 'compare', 'terms'),
  panes: paneList,
};

/** The keys, in the order the hash writes them. */
export const SETTING_KEYS = Object.keys(FIELDS) as Key[];

export function defaultSettings(): Settings {
  return {
    model: 'bunny',
    shading: 'phong',
    specular: 'phong',
    toon: 0,
    headlight: false,
    twoside: false,
    term: 'total',
    ka: 0.15,
    kd: 0.7,
    ks: 0.5,
    la: [1, 1, 1],
    ld: [1, 1, 1],
    ls: [1, 1, 1],
    shininess: 32,
    cull: false,
    light: [35, 30],
    cam: [0, 0, 3],
    scale: [1, 1, 1],
    crease: 180,
    normals: 'correct',
    normallines: false,
    probe: false,
    colors: 'file',
    alpha: false,
    wire: 'off',
    wirewidth: 1,
    wirecolor: [0.08, 0.08, 0.1],
    backedges: true,
    anim: false,
    time: -1,
    speed: 0.5,
    amp: 0.05,
    debug: 'none',
    bg: [0.106, 0.122, 0.153],
    aa: false,
    layout: 'single',
    panes: ['gouraud', 'phong', 'flat', 'blinn', 'toon'],
  };
}

/**
 * Parses one key's text; undefined when the key or value is bad, and then a line that says why goes
 * to `problems` (the page shows them: see Viewer.notice), or without it to the console.
 */
export function parseSetting<K extends Key>(key: K, value: string, problems?: string[]): Settings[K] | undefined {
  const field = FIELDS[key] as Field<Settings[K]> | undefined;
  if (!field) {
    report(problems, unknownSetting(key));
    return undefined;
  }
  const v = field.parse(value);
  if (v === undefined) report(problems, `${key}: '${value}' ignored; it takes ${field.accepts}`);
  return v;
}

function report(problems: string[] | undefined, line: string): void {
  if (problems) problems.push(line);
  else console.warn(`shading-lab: ${line}`);
}

/** "'shadng' is not a setting (did you mean 'shading'?)": the nearest key by spelling, if one is near. */
export function unknownSetting(key: string, what = 'a setting', spell: (k: Key) => string = (k) => k): string {
  const near = nearestKey(key);
  return `'${key}' is not ${what}: ignored${near ? ` (did you mean '${spell(near)}'?)` : ''}`;
}

/** Names users reach for that are settings under another name. */
const ALIASES: Record<string, Key> = { src: 'model', mesh: 'model', file: 'model', url: 'model', color: 'colors', colour: 'colors', colours: 'colors', wireframe: 'wire', shader: 'shading', background: 'bg', camera: 'cam', zoom: 'cam' };

/** The setting a mistyped key most likely meant: an alias, one or two letters off, or cut short. */
export function nearestKey(key: string): Key | undefined {
  const k = key.toLowerCase();
  if (isSettingKey(k)) return k; // a capital letter: keys are lower case
  if (Object.prototype.hasOwnProperty.call(ALIASES, k)) return ALIASES[k];
  let best: Key | undefined;
  let bestD = Infinity;
  for (const c of SETTING_KEYS) {
    const d = editDistance(k, c);
    // a short key (ka, ld, anim…) is a letter or two off many others: only one edit for those
    const allowed = Math.min(c.length, k.length) <= 4 ? 1 : 2;
    if (d <= allowed && d < bestD) [best, bestD] = [c, d];
  }
  return best ?? SETTING_KEYS.find((c) => c.length >= 4 && k.length >= 3 && (c.startsWith(k) || k.startsWith(c)));
}

/** Levenshtein distance, with a swap of two neighbours counted as one edit (shaidng → shading). */
export function editDistance(a: string, b: string): number {
  const d = Array.from({ length: a.length + 1 }, (_, i) => Array.from({ length: b.length + 1 }, (_, j) => (i === 0 ? j : j === 0 ? i : 0)));
  for (let i = 1; i <= a.length; i++) {
    for (let j = 1; j <= b.length; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      d[i][j] = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.length][b.length];
}

/**
 * Settings given from script (`el.settings = { … }`, `viewer.set`), checked as the hash's are: each
 * value as the settings hold it (a number, [r, g, b] from 0 to 1 …) or as the hash writes it (a
 * string: `light: '45,30'`). What is not a setting, or not a value it takes, is left out, with a
 * line in `problems` (or the console without it); the rest is returned.
 */
export function checkSettings(partial: Record<string, unknown>, problems?: string[]): Partial<Settings> {
  const out: Partial<Record<Key, unknown>> = {};
  for (const [key, value] of Object.entries(partial)) {
    if (value === undefined) continue; // { ...spread } of an optional key: not given
    if (!isSettingKey(key)) {
      report(problems, unknownSetting(key));
      continue;
    }
    const field = FIELDS[key] as Field<unknown>;
    const v = typeof value === 'string' ? field.parse(value) : field.check(value);
    if (v === undefined) report(problems, `${key}: ${describe(value)} ignored; it takes ${field.accepts}`);
    else out[key] = v;
  }
  return out as Partial<Settings>;
}

function describe(value: unknown): string {
  if (typeof value === 'string') return `'${value}'`;
  try {
    return JSON.stringify(value) ?? String(value);
  } catch {
    return String(value);
  }
}

export function formatSetting<K extends Key>(key: K, value: Settings[K]): string {
  return (FIELDS[key] as Field<Settings[K]>).format(value);
}

export function isSettingKey(key: string): key is Key {
  return Object.prototype.hasOwnProperty.call(FIELDS, key);
}

/**
 * `#model=bunny&shading=gouraud` → a partial update; bad keys and values are left out, and each
 * gets a line in `problems` (or the console without it).
 */
export function parseHash(hash: string, problems?: string[]): Partial<Settings> {
  const out: Partial<Record<Key, unknown>> = {};
  const body = hash.replace(/^#/, '');
  if (!body) return {};
  for (const pair of body.split('&')) {
    if (!pair) continue;
    const eq = pair.indexOf('=');
    let key: string, value: string;
    try {
      key = decodeURIComponent(eq < 0 ? pair : pair.slice(0, eq));
      value = eq < 0 ? '' : decodeURIComponent(pair.slice(eq + 1));
    } catch {
      // a cut or mistyped %-escape (a link pasted in part): that pair alone is lost
      report(problems, `'${pair}' is not a valid URL-encoded setting (a % not followed by two hex digits): ignored`);
      continue;
    }
    if (!isSettingKey(key)) {
      if (key !== 'embed') report(problems, unknownSetting(key));
      continue;
    }
    const v = parseSetting(key, value, problems);
    if (v !== undefined) out[key] = v;
  }
  return out as Partial<Settings>;
}

/** Settings → hash text (without '#'), only the values that differ from the defaults. */
export function toHash(s: Settings): string {
  const d = defaultSettings();
  const parts: string[] = [];
  for (const key of SETTING_KEYS) {
    const v = formatSetting(key, s[key]);
    if (v !== formatSetting(key, d[key])) parts.push(`${key}=${encodeURIComponent(v).replace(/%2C/g, ',')}`);
  }
  return parts.join('&');
}

/** Unit vector towards the light from `light=az,el`. */
export function lightDirection([az, el]: [number, number]): [number, number, number] {
  const a = (az * Math.PI) / 180;
  const e = (el * Math.PI) / 180;
  return [Math.cos(e) * Math.sin(a), Math.sin(e), Math.cos(e) * Math.cos(a)];
}
