import { expect, test, type Page } from '@playwright/test';
import { BASE, bundledMesh, grab, openApp, samples, setup, worst, type Grab } from './helpers';
import { phongShadingAt } from '../reference/cpu-phong';

// Lighting once a pixel (src/shading/pixel-lighting.ts): a mesh of many small triangles is lit in
// two passes, its normals stored at each pixel, then the formula once a pixel. The renderer's
// threshold (triangles a pixel) is lowered here so that the bundled sphere takes that path.

/** Sets the renderer's threshold (0: every eligible view; Infinity: none) and grabs a frame. */
async function grabWith(page: Page, from: number): Promise<{ g: Grab; lit: number }> {
  await page.evaluate((f) => ((window as any).shadingLab.viewer.renderer.pixelLightingFrom = f), from);
  const g = await grab(page);
  const lit = await page.evaluate(() => (window as any).shadingLab.viewer.renderStats.litPerPixel as number);
  return { g, lit };
}

/**
 * The two images' largest channel difference and the share of channels that differ at all. A
 * pixel more than 1 apart counts only if it is not on a boundary between toon's bands, where the
 * normal's last bits may put it in either band: such a pixel has the other image's value in a
 * neighbour (`banded`: how many of them there are).
 */
function compare(a: Grab, b: Grab): { max: number; differ: number; banded: number } {
  let max = 0, differ = 0, banded = 0;
  const w = a.width, h = a.height;
  const near = (x: number, y: number, c: number, v: number) => {
    for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) {
      const xx = x + dx, yy = y + dy;
      if (xx >= 0 && yy >= 0 && xx < w && yy < h && Math.abs(a.data[(yy * w + xx) * 4 + c] - v) <= 1) return true;
    }
    return false;
  };
  for (let i = 0; i < a.data.length; i++) {
    if (i % 4 === 3) continue;
    const d = Math.abs(a.data[i] - b.data[i]);
    if (d) differ++;
    const px = i >> 2;
    if (d > 1 && near(px % w, Math.floor(px / w), i % 4, b.data[i])) banded++;
    else max = Math.max(max, d);
  }
  return { max, differ: differ / ((a.data.length / 4) * 3), banded };
}

test('lit once a pixel, Phong shading matches the CPU reference within 2/255', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  const { g, lit } = await grabWith(page, 0);
  expect(lit).toBe(1);
  // its target: a 32-bit normal and a 24-bit depth a pixel of the view
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.renderStats.pixelLightingBytes)).toBe(g.width * g.height * 8);
  const { scene, rc, mat } = setup(g, bundledMesh('sphere'));
  const list = samples(rc, g, 12);
  expect(list.length).toBeGreaterThan(300);
  const w = worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  // and under a non-uniform scale (the normal matrix in the first pass's vertex stage)
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ scale: [1.6, 0.6, 1] }));
  const gs = (await grabWith(page, 0)).g;
  const s2 = setup(gs, bundledMesh('sphere'));
  const list2 = samples(s2.rc, gs, 12);
  expect(list2.length).toBeGreaterThan(150);
  const w2 = worst(gs, list2, (s) => phongShadingAt(s2.rc, s2.scene, s2.mat, s.hit));
  expect(w2.max, w2.at).toBeLessThanOrEqual(2);
});

test('lit once a pixel, every variant it draws is the per-fragment image to within 1/255', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  const variants: Record<string, unknown>[] = [
    {},
    { specular: 'blinn', shininess: 200 },
    { toon: 4 },
    { term: 'specular', shininess: 1024 },
    { headlight: true, light: [20, 10] },
    { colors: 'normal' },
    { twoside: true, cam: [0, 0, 0.6] }, // the eye inside the sphere: the whole view, the inside lit
    { anim: true, time: 0.7, amp: 0.2 },
    { cam: [140, -35, 2.4], scale: [1, 1.5, 1] }, // near, from behind and below: the model over the view's edges
  ];
  for (const v of variants) {
    await page.evaluate((v) => (window as any).shadingLab.viewer.set({ shading: 'phong', specular: 'phong', toon: 0, term: 'total', headlight: false, colors: 'none', twoside: false, anim: false, cam: [0, 0, 3], scale: [1, 1, 1], shininess: 24, light: [-40, 35], ...v }), v);
    const fragment = await grabWith(page, Infinity);
    const pixel = await grabWith(page, 0);
    expect([fragment.lit, pixel.lit], JSON.stringify(v)).toEqual([0, 1]);
    const c = compare(fragment.g, pixel.g);
    expect(c.max, JSON.stringify(v)).toBeLessThanOrEqual(1);
    expect(c.differ, JSON.stringify(v)).toBeLessThan(0.01);
    if (!('toon' in v)) expect(c.banded, JSON.stringify(v)).toBe(0);
    // not an empty frame: the sphere covers a good part of the view (the highlight alone, of the
    // specular term at shininess 1024, a few hundred pixels)
    let lit = 0;
    for (let i = 0; i < pixel.g.data.length; i += 4) if (pixel.g.data[i] + pixel.g.data[i + 1] + pixel.g.data[i + 2] > 0) lit++;
    expect(lit, JSON.stringify(v)).toBeGreaterThan('term' in v ? 100 : 0.1 * pixel.g.width * pixel.g.height);
  }
});

test('lit once a pixel in the compare layout: the Phong, Blinn-Phong and toon panes, each its per-fragment image', async ({ page }) => {
  await page.setViewportSize({ width: 900, height: 600 });
  await openApp(page, `model=sphere&${BASE}&layout=compare&panes=gouraud,phong,flat,blinn,toon`);
  const fragment = await grabWith(page, Infinity);
  const pixel = await grabWith(page, 0);
  expect([fragment.lit, pixel.lit]).toEqual([0, 3]);
  const c = compare(fragment.g, pixel.g);
  expect(c.max).toBeLessThanOrEqual(1);
  expect(c.differ).toBeLessThan(0.01);
});

test('what lighting once a pixel leaves out is lit per fragment, and a mesh\'s first frame is', async ({ page }) => {
  await openApp(page, `model=sphere-colors&shading=phong&${BASE}`);
  for (const v of [{ colors: 'file' }, { colors: 'noise' }, { wire: 'overlay' }, { normallines: true }, { aa: true }, { debug: 'normal' }, { shading: 'gouraud' }, { shading: 'facet' }, { shading: 'unlit' }]) {
    await page.evaluate((v) => (window as any).shadingLab.viewer.set({ colors: 'none', wire: 'off', normallines: false, aa: false, debug: 'none', shading: 'phong', ...v }), v);
    expect((await grabWith(page, 0)).lit, JSON.stringify(v)).toBe(0);
  }
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ colors: 'none', wire: 'off', normallines: false, aa: false, debug: 'none', shading: 'phong' }));
  expect((await grabWith(page, 0)).lit).toBe(1);
  // a new mesh's first frame, the one its load waits for, is lit per fragment; the next once a pixel
  const first = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    v.set({ model: 'sphere' });
    await v.ready();
    return v.renderStats.litPerPixel;
  });
  expect(first).toBe(0);
  expect((await grabWith(page, 0)).lit).toBe(1);
});

test('by default a view is lit once a pixel from half a triangle a pixel: the 20,480-triangle sphere in 200x200, not in 300x300', async ({ page }) => {
  const litAt = async (size: number) => {
    await page.setViewportSize({ width: size, height: size });
    await openApp(page, `model=sphere&shading=phong&${BASE}`);
    await grab(page);
    return page.evaluate(() => {
      const v = (window as any).shadingLab.viewer;
      return { lit: v.renderStats.litPerPixel, pixels: v.canvas.width * v.canvas.height, triangles: v.stats.triangles };
    });
  };
  const small = await litAt(200);
  expect(small.triangles).toBe(20480);
  expect(small.pixels).toBeLessThanOrEqual(2 * 20480);
  expect(small.lit).toBe(1);
  const large = await litAt(300);
  expect(large.pixels).toBeGreaterThan(2 * 20480);
  expect(large.lit).toBe(0);
});
