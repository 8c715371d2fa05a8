import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';

// Debian's Chromium renders WebGL2 through SwiftShader with these flags (../shared/DESIGN.md).
// CHROMIUM_PATH overrides; without /usr/bin/chromium, Playwright's own browser is used.
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 60_000,
  expect: { timeout: 15_000, toHaveScreenshot: { maxDiffPixelRatio: 0.01, threshold: 0.1 } },
  fullyParallel: false,
  workers: 1,
  reporter: [['list']],
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFilePath}/{arg}{ext}',
  use: {
    baseURL: 'http://127.0.0.1:4173/',
    viewport: { width: 512, height: 384 },
    deviceScaleFactor: 1,
    launchOptions: {
      executablePath,
      args: [
        '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu', '--no-first-run',
        '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic',
        // new headless builds the address bar's popup (a WebUI page) for every window: a second of
        // CPU per test page, for nothing a test looks at
        '--disable-features=WebUIOmniboxPopup,WebUIOmniboxAimPopup,WebUIOmniboxFullPopup',
      ],
    },
  },
  // the production build, as a course site serves it: at the root, and from a sub-folder
  webServer: [
    { command: 'npx vite preview --port 4173 --strictPort --host 127.0.0.1', url: 'http://127.0.0.1:4173/', reuseExistingServer: !process.env.CI },
    { command: 'node scripts/serve-subfolder.mjs dist 4174 /courses/tp4/', url: 'http://127.0.0.1:4174/courses/tp4/index.html', reuseExistingServer: !process.env.CI },
  ],
});
