import { expect, test, type Locator, type Page } from '@playwright/test';
import { grab, openApp, type Grab } from './helpers';

const STYLE = 'model=sphere-low&bg=000000&colors=none&light=-40,35&shininess=24&ka=0.1&kd=0.6&ks=0.6';

interface PaneRect { label: string; x: number; y: number; w: number; h: number }

const panes = (page: Page) => page.evaluate(() => (window as any).shadingLab.viewer.panes() as PaneRect[]);

/** The pixels of one pane (RGBA rows, bottom first). */
function crop(g: Grab, p: PaneRect): Uint8Array {
  const out = new Uint8Array(p.w * p.h * 4);
  for (let y = 0; y < p.h; y++) out.set(g.data.subarray(((p.y + y) * g.width + p.x) * 4, ((p.y + y) * g.width + p.x + p.w) * 4), y * p.w * 4);
  return out;
}

function maxDiff(a: Uint8Array, b: Uint8Array): number {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

test('compare: each pane equals the single-view render of its mode at the same size', async ({ page, context }) => {
  await page.setViewportSize({ width: 900, height: 600 });
  await openApp(page, `${STYLE}&layout=compare&panes=gouraud,phong,flat,blinn,toon`);
  const g = await grab(page);
  const list = await panes(page);
  expect(list.map((p) => p.label)).toEqual(['Gouraud', 'Phong', 'flat (flat qualifier)', 'Blinn-Phong', 'toon']);
  await expect(page.locator('.sl-pane-label')).toHaveCount(5);
  const hashes: Record<string, string> = {
    Gouraud: 'shading=gouraud', Phong: 'shading=phong', 'flat (flat qualifier)': 'shading=flat', 'Blinn-Phong': 'specular=blinn', toon: 'toon=3',
  };
  const single = await context.newPage();
  await single.setViewportSize({ width: list[0].w, height: list[0].h });
  const crops: Uint8Array[] = [];
  for (const p of list) {
    await openApp(single, `${STYLE}&${hashes[p.label]}`);
    const one = await grab(single);
    expect([one.width, one.height]).toEqual([p.w, p.h]);
    const c = crop(g, p);
    crops.push(c);
    expect(maxDiff(c, one.data), p.label).toBeLessThanOrEqual(1);
  }
  // and the panes are not all the same picture
  expect(maxDiff(crops[0], crops[1])).toBeGreaterThan(40);
});

test('terms: total = ambient + diffuse + specular pane by pane, for unsaturated pixels', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 600 });
  await openApp(page, `${STYLE}&model=sphere&layout=terms&ks=0.4&kd=0.5`);
  const g = await grab(page);
  const list = await panes(page);
  expect(list.map((p) => p.label)).toEqual(['ambient ρa·La', 'diffuse ρd·Ld·max(−n·l, 0)', 'specular ρs·Ls·max(r·e, 0)^s', 'total Lf']);
  const [a, d, s, t] = list.map((p) => crop(g, p));
  let max = 0;
  let n = 0;
  for (let i = 0; i < t.length; i++) {
    if (i % 4 === 3 || t[i] === 0 || t[i] === 255) continue;
    max = Math.max(max, Math.abs(a[i] + d[i] + s[i] - t[i]));
    n++;
  }
  expect(n).toBeGreaterThan(30000);
  expect(max).toBeLessThanOrEqual(3);
});

test('a drag in pane 2 changes the light in every pane; orbiting in a pane orbits all', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 400 });
  await openApp(page, `${STYLE}&layout=compare&panes=gouraud,phong,blinn&light=90,0`);
  const before = await grab(page);
  const list = await panes(page);
  const box = (await page.locator('canvas').boundingBox())!;
  // pane 2's centre, in CSS pixels (panes are in drawing-buffer pixels, bottom-left origin; DPR 1)
  const p = list[1];
  const cx = box.x + p.x + p.w / 2;
  const cy = box.y + (before.height - p.y - p.h) + p.h / 2;
  await page.mouse.move(cx + p.w / 2 - 4, cy);
  await page.mouse.down();
  await page.mouse.move(cx, cy, { steps: 6 });
  await page.mouse.up();
  const light = (await page.evaluate(() => (window as any).shadingLab.viewer.settings.light)) as number[];
  expect(Math.abs(light[0])).toBeLessThan(2); // the pane's centre: the light comes from the viewer
  const after = await grab(page);
  for (const q of list) {
    const c0 = crop(before, q);
    const c1 = crop(after, q);
    const mid = ((q.h >> 1) * q.w + (q.w >> 1)) * 4;
    expect(c1[mid], q.label).toBeGreaterThan(c0[mid] + 60); // every pane's centre is lit now
  }
  await page.mouse.move(cx, cy);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(cx + 60, cy, { steps: 4 });
  await page.mouse.up({ button: 'right' });
  const cam = (await page.evaluate(() => (window as any).shadingLab.viewer.settings.cam)) as number[];
  expect(cam[0]).toBeLessThan(-20);
});

test('Save PNG saves the whole grid with its labels', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 400 });
  await openApp(page, `${STYLE}&layout=compare&panes=gouraud,phong`);
  const size = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    const blob: Blob = await v.toBlob(1);
    const bmp = await createImageBitmap(blob);
    const c = document.createElement('canvas');
    c.width = bmp.width;
    c.height = bmp.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(bmp, 0, 0);
    // the label box sits at the top-left corner of each pane: light text pixels on a dark box
    const panes = v.panes();
    const light = panes.map((p: any) => {
      const d = ctx.getImageData(p.x + 8, c.height - p.y - p.h + 8, 60, 16).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 150) n++;
      return n;
    });
    return { w: bmp.width, h: bmp.height, canvas: [v.canvas.width, v.canvas.height], light, name: v.fileName(1) };
  });
  expect([size.w, size.h]).toEqual(size.canvas);
  for (const n of size.light) expect(n).toBeGreaterThan(10);
  expect(size.name).toBe('sphere-low-phong-compare.png');
});

test("the probe's box leaves the pane probed in sight, in any pane of the grid, and stays inside the view", async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 600 });
  await openApp(page, `${STYLE}&layout=compare&panes=gouraud,phong,flat,blinn,toon&probe=1`);
  const list = await panes(page);
  const canvas = (await page.locator('canvas').boundingBox())!;
  const height = await page.evaluate(() => (window as any).shadingLab.viewer.renderer.gl.drawingBufferHeight);
  for (const [i, p] of list.entries()) {
    // the pane's centre (the sphere's), in CSS pixels from the page's top left (DPR 1; pane.y from the bottom)
    await page.mouse.click(canvas.x + p.x + p.w / 2, canvas.y + height - (p.y + p.h / 2));
    await page.evaluate(() => (window as any).shadingLab.viewer.ready());
    const r = await page.evaluate(() => (window as any).shadingLab.viewer.probeBoxRect);
    expect(await page.evaluate(() => (window as any).shadingLab.viewer.probe?.point), p.label).toBeTruthy();
    await expect(page.locator('.sl-probe')).toContainText(`probe (${p.label})`);
    const top = height - (p.y + p.h); // the pane's top, from the view's top
    const overlaps = r.x < p.x + p.w && r.x + r.w > p.x && r.y < top + p.h && r.y + r.h > top;
    expect(overlaps, `${p.label}: box ${JSON.stringify(r)}`).toBe(false);
    expect(r.x >= 0 && r.y >= 0 && r.x + r.w <= canvas.width && r.y + r.h <= canvas.height, `${p.label} inside`).toBe(true);
    if (i === 1) await page.screenshot({ path: test.info().outputPath('probe-in-grid.png') });
  }
});

for (const layout of ['compare', 'terms']) test(`in a narrow viewer the collapsed panel leaves every pane's label in sight (${layout}); opened, it is its full width`, async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 800 });
  await openApp(page, `model=sphere-low&layout=${layout}&panes=gouraud,phong,flat,facet,blinn`);
  const rect = (l: Locator) => l.evaluate((e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; });
  const panel = page.locator('.sl-panel');
  await expect(panel).toHaveClass(/sl-collapsed/); // it starts collapsed in a small viewer
  const p = await rect(panel);
  const labels = page.locator('.sl-pane-label');
  const n = layout === 'terms' ? 4 : 5;
  expect(await labels.count()).toBe(n);
  // what each shows: its name alone (the formula or note after it is left out here)
  const shown = await labels.evaluateAll((els) => els.map((e) => (e as HTMLElement).innerText));
  expect(shown).toEqual(layout === 'terms' ? ['ambient', 'diffuse', 'specular', 'total'] : ['Gouraud', 'Phong', 'flat', 'facet', 'Blinn-Phong']);
  for (let i = 0; i < n; i++) {
    const l = await rect(labels.nth(i));
    const overlaps = l.x < p.x + p.w && p.x < l.x + l.w && l.y < p.y + p.h && p.y < l.y + l.h;
    expect(overlaps, `label ${i} at ${JSON.stringify(l)}, the panel at ${JSON.stringify(p)}`).toBe(false);
  }
  await page.locator('.sl-panel-toggle').click();
  expect((await rect(panel)).w).toBeGreaterThanOrEqual(270);
});

test("in a narrow or small viewer the probe's hint and box stay in the view, whole, clear of the panel's button and of the point", async ({ page }) => {
  const rect = (l: Locator) => l.evaluate((e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; });
  const overlaps = (a: { x: number; y: number; w: number; h: number }, b: typeof a) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
  const box = page.locator('.sl-probe');
  // whole: no line cut off at the box's side (it is a fixed-width table: its font shrinks instead)
  const whole = () => box.evaluate((e) => e.scrollWidth <= e.clientWidth && e.scrollHeight <= e.clientHeight);
  const font = () => box.evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
  for (const [width, height] of [[390, 844], [480, 300]]) {
    await page.setViewportSize({ width, height });
    await openApp(page, 'model=sphere-low&probe=1&light=35,30');
    const view = { x: 0, y: 0, w: width, h: height };
    const button = await rect(page.locator('.sl-panel'));
    await expect(page.locator('.sl-panel')).toHaveClass(/sl-collapsed/);
    const hint = await rect(box);
    expect(await box.innerText()).toContain('click or drag on the model');
    expect(overlaps(hint, button), `${width}x${height}: the hint ${JSON.stringify(hint)} under the button ${JSON.stringify(button)}`).toBe(false);
    expect(hint.x >= 0 && hint.y >= 0 && hint.x + hint.w <= width && hint.y + hint.h <= height, `${width}x${height}: the hint inside`).toBe(true);
    expect(await whole(), `${width}x${height}: the hint whole`).toBe(true);
    // a point on the sphere, right of and above its centre
    await page.mouse.click(width * 0.55, height * 0.45);
    await page.evaluate(() => (window as any).shadingLab.viewer.ready());
    await expect(box).toContainText('pixel: per fragment');
    const r = await rect(box);
    expect(overlaps(r, button), `${width}x${height}: the box ${JSON.stringify(r)} under the button ${JSON.stringify(button)}`).toBe(false);
    expect(overlaps(r, view) && r.x >= 0 && r.y >= 0 && r.x + r.w <= width && r.y + r.h <= height, `${width}x${height}: the box inside`).toBe(true);
    expect(await whole(), `${width}x${height}: the box whole`).toBe(true);
    // its font made smaller than the stylesheet's 11 px to fit, not below 7
    const px = await font();
    expect(px, `${width}x${height}`).toBeLessThan(11);
    expect(px).toBeGreaterThanOrEqual(7);
    // the point's marker in sight, beside the box
    const dot = await rect(page.locator('.sl-probe-dot'));
    expect(overlaps(r, dot), `${width}x${height}: the marker ${JSON.stringify(dot)} under the box ${JSON.stringify(r)}`).toBe(false);
    await page.screenshot({ path: test.info().outputPath(`probe-${width}x${height}.png`) });
  }
});

test('in a narrow viewer the help starts below the panel\'s button, and what each gesture and key does keeps its room', async ({ page }) => {
  const rect = (l: Locator) => l.evaluate((e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; });
  for (const [width, height] of [[390, 844], [480, 300]]) {
    await page.setViewportSize({ width, height });
    await openApp(page, 'model=sphere-low');
    await page.locator('.sl-help-button').click();
    const help = page.locator('.sl-help');
    await expect(help).toBeVisible();
    const h = await rect(help), b = await rect(page.locator('.sl-panel'));
    expect(h.y, `${width}x${height}: the help's top below the button's bottom ${b.y + b.h}`).toBeGreaterThanOrEqual(b.y + b.h);
    // the gestures' words wrap (the drop's is the longest) rather than squeeze what they do
    const list = await rect(page.locator('.sl-help dl'));
    const widths = await page.locator('.sl-help dd').evaluateAll((els) => els.map((e) => e.getBoundingClientRect().width));
    expect(widths.length).toBeGreaterThan(10);
    for (const w of widths) expect(w, `${width}x${height}: a dd ${w} px of ${list.w}`).toBeGreaterThanOrEqual(0.45 * list.w);
  }
});

test("in a narrow viewer a broken file's error shows over the panel opened to choose it", async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openApp(page, 'model=sphere-low');
  await page.locator('.sl-panel-toggle').click();
  await expect(page.locator('.sl-panel')).not.toHaveClass(/sl-collapsed/);
  await page.locator('input[type=file]').setInputFiles({ name: 'broken.off', mimeType: 'text/plain', buffer: Buffer.from('OFF\n3 1 0\n0 0 0\n1 0 0\n') });
  const message = page.locator('.sl-message');
  await expect(message).toContainText('broken.off: line 4');
  // what is on top at the message's middle and near its sides (one of them under the panel) is the message
  const onTop = await message.evaluate((e) => {
    const r = e.getBoundingClientRect();
    const root = e.getRootNode() as Document | ShadowRoot;
    return [0.1, 0.5, 0.9].map((f) => {
      const hit = root.elementFromPoint(r.left + f * r.width, r.top + r.height / 2);
      return !!hit && e.contains(hit);
    });
  });
  expect(onTop).toEqual([true, true, true]);
  const panel = await page.locator('.sl-panel').boundingBox(), box = await message.boundingBox();
  expect(box!.x + box!.width, 'the message reaches under the panel').toBeGreaterThan(panel!.x);
  // and leaves the view's corner buttons (help, full screen) in sight
  for (const button of ['.sl-help-button', '.sl-fullscreen-button']) {
    const b = (await page.locator(button).boundingBox())!;
    expect(box!.x + box!.width, button).toBeLessThanOrEqual(b.x);
  }
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.name)).toBe('sphere-low'); // the mesh shown stays
});
