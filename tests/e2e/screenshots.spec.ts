import { expect, test } from '@playwright/test';
import { BUNDLED_MODELS } from '../../src/ui/panel';

// The last layer, not the proof (the pixel tests compare with the CPU reference). Regenerate with
// `npm run test:update-snapshots` and look at every image before committing it.
for (const model of BUNDLED_MODELS) {
  for (const shading of ['gouraud', 'phong']) {
    test(`${model} under ${shading} shading`, async ({ page }) => {
      await page.goto(`./?embed#model=${model}&shading=${shading}`);
      await page.waitForFunction((m) => (window as any).shadingLab?.viewer?.stats?.name === m, model);
      await page.evaluate(() => (window as any).shadingLab.viewer.ready());
      await expect(page.locator('canvas')).toHaveScreenshot(`${model}-${shading}.png`);
    });
  }
}

// a few of the other techniques, for the eye
const EXTRA: [string, string][] = [
  ['torus-overlay', 'model=torus-quads&wire=overlay&cam=20,30,3'],
  ['cube-edges-only', 'model=cube&wire=only&cam=35,25,4&wirewidth=2'],
  ['bunny-toon-blinn', 'model=bunny&toon=4&specular=blinn'],
  ['bunny-facet', 'model=bunny&shading=facet'],
];
for (const [name, hash] of EXTRA) {
  test(`view: ${name}`, async ({ page }) => {
    await page.goto(`./?embed#${hash}`);
    await page.waitForFunction(() => (window as any).shadingLab?.viewer?.stats);
    await page.evaluate(() => (window as any).shadingLab.viewer.ready());
    await expect(page.locator('canvas')).toHaveScreenshot(`${name}.png`);
  });
}
