import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { BASE, grab, interceptWorkers, loadText, openApp } from './helpers';

// Large frames are drawn offscreen and shown once a fence says the GPU is done (the page never
// waits for a long draw); large files are fetched and parsed in the worker. These tests force the
// deferred path on a small mesh (deferAbove = 0) and check it shows exactly what a direct frame does.

/** What the page shows: a screenshot of the canvas (the composited frame, not a readPixels). */
const shown = (page: Page) => page.locator('canvas').screenshot();

/** Sets settings with deferred frames forced; resolves once shown, with whether a frame was in flight. */
function setDeferred(page: Page, partial: object): Promise<{ inFlight: boolean; frames: number }> {
  return page.evaluate(async (p) => {
    const v = (window as any).shadingLab.viewer;
    v.deferAbove = 0;
    const f0 = v.frame;
    v.set(p);
    // this callback runs after the viewer's own in the same frame: the draw is issued, and no
    // fence can have signalled within the task that issued it
    const inFlight = await new Promise<boolean>((r) => requestAnimationFrame(() => r(v.renderer.inFlight)));
    await v.ready();
    return { inFlight, frames: v.frame - f0 };
  }, partial);
}

/**
 * Applies each step's settings in turn and says, for each, how its frame was drawn: straight to the
 * canvas ('direct') or offscreen and shown once done ('deferred'); and whether the GPU is software.
 */
async function framePaths(page: Page, steps: Record<string, object>): Promise<Record<string, string | boolean>> {
  return page.evaluate(async (steps) => {
    const v = (window as any).shadingLab.viewer;
    const r = v.renderer;
    const seen: string[] = [];
    const deferred = r.drawDeferred.bind(r);
    r.drawDeferred = (...a: unknown[]) => (seen.push('deferred'), deferred(...a));
    // straight to the canvas: drawn with no framebuffer of its own (a deferred frame's is its back image)
    const panes = r.drawPanes.bind(r);
    r.drawPanes = (...a: unknown[]) => (a[5] ? null : seen.push('direct'), panes(...a));
    const out: Record<string, string | boolean> = { software: r.software };
    for (const [name, settings] of Object.entries(steps)) {
      seen.length = 0;
      v.set(settings);
      await v.ready();
      out[name] = seen.join(',');
    }
    return out;
  }, steps);
}

test('a deferred frame shows exactly what a direct frame of the same state shows', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  const direct = await shown(page);
  const other = await setDeferred(page, { light: [30, 10] });
  expect(other.inFlight).toBe(true);
  const moved = await shown(page);
  expect(moved.equals(direct)).toBe(false); // the screenshots can tell a change
  const back = await setDeferred(page, { light: [-40, 35] });
  expect(back).toEqual({ inFlight: true, frames: 1 });
  expect((await shown(page)).equals(direct)).toBe(true);
});

test('in software, a frame that draws with a program for the first time is deferred; one whose programs have drawn goes straight to the canvas', async ({ page }) => {
  // SwiftShader compiles a program's routines at its first draw: drawn straight to a displayed
  // canvas, the compositor's read back of it would hold the page's thread meanwhile
  await openApp(page, 'model=bunny');
  const paths = await framePaths(page, {
    light: { light: [20, 25] }, // Phong has drawn: straight to the canvas
    flat: { shading: 'flat' }, // flat has not
    flatAgain: { light: [25, 25] },
    overlay: { wire: 'overlay' }, // a new variant again
    phongAgain: { shading: 'phong', wire: 'off' },
  });
  expect(paths).toEqual({ software: true, light: 'direct', flat: 'deferred', flatAgain: 'direct', overlay: 'deferred', phongAgain: 'direct' });
  // what the deferred frame showed is what a direct frame of the same state shows
  const before = await shown(page);
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ shading: 'facet' }));
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  const deferredFacet = await shown(page);
  await page.evaluate(() => (window as any).shadingLab.viewer.render());
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(deferredFacet.equals(await shown(page))).toBe(true);
  expect(deferredFacet.equals(before)).toBe(false);
});

test('in software, a translucent frame (depth peeling: nine passes) is always deferred, and shows what a direct frame shows', async ({ page }) => {
  const facecube = readFileSync(new URL('../../../shared/off/corpus/geomview_facecube_rgba_float.off', import.meta.url), 'latin1');
  await openApp(page, `model=cube&${BASE}&colors=file&twoside=1&bg=334d80&cam=30,25,3.2`);
  await loadText(page, facecube, 'facecube.off');
  const paths = await framePaths(page, {
    opaque: { light: [20, 25] },
    translucent: { alpha: true },
    again: { light: [25, 25] }, // its programs have drawn: deferred all the same
    opaqueAgain: { alpha: false },
  });
  expect(paths).toEqual({ software: true, opaque: 'direct', translucent: 'deferred', again: 'deferred', opaqueAgain: 'direct' });
  // the passes drawn into the offscreen image give the image drawn straight to the canvas
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ alpha: true }));
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  const deferredFrame = await shown(page);
  await page.evaluate(() => (window as any).shadingLab.viewer.render());
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(deferredFrame.equals(await shown(page))).toBe(true);
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ alpha: false }));
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  expect(deferredFrame.equals(await shown(page))).toBe(false); // (the screenshots tell the two apart)
});

test('a change made while a deferred frame is drawn is shown next, and ready waits for it', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}&light=30,10`);
  const target = await shown(page);
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  const r = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    v.deferAbove = 0;
    v.set({ light: [-80, 60] });
    await new Promise((res) => requestAnimationFrame(res));
    const inFlight = v.renderer.inFlight;
    v.set({ light: [30, 10] }); // while the first is drawn
    await v.ready();
    return { inFlight, settled: !v.renderer.inFlight };
  });
  expect(r).toEqual({ inFlight: true, settled: true });
  expect((await shown(page)).equals(target)).toBe(true);
});

/** An OFF grid of quads a little over 1 MB (above the worker threshold). */
function bigGrid(): string {
  const n = 200;
  const lines = ['OFF', `${(n + 1) * (n + 1)} ${n * n} 0`];
  for (let j = 0; j <= n; j++) for (let i = 0; i <= n; i++) lines.push(`${(i / n).toFixed(6)} ${(j / n).toFixed(6)} ${(0.1 * Math.sin(i / 9) * Math.cos(j / 7)).toFixed(6)}`);
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
    const a = j * (n + 1) + i;
    lines.push(`4 ${a} ${a + 1} ${a + n + 2} ${a + n + 1}`);
  }
  return lines.join('\n') + '\n';
}

test('a large URL is downloaded and parsed by the worker; a large dropped file is read there too', async ({ page }) => {
  const body = bigGrid();
  expect(body.length).toBeGreaterThan(1 << 20);
  await page.route('**/big-grid.off', (route) => route.fulfill({ body, contentType: 'application/octet-stream' }));
  await interceptWorkers(page);
  await openApp(page, 'model=cube&wire=overlay&cam=0,-50,1.2');
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'big-grid.off' }));
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats?.name === 'big-grid.off', null, { timeout: 30_000 });
  const stats = await page.evaluate(() => (window as any).shadingLab.viewer.stats);
  expect(stats).toMatchObject({ faces: 40000, triangles: 80000, edges: 80400, worker: true, bytes: body.length });
  // the worker sends the mesh first and its edges after: once ready, the overlay shows them
  const g = await grab(page);
  let edgePixels = 0;
  for (let i = 0; i < g.data.length; i += 4) if (g.data[i] === 0x14 && g.data[i + 1] === 0x14 && g.data[i + 2] === 0x1a) edgePixels++;
  expect(edgePixels).toBeGreaterThan(5000);
  const dropped = await page.evaluate(async (text) => {
    // what the workers tell the page while the file is read
    const told: any[] = [];
    (window as any).onWorkerReply = (data: any, deliver: () => void) => {
      if ('progress' in data || 'sizes' in data) told.push(data);
      deliver();
    };
    const v = (window as any).shadingLab.viewer;
    const file = new File([text.replace('0.100000', '0.200000')], 'dropped.off');
    await v.load(file);
    return { stats: v.stats, told, size: file.size };
  }, body);
  expect(dropped.stats).toMatchObject({ name: 'dropped.off', faces: 40000, worker: true });
  // read as a download is: the sizes from its counts, then progress rising to its size, then the parse
  const reads = dropped.told.filter((r) => r.progress === 'fetch');
  expect(dropped.told.find((r) => 'sizes' in r)?.sizes).toMatchObject({ vertices: 40401, triangles: 40000 });
  expect(reads.length).toBeGreaterThan(0);
  expect(reads.every((r) => r.total === dropped.size && r.loaded <= r.total)).toBe(true);
  expect(dropped.told.at(-1)).toEqual({ progress: 'parse', loaded: dropped.size, total: dropped.size });
});

test('the app page starts its model\'s download before the app\'s own code has come; the viewer takes that download over', async ({ page }) => {
  const body = bigGrid();
  const asked: number[] = [];
  let appServed = 0;
  await page.route('**/big-grid.off', (route) => {
    asked.push(Date.now());
    return route.fulfill({ body, contentType: 'application/octet-stream' });
  });
  // the app's code (the viewer, its element and panel) held back for a second and a half
  await page.route(/\/assets\/app-[\w-]+\.js$/, async (route) => {
    await new Promise((r) => setTimeout(r, 1500));
    appServed = Date.now();
    await route.continue();
  });
  const t0 = Date.now();
  await openApp(page, 'model=big-grid.off');
  expect(appServed).toBeGreaterThan(0);
  // asked once, by the page's entry, while the app's code was still on its way
  expect(asked).toHaveLength(1);
  expect(asked[0]).toBeLessThan(appServed - 1000);
  const stats = await page.evaluate(() => (window as any).shadingLab.viewer.stats);
  expect(stats).toMatchObject({ name: 'big-grid.off', faces: 40000, triangles: 80000, edges: 80400, worker: true, bytes: body.length });
  // the load's time is counted from the download's start, not from when the viewer asked for it
  expect(stats.loadMs).toBeGreaterThan(appServed - asked[0] - 50);
  expect(stats.loadMs).toBeLessThan(Date.now() - t0);
  // a failed early download is told as any failed load is: the file, the reason, the page working
  await page.route('**/nowhere.off', (route) => route.fulfill({ status: 404, body: 'not here' }));
  await page.goto('about:blank');
  await page.goto('./#model=nowhere.off');
  await expect(page.locator('.sl-message')).toContainText('nowhere.off');
  await expect(page.locator('.sl-message')).toContainText('404');
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'cube' }));
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats?.name === 'cube');
});

test('the progress box never comes back once the mesh is shown, while a worker load still finds its edges', async ({ page }) => {
  // the worker's second message (its edges) is held back 2.5 s, and the box is due 1 s into the
  // load: it falls due while the mesh is already drawn, and must stay hidden
  await interceptWorkers(page);
  await page.addInitScript(() => {
    (window as any).onWorkerReply = (data: any, deliver: () => void) => {
      if ('mesh' in data) (window as any).meshAt = performance.now();
      if ('edges' in data) setTimeout(deliver, 2500);
      else deliver();
    };
  });
  await openApp(page, 'model=cube');
  const box = page.locator('.sl-progress');
  const start = await page.evaluate(() => {
    const v = (window as any).shadingLab.viewer;
    v.progressDelay = 1000;
    (window as any).meshAt = undefined;
    v.set({ model: 'sphere' });
    return performance.now();
  });
  await page.waitForFunction(() => (window as any).meshAt !== undefined);
  expect(await page.evaluate(() => (window as any).meshAt) - start).toBeLessThan(1000); // the mesh came before the box was due
  await page.waitForFunction((t) => performance.now() > t + 1300, start); // the box is past due
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.name)).toBe('cube'); // the edges are not in yet
  await expect(box).toBeHidden();
  const framesBefore = await page.evaluate(() => (window as any).shadingLab.viewer.frame);
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'sphere');
  await expect(box).toBeHidden();
  // the mesh was drawn already and no edges are shown: their arrival draws nothing again
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.frame)).toBe(framesBefore);
  // with the overlay on, edges that arrive are drawn
  const v = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    const w = window as any;
    w.meshAt = undefined;
    v.set({ wire: 'overlay', model: 'sphere-low' });
    const until = (f: () => boolean) => new Promise<void>((r) => { const t = setInterval(() => { if (f()) { clearInterval(t); r(); } }, 20); });
    await until(() => w.meshAt !== undefined);
    await until(() => performance.now() > w.meshAt + 2000); // its mesh is drawn, its edges 0.5 s away
    const f1 = v.frame;
    await until(() => v.stats.name === 'sphere-low');
    await new Promise((r) => setTimeout(r, 300));
    return { framesAfterEdges: v.frame - f1, edges: v.stats.edges };
  });
  expect(v.edges).toBeGreaterThan(0);
  expect(v.framesAfterEdges).toBeGreaterThan(0);
});

test('a page that opens on a model draws it once: showing the canvas with that frame draws nothing again', async ({ page }) => {
  // the canvas is not displayed until its first frame; displaying it resizes it from nothing to
  // its box, which must not count as a resize (for a million triangles, a second 0.5 s draw)
  await openApp(page, 'model=sphere');
  await page.waitForTimeout(500);
  const frames = await page.evaluate(() => (window as any).shadingLab.viewer.frame);
  expect(frames).toBe(1);
  // that frame, drawn into the canvas before it was displayed (Renderer.drawHidden), is what the
  // page shows: the image a direct frame of the same state shows
  const first = await shown(page);
  await page.evaluate(() => (window as any).shadingLab.viewer.render());
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(first.equals(await shown(page))).toBe(true);
  // a real resize of the box still draws
  await page.setViewportSize({ width: 800, height: 600 });
  await page.waitForFunction(() => (window as any).shadingLab.viewer.frame > 1);
});

/** A torus of n x n quads (or 2 n x n triangles): a closed surface, wound counter-clockwise seen from outside. */
function torus(n: number, triangles = false): string {
  const lines = ['OFF', `${n * n} ${n * n} 0`];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
    const u = (2 * Math.PI * i) / n, v = (2 * Math.PI * j) / n;
    const r = 1 + 0.4 * Math.cos(v);
    lines.push(`${(r * Math.cos(u)).toFixed(6)} ${(r * Math.sin(u)).toFixed(6)} ${(0.4 * Math.sin(v)).toFixed(6)}`);
  }
  const at = (i: number, j: number) => (j % n) * n + (i % n);
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
    const [a, b, c, d] = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
    if (triangles) lines.push(`3 ${a} ${b} ${c}`, `3 ${a} ${c} ${d}`);
    else lines.push(`4 ${a} ${b} ${c} ${d}`);
  }
  if (triangles) lines[1] = `${n * n} ${2 * n * n} 0`;
  return lines.join('\n') + '\n';
}

/** Opens the app on the cube, with torus-200.off (40,000 quads: 160,000 corners, above the second worker's threshold) served. */
async function openWithTorus(page: Page): Promise<void> {
  const body = torus(200);
  await page.route('**/torus-200.off', (route) => route.fulfill({ body, contentType: 'application/octet-stream' }));
  const triangles = torus(200, true);
  await page.route('**/torus-200-triangles.off', (route) => route.fulfill({ body: triangles, contentType: 'application/octet-stream' }));
  await openApp(page, 'model=cube');
}

test('the page asks the driver nothing while the GPU side still works on what it was sent (new buffers, uploads, compiles)', async ({ page }) => {
  // Any question to the driver (a program's status, a parameter) waits on the page's thread for
  // every command before it: behind buffers the GPU side clears, slices it copies in or shaders it
  // compiles, that is tens of milliseconds. The renderer asks only once a fence set after that
  // work has passed. Every WebGL call is watched: after such work, a question counts as waiting
  // unless a fence made after the work was seen signalled first.
  await page.addInitScript(() => {
    const w = window as any;
    w.waited = [];
    w.heavyCalls = 0;
    let work = 0; // the last heavy command's number
    let clear = true; // a fence made after it has been seen signalled
    const made = new Map<WebGLSync, number>();
    const P = WebGL2RenderingContext.prototype as any;
    const wrap = (name: string, before: (args: any[]) => void, after: (r: any, args: any[]) => void = () => {}) => {
      const f = P[name];
      P[name] = function (this: WebGL2RenderingContext, ...args: any[]) {
        before(args);
        const r = f.apply(this, args);
        after(r, args);
        return r;
      };
    };
    const heavy = () => {
      work++;
      w.heavyCalls++;
      clear = false;
    };
    // a new buffer's memory is cleared by the GPU side (bufferData with a size), bytes are copied in
    wrap('bufferData', (a) => typeof a[1] === 'number' && a[1] > 0 && heavy());
    wrap('bufferSubData', heavy);
    wrap('compileShader', heavy);
    wrap('linkProgram', heavy);
    wrap('fenceSync', () => {}, (sync) => made.set(sync, work));
    wrap('getSyncParameter', () => {}, (r, [sync, pname]) => {
      if (pname === 0x9114 /* SYNC_STATUS */ && r === 0x9119 /* SIGNALED */ && (made.get(sync) ?? -1) >= work) clear = true;
    });
    for (const q of ['getProgramParameter', 'getShaderParameter', 'getParameter', 'getProgramInfoLog', 'getShaderInfoLog', 'getActiveUniform', 'getUniformLocation', 'getError']) {
      wrap(q, (a) => !clear && w.waited.push(`${q}(${a[a.length - 1]}) after ${work} heavy commands`));
    }
  });
  const body = torus(200, true); // 80,000 triangles, about 2 MB: buffers reserved from its counts, an upload in slices
  await page.route('**/torus-tri.off', (route) => route.fulfill({ body, contentType: 'application/octet-stream' }));
  await openApp(page, 'model=cube');
  const r = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    await v.load('torus-tri.off');
    await v.ready();
    const before = v.renderStats.compiles;
    v.set({ shading: 'gouraud' }); // a new program, compiled while the torus is shown
    await v.ready();
    const w = window as any;
    return { waited: w.waited, heavy: w.heavyCalls, reused: v.renderStats.reusedBuffers, compiled: v.renderStats.compiles - before };
  });
  expect(r.reused).toBe(3); // the reserved buffers were made and taken
  expect(r.heavy).toBeGreaterThan(10); // compiles, buffers, slices: the watch saw them
  expect(r.compiled).toBe(1);
  expect(r.waited).toEqual([]);
});

test('a large file\'s GPU buffers are made while it downloads, from its counts; the image is the one its bytes give', async ({ page }) => {
  const body = torus(200, true); // 80,000 triangles, about 2 MB
  expect(body.length).toBeGreaterThan(1 << 20);
  await page.route('**/torus-tri.off', (route) => route.fulfill({ body, contentType: 'application/octet-stream' }));
  await openApp(page, 'model=cube&cam=20,-35,3.2');
  const load = (how: 'url' | 'bytes') => page.evaluate(async ([how, text]) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(how === 'url' ? 'torus-tri.off' : new TextEncoder().encode(text).buffer, 'torus-tri.off');
    await v.ready();
    return { reused: v.renderStats.reusedBuffers, stats: v.stats };
  }, [how, how === 'bytes' ? body : ''] as const);
  const fromUrl = await load('url');
  // positions, packed normals and triangle indices: the sizes the counts announced
  expect(fromUrl.reused).toBe(3);
  expect(fromUrl.stats).toMatchObject({ vertices: 40000, triangles: 80000, worker: true, sealed: true });
  const a = await shown(page);
  const fromBytes = await load('bytes'); // bytes in hand: no download to make them during, no reservation
  expect(fromBytes.reused).toBe(0);
  const b = await shown(page);
  expect(a.equals(b)).toBe(true);
  // a file whose counts do not match what comes (quads: twice the triangles) takes the buffers that fit
  await page.route('**/torus-quads.off', (route) => route.fulfill({ body: torus(200), contentType: 'application/octet-stream' }));
  const quads = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    await v.load('torus-quads.off');
    await v.ready();
    return v.renderStats.reusedBuffers;
  });
  expect(quads).toBe(2);
});

/**
 * Before the page loads: once `window.hold()` arms it, each worker reply of a kind in `holds`
 * ('sealed', 'edges', 'mesh') waits for the event named there, which is the delivery of a reply of
 * that kind or `window.signal(name)`. `window.order` lists the replies in the order they were
 * delivered since hold() (`sealed true` with its verdict), and `window.workersMade` the workers made.
 */
async function holdReplies(page: Page, holds: Record<string, string>): Promise<void> {
  await interceptWorkers(page);
  await page.addInitScript((holds: Record<string, string>) => {
    const w = window as any;
    let gates = new Map<string, { open: Promise<void>; release: () => void }>();
    const gate = (name: string) => {
      let g = gates.get(name);
      if (!g) {
        let release = () => {};
        const open = new Promise<void>((r) => (release = r));
        gates.set(name, (g = { open, release }));
      }
      return g;
    };
    let armed = false;
    w.order = [];
    w.workersMade = 0;
    w.hold = () => {
      gates = new Map();
      w.order = [];
      w.workersMade = 0;
      armed = true;
    };
    w.signal = (name: string) => gate(name).release();
    w.onWorkerReply = (data: any, hand: () => void) => {
      const kind = ['sealed', 'edges', 'mesh'].find((k) => k in data);
      const deliver = () => {
        if (kind && armed) {
          w.order.push(kind === 'sealed' ? `sealed ${data.sealed}` : kind);
          w.signal(kind);
        }
        hand();
      };
      if (armed && kind && holds[kind]) void gate(holds[kind]).open.then(deliver);
      else deliver();
    };
  }, holds);
}

test('the edge worker says the surface is sealed before it sends the edges: a mesh drawn before its edges is culled', async ({ page }) => {
  // the mesh waits for the `sealed` message, and the edges wait until the mesh's first frame is drawn
  await holdReplies(page, { mesh: 'sealed', edges: 'frame' });
  await openWithTorus(page);
  const r = await loadTorus(page);
  expect(r.order).toEqual(['sealed true', 'mesh', 'frame', 'edges']);
  expect(r.culled).toEqual([1]);
  expect(r.stats).toMatchObject({ faces: 40000, edges: 80000, sealed: true });
});

/**
 * Loads the torus (40,000 quads) once holdReplies is armed. With `waitMs`, its first frame counts as
 * a heavy one (deferAbove = 0) and may wait `waitMs` for the sealed verdict (sealedWaitMs); with
 * `lateMs`, `window.signal('late')` is sent that long after the mesh reply is delivered. Returns
 * the delivery order (with 'frame' for each torus frame), each torus frame's culling, how many
 * frames were drawn in all, the time from the mesh's delivery to the first frame, and the
 * workers made.
 */
/** Loads the torus of quads (or of `triangles`), with the replies held as holdReplies says: what came in what order, each frame's culling, the workers made. */
async function loadTorus(page: Page, opts: { waitMs?: number; lateMs?: number; triangles?: boolean } = {}) {
  return page.evaluate(async ({ waitMs, lateMs, triangles }) => {
    const [file, faces] = triangles ? ['torus-200-triangles.off', 80000] : ['torus-200.off', 40000];
    const v = (window as any).shadingLab.viewer;
    const w = window as any;
    if (waitMs !== undefined) {
      v.deferAbove = 0;
      v.sealedWaitMs = waitMs;
    }
    w.hold();
    const culled: number[] = [];
    let frames = 0;
    let meshAt = 0;
    let firstAt = 0;
    const poll = setInterval(() => {
      if (!w.order.includes('mesh')) return;
      clearInterval(poll);
      meshAt = performance.now();
      if (lateMs !== undefined) setTimeout(() => w.signal('late'), lateMs);
    }, 1);
    v.addEventListener('frame', () => {
      frames++;
      if (!v.showsMesh || v.meshData?.stats.faces !== faces) return;
      firstAt ||= performance.now();
      culled.push(v.renderStats.autoCulled);
      w.order.push('frame');
      w.signal('frame');
    });
    await v.load(file);
    await v.ready();
    clearInterval(poll);
    return { order: w.order, culled, frames, waited: firstAt - meshAt, made: w.workersMade, software: v.renderStats.software, stats: v.stats };
  }, opts);
}

test('drawn in software, a heavy first frame waits for the sealed verdict that is still to come, and is culled', async ({ page }) => {
  // the verdict comes 300 ms after the mesh, well after its upload, and the edges (which would tell
  // it too) after the frame; the frame may wait 5 s for the verdict
  await holdReplies(page, { sealed: 'late', edges: 'frame' });
  await openWithTorus(page);
  const r = await loadTorus(page, { waitMs: 5000, lateMs: 300 });
  expect(r.software).toBe(true); // SwiftShader
  expect(r.order.slice(0, 3)).toEqual(['mesh', 'sealed true', 'frame']);
  expect(r.culled).toEqual([1]);
  expect(r.waited).toBeGreaterThanOrEqual(290);
  expect(r.stats).toMatchObject({ faces: 40000, sealed: true });
});

test('a heavy first frame waits for the sealed verdict no longer than sealedWaitMs, then is drawn unculled', async ({ page }) => {
  // the verdict (and the edges, which would tell it too) are held until the frame is shown: the
  // frame must not wait for them beyond 600 ms (without the wait it is shown about 0.2 s after the mesh)
  await holdReplies(page, { sealed: 'frame', edges: 'frame' });
  await openWithTorus(page);
  const r = await loadTorus(page, { waitMs: 600 });
  expect(r.order.slice(0, 3)).toEqual(['mesh', 'frame', 'sealed true']);
  expect(r.culled).toEqual([0]);
  expect(r.waited).toBeGreaterThanOrEqual(590);
  expect(r.stats).toMatchObject({ faces: 40000, sealed: true });
});

test('a large mesh\'s edges are found by a second worker; when they come before the mesh, its first frame is already culled', async ({ page }) => {
  // every mesh message waits until some worker has sent edges: the order a fast edge worker gives
  await holdReplies(page, { mesh: 'edges' });
  await openWithTorus(page);
  const r = await loadTorus(page);
  expect(r.made).toBe(2);
  // (the edge worker's verdict comes before its edges)
  expect(r.order).toEqual(['sealed true', 'edges', 'mesh', 'frame']);
  expect(r.stats).toMatchObject({ name: 'torus-200.off', faces: 40000, triangles: 80000, edges: 80000, sealed: true, worker: true });
  // the first frame of the torus culled its faces turned away, and it is the only frame drawn
  expect(r.culled).toEqual([1]);
  expect(r.frames).toBe(1);
});

test('a large triangle mesh\'s edges are found by its own worker, in WebAssembly, after the mesh: no second worker, its first frame waits for the verdict and is culled, and the edge lists follow that frame', async ({ page }) => {
  await holdReplies(page, {});
  await openWithTorus(page);
  const r = await loadTorus(page, { waitMs: 5000, triangles: true });
  // one worker (the code before sent the faces on, and the page started a second one for them)
  expect(r.made).toBe(1);
  // the worker reads the edge lists out once the page says the mesh is shown (edgesNow), not
  // beside the first frame's draw; nothing holds any reply here
  expect(r.order).toEqual(['mesh', 'sealed true', 'frame', 'edges']);
  expect(r.stats).toMatchObject({ name: 'torus-200-triangles.off', faces: 80000, triangles: 80000, edges: 120000, sealed: true, worker: true, warnings: [] });
  expect(r.culled).toEqual([1]);
  expect(r.frames).toBe(1);
});

test('when the edges\' kernel fails in the mesh\'s worker, after the mesh: the mesh shown stays, drawn at once without the verdict, with a warning and no wireframe', async ({ page }) => {
  // the worker's code, served with a wrapper that makes the edges' kernel (the module whose exports
  // include countSides) throw as its first call runs; the parse's and the preparation's kernels run
  await page.route(/\/assets\/mesh-service-[^/]*\.js$/, async (route) => {
    const res = await route.fetch();
    const wrap = `{ const I = WebAssembly.Instance;
      WebAssembly.Instance = function (m, imports) {
        const i = new I(m, imports);
        if (!WebAssembly.Module.exports(m).some((e) => e.name === 'countSides')) return i;
        return { exports: { ...i.exports, countSides() { throw new RangeError('a test made the edges kernel fail'); } } };
      }; }\n`;
    await route.fulfill({ response: res, body: wrap + (await res.text()) });
  });
  await holdReplies(page, {});
  await openWithTorus(page);
  const r = await loadTorus(page, { waitMs: 5000, triangles: true });
  expect(r.made).toBe(1);
  // no verdict and no edges came: the failure ended the first frame's wait for them
  expect(r.order).toEqual(['mesh', 'frame']);
  expect(r.waited).toBeLessThan(2500);
  expect(r.culled).toEqual([0]);
  expect(r.frames).toBe(1);
  expect(r.stats).toMatchObject({ name: 'torus-200-triangles.off', faces: 80000, triangles: 80000, edges: 0, worker: true });
  expect(r.stats.warnings).toEqual(['the polygon edges could not be found (a test made the edges kernel fail): no wireframe']);
  await expect(page.locator('.sl-message')).toBeHidden();
  await expect(page.locator('.sl-stats')).toContainText('polygon edges could not be found');
  // the mesh stays shown, and asking for its wireframe draws it again as it is, with no edges
  const after = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    let frames = 0;
    v.addEventListener('frame', () => frames++);
    v.set({ wire: 'overlay' });
    await v.ready();
    return { shows: v.showsMesh, name: v.stats.name, edges: v.stats.edges, frames };
  });
  expect(after).toMatchObject({ shows: true, name: 'torus-200-triangles.off', edges: 0 });
  expect(after.frames).toBeGreaterThan(0);
});

test('when a large mesh\'s edges cannot be found, the mesh shown stays, with a warning and no wireframe', async ({ page }) => {
  // the second worker gets face lists it cannot read, so it fails: before the mesh comes (the mesh
  // is held until then, once armed), or after it where its failure is held back (delayFailures)
  await interceptWorkers(page);
  await page.addInitScript(() => {
    const post = Worker.prototype.postMessage;
    Worker.prototype.postMessage = function (this: Worker, msg: any, transfer?: any) {
      if (msg && typeof msg === 'object' && 'edgesOf' in msg) return post.call(this, { edgesOf: { ...msg.edgesOf, faceIndices: null } });
      return post.call(this, msg, transfer);
    } as typeof Worker.prototype.postMessage;
    const w = window as any;
    w.order = [];
    let failureSeen = () => {};
    let failure = Promise.resolve();
    w.arm = () => void (failure = new Promise<void>((r) => (failureSeen = r)));
    w.onWorkerReply = (data: any, hand: () => void) => {
      const what = data.ok === false ? 'failure' : 'mesh' in data ? 'mesh' : null;
      const deliver = () => {
        if (what) w.order.push(what);
        hand();
        if (what === 'failure') failureSeen();
      };
      if (what === 'failure' && w.delayFailures) setTimeout(deliver, 1500);
      else if (what === 'mesh' && !w.delayFailures) void failure.then(deliver);
      else deliver();
    };
  });
  const body = bigGrid();
  await page.route('**/big-grid.off', (route) => route.fulfill({ body, contentType: 'application/octet-stream' }));
  await openApp(page, 'model=cube');
  for (const delayFailures of [false, true]) {
    const r = await page.evaluate(async (delay) => {
      const v = (window as any).shadingLab.viewer;
      const w = window as any;
      w.delayFailures = delay;
      w.order = [];
      if (!delay) w.arm();
      let error = '';
      v.addEventListener('error', (e: CustomEvent) => (error = String(e.detail?.message)));
      await v.load('big-grid.off', delay ? 'grid-b.off' : 'grid-a.off');
      v.set({ wire: 'overlay' });
      await v.ready();
      return { stats: v.stats, error, order: w.order };
    }, delayFailures);
    expect(r.order).toEqual(delayFailures ? ['mesh', 'failure'] : ['failure', 'mesh']);
    expect(r.error).toBe('');
    expect(r.stats).toMatchObject({ name: delayFailures ? 'grid-b.off' : 'grid-a.off', faces: 40000, triangles: 80000, edges: 0, worker: true });
    expect(r.stats.warnings.join('\n')).toContain('the polygon edges could not be found');
    await expect(page.locator('.sl-stats')).toContainText('polygon edges could not be found');
  }
});

test('what is made on first use leaves the first frame that shows it as it is drawn again: the overlay\'s vertex textures, a colour source, the edge lists, the panes', async ({ page }) => {
  // each resource a state makes when it is first shown (src/gl: PullBuffers, its colour textures,
  // the noise colours, the edges' FetchBuffers; the layouts' panes), in a fresh page and after another state
  const states = [
    'model=cube-face-colors&cam=35,25,4&wire=overlay&colors=file',
    'model=sphere-colors&wire=overlay&colors=noise',
    'model=sphere-colors&wire=only&colors=noise',
    'model=sphere-colors&colors=noise&shading=gouraud',
    'model=cube-face-colors&cam=35,25,4&layout=terms&wire=overlay&colors=file',
    'model=torus-quads&layout=compare&wire=overlay&colors=normal',
  ];
  // the canvas alone: the rounded corners of the pane labels and the panel, over it, can come out
  // a unit apart from one composite to the next
  const canvasOnly = () => page.locator('canvas').screenshot({ style: '*:not(canvas) { visibility: hidden !important; } canvas { visibility: visible !important; }' });
  const drawnAgain = async () => {
    await page.evaluate(() => (window as any).shadingLab.viewer.render());
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    return canvasOnly();
  };
  for (const h of states) {
    await openApp(page, `bg=000000&${h}`);
    const first = await canvasOnly();
    expect(first.equals(await drawnAgain()), `fresh page: ${h}`).toBe(true);
  }
  await openApp(page, 'bg=000000&model=cube-face-colors&cam=35,25,4');
  for (const h of states) {
    await page.evaluate(async (hash) => {
      location.hash = hash;
      await new Promise((r) => window.addEventListener('hashchange', r, { once: true }));
      await (window as any).shadingLab.viewer.ready();
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    }, `bg=000000&${h}`);
    const first = await canvasOnly();
    expect(first.equals(await drawnAgain()), `after the state before: ${h}`).toBe(true);
  }
});

for (const dpr of [1, 2]) {
  test.describe(`devicePixelRatio ${dpr}`, () => {
    test.use({ deviceScaleFactor: dpr });
    test(`a point cloud's points are 3 CSS pixels across (${3 * dpr} device pixels)`, async ({ page }) => {
      await openApp(page, `model=cube&shading=unlit&colors=none&bg=000000`);
      // three points well apart, none on another's pixels
      const cloud = 'OFF\n3 0 0\n-0.5 -0.3 0\n0.5 -0.3 0\n0 0.5 0\n';
      const g = await page.evaluate(async (text) => {
        const v = (window as any).shadingLab.viewer;
        await v.load(new TextEncoder().encode(text).buffer, 'cloud.off');
        await v.ready();
        const { width, height, data } = v.readPixels();
        let lit = 0;
        for (let i = 0; i < data.length; i += 4) if (data[i] > 128) lit++;
        return { width, height, lit, css: v.canvas.clientWidth };
      }, cloud);
      expect(g.width).toBe(g.css * dpr); // the canvas has device pixels
      expect(g.lit).toBe(3 * (3 * dpr) ** 2);
    });
  });
}
