import { formatSetting, parseSetting, type Settings } from '../settings';
import { elementLine, iframeLine, LOCAL_NOTE, servedLocally, viewLink } from './share';
import { countText, durationText, sizeText } from './units';
import type { Viewer, ViewerStats } from '../viewer';
import { PANE_NAMES, type PaneName } from '../layout';
import { showsTranslucent } from '../shading/variants';
import { whyHiddenFacesDrawn } from '../shading/auto-cull';
import { SHARP_DEGREES } from '../mesh/crease';
import { ImageTooLargeError } from '../gl/renderer';

/** The model picker's value while a file opened or dropped is shown (no model name can be it). */
const OPENED_FILE = '\u0000file';

/** The bundled models (public/models/), in the picker's order. */
export const BUNDLED_MODELS = ['bunny', 'cube', 'sphere-low', 'sphere', 'torus-quads', 'sphere-colors', 'cube-face-colors'];

type Control =
  | { key: keyof Settings; label: string; type: 'select'; options: [string, string][] }
  | { key: keyof Settings; label: string; type: 'range'; min: number; max: number; step: number; show?: (text: string) => string }
  | { key: keyof Settings; label: string; type: 'color' }
  | { key: keyof Settings; label: string; type: 'checkbox' }
  | { key: 'light' | 'cam' | 'scale'; label: string; type: 'vector'; part: number; min: number; max: number; step: number };

const GROUPS: [string, Control[]][] = [
  ['Shading', [
    { key: 'shading', label: 'Shading', type: 'select', options: [
      ['gouraud', 'Gouraud (per vertex)'], ['phong', 'Phong (per fragment)'], ['flat', 'flat (flat qualifier)'], ['facet', 'facet (face normal)'], ['unlit', 'unlit (no lighting)']] },
    { key: 'crease', label: 'Crease angle', type: 'range', min: 0, max: 180, step: 1, show: (t) => (t === '180' ? 'off' : `${t}°`) },
    { key: 'specular', label: 'Specular', type: 'select', options: [['phong', 'Phong: max(r·e,0)^s'], ['blinn', 'Blinn-Phong: max(n·h,0)^s']] },
    { key: 'toon', label: 'Toon levels', type: 'select', options: [['0', 'off'], ...[2, 3, 4, 5, 6, 7, 8].map((n): [string, string] => [String(n), String(n)])] },
    { key: 'term', label: 'Terms', type: 'select', options: [
      ['total', 'total Lf'], ['ambient', 'ambient ρa·La'], ['diffuse', 'diffuse ρd·Ld·max(−n·l,0)'], ['specular', 'specular ρs·Ls·max(r·e,0)^s']] },
    { key: 'colors', label: 'Colours', type: 'select', options: [['file', 'from the file'], ['noise', 'fractal noise'], ['normal', 'normal as colour'], ['none', 'none (white)']] },
    { key: 'alpha', label: 'Transparency (alpha)', type: 'checkbox' },
    { key: 'debug', label: 'Debug view', type: 'select', options: [['none', 'none'], ['normal', 'normal n'], ['light', 'light vector l'], ['view', 'view vector e']] },
  ]],
  ['Material', [
    { key: 'ka', label: 'ρa ambient', type: 'range', min: 0, max: 1, step: 0.01 },
    { key: 'kd', label: 'ρd diffuse', type: 'range', min: 0, max: 1, step: 0.01 },
    { key: 'ks', label: 'ρs specular', type: 'range', min: 0, max: 1, step: 0.01 },
    { key: 'shininess', label: 's shininess', type: 'range', min: 1, max: 256, step: 1 },
  ]],
  ['Light', [
    { key: 'la', label: 'La ambient', type: 'color' },
    { key: 'ld', label: 'Ld diffuse', type: 'color' },
    { key: 'ls', label: 'Ls specular', type: 'color' },
    { key: 'light', part: 0, label: 'azimuth °', type: 'vector', min: -180, max: 180, step: 1 },
    { key: 'light', part: 1, label: 'elevation °', type: 'vector', min: -90, max: 90, step: 1 },
    { key: 'headlight', label: 'Headlight (view space)', type: 'checkbox' },
    { key: 'twoside', label: 'Two-sided lighting', type: 'checkbox' },
    { key: 'probe', label: 'Probe a point (click)', type: 'checkbox' },
  ]],
  ['Wireframe', [
    { key: 'wire', label: 'Edges', type: 'select', options: [['off', 'faces only'], ['overlay', 'faces + edges'], ['only', 'edges only']] },
    { key: 'wirewidth', label: 'width (px)', type: 'range', min: 1, max: 4, step: 0.5 },
    { key: 'wirecolor', label: 'colour', type: 'color' },
    { key: 'backedges', label: 'Back edges (edges only)', type: 'checkbox' },
  ]],
  ['Animation', [
    { key: 'anim', label: 'Wave along n', type: 'checkbox' },
    { key: 'speed', label: 'speed (Hz)', type: 'range', min: 0, max: 3, step: 0.05 },
    { key: 'amp', label: 'amplitude', type: 'range', min: 0, max: 0.2, step: 0.005 },
    { key: 'time', label: 'time (s, −1 live)', type: 'range', min: -1, max: 20, step: 0.05 },
  ]],
  ['Layout', [
    { key: 'layout', label: 'Layout', type: 'select', options: [['single', 'one view'], ['compare', 'shadings side by side'], ['terms', 'terms side by side']] },
  ]],
  ['View', [
    { key: 'cull', label: 'Back-face culling', type: 'checkbox' },
    { key: 'scale', part: 0, label: 'scale x', type: 'vector', min: 0.25, max: 3, step: 0.05 },
    { key: 'scale', part: 1, label: 'scale y', type: 'vector', min: 0.25, max: 3, step: 0.05 },
    { key: 'scale', part: 2, label: 'scale z', type: 'vector', min: 0.25, max: 3, step: 0.05 },
    { key: 'normals', label: 'Normal matrix', type: 'select', options: [['correct', 'inverse-transpose (correct)'], ['naive', 'model matrix (naive)']] },
    { key: 'normallines', label: 'Normals as lines', type: 'checkbox' },
    { key: 'bg', label: 'Background', type: 'color' },
    { key: 'aa', label: 'Antialiasing (4 samples)', type: 'checkbox' },
  ]],
];

/**
 * What the stats say of the surface: faces wound against their neighbours (some look dark), an
 * open surface wound inside out (why it looks dark), or a sealed surface: whether its hidden faces
 * are culled in the view as set (see autoCullSide), and, wound inside out, why it looks dark.
 */
function surfaceNote(s: ViewerStats, v: Settings): string {
  // (their shared edges run the same way: they are not counted as faces wound opposite ways)
  const n = s.repeatedFaces;
  const repeats = n > 0 ? `; ${countText(n)} face${n === 1 ? ' repeats' : 's repeat'} another (the same corners, the same way round): drawn twice, one over the other` : '';
  return repeats + windingNote(s, v);
}

/** How the faces are wound, and whether a sealed surface's hidden faces are culled (see surfaceNote). */
function windingNote(s: ViewerStats, v: Settings): string {
  if (s.flippedEdges > 0) {
    return `; ${countText(s.flippedEdges)} edge${s.flippedEdges === 1 ? ' joins' : 's join'} faces wound opposite ways (of each such pair one is lit from behind and looks dark: two-sided lighting, key t, lights both)`;
  }
  // the lab's culling of the faces wound clockwise on screen takes the near side of one wound inside out
  const nearSideCulled = v.cull && s.insideOut ? ': back-face culling takes its near side away' : '';
  if (!s.sealed) {
    // an open surface: no culling of its own
    if (!s.insideOut) return '';
    const why = s.normalsFromFile ? '' : ' (seen from outside they are lit from behind and look dark: two-sided lighting, key t, lights them)';
    return `; open surface, its faces mostly turned inwards${why}${nearSideCulled}`;
  }
  const drawn = whyHiddenFacesDrawn(v, s, showsTranslucent(v, s));
  const culled = nearSideCulled || (drawn ? `: hidden faces drawn (${drawn})` : ': hidden faces culled');
  if (!s.insideOut) return `; closed surface${culled}`;
  // normals from the file may point outwards all the same: then the lighting is right
  return `; closed surface wound inside out${s.normalsFromFile ? '' : ' (its normals point inwards: two-sided lighting, key t, lights it)'}${culled}`;
}

/** What the stats say of colours that are not all opaque: how transparent, and how to see it where it is not shown. */
function alphaNote(s: ViewerStats, v: Settings): string {
  if (s.minAlpha >= 1) return '';
  const how = showsTranslucent(v, s) ? '' : '; transparency, key a, shows it';
  return `, translucent (alpha down to ${s.minAlpha.toFixed(2)}${s.minAlpha === 0 ? ': invisible where it is 0' : ''}${how})`;
}

/** Save PNG's scales: the canvas's size, 2x and 4x. */
const SAVE_SCALES = [1, 2, 4];

/** Which of the panel's smaller scales fits where Save PNG at `scale` was too large, and its size. */
function fitNote(e: ImageTooLargeError, scale: number): string {
  const fits = SAVE_SCALES.filter((s) => s < scale && (e.width / scale) * s <= e.max && (e.height / scale) * s <= e.max).pop();
  return fits ? `; ${fits === 1 ? 'Save PNG' : `${fits}x`} fits (${(e.width / scale) * fits}x${(e.height / scale) * fits})` : '';
}

/** From this share of sharp corners on (see sharpCorners), the panel suggests a crease angle: CAD parts and polyhedra have 37–100%, scanned and sculpted models 0–13%. */
const SHARP_HINT = 0.2;

/** The suggestion: smooth normals round off this mesh's sharp edges. */
function sharpNote(share: number): string {
  return `sharp edges rounded off: at ${Math.round(share * 100)}% of the corners the face leans over ${SHARP_DEGREES}° from the smooth normal (a crease angle, key c, keeps them sharp)`;
}

/**
 * What the crease angle did: still being computed, or could not be; the vertices it split, or
 * that the file's own normals are kept.
 */
function creaseNote(s: ViewerStats, crease: number, v: Pick<Viewer, 'creasePending' | 'creaseFailure' | 'creaseCopies'>): string {
  if (v.creasePending) return `crease angle ${crease}°: computing the normals…`;
  if (v.creaseFailure !== null) return `crease angle ${crease}°: not applied, the normals could not be computed (the mesh is drawn as it was)`;
  const copies = v.creaseCopies;
  if (s.normalsFromFile) return `crease angle ${crease}°: not used, the file gives its own normals`;
  if (copies > 0) return `crease angle ${crease}°: ${countText(copies)} vertex cop${copies === 1 ? 'y' : 'ies'} at creases`;
  // face colours give every corner a vertex of its own already
  return `crease angle ${crease}°: no vertex split (${s.colors === 'face' ? 'each face has vertices of its own, for its colour' : 'no edge is sharper'})`;
}

/** Plain HTML form controls, one per setting, grouped; every control writes the viewer's settings. */
export class Panel {
  readonly el: HTMLElement;
  private readonly sync: (() => void)[] = [];
  private readonly statsEl: HTMLElement;
  private statsShown: ViewerStats | null = null;
  private statsText = '';

  /**
   * `share`: what the copy buttons copy: on the app page a link and an iframe line, in a viewer on
   * another page (a course page's element) that element's line.
   */
  constructor(parent: HTMLElement, private readonly viewer: Viewer, onFile: (f: File) => void, private readonly share: 'app' | 'element' = 'element') {
    this.el = document.createElement('aside');
    this.el.className = 'sl-panel';
    const toggle = document.createElement('button');
    toggle.type = 'button';
    toggle.className = 'sl-panel-toggle';
    toggle.textContent = 'Settings';
    toggle.setAttribute('aria-expanded', 'true');
    toggle.addEventListener('click', () => {
      const open = this.el.classList.toggle('sl-collapsed');
      toggle.setAttribute('aria-expanded', String(!open));
    });
    const body = document.createElement('div');
    body.className = 'sl-panel-body';
    this.el.append(toggle, body);

    // Model
    const model = this.group(body, 'Model');
    const pick = document.createElement('select');
    pick.id = 'sl-model';
    for (const m of BUNDLED_MODELS) pick.append(new Option(m, m));
    // a file opened or dropped is no model setting: the picker names it while it is shown
    const opened = new Option('', OPENED_FILE);
    opened.disabled = true;
    pick.addEventListener('change', () => viewer.showModel(pick.value));
    model.append(this.row('Model', pick));
    this.sync.push(() => {
      const m = viewer.settings.model;
      if (!BUNDLED_MODELS.includes(m) && ![...pick.options].some((o) => o.value === m)) pick.append(new Option(m, m));
      const openedName = viewer.modelShown === null && viewer.stats ? viewer.stats.name : null;
      if (openedName) {
        opened.text = `${openedName} (opened file)`;
        pick.prepend(opened);
      } else opened.remove();
      pick.value = openedName ? OPENED_FILE : m;
    });
    // the browser's own file input says "No file chosen" (cut to "No …sen" in the panel's width)
    // even once the file is shown: it is hidden, and a button opens its dialog
    const file = document.createElement('input');
    file.type = 'file';
    file.accept = '.off,.OFF,.gz,.tgz,.zip,.tar'; // (compressed files and archives are unpacked: load/unpack.ts)
    file.id = 'sl-file';
    file.className = 'sl-file';
    file.tabIndex = -1;
    file.setAttribute('aria-hidden', 'true');
    file.addEventListener('change', () => {
      const chosen = file.files?.[0];
      // (emptied, so that choosing the same file again, edited since, opens it again)
      file.value = '';
      if (chosen) onFile(chosen);
    });
    const choose = document.createElement('button');
    choose.type = 'button';
    choose.className = 'sl-action';
    choose.textContent = 'Choose a file…';
    choose.title = 'An .off file, or an .off.gz, .zip, .tar or .tar.gz holding one';
    choose.addEventListener('click', () => file.click());
    const pickFile = document.createElement('span');
    pickFile.className = 'sl-pick';
    pickFile.append(choose, file);
    model.append(this.row('Open file', pickFile));
    this.statsEl = document.createElement('div');
    this.statsEl.className = 'sl-stats';
    model.append(this.statsEl);

    model.append(this.outputRow());
    for (const [title, controls] of GROUPS) {
      const g = this.group(body, title);
      for (const c of controls) g.append(this.control(c));
      if (title === 'Shading') g.append(this.flatNote());
      if (title === 'Layout') g.append(this.paneChoice());
    }
    parent.append(this.el);
    // in a narrow viewer (a phone, a small iframe) the panel would cover the model: start collapsed
    if (parent.clientWidth <= 720) {
      this.el.classList.add('sl-collapsed');
      toggle.setAttribute('aria-expanded', 'false');
    }
    viewer.addEventListener('change', () => this.refresh());
    viewer.addEventListener('load', () => this.refresh());
    viewer.addEventListener('mesh', () => this.refresh());
    this.refresh();
  }

  private group(body: HTMLElement, title: string): HTMLElement {
    const f = document.createElement('fieldset');
    const l = document.createElement('legend');
    l.textContent = title;
    f.append(l);
    body.append(f);
    return f;
  }

  private row(label: string, input: HTMLElement, value?: HTMLElement): HTMLElement {
    const row = document.createElement('label');
    row.className = 'sl-row';
    const span = document.createElement('span');
    span.textContent = label;
    row.append(span, input);
    if (value) row.append(value);
    return row;
  }

  private control(c: Control): HTMLElement {
    const v = this.viewer;
    const id = `sl-${c.key}${c.type === 'vector' ? `-${c.part}` : ''}`;
    if (c.type === 'select') {
      const sel = document.createElement('select');
      sel.id = id;
      for (const [value, text] of c.options) sel.append(new Option(text, value));
      sel.addEventListener('change', () => this.write(c.key, sel.value));
      this.sync.push(() => (sel.value = formatSetting(c.key, v.settings[c.key])));
      return this.row(c.label, sel);
    }
    const input = document.createElement('input');
    input.id = id;
    if (c.type === 'checkbox') {
      input.type = 'checkbox';
      input.addEventListener('change', () => this.write(c.key, input.checked ? '1' : '0'));
      this.sync.push(() => (input.checked = formatSetting(c.key, v.settings[c.key]) === '1'));
      return this.row(c.label, input);
    }
    if (c.type === 'color') {
      input.type = 'color';
      input.addEventListener('input', () => this.write(c.key, input.value.slice(1)));
      this.sync.push(() => (input.value = '#' + formatSetting(c.key, v.settings[c.key])));
      return this.row(c.label, input);
    }
    input.type = 'range';
    input.min = String(c.min);
    input.max = String(c.max);
    input.step = String(c.step);
    const out = document.createElement('output');
    if (c.type === 'range') {
      input.addEventListener('input', () => this.write(c.key, input.value));
      this.sync.push(() => {
        input.value = formatSetting(c.key, v.settings[c.key]);
        out.textContent = c.show ? c.show(input.value) : input.value;
      });
    } else {
      input.addEventListener('input', () => {
        const vec = [...(v.settings[c.key] as number[])];
        vec[c.part] = Number(input.value);
        this.write(c.key, vec.join(','));
      });
      this.sync.push(() => (input.value = out.textContent = String((v.settings[c.key] as number[])[c.part])));
    }
    return this.row(c.label, input, out);
  }

  /** Copy link (the hash reproduces the image) and Save PNG at 1x, 2x, 4x. */
  private outputRow(): HTMLElement {
    const row = document.createElement('div');
    // the copy buttons on one line, Save PNG and its scales on the next
    const [copies, saves] = [document.createElement('div'), document.createElement('div')];
    row.append(copies, saves);
    let line = copies;
    const button = (text: string, onClick: () => void) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'sl-action';
      b.textContent = text;
      b.addEventListener('click', onClick);
      line.append(b);
      return b;
    };
    /** A button that copies what `text` makes, and says "Copied" a moment. */
    const copier = (label: string, what: string, title: string, text: () => string) => {
      const b = button(label, () => {
        const t = text();
        void copyText(t).then((copied) => {
          if (!copied) return window.prompt(`Copy this ${what}:`, t);
          b.textContent = 'Copied';
          setTimeout(() => (b.textContent = label), 1500);
        });
      });
      // what is copied opens the model its settings name: a file opened from this computer cannot
      // be named, and the model shown before it would show something else
      this.sync.push(() => {
        b.disabled = this.viewer.modelShown === null && this.viewer.stats !== null;
        b.title = b.disabled ? `A file opened from this computer cannot be linked: put it on a web server and open it with ${this.share === 'app' ? '#model=' : 'src='}its URL` : title;
      });
    };
    const s = () => this.viewer.settings;
    if (this.share === 'app') {
      // (the element's line names the model as the course page does: it is the same wherever it is copied)
      const local = servedLocally(location.href) ? ` (${LOCAL_NOTE})` : '';
      copier('Copy link', 'link', `Copy a link that opens this view: the model and every setting${local}`, () => viewLink(location.href, s()));
      copier('Copy embed', 'line', `Copy an <iframe> line that shows this view, without the panel, in a course page${local}`, () => iframeLine(location.href, s(), `Shading Lab: ${this.viewer.stats?.name ?? s().model}`));
    } else {
      // on a course page a link to the page would not carry the view: its element's line does
      copier('Copy element', 'line', 'Copy the <shading-viewer> line of this view, as set in this panel, for the page (add controls for the panel)', () => elementLine(s()));
    }
    line = saves;
    for (const scale of SAVE_SCALES) {
      button(scale === 1 ? 'Save PNG' : `${scale}x`, () => {
        void this.viewer.toBlob(scale).then(
          (blob) => {
            const a = document.createElement('a');
            a.href = URL.createObjectURL(blob);
            a.download = this.viewer.fileName(scale);
            a.click();
            setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
          },
          (e: unknown) => this.viewer.report(`Save PNG at ${scale}x: ${(e as Error)?.message ?? e}${e instanceof ImageTooLargeError ? fitNote(e, scale) : ''}`),
        );
      });
    }
    return row;
  }

  /** Which shadings `compare` shows: 2 to 6 of them, in this order. */
  private paneChoice(): HTMLElement {
    const box = document.createElement('div');
    box.className = 'sl-panes';
    const boxes = PANE_NAMES.map((name) => {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'checkbox';
      input.value = name;
      input.id = `sl-pane-${name}`;
      input.addEventListener('change', () => {
        const chosen = boxes.filter((b) => b.checked).map((b) => b.value);
        if (chosen.length >= 2 && chosen.length <= 6) this.write('panes', chosen.join(','));
        else input.checked = !input.checked; // keep 2..6
      });
      label.append(input, ` ${name}`);
      box.append(label);
      return input;
    });
    this.sync.push(() => {
      const s = this.viewer.settings;
      box.hidden = s.layout !== 'compare';
      for (const b of boxes) b.checked = s.panes.includes(b.value as PaneName);
    });
    return box;
  }

  /** The honest note on the lab's flat shading. */
  private flatNote(): HTMLElement {
    const note = document.createElement('p');
    note.className = 'sl-note';
    note.textContent =
      'flat qualifier: WebGL2 takes the LAST vertex of each triangle (the provoking vertex), so each triangle shows that vertex\'s lighting, not its face normal. "face normal" uses cross(dFdx(p), dFdy(p)).';
    this.sync.push(() => (note.hidden = this.viewer.settings.shading !== 'flat'));
    return note;
  }

  private write(key: keyof Settings, text: string): void {
    const value = parseSetting(key, text);
    if (value !== undefined) this.viewer.set({ [key]: value } as Partial<Settings>);
  }

  refresh(): void {
    for (const s of this.sync) s();
    this.showStats(this.viewer.stats);
  }

  /** The stats of the mesh shown and its warnings; written again only when their words change (a setting can change the surface note). */
  private showStats(s: ViewerStats | null): void {
    if (!s) return;
    const v = this.viewer.settings;
    const lines = [
      `${s.name}: ${countText(s.vertices)} vertices, ${countText(s.faces)} faces,`,
      `${countText(s.triangles)} triangles, ${countText(s.edges)} edges` + surfaceNote(s, v),
      `${sizeText(s.bytes)} loaded in ${durationText(s.loadMs)}; colours: ${s.colors}${alphaNote(s, v)}`,
    ];
    if (v.crease >= 180 && s.sharpCorners >= SHARP_HINT) lines.push(sharpNote(s.sharpCorners));
    if (v.crease < 180) lines.push(creaseNote(s, v.crease, this.viewer));
    const text = lines.join('\n');
    if (s === this.statsShown && text === this.statsText) return;
    this.statsShown = s;
    this.statsText = text;
    this.statsEl.textContent = text;
    if (s.warnings.length) {
      const ul = document.createElement('ul');
      ul.className = 'sl-warnings';
      for (const w of s.warnings) {
        const li = document.createElement('li');
        li.textContent = w;
        ul.append(li);
      }
      this.statsEl.append(ul);
    }
  }
}

/**
 * Puts text on the clipboard: through the Clipboard API, which exists only in a secure context
 * (https or localhost: a course site on plain http has none), else through a selected text area
 * and the copy command. False where neither worked.
 */
async function copyText(text: string): Promise<boolean> {
  try {
    if (navigator.clipboard) {
      await navigator.clipboard.writeText(text);
      return true;
    }
  } catch {
    // (denied: the copy command may still work)
  }
  // (the panel may be in a shadow root: the element focused is inside it)
  let focused = document.activeElement;
  while (focused?.shadowRoot?.activeElement) focused = focused.shadowRoot.activeElement;
  const area = document.createElement('textarea');
  area.value = text;
  area.setAttribute('readonly', '');
  area.style.cssText = 'position:fixed;top:0;left:0;opacity:0';
  document.body.append(area);
  area.select();
  try {
    return document.execCommand('copy');
  } catch {
    return false;
  } finally {
    area.remove();
    (focused as HTMLElement | null)?.focus();
  }
}
