import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { grab, openApp, pixel, type Grab } from './helpers';

const SPHERE = 'model=sphere&shading=phong&bg=000000&colors=none&ka=0.05&kd=0.8&ks=0.5&shininess=32';
const viewer = (page: Page) => page.evaluate(() => (window as any).shadingLab.viewer.settings);

async function canvasBox(page: Page) {
  const b = (await page.locator('canvas').boundingBox())!;
  return { ...b, cx: b.x + b.width / 2, cy: b.y + b.height / 2 };
}

function centre(g: Grab): number {
  return pixel(g, g.width / 2, g.height / 2)[0];
}

function brightPixels(g: Grab, threshold = 30): number {
  let n = 0;
  for (let i = 0; i < g.data.length; i += 4) if (g.data[i] > threshold) n++;
  return n;
}

/** The highlight's centre: the mean pixel of those above half the brightest red (rows bottom first). */
function highlight(g: Grab): { x: number; y: number } {
  let max = 0;
  for (let i = 0; i < g.data.length; i += 4) max = Math.max(max, g.data[i]);
  let x = 0, y = 0, n = 0;
  for (let i = 0; i < g.data.length; i += 4) {
    if (g.data[i] <= max / 2) continue;
    const p = i / 4;
    x += p % g.width;
    y += Math.floor(p / g.width);
    n++;
  }
  return { x: x / n, y: y / n };
}

test('dragging the light towards the viewer brightens the centre of a sphere, away from it darkens it', async ({ page }) => {
  await openApp(page, `${SPHERE}&light=90,0`);
  const side = centre(await grab(page));
  const b = await canvasBox(page);
  // drag from the right edge to the centre: the light comes from the viewer
  await page.mouse.move(b.x + b.width - 5, b.cy);
  await page.mouse.down();
  await page.mouse.move(b.cx + 40, b.cy, { steps: 4 });
  await page.mouse.move(b.cx, b.cy, { steps: 4 });
  await page.mouse.up();
  const front = await grab(page);
  const light = (await viewer(page)).light;
  expect(Math.abs(light[0])).toBeLessThan(2);
  expect(Math.abs(light[1])).toBeLessThan(2);
  expect(centre(front)).toBeGreaterThan(side + 60);
  // and away, to the left rim: the centre gets the grazing light again
  await page.mouse.move(b.cx, b.cy);
  await page.mouse.down();
  await page.mouse.move(b.x + 2, b.cy, { steps: 6 });
  await page.mouse.up();
  const away = await grab(page);
  expect((await viewer(page)).light[0]).toBeLessThan(-80);
  expect(centre(away)).toBeLessThan(centre(front) - 60);
});

test('the click that gives the view focus does not move the light; a click on the focused view, or a drag, does', async ({ page }) => {
  await openApp(page, `${SPHERE}&light=90,0`);
  const b = await canvasBox(page);
  const focused = () => page.evaluate(() => { const c = (window as any).shadingLab.viewer.canvas as HTMLCanvasElement; return (c.getRootNode() as ShadowRoot).activeElement === c; });
  expect(await focused()).toBe(false);
  // a click with a pixel of jitter, as a hand makes
  await page.mouse.move(b.cx, b.cy);
  await page.mouse.down();
  await page.mouse.move(b.cx + 2, b.cy + 1);
  await page.mouse.up();
  expect(await focused()).toBe(true);
  expect((await viewer(page)).light).toEqual([90, 0]);
  await expect(page.locator('.sl-gizmo')).toBeHidden();
  // the same click again, now that the view has focus: the light comes from the pointer (the centre: the viewer's side)
  await page.mouse.move(b.cx, b.cy);
  await page.mouse.down();
  await page.mouse.up();
  let light = (await viewer(page)).light;
  expect(Math.abs(light[0]) + Math.abs(light[1])).toBeLessThan(2);
  // focus elsewhere, then a drag that starts as a focusing press: the light follows once it moves
  await page.evaluate(() => ((window as any).shadingLab.viewer.canvas as HTMLCanvasElement).blur());
  expect(await focused()).toBe(false);
  await page.mouse.move(b.cx, b.cy);
  await page.mouse.down();
  await page.mouse.move(b.x + 2, b.cy, { steps: 6 });
  await expect(page.locator('.sl-gizmo')).toBeVisible();
  await page.mouse.up();
  light = (await viewer(page)).light;
  expect(light[0]).toBeLessThan(-80);
});

test('the light gizmo shows while dragging', async ({ page }) => {
  await openApp(page, SPHERE);
  const b = await canvasBox(page);
  await page.mouse.move(b.cx, b.cy);
  await page.mouse.down();
  await page.mouse.move(b.cx + 30, b.cy - 30, { steps: 3 });
  await expect(page.locator('.sl-gizmo')).toBeVisible();
  await page.mouse.up();
  await expect(page.locator('.sl-gizmo')).toBeHidden();
});

test('right-drag orbits the camera: the view changes, the light does not', async ({ page }) => {
  await openApp(page, `model=bunny&${SPHERE.replace('model=sphere&', '')}`);
  const before = await viewer(page);
  const img0 = await grab(page);
  const b = await canvasBox(page);
  await page.mouse.move(b.cx, b.cy);
  await page.mouse.down({ button: 'right' });
  await page.mouse.move(b.cx + 80, b.cy + 20, { steps: 5 });
  await page.mouse.up({ button: 'right' });
  const after = await viewer(page);
  expect(after.light).toEqual(before.light);
  expect(after.cam[0]).toBeLessThan(before.cam[0] - 20);
  expect(after.cam[1]).toBeGreaterThan(before.cam[1] + 5);
  const img1 = await grab(page);
  expect(Buffer.from(img0.data).equals(Buffer.from(img1.data))).toBe(false);
  // the wheel zooms
  await page.mouse.wheel(0, 300);
  await expect.poll(async () => (await viewer(page)).cam[2]).toBeGreaterThan(after.cam[2]);
});

test('keys change the shininess (the highlight shrinks), the arrows move the light (the highlight follows) and with Shift orbit, and keys act only while the viewer has focus', async ({ page }) => {
  await openApp(page, `${SPHERE}&term=specular`); // the highlight alone
  const big = brightPixels(await grab(page));
  expect(big).toBeGreaterThan(500);
  await page.evaluate(() => {
    (window as any).pageKeys = [];
    document.addEventListener('keydown', (e) => (window as any).pageKeys.push(e.key));
  });
  // no focus on the viewer: the page gets the key, the viewer ignores it
  await page.locator('body').focus();
  await page.keyboard.press('+');
  expect((await viewer(page)).shininess).toBe(32);
  expect(await page.evaluate(() => (window as any).pageKeys)).toEqual(['+']);
  // the view is a widget a screen reader names, with its keys
  const view = page.getByRole('application', { name: /arrow keys move the light/ });
  await expect(view).toHaveCount(1);
  await view.focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('+');
  const s = (await viewer(page)).shininess;
  expect(s).toBeGreaterThan(90);
  const small = brightPixels(await grab(page));
  expect(small).toBeLessThan(big * 0.7);
  // the arrows move the light, with Shift they orbit the camera
  const lit = await grab(page);
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
  for (let i = 0; i < 2; i++) await page.keyboard.press('ArrowUp');
  expect((await viewer(page)).light).toEqual([55, 40]);
  // the dot shows where the light comes from (right of the centre, above it), for a moment
  const dot = page.locator('.sl-gizmo');
  await expect(dot).toBeVisible();
  const at = await dot.evaluate((e) => [parseFloat((e as HTMLElement).style.left), parseFloat((e as HTMLElement).style.top)]);
  expect(at[0]).toBeGreaterThan(50);
  expect(at[1]).toBeLessThan(50);
  await expect(dot).toBeHidden();
  // the direction drawn with: the light 55° from +Z towards +X, 40° up (lightDir is the lab's l,
  // the way the light travels: from there); the highlight moves right and up
  const moved = await grab(page);
  const [az, el] = [55, 40].map((d) => (d * Math.PI) / 180);
  const toward = [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)];
  moved.m.lightDir.forEach((c, i) => expect(c).toBeCloseTo(-toward[i], 5));
  const [before, after] = [lit, moved].map((g) => highlight(g));
  expect(after.x).toBeGreaterThan(before.x + 1);
  expect(after.y).toBeGreaterThan(before.y + 1); // (rows bottom first)
  await page.keyboard.press('Shift+ArrowLeft');
  await page.keyboard.press('Shift+ArrowDown');
  expect((await viewer(page)).cam.slice(0, 2)).toEqual([5, 5]);
  expect((await viewer(page)).light).toEqual([55, 40]);
  // Page Up and Page Down zoom (a keyboard's wheel): the sphere grows, then is as it was
  const far = await grab(page);
  const d = (await viewer(page)).cam[2];
  await page.keyboard.press('PageUp');
  expect((await viewer(page)).cam[2]).toBeCloseTo(d / Math.exp(0.1), 2);
  const near = await grab(page);
  const covered = (g: Awaited<ReturnType<typeof grab>>) => { let n = 0; for (let i = 0; i < g.data.length; i += 4) if (g.data[i] + g.data[i + 1] + g.data[i + 2] > 0) n++; return n; };
  expect(covered(near)).toBeGreaterThan(covered(far) * 1.1);
  await page.keyboard.press('PageDown');
  expect((await viewer(page)).cam[2]).toBeCloseTo(d, 1);
  expect(await page.evaluate(() => window.scrollY)).toBe(0);
  // a screen reader reads what the view shows as its description, which follows the settings
  await expect(view).toHaveAccessibleDescription(/^sphere: [\d,]+ triangles; Phong shading \(per fragment\), Phong highlight, shininess \d+, the specular term alone; light from azimuth 55°, elevation 40°\.$/);
  await page.keyboard.press('s');
  expect((await viewer(page)).shading).toBe('flat');
  await expect(view).toHaveAccessibleDescription(/; flat shading, Phong highlight/);
  await page.keyboard.press('w');
  expect((await viewer(page)).wire).toBe('overlay');
  await page.keyboard.press('t');
  expect((await viewer(page)).twoside).toBe(true);
  await page.keyboard.press('?');
  await expect(page.locator('.sl-help')).toBeVisible();
  await expect(page.locator('.sl-help')).toContainText('orbit the camera');
  // the app page takes dropped files, and its help says so, after the other gestures and before the keys
  const terms = await page.locator('.sl-help dt').allTextContents();
  expect(terms.slice(0, 5)).toEqual(['drag', 'right-drag, Shift/Ctrl/Alt + drag, two fingers', 'wheel, pinch', 'drop a .off file (or a .zip, .tar.gz) on the page', '+ =']);
  expect(terms).toContain('← → ↑ ↓');
  expect(terms).toContain('Shift + ← → ↑ ↓');
});

test('reloading a copied URL gives a pixel-identical canvas', async ({ page, context }) => {
  await openApp(page, 'model=torus-quads');
  await page.evaluate(() =>
    (window as any).shadingLab.viewer.set({ shading: 'gouraud', light: [-61.5, 12.25], cam: [33.3, -21, 2.7], ks: 0.8, shininess: 77, wire: 'overlay', toon: 3 }),
  );
  await page.waitForFunction(() => location.hash.includes('cam=33.3,-21,2.7'));
  const url = page.url();
  const a = await grab(page);
  const other = await context.newPage();
  await openApp(other, url.split('#')[1]);
  const b = await grab(other);
  expect(b.settings).toEqual(a.settings);
  expect(Buffer.from(b.data).equals(Buffer.from(a.data))).toBe(true);
});

test('Save PNG downloads a valid PNG of the requested size, named after the model and mode', async ({ page }) => {
  await openApp(page, 'model=cube&shading=gouraud');
  await page.locator('.sl-panel-toggle').click();
  const size = await page.evaluate(() => {
    const c = (window as any).shadingLab.viewer.canvas as HTMLCanvasElement; // inside the element's shadow root
    return [c.width, c.height];
  });
  for (const [label, scale] of [['Save PNG', 1], ['2x', 2]] as const) {
    const download = page.waitForEvent('download');
    await page.getByRole('button', { name: label, exact: true }).click();
    const d = await download;
    expect(d.suggestedFilename()).toBe(scale === 1 ? 'cube-gouraud.png' : 'cube-gouraud-2x.png');
    const path = await d.path();
    const bytes = readFileSync(path);
    expect(bytes.subarray(0, 8).toString('hex')).toBe('89504e470d0a1a0a');
    expect([bytes.readUInt32BE(16), bytes.readUInt32BE(20)]).toEqual([size[0] * scale, size[1] * scale]);
  }
});

test("Save PNG at a scale over the GPU's size limit says so in the view and names the panel's largest scale that fits, which saves", async ({ page }) => {
  const max = await page.evaluate(() => document.createElement('canvas').getContext('webgl2')!.getParameter(WebGL2RenderingContext.MAX_RENDERBUFFER_SIZE) as number);
  await page.setViewportSize({ width: Math.ceil(max / 4) + 400, height: 300 });
  await openApp(page, 'model=cube');
  const size = () => page.evaluate(() => (({ width, height }) => ({ width, height }))((window as any).shadingLab.viewer.canvas as HTMLCanvasElement));
  const { width, height } = await size();
  expect(width * 4, 'the canvas at 4x is over the limit').toBeGreaterThan(max);
  expect(width * 2).toBeLessThanOrEqual(max);
  let downloads = 0;
  page.on('download', () => downloads++);
  await page.getByRole('button', { name: '4x', exact: true }).click();
  await expect(page.locator('.sl-message')).toContainText(`Save PNG at 4x: ${width * 4}x`);
  await expect(page.locator('.sl-message')).toContainText(`is larger than this GPU's ${max}px limit; 2x fits (${width * 2}x${height * 2})`);
  expect(downloads).toBe(0);
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: '2x', exact: true }).click();
  expect((await download).suggestedFilename()).toBe('cube-phong-2x.png');
  // wider than half the limit: 2x is too large too, and the view names 1x
  await page.setViewportSize({ width: Math.ceil(max / 2) + 400, height: 300 });
  await page.waitForFunction((w) => (window as any).shadingLab.viewer.canvas.width * 2 > w, max);
  const wide = await size();
  await page.getByRole('button', { name: '2x', exact: true }).click();
  await expect(page.locator('.sl-message')).toContainText(`Save PNG at 2x: ${wide.width * 2}x${wide.height * 2} is larger than this GPU's ${max}px limit; Save PNG fits (${wide.width}x${wide.height})`);
  expect(downloads).toBe(1);
});

test("Copy link puts the view's URL on the clipboard, and without the Clipboard API (a course site on plain http) through the copy command", async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page, 'model=cube&shading=gouraud&ks=0.8');
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  const copy = page.locator('.sl-action[title^="Copy a link"]'); // (its text changes)
  await expect(copy).toHaveText('Copy link');
  await copy.click();
  await expect(copy).toHaveText('Copied');
  const url = page.url();
  expect(url).toContain('ks=0.8');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(url);
  // no Clipboard API, as outside a secure context: the copy command copies the same text
  await page.evaluate(() => {
    Object.defineProperty(navigator, 'clipboard', { value: undefined });
    (window as any).copied = [];
    document.addEventListener('copy', (e) => (window as any).copied.push((e.target as HTMLTextAreaElement).value));
  });
  let prompted = false;
  page.on('dialog', (d) => ((prompted = true), d.dismiss()));
  await expect(copy).toHaveText('Copy link');
  await copy.click();
  await expect(copy).toHaveText('Copied');
  expect(await page.evaluate(() => (window as any).copied)).toEqual([url]);
  expect(prompted).toBe(false);
  // the copy button keeps the focus it had
  const focused = () =>
    page.evaluate(() => {
      let a = document.activeElement;
      while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
      return a?.textContent;
    });
  expect(await focused()).toBe('Copied');
});

test('"Choose a file…" opens the file dialog; the file chosen shows, and the input is emptied so that the same file chosen again, edited since, shows again', async ({ page }) => {
  await openApp(page, 'model=cube');
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  // the browser's own input (its "No file chosen") is not shown
  expect(await page.locator('input[type=file]').evaluate((e) => e.getBoundingClientRect().width)).toBeLessThanOrEqual(1);
  const choose = async (text: string) => {
    const chooser = page.waitForEvent('filechooser');
    await page.getByRole('button', { name: 'Open file', exact: true }).click(); // (its label names it)
    await (await chooser).setFiles({ name: 'mine.off', mimeType: 'text/plain', buffer: Buffer.from(text) });
  };
  const stats = page.locator('.sl-stats');
  await choose('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n');
  await expect(stats).toContainText('mine.off: 3 vertices, 1 faces');
  // emptied: a browser fires no change for the file it holds chosen again (Playwright's files fire
  // one anyway, so this is what the test can check of it)
  expect(await page.locator('input[type=file]').inputValue()).toBe('');
  await choose('OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n');
  await expect(stats).toContainText('mine.off: 4 vertices, 1 faces');
});

test('the progress box follows reports that come fast at most every 200 ms, and ends on the latest', async ({ page }) => {
  await openApp(page, 'model=cube');
  const r = await page.evaluate(async () => {
    const box = (window as any).shadingLab.viewer.progress;
    const label = box.label as HTMLElement;
    // when each repaint is made (a MutationObserver's callback would come later, by as much as a
    // garbage collection or a busy moment takes, and two of them closer than the repaints were)
    const repaints: number[] = [];
    const paint = box.paint.bind(box);
    box.paint = (...a: unknown[]) => {
      repaints.push(performance.now());
      paint(...a);
    };
    const t0 = performance.now();
    // a download reporting every 1%, 100 times a second
    for (let i = 1; i <= 100; i++) {
      box.show(`Loading big.off: ${i} MB`, i / 100, () => {});
      await new Promise((res) => setTimeout(res, 10));
    }
    const reported = performance.now() - t0;
    await new Promise((res) => setTimeout(res, 400));
    const out = { repaints: repaints.map((t) => t - t0), reported, text: label.textContent, value: box.bar.value as number };
    box.hide();
    delete box.paint;
    return out;
  });
  expect(r.text).toBe('Loading big.off: 100 MB');
  expect(r.value).toBe(1);
  expect(r.repaints[0]).toBeLessThan(50); // the first at once
  for (let k = 1; k < r.repaints.length; k++) expect(r.repaints[k] - r.repaints[k - 1]).toBeGreaterThanOrEqual(199);
  expect(r.repaints.length).toBeLessThanOrEqual(Math.floor(r.reported / 200) + 2);
  expect(r.repaints.length).toBeGreaterThanOrEqual(4); // and it does move meanwhile
});

test('a long load shows a progress bar and can be cancelled; the previous mesh stays', async ({ page }) => {
  await openApp(page, 'model=cube');
  await page.route('**/slow.off', async (route) => {
    await new Promise((r) => setTimeout(r, 3000));
    await route.fulfill({ body: 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' }).catch(() => {});
  });
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'slow.off' }));
  await expect(page.locator('.sl-progress')).toBeVisible();
  await expect(page.locator('.sl-progress')).toContainText('Loading slow.off');
  await page.locator('.sl-progress').getByRole('button', { name: 'Cancel' }).click();
  await expect(page.locator('.sl-progress')).toBeHidden();
  await expect(page.locator('.sl-message')).toContainText('slow.off: loading cancelled');
  await expect.poll(() => page.evaluate(() => (window as any).shadingLab.viewer.settings.model)).toBe('cube');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.name)).toBe('cube');
});

test('the crease angle from the panel and the c key: the slider writes the setting and reads "off" at 180, the key toggles 30° and off, and the hash keeps it; off, the panel suggests it for a cube and not for a sphere', async ({ page }) => {
  // a smooth sphere: no suggestion
  await openApp(page, 'model=sphere');
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  await expect(page.locator('.sl-stats')).toContainText('sphere:');
  await expect(page.locator('.sl-stats')).not.toContainText('sharp edges');
  await openApp(page, 'model=cube');
  await page.locator('.sl-panel-toggle').click();
  const slider = page.locator('#sl-crease');
  const shown = page.locator('.sl-row', { has: slider }).locator('output');
  await expect(shown).toHaveText('off');
  await slider.fill('45');
  await expect.poll(async () => (await viewer(page)).crease).toBe(45);
  await expect(shown).toHaveText('45°');
  await expect(page.locator('.sl-stats')).toContainText('crease angle 45°: 16 vertex copies at creases');
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('crease=45');
  await page.locator('canvas').focus();
  await page.keyboard.press('c');
  expect((await viewer(page)).crease).toBe(180);
  await expect(shown).toHaveText('off');
  // off, the panel suggests it for this mesh of sharp edges (every corner of a cube leans 54.7° from its smooth normal)
  await expect(page.locator('.sl-stats')).not.toContainText('vertex copies');
  await expect(page.locator('.sl-stats')).toContainText('sharp edges rounded off: at 100% of the corners the face leans over 30° from the smooth normal (a crease angle, key c, keeps them sharp)');
  await page.keyboard.press('c');
  expect((await viewer(page)).crease).toBe(30);
  await expect(shown).toHaveText('30°');
});

test('Space pauses the wave where it is (its time kept, as a link keeps it, no frame drawn) and plays it again from there; a reader who asked for less motion sees it stopped until Space', async ({ page, browser }) => {
  await openApp(page, 'model=sphere-low&anim=1&amp=0.1');
  await page.locator('canvas').focus();
  const state = () => page.evaluate(() => { const v = (window as any).shadingLab.viewer; return { time: v.settings.time as number, t: v.animationTime() as number, frame: v.frame as number }; });
  await expect.poll(async () => (await state()).frame).toBeGreaterThan(3); // the clock runs: a frame after frame
  await page.keyboard.press(' ');
  const paused = await state();
  expect(paused.time).toBeGreaterThan(0);
  expect(paused.t).toBe(paused.time);
  await page.waitForTimeout(400);
  const still = await state();
  expect(still.t).toBe(paused.time);
  expect(still.frame - paused.frame).toBeLessThanOrEqual(1); // (the paused frame itself)
  await expect.poll(() => page.evaluate(() => location.hash)).toContain(`time=${paused.time}`);
  // played again: from where it stopped, not from the page's clock
  await page.keyboard.press(' ');
  const played = await state();
  expect(played.time).toBe(-1);
  expect(Math.abs(played.t - paused.time)).toBeLessThan(0.3);
  await expect.poll(async () => (await state()).frame).toBeGreaterThan(played.frame + 3);
  // without the wave, Space is the page's
  await openApp(page, 'model=sphere-low');
  await page.locator('canvas').focus();
  const pageSpace = await page.evaluate(() => new Promise<boolean>((done) => {
    window.addEventListener('keydown', (e) => done(!e.defaultPrevented), { once: true });
    (document.querySelector('shading-viewer') as any).shadowRoot.querySelector('canvas').dispatchEvent(new KeyboardEvent('keydown', { key: ' ', bubbles: true, composed: true, cancelable: true }));
  }));
  expect(pageSpace).toBe(true);
  // less motion asked for: stopped at its start, until Space plays it
  const calm = await browser.newContext({ reducedMotion: 'reduce', viewport: { width: 640, height: 480 } });
  const p2 = await calm.newPage();
  await openApp(p2, 'model=sphere-low&anim=1&amp=0.1');
  expect(await p2.evaluate(() => (window as any).shadingLab.viewer.settings.time)).toBe(0);
  const f0 = await p2.evaluate(() => (window as any).shadingLab.viewer.frame);
  await p2.waitForTimeout(400);
  expect(await p2.evaluate(() => (window as any).shadingLab.viewer.frame)).toBe(f0);
  await p2.locator('canvas').focus();
  await p2.keyboard.press(' ');
  expect(await p2.evaluate(() => (window as any).shadingLab.viewer.settings.time)).toBe(-1);
  await expect.poll(() => p2.evaluate(() => (window as any).shadingLab.viewer.frame)).toBeGreaterThan(f0 + 3);
  await calm.close();
});
