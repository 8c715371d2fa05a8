import { expect, test } from '@playwright/test';

test('the app shows the bunny with Phong shading', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto('./');
  await page.waitForFunction(() => (window as any).shadingLab?.viewer?.stats?.name === 'bunny');
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  await page.screenshot({ path: 'test-results/smoke.png' });
  expect(errors).toEqual([]);
});
