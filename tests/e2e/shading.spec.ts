import { expect, test } from '@playwright/test';
import { BASE, bundledMesh, grab, openApp, pixel, samples, setup, worst } from './helpers';
import { gouraudShadingAt, phongShadingAt } from '../reference/cpu-phong';


test('Phong shading matches the CPU reference within 2/255', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  const g = await grab(page);
  const { scene, rc, mat } = setup(g, bundledMesh('sphere'));
  const list = samples(rc, g, 12);
  expect(list.length).toBeGreaterThan(300);
  const w = worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  // the samples cover the highlight, the lit side and the unlit (ambient-only) side
  const values = list.map((s) => pixel(g, s.x, s.y)[0]);
  expect(Math.max(...values)).toBeGreaterThan(240);
  expect(Math.min(...values)).toBeLessThan(30);
});

test('Gouraud shading matches the CPU reference (colours computed at the vertices, interpolated)', async ({ page }) => {
  await openApp(page, `model=sphere-low&shading=gouraud&${BASE}`);
  const g = await grab(page);
  const { scene, rc, mat } = setup(g, bundledMesh('sphere-low'));
  const list = samples(rc, g, 8);
  expect(list.length).toBeGreaterThan(300);
  const w = worst(g, list, (s) => gouraudShadingAt(rc, scene, mat, s.hit));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  // and it is not the Phong image: per-pixel evaluation would be far off somewhere
  const p = worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit));
  expect(p.max).toBeGreaterThan(20);
});

test('low-poly sphere: Gouraud and Phong differ visibly at the highlight; high-res sphere: they agree', async ({ page }) => {
  const diff = async (model: string) => {
    await openApp(page, `model=${model}&shading=phong&${BASE}`);
    const phong = await grab(page);
    await page.evaluate(() => (window as any).shadingLab.viewer.set({ shading: 'gouraud' }));
    const gouraud = await grab(page);
    let max = 0;
    let sum = 0;
    for (let i = 0; i < phong.data.length; i += 4) {
      const d = Math.abs(phong.data[i] - gouraud.data[i]);
      max = Math.max(max, d);
      sum += d;
    }
    return { max, mean: sum / (phong.width * phong.height) };
  };
  const low = await diff('sphere-low');
  const high = await diff('sphere');
  expect(low.max).toBeGreaterThan(60); // the 80-triangle sphere's highlight is smeared (or lost) by Gouraud
  expect(high.max).toBeLessThan(low.max / 3);
  expect(high.mean).toBeLessThan(0.5);
});

test('under a non-uniform scale the image matches the inverse-transpose reference, not the naive one', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&scale=1.6,0.6,1&${BASE}`);
  const g = await grab(page);
  const { scene, rc, mat } = setup(g, bundledMesh('sphere'));
  const list = samples(rc, g, 12);
  expect(list.length).toBeGreaterThan(150);
  const correct = worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit));
  expect(correct.max, correct.at).toBeLessThanOrEqual(2);
  // the normal matrix is not the model matrix here
  const naiveMatrix = [g.m.model[0], g.m.model[1], g.m.model[2], g.m.model[4], g.m.model[5], g.m.model[6], g.m.model[8], g.m.model[9], g.m.model[10]];
  const naive = worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit, naiveMatrix));
  expect(naive.max).toBeGreaterThan(25);

  // and the `normals=naive` demonstrator draws exactly that artefact
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ normals: 'naive' }));
  const gn = await grab(page);
  const wn = worst(gn, list, (s) => phongShadingAt(rc, scene, mat, s.hit, naiveMatrix));
  expect(wn.max, wn.at).toBeLessThanOrEqual(2);
});
