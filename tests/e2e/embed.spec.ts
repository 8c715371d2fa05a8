import { readdirSync, readFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';
import { expect, test, type Page } from '@playwright/test';
import { interceptWorkers } from './helpers';
import { latticeCubeOff } from '../reference/crease-shapes';
import { parseOff } from '../../src/off/parse-off';
import { prepareMesh } from '../../src/mesh/mesh-data';

// dist/ served from a sub-folder, as a course site would (scripts/serve-subfolder.mjs)
const SITE = 'http://127.0.0.1:4174/courses/tp4/';

/** Pixels of one element's canvas (RGBA rows, bottom first) as base64, after its ready frame. */
async function elementPixels(page: Page, selector: string): Promise<{ w: number; h: number; b64: string }> {
  return page.evaluate(async (sel) => {
    const el = document.querySelector(sel) as any;
    await el.ready;
    const { width, height, data } = el.viewer.readPixels();
    let bin = '';
    for (let i = 0; i < data.length; i += 0x8000) bin += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return { w: width, h: height, b64: btoa(bin) };
  }, selector);
}

/** Pixels of the app page's viewer (RGBA rows, bottom first) as base64, after its ready frame: a page's, or an iframe's. */
async function appPixels(where: Pick<Page, 'evaluate'>): Promise<{ w: number; h: number; b64: string }> {
  return where.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    await v.ready();
    const { width, height, data } = v.readPixels();
    let bin = '';
    for (let i = 0; i < data.length; i += 0x8000) bin += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return { w: width, h: height, b64: btoa(bin) };
  });
}

function maxDiff(a: { b64: string }, b: { b64: string }): number {
  const x = Buffer.from(a.b64, 'base64');
  const y = Buffer.from(b.b64, 'base64');
  if (x.length !== y.length) return 255;
  let m = 0;
  for (let i = 0; i < x.length; i++) m = Math.max(m, Math.abs(x[i] - y[i]));
  return m;
}

async function openEmbed(page: Page): Promise<string[]> {
  const problems: string[] = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('pageerror', (e) => problems.push(e.message));
  await page.goto(`${SITE}embed.html`);
  await page.waitForFunction(() => customElements.get('shading-viewer'));
  return problems;
}

test('embed.html from a sub-folder under a strict CSP: every viewer renders its own mode, as its single view does', async ({ page, context }) => {
  await page.setViewportSize({ width: 1100, height: 900 });
  const problems = await openEmbed(page);
  const gouraud = await elementPixels(page, '#v-gouraud');
  const phong = await elementPixels(page, '#v-phong');
  await elementPixels(page, '#v-toon');
  expect(gouraud.w).toBeGreaterThan(200);
  expect(maxDiff(gouraud, phong)).toBeGreaterThan(40);
  expect(problems).toEqual([]); // no CSP violation, no error
  // the same settings in the app page, at the same size, give the same pixels
  for (const [id, shading, px] of [['gouraud', 'gouraud', gouraud], ['phong', 'phong', phong]] as const) {
    const single = await context.newPage();
    await single.setViewportSize({ width: px.w, height: px.h });
    await single.goto(`${SITE}index.html?embed#model=sphere-low&shading=${shading}&light=-40,35&shininess=24`);
    await single.waitForFunction(() => (window as any).shadingLab?.viewer?.stats);
    const one = await appPixels(single);
    expect([one.w, one.h], id).toEqual([px.w, px.h]);
    expect(maxDiff(one, px), id).toBeLessThanOrEqual(1);
    await single.close();
  }
  // the iframe shows the app without its panel
  const frame = page.frameLocator('#frame');
  await expect(frame.locator('canvas')).toBeVisible();
  await expect(frame.locator('.sl-panel')).toHaveCount(0);
  // the one with `controls` has the panel
  await expect(page.locator('#v-controls .sl-panel')).toHaveCount(1);
  await expect(page.locator('#v-gouraud .sl-panel')).toHaveCount(0);
});

test("a viewer's panel on a course page copies that element's line for the view as tuned (a link to the page would not carry it): pasted, it shows the same image", async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.setViewportSize({ width: 1100, height: 900 });
  const problems = await openEmbed(page);
  const panel = page.locator('#v-controls .sl-panel');
  await expect(panel.getByRole('button', { name: 'Copy link' })).toHaveCount(0);
  await panel.locator('#sl-shading').selectOption('gouraud');
  await page.evaluate(() => ((document.querySelector('#v-controls') as any).settings = { ks: 0.9, light: '-30,20' }));
  await panel.getByRole('button', { name: 'Copy element' }).click();
  await expect(panel.getByRole('button', { name: 'Copied' })).toBeVisible();
  const line = await page.evaluate(() => navigator.clipboard.readText());
  expect(line).toBe('<shading-viewer src="models/torus-quads.off" shading="gouraud" ks="0.9" light="-30,20"></shading-viewer>');
  // without the Clipboard API (a course site on plain http) the copy command copies the same line,
  // and the page's strict CSP refuses nothing
  await page.evaluate(() => {
    Object.defineProperty(navigator, 'clipboard', { value: undefined });
    document.addEventListener('copy', (e) => ((window as any).copied = (e.target as HTMLTextAreaElement).value));
  });
  await expect(panel.getByRole('button', { name: 'Copy element' })).toBeVisible();
  await panel.getByRole('button', { name: 'Copy element' }).click();
  await expect(panel.getByRole('button', { name: 'Copied' })).toBeVisible();
  expect(await page.evaluate(() => (window as any).copied)).toBe(line);
  expect(problems).toEqual([]);
  await page.locator('#v-controls').scrollIntoViewIfNeeded();
  const tuned = await elementPixels(page, '#v-controls');
  // pasted into the page, as large as the tuned one's canvas (beside its panel; DPR 1)
  await page.evaluate(([html, w, h]) => {
    const t = document.createElement('template');
    t.innerHTML = html;
    const el = t.content.firstElementChild as HTMLElement;
    el.id = 'pasted';
    // (the page's CSP takes no style attribute: the properties one by one)
    el.style.width = `${w}px`;
    el.style.height = `${h}px`;
    document.querySelector('#v-controls')!.after(el);
  }, [line, tuned.w, tuned.h] as const);
  await page.locator('#pasted').scrollIntoViewIfNeeded();
  const settings = (sel: string) => page.evaluate((s) => (document.querySelector(s) as any).settings, sel);
  expect(await settings('#pasted')).toEqual(await settings('#v-controls'));
  const pasted = await elementPixels(page, '#pasted');
  expect([pasted.w, pasted.h]).toEqual([tuned.w, tuned.h]);
  expect(maxDiff(pasted, tuned)).toBeLessThanOrEqual(1);
});

test('the app copies an iframe line of the view, which another page shows without the panel, with the same settings; served from this computer, its copy buttons say so', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.setViewportSize({ width: 1100, height: 800 });
  await page.goto(`${SITE}index.html#model=sphere-low&shading=flat&ks=0.2&wire=overlay`);
  await page.waitForFunction(() => (window as any).shadingLab?.viewer?.stats);
  // (served from this computer, as under npm start: the buttons say that what they copy opens here alone)
  for (const name of ['Copy link', 'Copy embed']) await expect(page.getByRole('button', { name })).toHaveAttribute('title', /\(This page is served from this computer, so what is copied opens here alone: copy it from the app on your course site\)$/);
  await page.getByRole('button', { name: 'Copy embed' }).click();
  const line = await page.evaluate(() => navigator.clipboard.readText());
  expect(line).toBe(`<iframe src="${SITE}index.html?embed#model=sphere-low&amp;shading=flat&amp;ks=0.2&amp;wire=overlay" width="640" height="480" style="border:0;max-width:100%" title="Shading Lab: sphere-low" allowfullscreen></iframe>`);
  const course = await context.newPage();
  await course.setViewportSize({ width: 1100, height: 800 });
  await course.setContent(`<!doctype html><p>TP4</p>${line}`);
  const frame = course.frameLocator('iframe');
  await expect(frame.locator('canvas')).toBeVisible();
  await expect(frame.locator('.sl-panel')).toHaveCount(0);
  const inner = course.frames()[1];
  await inner.waitForFunction(() => (window as any).shadingLab?.viewer?.stats);
  const settings = (f: { evaluate: Page['evaluate'] }) => f.evaluate(() => (window as any).shadingLab.viewer.settings);
  expect(await settings(inner)).toEqual(await settings(page));
  expect(await inner.evaluate(() => [innerWidth, innerHeight])).toEqual([640, 480]);
  // in a phone's column it gives way to the page's width, as an image does, and shows the view
  await course.setViewportSize({ width: 390, height: 700 });
  await expect.poll(() => inner.evaluate(() => innerWidth)).toBeLessThanOrEqual(390 - 16); // (the body's margins)
  expect(await course.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
  await expect.poll(() => inner.evaluate(() => (window as any).shadingLab.viewer.canvas.width)).toBe(374);
});

test('changing an attribute re-renders; ready resolves; a bad file fires error with its line', async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 900 });
  await openEmbed(page);
  const phong = await elementPixels(page, '#v-phong');
  await page.evaluate(() => document.querySelector('#v-gouraud')!.setAttribute('shading', 'phong'));
  const nowPhong = await elementPixels(page, '#v-gouraud');
  expect(maxDiff(nowPhong, phong)).toBeLessThanOrEqual(1);

  await page.route('**/broken.off', (r) => r.fulfill({ body: 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n', contentType: 'text/plain' }));
  const err = await page.evaluate(async () => {
    const el = document.querySelector('#v-phong') as any;
    const got = new Promise<any>((resolve) => el.addEventListener('error', (e: CustomEvent) => resolve(e.detail), { once: true }));
    el.setAttribute('src', 'broken.off');
    const e = await got;
    await el.ready;
    return { line: e.line, message: e.message, model: el.settings.model, stats: el.stats.name };
  });
  expect(err).toEqual({
    line: 6,
    message: 'broken.off: line 6: face 0: vertex index 7 out of range 0..2',
    model: 'models/sphere-low.off',
    stats: 'models/sphere-low.off',
  });
});

test('an attribute with a value its setting does not take is ignored, and the viewer says so until it is mended', async ({ page }) => {
  await openEmbed(page);
  const note = page.locator('#v-gouraud .sl-notice');
  await expect(note).toBeHidden();
  const shading = await page.evaluate(async () => {
    const el = document.querySelector('#v-gouraud') as any;
    el.setAttribute('shading', 'phongg');
    el.setAttribute('src', ' ');
    await el.ready;
    return el.settings.shading;
  });
  expect(shading).toBe('gouraud');
  await expect(note).toContainText('2 settings were ignored:');
  await expect(note).toContainText("shading: 'phongg' ignored; it takes one of gouraud, phong, flat, facet, unlit");
  await expect(note).toContainText("src: ' ' ignored; it takes a model name or a URL");
  await page.evaluate(() => document.querySelector('#v-gouraud')!.setAttribute('shading', 'phong'));
  await expect(note).toContainText('A setting was ignored:');
  await page.evaluate(() => document.querySelector('#v-gouraud')!.removeAttribute('src'));
  await expect(note).toBeHidden();
  expect(await page.evaluate(() => (document.querySelector('#v-gouraud') as any).settings.shading)).toBe('phong');
});

test("an attribute that is not one of the element's is told, with the one it most likely meant; a page's own attributes are not", async ({ page }) => {
  await openEmbed(page);
  const r = await page.evaluate(async () => {
    const el = document.createElement('shading-viewer') as any;
    const attrs: Record<string, string> = { src: 'models/cube.off', shadng: 'gouraud', model: 'bunny', toon: '3', id: 'extra', class: 'wide', style: 'height: 200px', 'data-lesson': '4', 'aria-label': 'a cube', height: '200' };
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.body.prepend(el);
    await el.ready;
    const note = el.shadowRoot.querySelector('.sl-notice');
    return { hidden: note.hidden, text: note.textContent, toon: el.settings.toon, shading: el.settings.shading };
  });
  expect(r.hidden).toBe(false);
  expect(r.text).toBe("2 settings were ignored:\n• 'shadng' is not an attribute of shading-viewer: ignored (did you mean 'shading'?)\n• 'model' is not an attribute of shading-viewer: ignored (did you mean 'src'?)×");
  expect(r.toon).toBe(3); // the rest applies

  // set later, one is told too (the browser reports the element's own attributes' changes alone);
  // a page's own attribute set later is not, and a mistyped one taken away leaves the list
  const later = await page.evaluate(async () => {
    const el = document.querySelector('shading-viewer') as any;
    const note = el.shadowRoot.querySelector('.sl-notice');
    const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    el.removeAttribute('shadng');
    el.removeAttribute('model');
    await frame();
    const cleared = note.hidden;
    el.setAttribute('wirecolour', 'ff0000');
    el.setAttribute('class', 'narrow');
    await frame();
    const told = note.hidden ? null : note.textContent;
    el.removeAttribute('wirecolour');
    await frame();
    return { cleared, told, after: note.hidden };
  });
  expect(later.cleared).toBe(true);
  expect(later.told).toBe("A setting was ignored:\n• 'wirecolour' is not an attribute of shading-viewer: ignored (did you mean 'wirecolor'?)×");
  expect(later.after).toBe(true);
});

test('settings set from script with wrong values leave those settings as they were, say why, and break nothing', async ({ page }) => {
  const problems = await openEmbed(page);
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  const before = await elementPixels(page, '#v-phong');
  const r = await page.evaluate(async () => {
    const el = document.querySelector('#v-phong') as any;
    const was = el.settings;
    // each of these broke the page before (a light of one number, a colour as a name, two camera numbers…)
    el.settings = { light: 45, bg: 'red', cam: [0, 0], panes: ['phong'], shading: 'bogus', ks: 'x' };
    await el.ready;
    const now = el.settings;
    const same = ['light', 'bg', 'cam', 'panes', 'shading', 'ks'].every((k) => JSON.stringify(now[k]) === JSON.stringify(was[k]));
    // and what is right among wrong ones applies
    el.settings = { ks: 0.9, light: '45' };
    await el.ready;
    return { same, ks: el.settings.ks, light: el.settings.light, wasLight: was.light };
  });
  expect(r).toEqual({ same: true, ks: 0.9, light: r.wasLight, wasLight: r.wasLight });
  const note = page.locator('#v-phong .sl-notice');
  await expect(note).toContainText('A setting was ignored:');
  await expect(note).toContainText("light: '45' ignored; it takes 2 numbers separated by commas");
  // an attribute set to a value its setting takes leaves the script's note in place
  await page.evaluate(() => document.querySelector('#v-phong')!.setAttribute('shininess', '24'));
  await expect(note).toBeVisible();
  await expect(note).toContainText("light: '45' ignored");
  expect(pageErrors).toEqual([]);
  expect(problems).toEqual([]);
  // the view still draws: the ks change shows, and setting it back gives the first image again
  await page.evaluate(async () => {
    const el = document.querySelector('#v-phong') as any;
    el.settings = { ks: 0.5 };
    await el.ready;
  });
  expect(maxDiff(await elementPixels(page, '#v-phong'), before)).toBeLessThanOrEqual(1);
});

test('settings, stats, load() and toBlob() on the element; events load and change', async ({ page }) => {
  await openEmbed(page);
  const r = await page.evaluate(async () => {
    const { createViewer } = await import('./shading-viewer.js' as string);
    const box = document.createElement('div');
    box.style.width = '300px';
    box.style.height = '200px';
    document.body.prepend(box);
    const el = createViewer(box, { model: 'models/cube.off', shading: 'gouraud' });
    const events: string[] = [];
    el.addEventListener('load', () => events.push('load'));
    el.addEventListener('change', () => events.push('change'));
    await el.ready;
    // on screen: ready waits for its first frame (not only for the load: the element learns it is
    // on screen a frame after it is added, and had made no context before)
    const frameAtReady = Number(el.dataset.frame ?? 0);
    el.settings = { toon: 4 };
    await el.load(new TextEncoder().encode('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n').buffer, 'tri.off');
    const blob: Blob = await el.toBlob(2);
    const head = new Uint8Array(await blob.slice(0, 24).arrayBuffer());
    const s = { shading: el.settings.shading, toon: el.settings.toon, stats: el.stats.name, frame: el.dataset.frame };
    el.dispose();
    return { s, events, type: blob.type, w: new DataView(head.buffer).getUint32(16), canvasW: 300, frameAtReady };
  });
  expect(r.frameAtReady).toBeGreaterThan(0);
  expect(r.s).toMatchObject({ shading: 'gouraud', toon: 4, stats: 'tri.off' });
  expect(Number(r.s.frame)).toBeGreaterThan(0);
  expect(r.events).toContain('change');
  expect(r.events).toContain('load');
  expect(r.type).toBe('image/png');
  expect(r.w).toBe(600);
});

/**
 * In a page of the course site: a viewer of the cube (a small file), then a file of 2 MB loaded by
 * URL and the same as bytes, then its crease angle: what each says, the workers made so far and
 * their scripts, and the pixels of the file loaded by URL.
 */
async function libraryLoads(page: Page, text: string, library = './shading-viewer.js', policy = '') {
  await page.route('**/lattice-cube.off', (r) => r.fulfill({ status: 200, contentType: 'text/plain', body: text }));
  await interceptWorkers(page);
  if (library.startsWith('./')) await openEmbed(page);
  else {
    // a page of the course site that takes the library from where it says, under `policy`
    const meta = policy && `<meta http-equiv="Content-Security-Policy" content="${policy}">`;
    await page.route(`${SITE}blank.html`, (r) => r.fulfill({ status: 200, contentType: 'text/html', body: `<!doctype html>${meta}<title>blank</title><body></body>` }));
    // (the app's server sends no Access-Control-Allow-Origin header; a CDN does)
    if (!library.startsWith(SITE)) await page.route(library, async (r) => {
      const response = await r.fetch();
      await r.fulfill({ response, headers: { ...response.headers(), 'access-control-allow-origin': '*' } });
    });
    await page.goto(`${SITE}blank.html`);
  }
  return page.evaluate(async ([text, library]) => {
    const w = window as any;
    const { createViewer } = await import(library);
    const box = document.createElement('div');
    box.style.width = '200px';
    box.style.height = '150px';
    document.body.prepend(box);
    const el = createViewer(box, { model: 'models/cube.off' });
    await el.ready;
    const seen = () => {
      const s = el.stats;
      return { made: w.workersMade, worker: s.worker, vertices: s.vertices, triangles: s.triangles, edges: s.edges, sealed: s.sealed, warnings: s.warnings };
    };
    const small = seen();
    await el.load('lattice-cube.off');
    const url = seen();
    const { width, height, data } = el.viewer.readPixels();
    const bytes = new TextEncoder().encode(text);
    await el.load(bytes.buffer, 'lattice-cube.off');
    const buffer = { ...seen(), size: bytes.length };
    // its crease angle's normals (67,500 triangles: a worker's job)
    el.viewer.set({ crease: 30 });
    await el.viewer.ready();
    const crease = { made: w.workersMade, copies: el.viewer.creaseCopies, failure: el.viewer.creaseFailure };
    el.dispose();
    return { small, url, buffer, crease, scripts: w.workerScripts as string[], pixels: { width, height, data: Array.from(data as Uint8Array) } };
  }, [text, library]);
}

test("the library's worker is its own file: a small model is read on the page's thread, a file over 1 MB (by URL or as bytes) and its crease angle in workers started from shading-viewer.js, with the counts the parser gives in Node; no other file is built", async ({ page }) => {
  const text = latticeCubeOff(75);
  const ref = prepareMesh(parseOff(new TextEncoder().encode(text)));
  const r = await libraryLoads(page, text);
  expect(r.buffer.size).toBeGreaterThan(1 << 20);
  // the cube: no worker (its start would cost more than the file's whole load)
  expect(r.small).toMatchObject({ made: 0, worker: false, vertices: 8, warnings: [] });
  // the 2 MB file: by URL (the page's response announced its size), then as bytes, each in a worker
  const expected = { worker: true, vertices: ref.stats.vertices, triangles: ref.stats.triangles, edges: ref.stats.edges, sealed: ref.stats.sealed, warnings: [] };
  expect(ref.stats.sealed).toBe(true);
  expect(r.url).toMatchObject(expected);
  expect(r.buffer).toMatchObject(expected);
  expect(r.url.made).toBeGreaterThan(0);
  expect(r.buffer.made).toBeGreaterThan(r.url.made);
  expect(r.crease).toMatchObject({ made: r.buffer.made + 1, copies: 904, failure: null });
  for (const script of r.scripts) expect(script).toBe(`${SITE}shading-viewer.js`);
  // every file under dist/assets is named by the page or by another built file
  const dir = new URL('../../dist/', import.meta.url);
  const assets = readdirSync(new URL('assets/', dir));
  const texts = [readFileSync(new URL('index.html', dir), 'utf8'), ...assets.map((a) => readFileSync(new URL(`assets/${a}`, dir), 'utf8'))];
  const unreferenced = assets.filter((a, k) => !texts.some((t, i) => i !== k + 1 && t.includes(a))); // (texts[k + 1] is a itself)
  expect(assets.length).toBeGreaterThan(0);
  expect(unreferenced).toEqual([]);
});

for (const [what, answer, reason] of [
  ['its file refused the second time', { status: 404, body: 'gone' }, "its script was not loaded, or the page's policy refused it"],
  ['its file, the second time, a script that throws (as another page\'s code would)', { status: 200, contentType: 'text/javascript', body: "throw new Error('not the viewer')" }, 'its script failed as it started: Uncaught Error: not the viewer'],
] as const) {
  test(`where the library's worker cannot start (${what}), the page reads the large files and creases them itself, with the same image, and says why; a small one says nothing`, async ({ page, context }) => {
    const text = latticeCubeOff(75);
    const reference = await context.newPage();
    const expected = await libraryLoads(reference, text);
    await reference.close();
    let asked = 0;
    await page.route(/\/shading-viewer\.js$/, (r) => (++asked > 1 ? r.fulfill(answer) : r.fallback()));
    const r = await libraryLoads(page, text);
    expect(asked).toBeGreaterThan(1);
    const why = `the mesh worker could not start (${reason}): the file was read on the page's thread`;
    expect(r.small).toMatchObject({ worker: false, vertices: 8, warnings: [] });
    expect(r.url).toMatchObject({ ...expected.url, made: 1, worker: false, warnings: [why] });
    expect(r.buffer).toMatchObject({ ...expected.buffer, made: 1, worker: false, warnings: [why] });
    expect(r.crease).toEqual({ ...expected.crease, made: 1 });
    expect(r.pixels.data.length).toBeGreaterThan(0);
    expect(r.pixels).toEqual(expected.pixels);
  });
}

test("the library renamed (or bundled into a page's own file) starts no worker, which would run that file: it reads every file on the page's thread, as it did before it had one, and says why for the large ones", async ({ page }) => {
  const text = latticeCubeOff(75);
  const ref = prepareMesh(parseOff(new TextEncoder().encode(text)));
  const lib = readFileSync(new URL('../../dist/shading-viewer.js', import.meta.url), 'utf8');
  await page.route(`${SITE}course-viewer.js`, (r) => r.fulfill({ status: 200, contentType: 'text/javascript', body: lib }));
  const r = await libraryLoads(page, text, `${SITE}course-viewer.js`);
  const why = "the mesh worker could not start (the viewer's file is not named shading-viewer…js: renamed, or bundled into another file, it starts none): the file was read on the page's thread";
  expect(r.small).toMatchObject({ made: 0, worker: false, vertices: 8, warnings: [] });
  const expected = { made: 0, worker: false, vertices: ref.stats.vertices, edges: ref.stats.edges, warnings: [why] };
  expect(r.url).toMatchObject(expected);
  expect(r.buffer).toMatchObject(expected);
  expect(r.crease).toMatchObject({ made: 0, copies: 904, failure: null });
});

test("a library taken from another site (as from a CDN) cannot start a worker from its file: the page reads the large files and creases them itself, and says why", async ({ page }) => {
  const text = latticeCubeOff(75);
  const ref = prepareMesh(parseOff(new TextEncoder().encode(text)));
  // the app's server: another port, another origin
  const r = await libraryLoads(page, text, 'http://127.0.0.1:4173/shading-viewer.js');
  const why = "the mesh worker could not start (the viewer's script is on another site, and a worker cannot run it): the file was read on the page's thread";
  expect(r.small).toMatchObject({ made: 0, worker: false, vertices: 8, warnings: [] });
  const expected = { worker: false, vertices: ref.stats.vertices, triangles: ref.stats.triangles, edges: ref.stats.edges, warnings: [why] };
  expect(r.url).toMatchObject(expected);
  expect(r.buffer).toMatchObject(expected);
  expect(r.crease).toMatchObject({ copies: 904, failure: null });
  // the constructor threw (nothing was made): the browser refuses another origin's worker script
  expect(r.crease.made).toBe(0);
});

test("a course page whose policy forbids workers (worker-src 'none') and WebAssembly (no 'wasm-unsafe-eval'): the library's worker fails to start, and the page reads the large files and creases them itself, with its TypeScript paths, and says why", async ({ page }) => {
  const text = latticeCubeOff(75);
  // (in Node, the WebAssembly kernels read and prepare it)
  const { vertices, triangles, edges, sealed } = prepareMesh(parseOff(new TextEncoder().encode(text))).stats;
  const r = await libraryLoads(page, text, `${SITE}shading-viewer.js`, "default-src 'self'; worker-src 'none'");
  // the page's policy refuses to compile WebAssembly, so the kernels do not run there
  expect(await page.evaluate(() => { try { new WebAssembly.Module(new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0])); return 'compiled'; } catch (e) { return (e as Error).name; } })).not.toBe('compiled');
  const why = "the mesh worker could not start (its script was not loaded, or the page's policy refused it): the file was read on the page's thread";
  expect(r.small).toMatchObject({ made: 0, worker: false, vertices: 8, warnings: [] });
  expect(r.url).toMatchObject({ made: 1, worker: false, vertices, triangles, edges, sealed, warnings: [why] });
  expect(r.buffer).toMatchObject({ made: 1, worker: false, vertices, triangles, edges, sealed, warnings: [why] });
  expect(r.crease).toMatchObject({ made: 1, copies: 904, failure: null });
});

test('context loss and restore give the same pixels; 30 add/remove cycles leave the page working', async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 900 });
  await openEmbed(page);
  const before = await elementPixels(page, '#v-phong');
  await page.evaluate(async () => {
    const el = document.querySelector('#v-phong') as any;
    const canvas = el.shadowRoot.querySelector('canvas');
    const ext = el.viewer.renderer.gl.getExtension('WEBGL_lose_context');
    const lost = new Promise((r) => canvas.addEventListener('webglcontextlost', r, { once: true }));
    ext.loseContext();
    await lost;
    await new Promise((r) => setTimeout(r, 100)); // restore after the lost event, as a browser would
    const restored = new Promise((r) => canvas.addEventListener('webglcontextrestored', r, { once: true }));
    ext.restoreContext();
    await restored;
  });
  const after = await elementPixels(page, '#v-phong');
  expect(maxDiff(before, after)).toBe(0);

  const last = await page.evaluate(async () => {
    for (let i = 0; i < 30; i++) {
      const el = document.createElement('shading-viewer') as any;
      el.setAttribute('src', 'models/cube.off');
      document.body.append(el);
      await el.ready;
      el.remove();
    }
    const el = document.createElement('shading-viewer') as any;
    el.setAttribute('src', 'models/sphere-low.off');
    el.setAttribute('bg', '000000');
    document.body.prepend(el);
    await el.ready;
    const { width, height, data } = el.viewer.readPixels();
    const i = (Math.floor(height / 2) * width + Math.floor(width / 2)) * 4;
    return { centre: data[i], lost: el.viewer.renderer.gl.isContextLost() };
  });
  expect(last.lost).toBe(false);
  expect(last.centre).toBeGreaterThan(40); // the sphere is drawn in the middle
});

test('an off-screen viewer gives its context back and restores it when scrolled into view', async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 600 });
  await openEmbed(page);
  const lost = () => page.evaluate(() => {
    const r = (document.querySelector('#v-controls') as any).viewer.renderer;
    return r ? r.gl.isContextLost() : 'no context';
  });
  expect(await lost()).toBe('no context'); // below the fold from the start: none taken yet
  await page.locator('#v-controls').scrollIntoViewIfNeeded();
  await expect.poll(lost).toBe(false);
  await page.evaluate(() => window.scrollTo(0, 0));
  await expect.poll(lost).toBe(true); // given back half a second after it left the view
  await page.locator('#v-controls').scrollIntoViewIfNeeded();
  await expect.poll(lost).toBe(false);
  const px = await elementPixels(page, '#v-controls');
  expect(px.w).toBeGreaterThan(100);
});

test('a viewer that starts off-screen makes its WebGL context only when scrolled into view', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 600 });
  await openEmbed(page);
  const before = await page.evaluate(async () => {
    const spacer = document.createElement('div');
    spacer.style.height = '3000px';
    const el = document.createElement('shading-viewer') as any;
    el.id = 'v-late';
    el.setAttribute('src', 'models/sphere.off');
    el.style.cssText = 'display:block;width:320px;height:240px';
    document.body.append(spacer, el);
    window.scrollTo(0, 0);
    await new Promise((r) => setTimeout(r, 1000));
    return { renderer: el.viewer.renderer !== null, frames: el.viewer.frame, model: el.viewer.stats?.name };
  });
  // it loaded its model, but a context (browsers keep about 16) waits until it is seen
  expect(before).toMatchObject({ renderer: false, frames: 0 });
  expect(before.model).toMatch(/sphere/);
  await page.locator('#v-late').scrollIntoViewIfNeeded();
  await expect.poll(() => page.evaluate(() => (document.querySelector('#v-late') as any).viewer.frame)).toBeGreaterThan(0);
  const px = await elementPixels(page, '#v-late');
  expect(px.w).toBe(320);
  const centre = Buffer.from(px.b64, 'base64')[((px.h >> 1) * px.w + (px.w >> 1)) * 4];
  expect(centre).toBeGreaterThan(40); // the sphere is drawn in the middle
});

test('an embedded viewer does not take the page\'s keys without focus, and takes them with it', async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 900 });
  await openEmbed(page);
  await page.evaluate(() => {
    (window as any).pageKeys = [];
    document.addEventListener('keydown', (e) => (window as any).pageKeys.push(e.key));
  });
  const shading = () => page.evaluate(() => (document.querySelector('#v-phong') as any).settings.shading);
  // its canvas is displayed (and so focusable) once it shows its first frame
  await page.evaluate(() => (document.querySelector('#v-phong') as any).ready);
  await page.locator('body').focus();
  await page.keyboard.press('s');
  expect(await shading()).toBe('phong');
  expect(await page.evaluate(() => (window as any).pageKeys)).toEqual(['s']);
  await page.locator('#v-phong canvas').focus();
  await page.keyboard.press('s');
  expect(await shading()).toBe('flat');
  // a course page's viewer takes no drops, so its help does not offer one
  await page.keyboard.press('?');
  await expect(page.locator('#v-phong .sl-help')).toContainText('orbit the camera');
  await expect(page.locator('#v-phong .sl-help')).not.toContainText('drop');
});

test("over a course page's viewer the wheel scrolls the page until the view has focus, and says how to zoom; with Ctrl, or once clicked, it zooms and the page stays", async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 600 });
  await openEmbed(page);
  await page.evaluate(() => (document.querySelector('#v-phong') as any).ready);
  const distance = () => page.evaluate(() => (document.querySelector('#v-phong') as any).settings.cam[2] as number);
  const scrolled = () => page.evaluate(() => window.scrollY);
  const overIt = async () => {
    const b = (await page.locator('#v-phong canvas').boundingBox())!;
    await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  };
  const d0 = await distance();
  await overIt();
  await page.mouse.wheel(0, 120);
  await expect.poll(scrolled).toBeGreaterThan(60);
  expect(await distance()).toBe(d0);
  const hint = page.locator('#v-phong .sl-passing-hint');
  await expect(hint).toHaveText('Click the view to zoom with the wheel (or hold Ctrl)');
  await expect(hint).toBeHidden({ timeout: 4000 }); // for a moment
  // Ctrl + wheel (a trackpad's pinch) zooms at once; the page neither scrolls nor zooms
  await overIt();
  let at = await scrolled();
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, 120);
  await page.keyboard.up('Control');
  await expect.poll(distance).toBeGreaterThan(d0);
  expect(await scrolled()).toBe(at);
  expect(await page.evaluate(() => window.visualViewport!.scale)).toBe(1);
  // a click gives the view focus (and leaves the light where it is); then the wheel zooms
  const d1 = await distance();
  const light = await page.evaluate(() => (document.querySelector('#v-phong') as any).settings.light);
  await overIt();
  await page.mouse.down();
  await page.mouse.up();
  expect(await page.evaluate(() => (document.querySelector('#v-phong') as any).settings.light)).toEqual(light);
  at = await scrolled();
  await page.mouse.wheel(0, -120);
  await expect.poll(distance).toBeLessThan(d1);
  expect(await scrolled()).toBe(at);
  await expect(hint).toBeHidden();
  // its help says so (the app's own page, which does not scroll, has the plain 'wheel, pinch': controls.spec)
  await page.keyboard.press('?');
  await expect(page.locator('#v-phong .sl-help')).toContainText('before that click the wheel scrolls the page');
  await expect(page.locator('#v-phong .sl-help')).toContainText('a swipe up or down scrolls the page');
  await page.keyboard.press('Escape');
  // the app in an iframe (`?embed`) shares the course page too: the wheel over it scrolls the page
  await page.evaluate(() => window.scrollTo(0, 0));
  const frame = page.frameLocator('#frame');
  await frame.locator('canvas').waitFor();
  await page.locator('#frame').scrollIntoViewIfNeeded();
  at = await scrolled();
  const fb = (await page.locator('#frame').boundingBox())!;
  await page.mouse.move(fb.x + fb.width / 2, fb.y + fb.height / 2);
  await page.mouse.wheel(0, 120);
  await expect.poll(scrolled).toBeGreaterThan(at + 60);
});

test("on a touch screen a course page's viewer lets a vertical swipe scroll the page, without moving its light; a sideways drag moves it, a tap sets it; the app's own page takes every swipe", async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 700 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await openEmbed(page);
  await page.evaluate(() => (document.querySelector('#v-gouraud') as any).ready);
  const cdp = await context.newCDPSession(page);
  // a finger's drag, a move a frame
  const drag = async (points: [number, number][]) => {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: points[0][0], y: points[0][1] }] });
    for (const [px, py] of points.slice(1)) {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: px, y: py }] });
      await page.waitForTimeout(16);
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  };
  const swipeUp = (x: number, y: number) => drag(Array.from({ length: 11 }, (_, k) => [x, y - k * 15] as [number, number]));
  const scrolled = () => page.evaluate(() => window.scrollY);
  const light = () => page.evaluate(() => (document.querySelector('#v-gouraud') as any).settings.light as [number, number]);
  const l0 = await light();
  const b = (await page.locator('#v-gouraud canvas').boundingBox())!;
  expect(b.y + b.height).toBeLessThan(700);
  expect(await page.locator('#v-gouraud canvas').evaluate((e) => getComputedStyle(e).touchAction)).toBe('pan-y');
  await swipeUp(b.x + b.width / 2, b.y + b.height * 0.8);
  await expect.poll(scrolled).toBeGreaterThan(60);
  expect(await light()).toEqual(l0);
  // (the swipe's fling over)
  let last = -1;
  await expect.poll(async () => { const now = await scrolled(), still = now === last; last = now; return still; }, { intervals: [250] }).toBe(true);
  // a drag that starts sideways is the view's, up and down after that
  const b2 = (await page.locator('#v-gouraud canvas').boundingBox())!;
  const cx = b2.x + b2.width / 2, cy = b2.y + b2.height / 2;
  const before = await scrolled();
  await drag([[cx, cy], [cx + 20, cy], [cx + 50, cy], [cx + 60, cy - 40]]);
  const l1 = await light();
  expect(l1[0]).not.toBe(l0[0]);
  expect(await scrolled()).toBe(before);
  // a tap sets the light where it touches (near the left side: from the left)
  await page.touchscreen.tap(b2.x + 10, cy);
  await expect.poll(async () => (await light())[0]).toBeLessThan(-45);
  // the app's own page: the view is the page, and takes the swipe (it moves the light)
  await page.goto(`${SITE}index.html#model=sphere-low&light=35,30`);
  await page.waitForFunction(() => (window as any).shadingLab?.viewer?.stats);
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  const appLight = () => page.evaluate(() => (window as any).shadingLab.viewer.settings.light as [number, number]);
  expect(await page.locator('canvas').evaluate((e) => getComputedStyle(e).touchAction)).toBe('none');
  const c = (await page.locator('canvas').boundingBox())!;
  await swipeUp(c.x + c.width / 2, c.y + c.height * 0.6);
  await expect.poll(appLight).not.toEqual([35, 30]);
  expect(await scrolled()).toBe(0);
  await context.close();
});

/** The images of a PDF as Chrome prints them (Flate-compressed 8-bit RGB), in the order they are in the file. */
function pdfImages(pdf: Buffer): { w: number; h: number; rgb: Buffer }[] {
  const text = pdf.toString('latin1');
  const out: { w: number; h: number; rgb: Buffer }[] = [];
  for (const m of text.matchAll(/<<((?:(?!>>)[\s\S])*?\/Subtype\s*\/Image(?:(?!>>)[\s\S])*?)>>\s*stream\r?\n/g)) {
    const dict = m[1];
    const num = (key: string) => Number(new RegExp(`/${key} (\\d+)(?! \\d+ R)`).exec(dict)?.[1]);
    const start = m.index! + m[0].length;
    expect(dict).toContain('/FlateDecode');
    out.push({ w: num('Width'), h: num('Height'), rgb: inflateSync(pdf.subarray(start, start + num('Length'))) });
  }
  return out;
}

/** The largest difference between a printed image (RGB, top row first) and a view's pixels (RGBA, bottom row first). */
function printedDiff(img: { w: number; h: number; rgb: Buffer }, px: { w: number; h: number; b64: string }): number {
  if (img.w !== px.w || img.h !== px.h || img.rgb.length !== img.w * img.h * 3) return 255;
  const rgba = Buffer.from(px.b64, 'base64');
  let m = 0;
  for (let y = 0; y < img.h; y++) for (let x = 0; x < img.w; x++) for (let c = 0; c < 3; c++) {
    m = Math.max(m, Math.abs(img.rgb[(y * img.w + x) * 3 + c] - rgba[((img.h - 1 - y) * img.w + x) * 4 + c]));
  }
  return m;
}

test('printing the course page (or saving it as a PDF) prints each view as it shows, one never scrolled to and the app in an iframe too, where a WebGL canvas prints blank', async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 900 });
  await openEmbed(page);
  const shown = { gouraud: await elementPixels(page, '#v-gouraud'), phong: await elementPixels(page, '#v-phong'), toon: await elementPixels(page, '#v-toon') };
  await page.frameLocator('#frame').locator('canvas').waitFor();
  // the viewer with the panel is below the fold: it has made no WebGL context yet
  expect((await page.locator('#v-controls').boundingBox())!.y).toBeGreaterThan(900);
  await page.waitForFunction(() => (document.querySelector('#v-controls') as any).viewer?.stats);
  expect(await page.evaluate(() => (document.querySelector('#v-controls') as any).viewer.renderer)).toBeFalsy();
  const images = pdfImages(await page.pdf({ format: 'A4', printBackground: true }));
  expect(images.length).toBe(5); // the three views, the iframe's, the panel's
  for (const [name, px] of Object.entries(shown)) {
    const best = Math.min(...images.map((img) => printedDiff(img, px)));
    expect(best, `${name}: printed as shown`).toBeLessThanOrEqual(1);
  }
  // after printing, the copies go
  await expect(page.locator('.sl-print')).toHaveCount(0);
  expect(await page.evaluate(() => (document.querySelector('#v-controls') as any).viewer.renderer)).toBeFalsy(); // (its context for the print was its own, and went)
  // the one below the fold printed what it shows once scrolled to
  await page.locator('#v-controls').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => (document.querySelector('#v-controls') as any).viewer.renderer);
  const controls = await elementPixels(page, '#v-controls');
  expect(Math.min(...images.map((img) => printedDiff(img, controls))), 'the panel\'s view').toBeLessThanOrEqual(1);
  // the iframe's: the app's view, printed by the app's own page
  const inFrame = await appPixels(page.frames().find((f) => f.url().includes('index.html?embed'))!);
  expect(Math.min(...images.map((img) => printedDiff(img, inFrame))), 'the iframe').toBeLessThanOrEqual(1);
});

test("full screen: a course page's viewer fills the screen with its button or the f key, drawn at that size, and leaves it; the app in an iframe with allowfullscreen too; an iframe without it shows no button", async ({ page }) => {
  await page.setViewportSize({ width: 1100, height: 700 });
  await openEmbed(page);
  await page.evaluate(() => (document.querySelector('#v-phong') as any).ready);
  const state = () => page.evaluate(() => {
    const el = document.querySelector('#v-phong') as any;
    return { full: document.fullscreenElement === el, pressed: el.shadowRoot.querySelector('.sl-fullscreen-button').getAttribute('aria-pressed'), canvas: [el.viewer.canvas.width, el.viewer.canvas.height] };
  });
  expect((await state()).canvas).toEqual([345, 260]);
  await page.locator('#v-phong .sl-fullscreen-button').click();
  // (the element's box is shown full screen: document.fullscreenElement is the element, its shadow box within)
  await expect.poll(state).toEqual({ full: true, pressed: 'true', canvas: [1100, 700] });
  // the image at that size is the one drawn at that size (its own frame, not a stretched one)
  await page.evaluate(() => (document.querySelector('#v-phong') as any).viewer.ready());
  const big = await page.evaluate(() => { const v = (document.querySelector('#v-phong') as any).viewer; const { width, height, data } = v.readPixels(); let lit = 0; for (let i = 0; i < data.length; i += 4) if (data[i] > 100) lit++; return { width, height, lit }; });
  expect([big.width, big.height]).toEqual([1100, 700]);
  expect(big.lit).toBeGreaterThan(345 * 260 * 0.5); // the sphere at that size: over half the small view's pixels lit
  await page.locator('#v-phong canvas').focus();
  await page.keyboard.press('f');
  await expect.poll(state).toEqual({ full: false, pressed: 'false', canvas: [345, 260] });
  await page.keyboard.press('f');
  await expect.poll(async () => (await state()).full).toBe(true);
  await page.evaluate(() => document.exitFullscreen());
  await expect.poll(async () => (await state()).full).toBe(false);
  // the app in an iframe from another site (the course platform's page, the app on the course's
  // server): with allowfullscreen, as Copy embed writes it, its button shows and fills the screen;
  // without, the page cannot give it, and there is no button (a same-site iframe may, either way)
  const course = await page.context().newPage();
  await course.setViewportSize({ width: 800, height: 600 });
  const src = `${SITE}index.html?embed#model=cube`;
  await course.setContent(`<!doctype html><iframe id="allowed" src="${src}" width="320" height="240" allowfullscreen></iframe><iframe id="plain" src="${src}" width="320" height="240"></iframe>`);
  const allowed = course.frameLocator('#allowed'), plain = course.frameLocator('#plain');
  await plain.locator('.sl-help-button').waitFor();
  await expect(plain.locator('.sl-fullscreen-button')).toBeHidden();
  await allowed.locator('.sl-fullscreen-button').click();
  await expect.poll(() => course.evaluate(() => document.fullscreenElement?.id)).toBe('allowed');
  await course.evaluate(() => document.exitFullscreen());
  await course.close();
});

test('without WebGL2 the element shows a message, not a blank box', async ({ page }) => {
  await page.addInitScript(() => {
    const orig = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      return type === 'webgl2' ? null : (orig as any).call(this, type, ...rest);
    } as typeof orig;
  });
  await openEmbed(page);
  const msg = page.locator('#v-gouraud .sl-message');
  await expect(msg).toBeVisible();
  await expect(msg).toContainText('cannot create a WebGL2 context');
});
