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
