import { expect, test } from '@playwright/test';
import { BASE, loadText, openApp } from './helpers';
import { lcg, sphereFaces, triangleOff } from '../unit/random-off';

// A culled frame of a large mesh sends only the runs of faces that may face the eye
// (src/mesh/clusters.ts): the GPU would cull every face left out, so each view must come out the
// same, pixel for pixel, with the runs left out and with every face sent.

/** A subdivided octahedron of 32768 triangles (the preparation's kernel finds the runs' bounds from that many), bumped by up to 0.2% of its radius. */
function bumpySphere(reversed: boolean): string {
  const { v, faces } = sphereFaces(6);
  const r = lcg(9);
  const bumped = v.map((p) => p.map((x) => x * (1 + 0.002 * (r() * 2 - 1))));
  return triangleOff(bumped, reversed ? faces.map((f) => [...f].reverse()) : faces);
}

/** Views of the mesh: each a change of settings from the last, and whether the runs apply (a side culled, no wave). */
const VIEWS: [object, boolean][] = [
  [{ cam: [0, 0, 3], scale: [1, 1, 1] }, true],
  [{ cam: [40, 25, 2.2] }, true],
  [{ cam: [200, -60, 6], scale: [2, 0.5, 1] }, true],
  [{ cam: [-70, 10, 1.6], scale: [1, 1, 1], shading: 'flat', specular: 'blinn' }, true],
  [{ cam: [10, 80, 3], shading: 'gouraud' }, true],
  [{ cam: [0, 0, 3], shading: 'phong', specular: 'phong', wire: 'overlay' }, true],
  [{ wire: 'only', backedges: false }, true],
  [{ wire: 'off', layout: 'compare', panes: ['gouraud', 'phong', 'toon'] }, true],
  [{ layout: 'single', anim: true, time: 0.3 }, false],
  [{ anim: false, twoside: true }, true],
  // the eye inside the model's bounding sphere: nothing is culled automatically
  [{ scale: [1.5, 1.5, 1.5], cam: [0, 0, 1.05] }, false],
];

test('a culled frame leaves out runs of faces turned away, and draws the same pixels as with every face sent', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  for (const reversed of [false, true]) {
    await loadText(page, bumpySphere(reversed), reversed ? 'reversed.off' : 'sphere.off');
    const rows = await page.evaluate(async (views) => {
      const v = (window as any).shadingLab.viewer;
      const r = v.renderer;
      const out = [];
      for (const [settings] of views) {
        v.set(settings);
        await v.ready();
        r.clusterCulling = true;
        const runs = v.readPixels().data.slice();
        const sent = r.sentTriangles;
        r.clusterCulling = false;
        const all = v.readPixels().data;
        const sentAll = r.sentTriangles;
        r.clusterCulling = true;
        let differ = 0;
        let lit = 0;
        for (let i = 0; i < all.length; i += 4) {
          if (all[i] !== runs[i] || all[i + 1] !== runs[i + 1] || all[i + 2] !== runs[i + 2]) differ++;
          if (all[i] + all[i + 1] + all[i + 2] > 0) lit++;
        }
        out.push({ settings, differ, lit, sent, sentAll, triangles: v.stats.triangles, culled: r.autoCulled });
      }
      return out;
    }, VIEWS);
    for (const [i, row] of rows.entries()) {
      const what = `${reversed ? 'reversed' : 'sphere'} ${JSON.stringify(row.settings)}`;
      expect(row.triangles, what).toBe(32768);
      expect(row.lit, what).toBeGreaterThan(10000);
      expect(row.differ, what).toBe(0);
      expect(row.sentAll, what).toBe(32768);
      // where the runs apply, a good part of the sphere is left out; elsewhere every face is sent
      if (VIEWS[i][1]) expect(row.sent, what).toBeLessThan(32768 * 0.75);
      else expect(row.sent, what).toBe(32768);
    }
  }
});

test('the lab’s own culling of an open mesh leaves runs out too; without culling every face is sent', async ({ page }) => {
  // a sphere of 131072 triangles with its top cut off: not sealed, so nothing is culled unless the
  // lab's switch says so
  test.setTimeout(120_000);
  const { v, faces } = sphereFaces(7);
  const open = faces.filter((f) => !f.every((k) => v[k][1] > 0.9));
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  await loadText(page, triangleOff(v, open), 'open.off');
  const out = await page.evaluate(async () => {
    const view = (window as any).shadingLab.viewer;
    const r = view.renderer;
    const frame = () => {
      r.clusterCulling = true;
      const runs = view.readPixels().data.slice();
      const sent = r.sentTriangles;
      r.clusterCulling = false;
      const all = view.readPixels().data;
      r.clusterCulling = true;
      let differ = 0;
      for (let i = 0; i < all.length; i++) if (all[i] !== runs[i]) differ++;
      return { sent, differ };
    };
    const plain = frame();
    view.set({ cull: true, cam: [30, -20, 3] });
    await view.ready();
    return { sealed: view.stats.sealed, plain, lab: frame(), triangles: view.stats.triangles };
  });
  expect(out.sealed).toBe(false);
  expect(out.triangles).toBe(open.length);
  expect(out.plain).toEqual({ sent: open.length, differ: 0 });
  expect(out.lab.differ).toBe(0);
  expect(out.lab.sent).toBeLessThan(open.length * 0.75);
});
