import { expect, test } from '@playwright/test';
import { readFileSync, statSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { bundledMesh, grab, loadText, openApp } from './helpers';
import { latticeCubeOff } from '../reference/crease-shapes';
import { BINARY_HEAD, binaryFile, mutate, rng } from '../reference/mutate';
import { zipOf } from '../reference/zip-writer';
import { parseOff } from '../../src/off/parse-off';
import { OffParseError } from '../../src/off/off-error';
import { prepareMesh } from '../../src/mesh/mesh-data';

test('every surface shader variant compiles and links, and switching back compiles nothing', async ({ page }) => {
  await openApp(page, 'model=cube');
  const r = await page.evaluate(() => {
    const v = (window as any).shadingLab.viewer;
    const count = v.compileAllVariants();
    const before = v.renderStats.compiles;
    v.set({ shading: 'gouraud' });
    v.render();
    v.set({ shading: 'phong' });
    v.render();
    return { count, before, after: v.renderStats.compiles };
  });
  console.log(`surface variants linked: ${r.count}`);
  expect(r.count).toBeGreaterThanOrEqual(2);
  expect(r.before).toBe(r.count);
  expect(r.after).toBe(r.before);
});

test('a broken shader reports its own file and line', async ({ page }) => {
  await openApp(page, 'model=cube');
  const r = await page.evaluate(() => {
    const v = (window as any).shadingLab.viewer;
    const lib = `// line 1\nvec3 phongIllumination(vec3 n, vec3 p, vec3 a) {\n  return n + undefinedThing;\n}\n`;
    try {
      v.tryCompile({ 'lib/lighting.glsl': lib }, { GOURAUD: 0, FLAT: 0, FACET: 0 });
      return null;
    } catch (e: any) {
      return { name: e.name, errors: e.errors, message: e.message };
    }
  });
  expect(r).not.toBeNull();
  expect(r!.name).toBe('ShaderCompileError');
  expect(r!.errors[0]).toMatchObject({ file: 'lib/lighting.glsl', line: 3 });
  expect(r!.message).toMatch(/^shaders\/lib\/lighting\.glsl:3: .*undefinedThing/);
  expect(r!.message).toContain('>    3 |   return n + undefinedThing;');
});

test('a broken file shows file, line and message, and the previous mesh stays', async ({ page }) => {
  await openApp(page, 'model=cube');
  const before = await grab(page);
  const err = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    const text = 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n';
    const got = new Promise<any>((resolve) => v.addEventListener('error', (e: CustomEvent) => resolve(e.detail), { once: true }));
    await v.load(new TextEncoder().encode(text).buffer, 'broken.off');
    const e = await got;
    return { message: e.message, line: e.line, file: e.file, model: v.settings.model };
  });
  expect(err).toEqual({
    message: 'broken.off: line 6: face 0: vertex index 9 out of range 0..2',
    line: 6,
    file: 'broken.off',
    model: 'cube',
  });
  await expect(page.locator('.sl-message')).toBeVisible();
  await expect(page.locator('.sl-message')).toContainText('broken.off: line 6: face 0: vertex index 9 out of range 0..2');
  const after = await grab(page);
  expect(Buffer.from(after.data).equals(Buffer.from(before.data))).toBe(true);
  // the page keeps working: another model loads
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'sphere-low' }));
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'sphere-low');
  await expect(page.locator('.sl-message')).toBeHidden();
});

test('a link with a mistyped setting shows the rest, and a note says what was ignored and why', async ({ page }) => {
  await openApp(page, 'model=cube&shadng=gouraud&ka=abc&kd=0.3');
  const v = await page.evaluate(() => {
    const v = (window as any).shadingLab.viewer;
    return { name: v.stats.name, kd: v.settings.kd, ka: v.settings.ka, shading: v.settings.shading };
  });
  // what the link set right is set; the two mistakes leave their defaults
  expect(v).toEqual({ name: 'cube', kd: 0.3, ka: 0.15, shading: 'phong' });
  const note = page.locator('.sl-notice');
  await expect(note).toBeVisible(); // and still, after the model loaded
  await expect(note).toHaveText([
    '2 settings were ignored:',
    "• 'shadng' is not a setting: ignored (did you mean 'shading'?)",
    "• ka: 'abc' ignored; it takes a number from 0 to 1",
  ].join('\n') + '×');
  await expect(note).toHaveAttribute('role', 'status');
  // an error shows beside it, not in its place
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'no-such-model' }));
  await expect(page.locator('.sl-message')).toContainText('no-such-model: could not fetch');
  await expect(note).toBeVisible();
  const [n, m] = await Promise.all([note.boundingBox(), page.locator('.sl-message').boundingBox()]);
  expect(n!.y + n!.height).toBeLessThanOrEqual(m!.y); // the note above the error, not over it
  // a link edited right takes the note away; × dismisses one
  await page.evaluate(() => (location.hash = '#model=cube&shading=gouraud'));
  await expect(note).toBeHidden();
  await page.waitForFunction(() => (window as any).shadingLab.viewer.settings.shading === 'gouraud');
  await page.evaluate(() => (location.hash = '#model=cube&wireframe=1'));
  await expect(note).toContainText("'wireframe' is not a setting: ignored (did you mean 'wire'?)");
  await note.getByRole('button', { name: 'Dismiss' }).click();
  await expect(note).toBeHidden();
});

test("the app's code that cannot be loaded (a site updated since the page was cached, or the network) says so and what to do, where the page was blank", async ({ page }) => {
  await page.route(/\/assets\/app-[^/]*\.js$/, (r) => r.fulfill({ status: 404, body: 'gone' }));
  await page.goto('./#model=cube');
  const alert = page.locator('.sl-boot-error');
  await expect(alert).toHaveAttribute('role', 'alert');
  await expect(alert).toContainText('Shading Lab could not load its code (');
  await expect(alert).toContainText('Reload the page');
  expect(await page.evaluate(() => (window as any).shadingLab)).toBeUndefined();
});

// The worker's first module (mesh-worker.ts, a few hundred bytes) requests a download at once and
// imports the rest of its code (mesh-service's chunk): either may fail to load.
const workerScripts = [
  { what: 'script', url: /\/assets\/mesh-worker-[^/]*\.js$/, why: "its script was not loaded, or the page's policy refused it" },
  { what: 'code beyond its first module', url: /\/assets\/mesh-service-[^/]*\.js$/, why: 'its script failed as it started: Uncaught TypeError: Failed to fetch dynamically imported module: ' },
];
for (const { what, url, why } of workerScripts) {
  test(`a mesh worker whose ${what} cannot be loaded (a server that answers 404 for it): every load and crease is done on the page's thread, with the same image, and the panel says why`, async ({ page, context }) => {
    const reference = await context.newPage();
    await openApp(reference, 'model=bunny&wire=overlay');
    const expected = await grab(reference);
    await reference.close();
    let asked = 0;
    await page.route(url, (r) => (asked++, r.fulfill({ status: 404, body: 'gone' })));
    await openApp(page, 'model=bunny&wire=overlay');
    expect(asked).toBeGreaterThan(0);
    const g = await grab(page);
    expect(Buffer.from(g.data).equals(Buffer.from(expected.data))).toBe(true);
    await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
    const stats = page.locator('.sl-stats');
    const said = `the mesh worker could not start (${why}`;
    await expect(stats).toContainText(said);
    await expect(stats).toContainText("): the file was read on the page's thread");
    await expect(page.locator('.sl-message')).toBeHidden();
    // a file of 2 MB, which a worker would parse, and its crease angle, which a worker would compute
    await loadText(page, latticeCubeOff(75), 'lattice-cube.off');
    await page.evaluate(() => (window as any).shadingLab.viewer.set({ crease: 30 }));
    await page.evaluate(() => (window as any).shadingLab.viewer.ready());
    await expect(stats).toContainText('lattice-cube.off: 33,752 vertices');
    await expect(stats).toContainText(said);
    await expect(stats).toContainText('crease angle 30°: 904 vertex copies at creases');
    await expect(page.locator('.sl-message')).toBeHidden();
  });
}

test("the mesh worker requests the page's model before the rest of its code has come", async ({ page }) => {
  const events: string[] = [];
  await page.route(/\/assets\/mesh-service-[^/]*\.js$/, async (r) => {
    events.push('code asked');
    await new Promise((w) => setTimeout(w, 500));
    events.push('code sent');
    await r.continue();
  });
  await page.route('**/models/bunny.off', (r) => (events.push('model asked'), r.continue()));
  await openApp(page, 'model=bunny');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats)).toMatchObject({ name: 'bunny', worker: true });
  expect(events.slice(0, 3)).toEqual(['code asked', 'model asked', 'code sent']);
});

test('a missing model URL is an error in the page, and the previous mesh stays', async ({ page }) => {
  await openApp(page, 'model=cube');
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'no-such-model' }));
  await expect(page.locator('.sl-message')).toContainText('no-such-model: could not fetch');
  await page.waitForFunction(() => (window as any).shadingLab.viewer.settings.model === 'cube');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.name)).toBe('cube');
});

test('a model URL on another site that cannot be read: the error says why that may be and what to do, and the previous mesh stays', async ({ page }) => {
  await openApp(page, 'model=cube');
  // nothing answers there: the browser says no more than "Failed to fetch", as it does for a
  // server that sends no Access-Control-Allow-Origin header
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'http://127.0.0.1:9/model.off' }));
  await expect(page.locator('.sl-message')).toContainText('could not fetch http://127.0.0.1:9/model.off');
  await expect(page.locator('.sl-message')).toContainText('it does not let other sites read its files (no Access-Control-Allow-Origin header); save the file and open it here instead');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.name)).toBe('cube');
});

test('a link to a model dragged from another page loads that URL; of several files dropped, the OFF file loads', async ({ page }) => {
  await openApp(page, 'model=cube');
  const url = new URL('models/sphere-low.off', page.url()).href;
  const drop = (make: string, arg: string) => page.evaluateHandle(([make, arg]) => {
    const d = new DataTransfer();
    if (make === 'link') {
      d.setData('text/uri-list', `# a comment line\r\n${arg}\r\n`);
      d.setData('text/plain', arg);
    } else {
      d.items.add(new File(['some notes'], 'notes.txt'));
      d.items.add(new File([arg], 'quad.OFF'));
    }
    return d;
  }, [make, arg]);
  await page.dispatchEvent('#app', 'drop', { dataTransfer: await drop('link', url) });
  await page.waitForFunction((u) => (window as any).shadingLab.viewer.settings.model === u && (window as any).shadingLab.viewer.stats.name === u, url);
  const sphere = bundledMesh('sphere-low');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.triangles)).toBe(sphere.indices.length / 3);
  await page.dispatchEvent('#app', 'drop', { dataTransfer: await drop('files', 'OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n') });
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'quad.OFF');
  // the choice is told in the view, not only in the console
  await expect(page.locator('.sl-notice')).toHaveText('2 files dropped:\n• showing quad.OFF (the OFF file among them); drop one file to choose×');
  // text that is not a link does nothing (once the quad's own frames are drawn)
  const before = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    await v.ready();
    return v.frame;
  });
  const words = await page.evaluateHandle(() => { const d = new DataTransfer(); d.setData('text/plain', 'a sentence, not a link'); return d; });
  await page.dispatchEvent('#app', 'drop', { dataTransfer: words });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.name)).toBe('quad.OFF');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.frame)).toBe(before);
});

test('a link cut inside a %-escape opens with the rest of its settings', async ({ page }) => {
  // openApp fails on any error the page throws
  await openApp(page, 'model=cube&kd=0.25&ld=%E0%A4');
  const s = await page.evaluate(() => (window as any).shadingLab.viewer.settings);
  expect(s).toMatchObject({ model: 'cube', kd: 0.25, ld: [1, 1, 1] });
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.name)).toBe('cube');
});

test('a large file is parsed in a worker and shows', async ({ page }) => {
  await openApp(page, 'model=cube');
  const stats = await page.evaluate(async () => {
    // a 1.3 MB file (above the worker threshold): a grid of quads
    const n = 200;
    const lines = ['OFF', `${(n + 1) * (n + 1)} ${n * n} 0`];
    for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) lines.push(`${(i / n).toFixed(6)} ${(j / n).toFixed(6)} ${(0.1 * Math.sin(i / 9) * Math.cos(j / 7)).toFixed(6)}`);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) { const a = j * (n + 1) + i; lines.push(`4 ${a} ${a + 1} ${a + n + 2} ${a + n + 1}`); }
    const bytes = new TextEncoder().encode(lines.join('\n'));
    const v = (window as any).shadingLab.viewer;
    await v.load(bytes.buffer, 'grid.off');
    return { ...v.stats, size: bytes.length };
  });
  expect(stats.size).toBeGreaterThan(1 << 20); // the caller's buffer is not detached
  expect(stats).toMatchObject({ name: 'grid.off', faces: 40000, triangles: 80000, edges: 80400, worker: true });
});

test('a gzip file (.off.gz) dropped on the page is decompressed and shows: a large one in the worker, a small one on the page', async ({ page }, info) => {
  await openApp(page, 'model=cube');
  const plain = readFileSync(new URL('../../../shared/off/corpus/keeganl_armadillo.off', import.meta.url));
  const expected = prepareMesh(parseOff(plain)).stats;
  const big = info.outputPath('armadillo.off.gz');
  writeFileSync(big, gzipSync(plain));
  expect(statSync(big).size).toBeGreaterThan(1 << 20); // above the worker threshold
  await page.locator('input[type=file]').setInputFiles(big);
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'armadillo.off.gz');
  const stats = await page.evaluate(() => (window as any).shadingLab.viewer.stats);
  expect(stats).toMatchObject({ vertices: expected.vertices, faces: expected.faces, triangles: expected.triangles, worker: true });
  // a small one, and a broken one (the mesh before it stays)
  const small = Array.from(gzipSync(readFileSync(new URL('../../public/models/cube-face-colors.off', import.meta.url))));
  const r = await page.evaluate(async (bytes) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new Uint8Array(bytes).buffer, 'cube.off.gz');
    const ok = { ...v.stats };
    let error = '';
    v.addEventListener('error', (e: CustomEvent) => (error = e.detail.message), { once: true });
    await v.load(new Uint8Array(bytes.slice(0, 30)).buffer, 'cut.off.gz');
    return { ok, error, shown: v.stats.name };
  }, small);
  expect(r.ok).toMatchObject({ name: 'cube.off.gz', faces: 6, colors: 'face', worker: false });
  expect(r.error).toMatch(/^cut\.off\.gz: the file is gzip-compressed but could not be decompressed/);
  expect(r.shown).toBe('cube.off.gz');
});

test('a ZIP archive opened or dropped shows the first .off file inside: a large one in the worker, a small one on the page; one with none says what it holds; a .tar.gz too', async ({ page }, info) => {
  await openApp(page, 'model=cube');
  // a large one: the armadillo, deflated, beside a readme
  const plain = readFileSync(new URL('../../../shared/off/corpus/keeganl_armadillo.off', import.meta.url));
  const expected = prepareMesh(parseOff(plain)).stats;
  const big = info.outputPath('armadillo.zip');
  writeFileSync(big, zipOf([{ name: 'README.txt', data: Buffer.from('the armadillo') }, { name: 'scans/armadillo.off', data: plain }]));
  expect(statSync(big).size).toBeGreaterThan(1 << 20); // above the worker threshold
  await page.locator('input[type=file]').setInputFiles(big);
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'armadillo.zip');
  const stats = await page.evaluate(() => (window as any).shadingLab.viewer.stats);
  expect(stats).toMatchObject({ vertices: expected.vertices, faces: expected.faces, triangles: expected.triangles, worker: true });
  // a small one dropped, whose image is the image of the .off file it holds
  const cube = Array.from(readFileSync(new URL('../fixtures/zip/cube-deflated.zip', import.meta.url)));
  const off = Array.from(readFileSync(new URL('../../public/models/cube.off', import.meta.url)));
  await page.evaluate(async (bytes) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new Uint8Array(bytes).buffer, 'cube.off');
    await v.ready();
  }, off);
  const direct = await grab(page);
  expect(direct.m.model[0]).toBeCloseTo(1 / Math.sqrt(3), 6); // the cube's radius, not the armadillo's
  const dt = await page.evaluateHandle((bytes) => {
    const d = new DataTransfer();
    d.items.add(new File(['see the archive'], 'README.txt'));
    d.items.add(new File([new Uint8Array(bytes)], 'tp4-cube.zip'));
    return d;
  }, cube);
  await page.dispatchEvent('#app', 'drop', { dataTransfer: dt });
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'tp4-cube.zip');
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  await expect(page.locator('.sl-notice')).toContainText('showing tp4-cube.zip (none is named .off: the first archive)');
  expect((await page.evaluate(() => (window as any).shadingLab.viewer.stats)).worker).toBe(false);
  const unzipped = await grab(page);
  expect(Buffer.from(unzipped.data).equals(Buffer.from(direct.data))).toBe(true);
  // an archive without an .off file: the error says what is in it, and the cube stays
  const none = Array.from(readFileSync(new URL('../fixtures/zip/no-off.zip', import.meta.url)));
  const r = await page.evaluate(async (bytes) => {
    const v = (window as any).shadingLab.viewer;
    let error = '';
    v.addEventListener('error', (e: CustomEvent) => (error = e.detail.message), { once: true });
    await v.load(new Uint8Array(bytes).buffer, 'obj-models.zip');
    return { error, shown: v.stats.name };
  }, none);
  expect(r.error).toBe('obj-models.zip: the ZIP archive holds no .off file (it holds bunny.obj, bunny.mtl, README.md, LICENSE, a.txt, and 2 more)');
  expect(r.shown).toBe('tp4-cube.zip');
  // a .tar.gz: the first of its two models, and the panel says which
  const tgz = Array.from(readFileSync(new URL('../fixtures/tar/tp4.tar.gz', import.meta.url)));
  const t = await page.evaluate(async (bytes) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new Uint8Array(bytes).buffer, 'tp4.tar.gz');
    return v.stats;
  }, tgz);
  expect(t).toMatchObject({ name: 'tp4.tar.gz', vertices: 8, faces: 6, warnings: ['the tar archive holds 2 .off files: showing the first, tp4/cube.off'] });
  await expect(page.locator('.sl-panel')).toContainText('the tar archive holds 2 .off files: showing the first, tp4/cube.off');
});

test('drag and drop of a local .off file loads it', async ({ page }) => {
  await openApp(page, 'model=cube');
  const dt = await page.evaluateHandle(() => {
    const d = new DataTransfer();
    d.items.add(new File(['OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n'], 'quad.off'));
    return d;
  });
  await page.dispatchEvent('#app', 'drop', { dataTransfer: dt });
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'quad.off');
  await expect(page.locator('.sl-stats')).toContainText('quad.off: 4 vertices, 1 faces');
  // the model picker names the file while it is shown, and picking the model the setting still
  // names (the cube) shows that model again
  const pick = page.locator('#sl-model');
  const shown = () => pick.evaluate((s: HTMLSelectElement) => s.selectedOptions[0]?.text);
  expect(await shown()).toBe('quad.off (opened file)');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.settings.model)).toBe('cube');
  // a link would open the cube: none is offered while the file is shown
  const copy = page.locator('.sl-action', { hasText: 'Copy link' });
  await expect(copy).toBeDisabled();
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  await pick.selectOption('cube');
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'cube');
  expect(await shown()).toBe('cube');
  expect(await pick.locator('option').allTextContents()).not.toContain('quad.off (opened file)');
  await expect(copy).toBeEnabled();
});

test('fuzzed files dropped one after another: each shows as Node parses it, or its error with its line; the page never throws', async ({ page }) => {
  // 60 mutants of five small files (tests/reference/mutate.ts), each loaded into one page in
  // turn. What Node's parseOff and prepareMesh make of each is the independent expectation: the
  // page shows the same triangle count, or the same error, and after an error the mesh before it.
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await openApp(page, 'model=cube&wire=overlay');
  const corpus = (f: string) => new Uint8Array(readFileSync(new URL(`../../../shared/off/corpus/${f}`, import.meta.url)));
  const sources: [string, Uint8Array, number][] = [
    ['geomview_dodec2_pentagons.off', corpus('geomview_dodec2_pentagons.off'), -1],
    ['geomview_vertcube_COFF.off', corpus('geomview_vertcube_COFF.off'), -1],
    ['geomview_br2_comments_colors.off', corpus('geomview_br2_comments_colors.off'), -1],
    ['geomview_hypercube_4OFF.off', corpus('geomview_hypercube_4OFF.off'), -1],
    ['binary', binaryFile(false, true), BINARY_HEAD.length],
  ];
  const r = rng(20261215);
  const cases: { name: string; bytes: number[]; expect: { triangles: number } | { line: number; message: string } }[] = [];
  for (const [file, bytes, binaryFrom] of sources) {
    for (let k = 0; k < 12; k++) {
      const b = mutate(bytes, r, binaryFrom);
      const name = `${file.replace('.off', '')}-${k}.off`;
      let expectation: (typeof cases)[number]['expect'];
      try {
        expectation = { triangles: prepareMesh(parseOff(b)).stats.triangles };
      } catch (e) {
        if (!(e instanceof OffParseError)) throw e;
        expectation = { line: e.line, message: `${name}: ${e.message}` };
      }
      cases.push({ name, bytes: Array.from(b), expect: expectation });
    }
  }
  const loaded = cases.filter((c) => 'triangles' in c.expect).length;
  expect(loaded).toBeGreaterThan(5);
  expect(cases.length - loaded).toBeGreaterThan(5);

  const got = await page.evaluate(async (list) => {
    const v = (window as any).shadingLab.viewer;
    const out: unknown[] = [];
    for (const c of list) {
      let error: any = null;
      const onError = (e: CustomEvent) => (error = e.detail);
      v.addEventListener('error', onError);
      const before = v.stats.name;
      await v.load(new Uint8Array(c.bytes).buffer, c.name);
      await v.ready();
      v.removeEventListener('error', onError);
      out.push(error ? { line: error.line, message: error.message, shown: v.stats.name === before } : { triangles: v.stats.triangles, shown: v.stats.name === c.name });
    }
    return out;
  }, cases);
  for (const [i, c] of cases.entries()) expect(got[i], c.name).toEqual({ ...c.expect, shown: true });
  expect(pageErrors).toEqual([]);
  // and the page still works: a good file shows, lit
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'sphere-low', wire: 'off' }));
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'sphere-low');
  const g = await grab(page);
  let lit = 0;
  for (let i = 0; i < g.data.length; i += 4) if (g.data[i] > 100) lit++;
  expect(lit).toBeGreaterThan(1000);
});
