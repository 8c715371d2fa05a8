import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { BASE, bundledMesh, grab, interceptWorkers, loadText, materialOf, openApp, pixel, samples, setup, worst, type Grab, type Sample } from './helpers';
import { latticeCubeOff, prismCreased, prismOff } from '../reference/crease-shapes';
import { meshNoise, prepareMesh } from '../../src/mesh/mesh-data';
import {
  corners, cross, dot, faceNormal, gouraudShadingAt, RayCaster, waved, interpolatedColor, interpolatedNormal, normalize, phong, phongShadingAt, phongTerms, seenFromBehind,
  toByte, twoSided, type V3,
} from '../reference/cpu-phong';
import { parseOff } from '../../src/off/parse-off';
import { NORMAL_LINE_COLOR, normalLineLength } from '../../src/shading/normal-lines';
import { PROBE_VECTOR_COLORS, PROBE_VECTOR_LENGTH } from '../../src/shading/probe';

const set = (page: Page, partial: object) => page.evaluate((p) => (window as any).shadingLab.viewer.set(p), partial);

/** Groups samples by a key and returns the spread (max − min over channels) inside each group. */
function spreadBy(g: Grab, list: Sample[], key: (s: Sample) => number): Map<number, number> {
  const groups = new Map<number, number[][]>();
  for (const s of list) {
    const k = key(s);
    if (!groups.has(k)) groups.set(k, []);
    groups.get(k)!.push(pixel(g, s.x, s.y));
  }
  const out = new Map<number, number>();
  for (const [k, px] of groups) {
    let spread = 0;
    for (let c = 0; c < 3; c++) spread = Math.max(spread, Math.max(...px.map((p) => p[c])) - Math.min(...px.map((p) => p[c])));
    out.set(k, spread);
  }
  return out;
}

/**
 * Distinct grey levels of the pixels that are not background (black), where values within 2/255 of
 * each other count as one level (a level of exactly x.5/255 rounds either way on the GPU).
 */
function distinctLevels(g: Grab, merge = 2): number {
  const values = new Set<number>();
  for (let i = 0; i < g.data.length; i += 4) if (g.data[i] + g.data[i + 1] + g.data[i + 2] > 0) values.add(g.data[i]);
  const sorted = [...values].sort((a, b) => a - b);
  let levels = sorted.length ? 1 : 0;
  for (let k = 1; k < sorted.length; k++) if (sorted[k] - sorted[k - 1] > merge) levels++;
  return levels;
}

/** Pixels whose 3x3 neighbourhood is covered by the object in both images (silhouettes left out). */
function interiorMaxDiff(a: Grab, b: Grab): { max: number; count: number } {
  const covered = (g: Grab, x: number, y: number) => {
    const i = (y * g.width + x) * 4;
    return g.data[i] + g.data[i + 1] + g.data[i + 2] > 0;
  };
  let max = 0;
  let count = 0;
  for (let y = 1; y < a.height - 1; y++) {
    for (let x = 1; x < a.width - 1; x++) {
      let inside = true;
      for (let dy = -1; dy <= 1 && inside; dy++) for (let dx = -1; dx <= 1; dx++) if (!covered(a, x + dx, y + dy) || !covered(b, x + dx, y + dy)) inside = false;
      if (!inside) continue;
      count++;
      const i = (y * a.width + x) * 4;
      for (let c = 0; c < 3; c++) max = Math.max(max, Math.abs(a.data[i + c] - b.data[i + c]));
    }
  }
  return { max, count };
}

function maxDiff(a: Grab, b: Grab): number {
  let m = 0;
  for (let i = 0; i < a.data.length; i++) m = Math.max(m, Math.abs(a.data[i] - b.data[i]));
  return m;
}

// three faces of the cube in view; no specular so that a flat face is one colour everywhere
const CUBE = `model=cube&cam=35,25,4&${BASE}&ks=0`;

test('facet shading: each visible cube face is one colour, the CPU face-normal colour', async ({ page }) => {
  await openApp(page, `${CUBE}&shading=facet`);
  const g = await grab(page);
  const { scene, rc, mat } = setup(g, bundledMesh('cube'));
  const list = samples(rc, g, 6);
  const faces = spreadBy(g, list, (s) => Math.floor(s.hit.triangle / 2)); // 2 triangles per quad
  expect(faces.size).toBe(3);
  for (const spread of faces.values()) expect(spread).toBeLessThanOrEqual(1);
  const w = worst(g, list, (s) => phong(mat, faceNormal(rc, scene, s.hit), scene.lightDir, s.hit.worldPos, scene.cameraPos));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
});

test('flat qualifier: every triangle is uniform, lit with its LAST vertex normal (not the face normal)', async ({ page }) => {
  await openApp(page, `${CUBE}&shading=flat`);
  const g = await grab(page);
  const { scene, rc, mat } = setup(g, bundledMesh('cube'));
  const list = samples(rc, g, 6);
  const tris = spreadBy(g, list, (s) => s.hit.triangle);
  expect(tris.size).toBe(6);
  for (const spread of tris.values()) expect(spread).toBeLessThanOrEqual(1);
  const provoking = (s: Sample) => {
    const v = corners(scene, s.hit)[2];
    return phong(mat, rc.vertexNormal(v), scene.lightDir, rc.worldVertex(v), scene.cameraPos);
  };
  const w = worst(g, list, provoking);
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  // the honest part: the two triangles of one quad differ, so this is not the face normal
  const faces = spreadBy(g, list, (s) => Math.floor(s.hit.triangle / 2));
  expect(Math.max(...faces.values())).toBeGreaterThan(10);
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  await expect(page.locator('.sl-note')).toBeVisible();
  await expect(page.locator('.sl-note')).toContainText('provoking vertex');
});

/** The bundled sphere with every face reversed: one closed surface wound inside out (its normals point inwards). */
function reversedSphere(): string {
  const text = readFileSync(new URL('../../public/models/sphere.off', import.meta.url), 'utf8');
  const reversed = text.split('\n').map((l) => (/^3 \d+ \d+ \d+\s*$/.test(l) ? `3 ${l.split(/\s+/).slice(1, 4).reverse().join(' ')}` : l)).join('\n');
  expect(reversed).not.toBe(text);
  return reversed;
}

// A square wound counter-clockwise seen from +z (its normals +z), seen from behind with the light on
// the eye's side, and nothing culled: the side in view is the one its normals point away from.
const SQUARE = 'OFF\n4 1 0\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n4 0 1 2 3\n';
const BEHIND = `model=cube&${BASE}&cam=160,20,3&light=150,30&cull=0`;

/** The square from behind under each of the four lit shadings: the GPU's worst difference from `shade` at each. */
async function squareFromBehind(page: Page, twoside: boolean) {
  await openApp(page, `${BEHIND}&twoside=${twoside ? 1 : 0}`);
  await page.evaluate(async (text) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new TextEncoder().encode(text).buffer, 'square.off');
    await v.ready();
  }, SQUARE);
  const mesh = prepareMesh(parseOff(new TextEncoder().encode(SQUARE)));
  const out: Record<string, { max: number; at: string; behind: number; mean: number }> = {};
  for (const shading of ['phong', 'gouraud', 'flat', 'facet'] as const) {
    await set(page, { shading });
    const g = await grab(page);
    const { scene, rc, mat } = setup(g, mesh);
    const list = samples(rc, g, 8);
    // the normal each shading lights a point with, turned round for a face seen from behind when two-sided
    const n = (s: Sample, normal: V3) => twoSided(normal, twoside && seenFromBehind(rc, scene, s.hit));
    const shade = {
      phong: (s: Sample) => phong(mat, n(s, interpolatedNormal(rc, scene, s.hit)), scene.lightDir, s.hit.worldPos, scene.cameraPos),
      gouraud: (s: Sample) => gouraudShadingAt(rc, scene, mat, s.hit, twoside),
      flat: (s: Sample) => {
        const v = corners(scene, s.hit)[2];
        return phong(mat, n(s, rc.vertexNormal(v)), scene.lightDir, rc.worldVertex(v), scene.cameraPos);
      },
      facet: (s: Sample) => phong(mat, n(s, faceNormal(rc, scene, s.hit)), scene.lightDir, s.hit.worldPos, scene.cameraPos),
    }[shading];
    const w = worst(g, list, shade);
    const mean = list.reduce((a, s) => a + pixel(g, s.x, s.y)[0], 0) / list.length;
    out[shading] = { ...w, behind: list.filter((s) => seenFromBehind(rc, scene, s.hit)).length / list.length, mean };
  }
  return out;
}

test('one-sided lighting: a face seen from behind is lit by its own normal, which points away (every lit shading, facet too)', async ({ page }) => {
  const out = await squareFromBehind(page, false);
  for (const [shading, r] of Object.entries(out)) {
    expect(r.behind, shading).toBe(1); // every sample is on the back of the square
    expect(r.max, `${shading} ${r.at}`).toBeLessThanOrEqual(2);
    // the light is on the eye's side, the normal points the other way: ambient alone, ρa·La = 0.1
    expect(r.mean, shading).toBeCloseTo(toByte(0.1), 0);
  }
});

test('two-sided lighting (twoside=1): a face seen from behind is lit with its normal turned towards the eye\'s side', async ({ page }) => {
  const out = await squareFromBehind(page, true);
  for (const [shading, r] of Object.entries(out)) {
    expect(r.behind, shading).toBe(1);
    expect(r.max, `${shading} ${r.at}`).toBeLessThanOrEqual(2);
    expect(r.mean, shading).toBeGreaterThan(toByte(0.1) + 60); // lit: the diffuse term shows
  }
  // a face seen from the front is lit as without it: the sphere, against the one-sided reference
  for (const shading of ['phong', 'gouraud'] as const) {
    await openApp(page, `model=sphere&shading=${shading}&twoside=1&${BASE}`);
    const g = await grab(page);
    const { scene, rc, mat } = setup(g, bundledMesh('sphere'));
    const list = samples(rc, g, 12);
    expect(list.every((s) => !seenFromBehind(rc, scene, s.hit))).toBe(true);
    const w = worst(g, list, (s) => (shading === 'phong' ? phongShadingAt(rc, scene, mat, s.hit) : gouraudShadingAt(rc, scene, mat, s.hit)));
    expect(w.max, `${shading} ${w.at}`).toBeLessThanOrEqual(2);
  }
  // a closed surface wound inside out (every face of the sphere reversed, so its normals point
  // inwards) looks dark with one-sided lighting, and with two-sided lighting like the sphere itself
  const reversed = reversedSphere();
  for (const shading of ['phong', 'gouraud'] as const) {
    await openApp(page, `model=sphere&shading=${shading}&twoside=1&${BASE}`);
    const sphere = await grab(page);
    await loadText(page, reversed, 'sphere-reversed.off');
    const inside = await grab(page);
    // the panel says so, and what to do
    expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats.insideOut)).toBe(true);
    await expect(page.locator('.sl-stats')).toContainText('closed surface wound inside out (its normals point inwards: two-sided lighting, key t, lights it)');
    await set(page, { twoside: false });
    const dark = await grab(page);
    const d = interiorMaxDiff(sphere, inside);
    expect(d.count, shading).toBeGreaterThan(50000);
    expect(d.max, shading).toBeLessThanOrEqual(2);
    expect(interiorMaxDiff(sphere, dark).max, shading).toBeGreaterThan(100);
  }
});

test("an open surface whose faces turn inwards (the corpus's Wuson): the panel says why it looks dark, and two-sided lighting lights it", async ({ page }) => {
  const wuson = readFileSync(new URL('../../../shared/off/corpus/assimp_Wuson.off', import.meta.url), 'latin1');
  await openApp(page, `model=cube&${BASE}`);
  await loadText(page, wuson, 'Wuson.off');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats)).toMatchObject({ sealed: false, flippedEdges: 0, insideOut: true });
  await expect(page.locator('.sl-stats')).toContainText('open surface, its faces mostly turned inwards (seen from outside they are lit from behind and look dark: two-sided lighting, key t, lights them)');
  // what the note says: seen from outside, its faces are lit from behind (dark); lit from the eye's side, far brighter
  const mean = (g: Grab) => {
    let sum = 0, n = 0;
    for (let i = 0; i < g.data.length; i += 4) {
      if (g.data[i] + g.data[i + 1] + g.data[i + 2] === 0) continue; // the background
      sum += g.data[i];
      n++;
    }
    return { mean: sum / n, n };
  };
  const dark = mean(await grab(page));
  await set(page, { twoside: true });
  const lit = mean(await grab(page));
  expect(dark.n).toBeGreaterThan(5000);
  expect(lit.mean, `${dark.mean} against ${lit.mean}`).toBeGreaterThan(2 * dark.mean);
});

test('Blinn-Phong matches the CPU reference, and its highlight covers more pixels than Phong at equal s', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&specular=blinn&${BASE}`);
  const g = await grab(page);
  const { scene, rc, mat } = setup(g, bundledMesh('sphere'));
  const list = samples(rc, g, 12);
  const w = worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  const highlight = async (specular: string) => {
    await set(page, { specular, term: 'specular' });
    const s = await grab(page);
    let n = 0;
    for (let i = 0; i < s.data.length; i += 4) if (s.data[i] > 25) n++;
    return n;
  };
  const blinn = await highlight('blinn');
  const phongCount = await highlight('phong');
  expect(phongCount).toBeGreaterThan(50);
  expect(blinn).toBeGreaterThan(phongCount * 1.5);
});

test('toon shading shows at most N diffuse levels, and N changes the count', async ({ page }) => {
  const count = async (n: number) => {
    await openApp(page, `model=sphere&shading=phong&toon=${n}&${BASE}&ks=0`);
    return distinctLevels(await grab(page));
  };
  const three = await count(3);
  const six = await count(6);
  expect(three).toBeLessThanOrEqual(3);
  expect(six).toBeLessThanOrEqual(6);
  expect(six).toBeGreaterThan(three);
  await openApp(page, `model=sphere&shading=phong&toon=0&${BASE}&ks=0`);
  expect(distinctLevels(await grab(page), 0)).toBeGreaterThan(50); // smooth without toon
});

test('headlight: orbiting around a sphere leaves the image unchanged; without it the image changes', async ({ page }) => {
  const orbit = async (headlight: number) => {
    await openApp(page, `model=sphere&shading=phong&headlight=${headlight}&${BASE}&cam=0,0,3`);
    const a = await grab(page);
    await set(page, { cam: [70, 30, 3] });
    return interiorMaxDiff(a, await grab(page));
  };
  const head = await orbit(1);
  expect(head.count).toBeGreaterThan(50000);
  expect(head.max).toBeLessThanOrEqual(3); // only the tessellation differs
  expect((await orbit(0)).max).toBeGreaterThan(100);
});

test('vertex colours, normal as colour and noise multiply the diffuse and ambient albedo (CPU reference)', async ({ page }) => {
  await openApp(page, `model=sphere-colors&shading=phong&${BASE}&colors=file`);
  const g = await grab(page);
  const mesh = bundledMesh('sphere-colors');
  const { scene, rc, mat } = setup(g, mesh);
  const list = samples(rc, g, 12);
  const w = worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit, undefined, interpolatedColor(mesh.fileColors!, scene, s.hit)));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  // normal as colour: albedo = n·0.5 + 0.5
  await set(page, { colors: 'normal' });
  const gn = await grab(page);
  const wn = worst(gn, list, (s) => {
    const n = interpolatedNormal(rc, scene, s.hit);
    return phong(mat, n, scene.lightDir, s.hit.worldPos, scene.cameraPos, n.map((x) => x * 0.5 + 0.5) as V3);
  });
  expect(wn.max, wn.at).toBeLessThanOrEqual(2);
  // fractal noise (the base code's colorize): the grey per vertex, interpolated, tints the albedo
  await set(page, { colors: 'noise' });
  const gz = await grab(page);
  const noise = meshNoise(mesh);
  const grey = new Uint8Array(noise.length * 4);
  noise.forEach((g, i) => grey.set([g, g, g, 255], i * 4));
  const wz = worst(gz, list, (s) => phongShadingAt(rc, scene, mat, s.hit, undefined, interpolatedColor(grey, scene, s.hit)));
  expect(wz.max, wz.at).toBeLessThanOrEqual(2);
  expect(maxDiff(gz, gn)).toBeGreaterThan(40);
});

test('unlit: the albedo alone (the file colours, or white), over exactly the pixels the mesh covers', async ({ page }) => {
  await openApp(page, `model=sphere-colors&shading=unlit&${BASE}&colors=file`);
  const g = await grab(page);
  const mesh = bundledMesh('sphere-colors');
  const { scene, rc } = setup(g, mesh);
  const list = samples(rc, g, 8);
  expect(list.length).toBeGreaterThan(500);
  const w = worst(g, list, (s) => interpolatedColor(mesh.fileColors!, scene, s.hit));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  // without colours: white wherever a pixel-centre ray hits the mesh, the background elsewhere
  await set(page, { colors: 'none', light: [120, -30], ka: 0.9 }); // light and material change nothing
  const gw = await grab(page);
  let covered = 0, wrong = 0;
  for (let y = 0; y < gw.height; y += 2) {
    for (let x = 0; x < gw.width; x += 2) {
      const hit = rc.cast(x, y) !== null;
      const p = pixel(gw, x, y);
      const white = p.every((c) => c === 255), black = p.every((c) => c === 0);
      if (hit) covered++;
      if (hit ? !white : !black) wrong++;
    }
  }
  expect(covered).toBeGreaterThan(2000);
  expect(wrong / covered, `${wrong} of ${covered}`).toBeLessThan(0.01); // silhouette pixels only
  // and Phong of the same view is not flat: the lighting is what unlit leaves out
  await set(page, { shading: 'phong', ka: 0.1 });
  expect(maxDiff(await grab(page), gw)).toBeGreaterThan(100);
});

test('face colours of a COFF-style file show per face', async ({ page }) => {
  await openApp(page, `model=cube-face-colors&cam=35,25,4&shading=facet&${BASE}&ks=0&colors=file`);
  const g = await grab(page);
  const mesh = bundledMesh('cube-face-colors');
  const { scene, rc, mat } = setup(g, mesh);
  const list = samples(rc, g, 6);
  const w = worst(g, list, (s) =>
    phong(mat, faceNormal(rc, scene, s.hit), scene.lightDir, s.hit.worldPos, scene.cameraPos, interpolatedColor(mesh.fileColors!, scene, s.hit)));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  const faces = spreadBy(g, list, (s) => Math.floor(s.hit.triangle / 2));
  expect(faces.size).toBe(3);
  for (const spread of faces.values()) expect(spread).toBeLessThanOrEqual(1);
});

test('terms on their own: total = ambient + diffuse + specular for unsaturated pixels', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}&ks=0.4&kd=0.5`);
  const img: Record<string, Grab> = {};
  for (const term of ['ambient', 'diffuse', 'specular', 'total']) {
    await set(page, { term });
    img[term] = await grab(page);
  }
  let checked = 0;
  let max = 0;
  for (let i = 0; i < img.total.data.length; i += 4) {
    for (let c = 0; c < 3; c++) {
      const t = img.total.data[i + c];
      if (t === 0 || t === 255) continue;
      const sum = img.ambient.data[i + c] + img.diffuse.data[i + c] + img.specular.data[i + c];
      max = Math.max(max, Math.abs(sum - t));
      checked++;
    }
  }
  expect(checked).toBeGreaterThan(50000);
  expect(max).toBeLessThanOrEqual(3);
  // and each term is the CPU's
  const { scene, rc, mat } = setup(img.diffuse, bundledMesh('sphere'));
  const list = samples(rc, img.diffuse, 16);
  const terms = (s: Sample) => phongTerms(mat, interpolatedNormal(rc, scene, s.hit), scene.lightDir, s.hit.worldPos, scene.cameraPos);
  for (const term of ['ambient', 'diffuse', 'specular'] as const) {
    const w = worst(img[term], list, (s) => terms(s)[term]);
    expect(w.max, `${term} ${w.at}`).toBeLessThanOrEqual(2);
  }
});

test('debug views: the normal, the light vector and the view vector e as colours', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}&debug=normal`);
  const g = await grab(page);
  const { scene, rc } = setup(g, bundledMesh('sphere'));
  const list = samples(rc, g, 12);
  const asColour = (v: V3) => v.map((x) => x * 0.5 + 0.5) as V3;
  expect(worst(g, list, (s) => asColour(interpolatedNormal(rc, scene, s.hit))).max).toBeLessThanOrEqual(2);
  await set(page, { debug: 'view' });
  const gv = await grab(page);
  const view = (s: Sample) => asColour(normalize([0, 1, 2].map((c) => scene.cameraPos[c] - s.hit.worldPos[c]) as V3));
  expect(worst(gv, list, view).max).toBeLessThanOrEqual(2);
  await set(page, { debug: 'light' });
  const gl = await grab(page);
  const towardsLight = asColour(scene.lightDir.map((x) => -x) as V3).map(toByte);
  expect(pixel(gl, list[0].x, list[0].y).map((v, c) => Math.abs(v - towardsLight[c])).every((d) => d <= 1)).toBe(true);
});

test('vertex animation: two times differ, the same time repeats, animation off draws no frames', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}&anim=1&time=0.3&amp=0.1`);
  const a = await grab(page);
  await set(page, { time: 0.8 });
  const b = await grab(page);
  await set(page, { time: 0.3 });
  const c = await grab(page);
  expect(maxDiff(a, b)).toBeGreaterThan(50);
  expect(Buffer.from(a.data).equals(Buffer.from(c.data))).toBe(true);
  const frames = () => page.evaluate(() => (window as any).shadingLab.viewer.frame as number);
  // a fixed time: idle
  let f0 = await frames();
  await page.waitForTimeout(400);
  expect(await frames()).toBe(f0);
  // animation off: idle
  await set(page, { anim: false });
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  f0 = await frames();
  await page.waitForTimeout(400);
  expect(await frames()).toBe(f0);
  // the clock running: frames keep coming
  await set(page, { anim: true, time: -1 });
  f0 = await frames();
  await page.waitForTimeout(400);
  expect(await frames()).toBeGreaterThan(f0 + 2);
});

test('switching between already-used variants compiles nothing', async ({ page }) => {
  await openApp(page, 'model=cube');
  const compiles = await page.evaluate(() => {
    const v = (window as any).shadingLab.viewer;
    // toon 4 → 7 changes N, a uniform: no new program
    const modes = [{ shading: 'gouraud' }, { shading: 'flat' }, { specular: 'blinn' }, { toon: 4 }, { toon: 7 }, { shading: 'phong', specular: 'phong', toon: 0 }];
    const start = v.renderStats.compiles;
    for (const m of modes) { v.set(m); v.render(); }
    const first = v.renderStats.compiles;
    for (const m of modes) { v.set(m); v.render(); }
    return [first - start, v.renderStats.compiles - start];
  });
  expect(compiles[0]).toBe(4); // gouraud, flat, flat+blinn, flat+blinn+toon (phong was built at load)
  expect(compiles[1]).toBe(compiles[0]);
});

test('automatic culling: a sealed mesh seen from outside draws only the faces turned towards the eye, and the same pixels', async ({ page }) => {
  // the sphere is one closed surface wound counter-clockwise from outside; the second copy is wound
  // the other way round (every face reversed), so the faces to cull are the front-facing ones
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  const reversed = reversedSphere();
  for (const [name, source] of [['sphere.off', null], ['sphere-reversed.off', reversed]] as const) {
    const out = await page.evaluate(async ([name, source]) => {
      const v = (window as any).shadingLab.viewer;
      if (source) await v.load(new TextEncoder().encode(source).buffer, name);
      await v.ready();
      const r = v.renderer;
      const sum = (d: Uint8Array) => { let s = 0; for (let i = 0; i < d.length; i += 4) s += d[i] + d[i + 1] + d[i + 2]; return s; };
      r.autoCulling = true;
      const culled = v.readPixels().data.slice();
      const stats = v.renderStats.autoCulled;
      r.autoCulling = false;
      const plain = v.readPixels().data;
      const statsOff = v.renderStats.autoCulled;
      r.autoCulling = true;
      let differ = 0;
      for (let i = 0; i < plain.length; i += 4) if (Math.max(Math.abs(plain[i] - culled[i]), Math.abs(plain[i + 1] - culled[i + 1]), Math.abs(plain[i + 2] - culled[i + 2])) > 2) differ++;
      // the lab's own switch culls the back faces: right for the sphere, holes in the reversed one
      v.set({ cull: true });
      const lab = sum(v.readPixels().data);
      v.set({ cull: false });
      // inside the model's bounding sphere (near plane cutting it) nothing is culled automatically
      v.set({ scale: [1.5, 1.5, 1.5], cam: [0, 0, 1.05] });
      v.render();
      const inside = v.renderStats.autoCulled;
      v.set({ scale: [1, 1, 1], cam: [0, 0, 3] });
      return { stats, statsOff, differ, pixels: plain.length / 4, lit: sum(plain), lab, inside, sealed: v.stats.sealed };
    }, [name, source] as const);
    expect(out.sealed, name).toBe(true);
    expect(out.stats, name).toBe(1);
    expect(out.statsOff, name).toBe(0);
    expect(out.inside, name).toBe(0);
    expect(out.lit, name).toBeGreaterThan(0);
    // an edge pixel whose centre falls on a silhouette edge may go either way: at most a few
    expect(out.differ, name).toBeLessThanOrEqual(out.pixels * 0.0005);
    if (name === 'sphere.off') expect(Math.abs(out.lab - out.lit) / out.lit).toBeLessThan(0.001);
    else expect(Math.abs(out.lab - out.lit) / out.lit).toBeGreaterThan(0.05); // the wrong side culled: visibly different
  }
  // an open mesh (a square) is never culled automatically
  const open = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new TextEncoder().encode('OFF\n4 1 0\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n4 0 1 2 3\n').buffer, 'square.off');
    await v.ready();
    v.render();
    return { sealed: v.stats.sealed, culled: v.renderStats.autoCulled };
  });
  expect(open).toEqual({ sealed: false, culled: 0 });
});

test('the panel says whether a closed surface\'s hidden faces are culled, as the renderer does in the view as set', async ({ page }) => {
  await openApp(page, `model=sphere&shading=phong&${BASE}`);
  const facecube = readFileSync(new URL('../../../shared/off/corpus/geomview_facecube_rgba_float.off', import.meta.url)).toString('latin1');
  const views: [string, Record<string, unknown>, string][] = [
    ['sphere.off', {}, 'closed surface: hidden faces culled'],
    ['sphere.off', { anim: true, time: 0.3 }, 'closed surface: hidden faces drawn (animated)'],
    ['sphere.off', { scale: [1.5, 1.5, 1.5], cam: [0, 0, 1.05] }, 'closed surface: hidden faces drawn (camera inside)'],
    ['sphere.off', { cull: true }, 'closed surface: hidden faces culled'],
    ['facecube.off', { alpha: true, colors: 'file' }, 'closed surface: hidden faces drawn (translucent)'],
    ['facecube.off', { alpha: true, colors: 'none' }, 'closed surface: hidden faces culled'],
    ['facecube.off', { alpha: false }, 'closed surface: hidden faces culled'],
  ];
  for (const [name, settings, words] of views) {
    const out = await page.evaluate(async ([name, settings, source]) => {
      const v = (window as any).shadingLab.viewer;
      if (name === 'facecube.off' && v.stats.name !== name) await v.load(new TextEncoder().encode(source).buffer, name);
      await v.ready();
      v.set({ anim: false, time: -1, scale: [1, 1, 1], cam: [0, 0, 3], cull: false, ...settings });
      v.render();
      // the lab's own culling counts too: it is on or the renderer culled automatically
      return { culled: v.renderStats.autoCulled > 0 || v.settings.cull, sealed: v.stats.sealed };
    }, [name, settings, facecube] as const);
    const label = `${name} ${JSON.stringify(settings)}`;
    expect(out.sealed, label).toBe(true);
    await expect(page.locator('.sl-stats'), label).toContainText(words);
    expect(out.culled, label).toBe(words.endsWith('hidden faces culled'));
  }
});

test("transparency (alpha=1): the near faces blended over the far ones over the background, by the file's alpha, as the CPU reference blends them", async ({ page }) => {
  // Geomview's own facecube: a face colour of alpha 0.75 on each side. Two-sided lighting, so that
  // the far faces, seen from behind, are lit and show; a background that is not black, so that
  // what shows through the far faces counts too.
  const file = readFileSync(new URL('../../../shared/off/corpus/geomview_facecube_rgba_float.off', import.meta.url));
  const mesh = prepareMesh(parseOff(file));
  const bg: V3 = [0.2, 0.3, 0.5];
  const open = async (alpha: 0 | 1) => {
    await openApp(page, `model=cube&${BASE}&colors=file&twoside=1&bg=334d80&cam=30,25,3.2&alpha=${alpha}`);
    await page.evaluate(async (bytes) => {
      const v = (window as any).shadingLab.viewer;
      await v.load(new Uint8Array(bytes).buffer, 'facecube.off');
      await v.ready();
    }, Array.from(file));
    return grab(page);
  };
  const g = await open(1);
  // the panel says the colours are translucent (and, below, with transparency off, what shows it)
  await expect(page.locator('.sl-stats')).toContainText('colours: face, translucent (alpha down to 0.75)');
  const { scene, rc, mat } = setup(g, mesh);
  const colorOf = (hit: ReturnType<typeof rc.cast> & object) => interpolatedColor(mesh.fileColors!, scene, hit);
  const alphaOf = (hit: ReturnType<typeof rc.cast> & object) => mesh.fileColors![corners(scene, hit)[0] * 4 + 3] / 255;
  const lit = (hit: ReturnType<typeof rc.cast> & object) => {
    const behind = seenFromBehind(rc, scene, hit);
    return phong(mat, twoSided(interpolatedNormal(rc, scene, hit), behind), scene.lightDir, hit.worldPos, scene.cameraPos, colorOf(hit));
  };
  const list = samples(rc, g, 6);
  expect(list.length).toBeGreaterThan(1000);
  let blended = 0;
  const w = worst(g, list, (s) => {
    const hits = rc.castAll(s.x, s.y);
    const near = hits.find((h) => !seenFromBehind(rc, scene, h))!;
    const far = hits.find((h) => seenFromBehind(rc, scene, h))!;
    expect(near && far && alphaOf(near) < 1 && alphaOf(far) < 1).toBe(true);
    blended++;
    // the far face over the background, stored as 8-bit values, then the near face over that
    const a = alphaOf(far), b = alphaOf(near);
    const under = lit(far).map((c, i) => toByte(a * Math.min(1, c) + (1 - a) * bg[i]) / 255);
    return lit(near).map((c, i) => b * Math.min(1, c) + (1 - b) * under[i]) as V3;
  });
  expect(blended).toBe(list.length);
  expect(w.max, w.at).toBeLessThanOrEqual(2);
  // Save PNG draws it again offscreen: the same blend, and opaque (the blend keeps the target's alpha)
  const png = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    const bmp = await createImageBitmap(await v.toBlob(1));
    const c = document.createElement('canvas');
    [c.width, c.height] = [bmp.width, bmp.height];
    const ctx = c.getContext('2d')!;
    ctx.drawImage(bmp, 0, 0);
    return { w: c.width, h: c.height, data: Array.from(ctx.getImageData(0, 0, c.width, c.height).data) };
  });
  expect([png.w, png.h]).toEqual([g.width, g.height]);
  let pngMax = 0, translucent = 0;
  for (const s of list) {
    const i = ((g.height - 1 - s.y) * g.width + s.x) * 4; // the PNG's rows run top down
    if (png.data[i + 3] !== 255) translucent++;
    for (let c = 0; c < 3; c++) pngMax = Math.max(pngMax, Math.abs(png.data[i + c] - pixel(g, s.x, s.y)[c]));
  }
  expect(translucent).toBe(0);
  expect(pngMax).toBeLessThanOrEqual(1);
  // at 4x, the peeling's textures of that size are let go with the image: what stays is the
  // on-screen frame's (16 bytes a pixel of the canvas), not 16 times that
  const held = await page.evaluate(async () => {
    const v = (window as any).shadingLab.viewer;
    const before = v.renderStats.peelBytes;
    await v.toBlob(4);
    return { before, after: v.renderStats.peelBytes };
  });
  expect(held.before).toBe(g.width * g.height * 16);
  expect(held.after).toBeLessThanOrEqual(held.before);

  // off: every face opaque, the near one alone (and the test can tell the two apart)
  const opaque = await open(0);
  await expect(page.locator('.sl-stats')).toContainText('colours: face, translucent (alpha down to 0.75; transparency, key a, shows it)');
  const o = worst(opaque, list, (s) => lit(s.hit));
  expect(o.max, o.at).toBeLessThanOrEqual(2);
  let differ = 0;
  for (const s of list) if (Math.max(...pixel(g, s.x, s.y).map((c, i) => Math.abs(c - pixel(opaque, s.x, s.y)[i]))) > 20) differ++;
  expect(differ).toBeGreaterThan(0.3 * list.length);
});

/** A cube of half-size h about the origin, as COFF face lines with one RGBA colour, wound counter-clockwise seen from outside. */
function cubeFaces(h: number, first: number, rgba: string): { vertices: string[]; faces: string[] } {
  const vertices: string[] = [];
  for (let i = 0; i < 8; i++) vertices.push(`${i & 1 ? h : -h} ${i & 2 ? h : -h} ${i & 4 ? h : -h}`);
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  return { vertices, faces: quads.map((q) => `4 ${q.map((k) => k + first).join(' ')} ${rgba}`) };
}

test('transparency with many layers (a translucent cube inside another): every face along a ray blended in depth order, as the CPU reference blends them', async ({ page }) => {
  // A ray through the middle meets four faces (the outer cube's near face, the inner cube's two, the
  // outer's far face); through a corner, more. Drawing the near side over the far side gets only
  // two of them; depth peeling blends them all, nearest last.
  const outer = cubeFaces(1, 0, '0.9 0.3 0.2 0.45');
  const inner = cubeFaces(0.45, 8, '0.2 0.5 1 0.6');
  const text = ['OFF', '16 12 0', ...outer.vertices, ...inner.vertices, ...outer.faces, ...inner.faces].join('\n') + '\n';
  const mesh = prepareMesh(parseOff(new TextEncoder().encode(text)));
  const bg: V3 = [0.2, 0.3, 0.5];
  await openApp(page, `model=cube&${BASE}&colors=file&twoside=1&bg=334d80&cam=35,25,3.4&alpha=1`);
  await loadText(page, text, 'nested-cubes.off');
  const g = await grab(page);
  const { scene, rc, mat } = setup(g, mesh);
  type Hit = ReturnType<typeof rc.castAll>[number];
  const alphaOf = (hit: Hit) => mesh.fileColors![corners(scene, hit)[0] * 4 + 3] / 255;
  const lit = (hit: Hit) => phong(mat, twoSided(interpolatedNormal(rc, scene, hit), seenFromBehind(rc, scene, hit)), scene.lightDir, hit.worldPos, scene.cameraPos, interpolatedColor(mesh.fileColors!, scene, hit));
  // pixels whose four neighbours' rays meet as many faces (none on a silhouette of the inner cube)
  const list = samples(rc, g, 4).filter((s) => {
    const n = rc.castAll(s.x, s.y).length;
    return [[1, 0], [-1, 0], [0, 1], [0, -1]].every(([dx, dy]) => rc.castAll(s.x + dx, s.y + dy).length === n);
  });
  const layers = new Map<number, number>();
  const w = worst(g, list, (s) => {
    const hits = rc.castAll(s.x, s.y);
    layers.set(hits.length, (layers.get(hits.length) ?? 0) + 1);
    // farthest first, each face over what lies behind it
    let c: number[] = bg;
    for (const h of [...hits].reverse()) {
      const a = alphaOf(h);
      c = lit(h).map((v, i) => a * Math.min(1, v) + (1 - a) * c[i]);
    }
    return c as V3;
  });
  // both kinds of ray are in the sample: through the outer cube alone (2 faces), and through both (4)
  expect(layers.get(2) ?? 0).toBeGreaterThan(200);
  expect(layers.get(4) ?? 0).toBeGreaterThan(200);
  // each layer is kept in 8 bits a channel, then put under those before it in 8 bits (four
  // roundings where the CPU makes one; with only two layers blended the worst pixel is off by 19)
  expect(w.max, w.at).toBeLessThanOrEqual(3);
});

test('the vertex normals as lines: each from its vertex along the normal the chosen normal matrix gives it, as the CPU computes them, under a non-uniform scale', async ({ page }) => {
  // A squashed, stretched sphere: the inverse-transpose keeps the normals normal to it, the model
  // matrix itself leans them over (the lab's artefact). Each render must draw its own matrix's lines
  // and not the other's: the points 85% along each line, projected on the CPU, are line-coloured.
  const mesh = bundledMesh('sphere');
  const lineRgb = NORMAL_LINE_COLOR.map(toByte);
  const renders: Record<string, Grab> = {};
  for (const normals of ['correct', 'naive'] as const) {
    await openApp(page, `model=sphere&${BASE}&normallines=1&scale=1.8,0.5,1&cam=25,20,3.4&normals=${normals}`);
    renders[normals] = await grab(page);
  }
  const g = renders.correct;
  const M = g.m.model;
  const col = (k: number): V3 => [M[4 * k], M[4 * k + 1], M[4 * k + 2]]; // the 3x3 part's columns
  const [a, b, c] = [col(0), col(1), col(2)];
  // the inverse-transpose up to a factor (its determinant): columns b×c, c×a, a×b
  const cof = [cross(b, c), cross(c, a), cross(a, b)];
  const length = normalLineLength(mesh.stats.vertices);
  const project = (p: V3): [number, number] => {
    const v = g.m.viewProj;
    const x = v[0] * p[0] + v[4] * p[1] + v[8] * p[2] + v[12], y = v[1] * p[0] + v[5] * p[1] + v[9] * p[2] + v[13], w = v[3] * p[0] + v[7] * p[1] + v[11] * p[2] + v[15];
    return [((x / w + 1) / 2) * g.width, ((y / w + 1) / 2) * g.height];
  };
  const onLine = (r: Grab, [x, y]: [number, number]) => pixel(r, Math.floor(x), Math.floor(y)).every((v, i) => Math.abs(v - lineRgb[i]) <= 1);
  const probes: { correct: [number, number]; naive: [number, number] }[] = [];
  for (let i = 0; i < mesh.positions.length / 3; i++) {
    const p: V3 = [mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]];
    const base: V3 = [0, 1, 2].map((r) => M[r] * p[0] + M[4 + r] * p[1] + M[8 + r] * p[2] + M[12 + r]) as V3;
    const n: V3 = [mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]];
    const dirs = {
      correct: normalize([0, 1, 2].map((r) => cof[0][r] * n[0] + cof[1][r] * n[1] + cof[2][r] * n[2]) as V3),
      naive: normalize([0, 1, 2].map((r) => a[r] * n[0] + b[r] * n[1] + c[r] * n[2]) as V3),
    };
    const along = (d: V3, t: number) => project([0, 1, 2].map((r) => base[r] + t * length * d[r]) as V3);
    const toEye = normalize([0, 1, 2].map((r) => g.m.cameraPos[r] - base[r]) as V3);
    // turned towards the eye, so that nothing of the convex surface hides its line
    if (dot(dirs.correct, toEye) < 0.05 || dot(dirs.naive, toEye) < 0.05) continue;
    const probe = { correct: along(dirs.correct, 0.85), naive: along(dirs.naive, 0.85) };
    if (Math.hypot(probe.correct[0] - probe.naive[0], probe.correct[1] - probe.naive[1]) < 3) continue; // where the two lines are apart
    if (![probe.correct, probe.naive].every(([x, y]) => x > 1 && y > 1 && x < g.width - 1 && y < g.height - 1)) continue;
    probes.push(probe);
  }
  expect(probes.length).toBeGreaterThan(200);
  for (const [mine, other] of [['correct', 'naive'], ['naive', 'correct']] as const) {
    const r = renders[mine];
    // every line this matrix gives is drawn where the CPU puts it, 85% along it
    const found = probes.filter((q) => onLine(r, q[mine])).length;
    expect(found, `${mine}: its own lines`).toBeGreaterThanOrEqual(0.97 * probes.length);
    // where the other matrix would put its lines, this render has lines only by chance, where one
    // of its own crosses (the lines do not cover the image: a render of the wrong matrix fails above)
    const chance = probes.filter((q) => onLine(r, q[other])).length;
    expect(chance, `${mine}: the other matrix's lines`).toBeLessThanOrEqual(0.6 * probes.length);
  }
});

test("the faces' normals as lines under facet shading: from each triangle's centre along the cross product of its sides, which no normal matrix turns", async ({ page }) => {
  // facet shading lights a face with its own normal: the lines show that one, even with the naive
  // matrix under a non-uniform scale (the vertex normals' lines would lean)
  const mesh = bundledMesh('sphere-low');
  const lineRgb = NORMAL_LINE_COLOR.map(toByte);
  await openApp(page, `model=sphere-low&${BASE}&normallines=1&shading=facet&scale=1.8,0.5,1&cam=25,20,3.4&normals=naive`);
  const g = await grab(page);
  const M = g.m.model, v = g.m.viewProj;
  const world = (i: number): V3 => [0, 1, 2].map((r) => M[r] * mesh.positions[3 * i] + M[4 + r] * mesh.positions[3 * i + 1] + M[8 + r] * mesh.positions[3 * i + 2] + M[12 + r]) as V3;
  const project = (p: V3): [number, number] => {
    const x = v[0] * p[0] + v[4] * p[1] + v[8] * p[2] + v[12], y = v[1] * p[0] + v[5] * p[1] + v[9] * p[2] + v[13], w = v[3] * p[0] + v[7] * p[1] + v[11] * p[2] + v[15];
    return [((x / w + 1) / 2) * g.width, ((y / w + 1) / 2) * g.height];
  };
  const onLine = ([x, y]: [number, number]) => pixel(g, Math.floor(x), Math.floor(y)).every((c, i) => Math.abs(c - lineRgb[i]) <= 1);
  const length = normalLineLength(mesh.stats.triangles);
  let probes = 0, found = 0;
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const [a, b, c] = [world(mesh.indices[t]), world(mesh.indices[t + 1]), world(mesh.indices[t + 2])];
    const centre = [0, 1, 2].map((r) => (a[r] + b[r] + c[r]) / 3) as V3;
    const n = normalize(cross([b[0] - a[0], b[1] - a[1], b[2] - a[2]], [c[0] - a[0], c[1] - a[1], c[2] - a[2]]));
    const toEye = normalize([0, 1, 2].map((r) => g.m.cameraPos[r] - centre[r]) as V3);
    if (dot(n, toEye) < 0.05) continue; // turned towards the eye: nothing of the convex surface hides it
    const q = project([0, 1, 2].map((r) => centre[r] + 0.85 * length * n[r]) as V3);
    if (!(q[0] > 1 && q[1] > 1 && q[0] < g.width - 1 && q[1] < g.height - 1)) continue;
    probes++;
    found += Number(onLine(q));
  }
  expect(probes).toBeGreaterThan(20);
  expect(found).toBeGreaterThanOrEqual(0.97 * probes);
});

test('the probe: a click shows the formula term by term at that point, and the colour it says the pixel has is the pixel the GPU drew', async ({ page }) => {
  // every shading, the Blinn lobe with toon bands, one term alone, two-sided lighting on a face seen
  // from behind (the open cube's inside), a file's colours and the normal as a colour
  const cases: [string, string][] = [
    ['sphere', 'shading=phong'], ['sphere', 'shading=gouraud'], ['sphere-low', 'shading=flat'], ['sphere-low', 'shading=facet'],
    ['sphere', 'shading=unlit&colors=normal'], ['sphere', 'specular=blinn&toon=4'], ['sphere', 'term=specular&shininess=8'],
    ['sphere-colors', 'colors=file&shading=gouraud'], ['bunny', 'shading=phong&twoside=1&cam=150,-20,1.6&scale=1.4,1,1'],
  ];
  for (const [model, hash] of cases) {
    await openApp(page, `model=${model}&${BASE}&probe=1&${hash}`);
    await expect(page.locator('.sl-probe')).toContainText('click or drag on the model');
    const g = await grab(page);
    const { rc, scene, mat } = setup(g, bundledMesh(model));
    const points = samples(rc, g, 24).filter((_, i) => i % 7 === 3).slice(0, 6);
    expect(points.length, hash).toBeGreaterThan(2);
    const canvas = (await page.locator('canvas').boundingBox())!;
    for (const s of points) {
      // the pixel's centre, in CSS pixels from the top left (DPR 1)
      await page.mouse.click(canvas.x + s.x + 0.5, canvas.y + (g.height - 1 - s.y) + 0.5);
      const v = await page.evaluate(() => (window as any).shadingLab.viewer.probe);
      const at = `${model} ${hash} at (${s.x},${s.y})`;
      expect(v, at).not.toBeNull();
      expect(v.point.triangle, at).toBe(s.hit.triangle); // the triangle the CPU's ray meets first
      const px = pixel(g, s.x, s.y);
      const shown = v.shown.map(toByte);
      expect(Math.max(...shown.map((c: number, i: number) => Math.abs(c - px[i]))), `${at}: probe ${shown}, pixel ${px}`).toBeLessThanOrEqual(2);
      await expect(page.locator('.sl-probe')).toContainText(`rgb(${shown.join(', ')})`);
      if (hash === 'shading=phong') {
        // each term the box lists, against the reference's own evaluation of the formula
        const ref = phongTerms(mat, interpolatedNormal(rc, scene, s.hit), scene.lightDir, s.hit.worldPos, scene.cameraPos);
        for (const term of ['ambient', 'diffuse', 'specular'] as const) {
          expect(Math.max(...ref[term].map((c, i) => Math.abs(c - v.here[term][i]))), `${at} ${term}`).toBeLessThan(2e-3);
        }
      }
    }
  }
  // probe mode off: a click moves the light again, and the box goes
  await openApp(page, `model=sphere&${BASE}&probe=1`);
  const canvas = (await page.locator('canvas').boundingBox())!;
  const click = () => page.mouse.click(canvas.x + canvas.width * 0.3, canvas.y + canvas.height * 0.4);
  const settings = () => page.evaluate(() => (window as any).shadingLab.viewer.settings);
  const before = await settings();
  await click(); // probes, and gives the view the focus keys need
  expect((await settings()).light).toEqual(before.light);
  await page.keyboard.press('p');
  await click();
  const after = await settings();
  expect(after.probe).toBe(false);
  expect(after.light).not.toEqual(before.light);
  await expect(page.locator('.sl-probe')).toBeHidden();
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.probe)).toBeNull();
});

test("the probe's vectors: n, −l, and r or h drawn from the point, each along the direction the box lists, in its colour", async ({ page }) => {
  // seen from the side; e is not drawn (it points at the eye: a dot in any view)
  await openApp(page, `model=sphere&${BASE}&probe=1&cam=40,15,3`);
  const canvas = (await page.locator('canvas').boundingBox())!;
  for (const [specular, light] of [['phong', [-60, 30]], ['blinn', [-150, 60]]] as const) {
    await page.evaluate(([specular, light]) => (window as any).shadingLab.viewer.set({ specular, light }), [specular, light] as const);
    await page.mouse.click(canvas.x + canvas.width * 0.45, canvas.y + canvas.height * 0.55);
    const v = await page.evaluate(() => (window as any).shadingLab.viewer.probe);
    const g = await grab(page);
    const vp = g.m.viewProj;
    const project = (p: number[]): [number, number] => {
      const x = vp[0] * p[0] + vp[4] * p[1] + vp[8] * p[2] + vp[12], y = vp[1] * p[0] + vp[5] * p[1] + vp[9] * p[2] + vp[13], w = vp[3] * p[0] + vp[7] * p[1] + vp[11] * p[2] + vp[15];
      return [((x / w + 1) / 2) * g.width, ((y / w + 1) / 2) * g.height];
    };
    const dirs: V3[] = [v.here.n, v.here.toLight, normalize(v.here.mirror)];
    const base = project(v.position);
    const along = (d: V3, t: number) => project([0, 1, 2].map((k) => v.position[k] + t * PROBE_VECTOR_LENGTH * d[k]));
    const distance = ([x, y]: [number, number], [bx, by]: [number, number]) => {
      const [ax, ay] = base, dx = bx - ax, dy = by - ay;
      const t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / Math.max(1e-9, dx * dx + dy * dy)));
      return Math.hypot(x - ax - t * dx, y - ay - t * dy);
    };
    const checked: number[] = [];
    dirs.forEach((d, k) => {
      const q = along(d, 0.8);
      if (Math.hypot(q[0] - base[0], q[1] - base[1]) < 12) return; // foreshortened: too short to tell
      // drawn in order, the last on top: skip where a later one passes (h runs along −l on the screen)
      if (dirs.some((o, j) => j > k && distance(q, along(o, 1)) < 4)) return;
      const want = PROBE_VECTOR_COLORS[k].map(toByte);
      const got = pixel(g, Math.floor(q[0]), Math.floor(q[1]));
      expect(Math.max(...want.map((c, i) => Math.abs(c - got[i]))), `${specular} vector ${k}: ${got} for ${want}`).toBeLessThanOrEqual(1);
      checked.push(k);
    });
    // r or h, the vector the two lobes differ by, among them, and one other at least
    expect(checked, specular).toContain(2);
    expect(checked.length, specular).toBeGreaterThanOrEqual(2);
  }
});

test('a face wound against its neighbours (Geomview\'s unitcube): the panel counts the edges between them and names what lights both', async ({ page }) => {
  await openApp(page, 'model=cube');
  const file = readFileSync(new URL('../../../shared/off/corpus/geomview_unitcube_trailing_comments.off', import.meta.url));
  const stats = await page.evaluate(async (bytes) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new Uint8Array(bytes).buffer, 'unitcube.off');
    await v.ready();
    return v.stats;
  }, Array.from(file));
  expect(stats).toMatchObject({ flippedEdges: 4, sealed: false });
  await expect(page.locator('.sl-stats')).toContainText('4 edges join faces wound opposite ways (of each such pair one is lit from behind and looks dark: two-sided lighting, key t, lights both)');
  // a bundled model wound consistently: no such words
  await page.evaluate(() => (window as any).shadingLab.viewer.set({ model: 'sphere-low' }));
  await page.waitForFunction(() => (window as any).shadingLab.viewer.stats.name === 'sphere-low');
  await expect(page.locator('.sl-stats')).not.toContainText('wound opposite ways');
});

test('a face the file repeats is named as such, not as faces wound opposite ways: a doubled triangle alone, and the cube with a face twice', async ({ page }) => {
  await openApp(page, 'model=cube');
  const stats = page.locator('.sl-stats');
  await loadText(page, 'OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 1 2 0\n', 'doubled.off');
  await expect(stats).toContainText('1 face repeats another (the same corners, the same way round): drawn twice, one over the other');
  await expect(stats).not.toContainText('wound opposite ways');
  const cube = readFileSync(new URL('../../public/models/cube.off', import.meta.url), 'utf8').trim().split('\n');
  // the counts line's face count plus one, and the first face again at the end
  const head = cube.findIndex((l) => /^\d+ \d+ \d+$/.test(l.trim()));
  const [nv, nf, ne] = cube[head].trim().split(/\s+/).map(Number);
  const firstFace = cube[head + 1 + nv];
  const twice = [...cube.slice(0, head), `${nv} ${nf + 1} ${ne}`, ...cube.slice(head + 1), firstFace].join('\n') + '\n';
  await loadText(page, twice, 'cube-twice.off');
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.stats)).toMatchObject({ repeatedFaces: 1, flippedEdges: 0, faces: nf + 1 });
  await expect(stats).toContainText('1 face repeats another');
  await expect(stats).not.toContainText('wound opposite ways');
});

test('antialiasing: the inside of each face is unchanged, and a silhouette pixel mixes face and background by a multiple of 1/4 (4 samples)', async ({ page }) => {
  // faces of one colour each (facet, no highlight) on black: a mixed pixel is f × its face's colour
  await openApp(page, 'model=cube&cam=25,20,3&shading=facet&ks=0&colors=none&bg=000000&light=40,30');
  const plain = await grab(page);
  await set(page, { aa: true });
  const aa = await grab(page);
  // the same frame again is the same image (SwiftShader's samples are deterministic)
  await page.evaluate(() => (window as any).shadingLab.viewer.render());
  expect(Buffer.from((await grab(page)).data).equals(Buffer.from(aa.data))).toBe(true);
  const w = plain.width, h = plain.height;
  const around = (x: number, y: number) => [[-1, -1], [0, -1], [1, -1], [-1, 0], [1, 0], [-1, 1], [0, 1], [1, 1]].map(([dx, dy]) => pixel(plain, x + dx, y + dy));
  const same = (a: number[], b: number[], tol = 0) => a.every((v, i) => Math.abs(v - b[i]) <= tol);
  const black = (p: number[]) => p[0] + p[1] + p[2] === 0;
  let inside = 0, changedInside = 0;
  const fractions: number[] = [];
  for (let y = 1; y < h - 1; y++) {
    for (let x = 1; x < w - 1; x++) {
      const p = pixel(plain, x, y), q = pixel(aa, x, y), ring = around(x, y);
      if (ring.every((r) => same(r, p))) {
        // a pixel with its neighbours all alike: whole in a face (or the background), in both images
        inside++;
        if (!same(p, q, 1)) changedInside++;
        continue;
      }
      // on the silhouette: next to the background and to one face colour only
      const faces = [p, ...ring].filter((r) => !black(r));
      if (!faces.length || faces.length === 9 || !faces.every((r) => same(r, faces[0], 1))) continue;
      const face = faces[0];
      if (Math.min(...face) < 40) continue; // (a dark face makes a coarse ratio)
      if (black(q) || same(q, face, 1)) continue; // this pixel's samples all on one side
      const f = face.map((c, i) => q[i] / c);
      expect(Math.max(...f) - Math.min(...f), `pixel ${x},${y}: ${q} is not a share of ${face}`).toBeLessThan(0.03);
      fractions.push(f[0]);
    }
  }
  expect(inside).toBeGreaterThan(0.9 * w * h);
  expect(changedInside).toBe(0);
  // the silhouette's mixed pixels: many, each a multiple of 1/4 (what 4 samples can show)
  expect(fractions.length).toBeGreaterThan(300);
  const off = fractions.map((f) => Math.abs(f * 4 - Math.round(f * 4)) / 4);
  expect(Math.max(...off)).toBeLessThan(0.02);
  for (const k of [1, 2, 3]) expect(fractions.filter((f) => Math.round(f * 4) === k).length, `pixels ${k}/4 covered`).toBeGreaterThan(20);
  // Save PNG at 2x draws antialiased too (into an image of its own size)
  const png = await page.evaluate(async () => {
    const b: Blob = await (window as any).shadingLab.viewer.toBlob(2);
    const v = new DataView(await b.arrayBuffer());
    return [v.getUint32(16), v.getUint32(20)];
  });
  expect(png).toEqual([2 * w, 2 * h]);
  // off again: no pixel mixes
  await set(page, { aa: false });
  const again = await grab(page);
  expect(Buffer.from(again.data).equals(Buffer.from(plain.data))).toBe(true);
});

test('crease angle: a 16-sided prism at 40° has flat caps and a smooth side; Phong and Gouraud match the CPU over the prism built by hand', async ({ page }) => {
  await openApp(page, `model=cube&${BASE}&cam=20,30,3.4&crease=40`);
  await loadText(page, prismOff(16), 'prism.off');
  // the reference: the side's vertices with radial normals, each cap with vertices of its own (±y)
  const hand = prismCreased(16);
  const cpu = async () => {
    const g = await grab(page);
    const scene = { ...hand, ...g.m, width: g.width, height: g.height };
    const rc = new RayCaster(scene);
    return { g, scene, rc, mat: materialOf(g.settings), list: samples(rc, g, 4) };
  };
  for (const shading of ['phong', 'gouraud'] as const) {
    await set(page, { shading });
    const { g, scene, rc, mat, list } = await cpu();
    const cap = list.filter((s) => faceNormal(rc, scene, s.hit)[1] > 0.5).length;
    expect(cap, 'samples on the top cap').toBeGreaterThan(200);
    expect(list.length - cap, 'samples on the side').toBeGreaterThan(1000);
    const shade = shading === 'phong' ? (s: Sample) => phongShadingAt(rc, scene, mat, s.hit) : (s: Sample) => gouraudShadingAt(rc, scene, mat, s.hit);
    const w = worst(g, list, shade);
    expect(w.max, `${shading} ${w.at}`).toBeLessThanOrEqual(3);
  }
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  await expect(page.locator('.sl-stats')).toContainText('crease angle 40°: 32 vertex copies at creases');
  // smooth everywhere (180°, the lab's normals): the rim's normals lean halfway to the cap, far from the reference
  await set(page, { crease: 180, shading: 'phong' });
  const { g, scene, rc, mat, list } = await cpu();
  expect(worst(g, list, (s) => phongShadingAt(rc, scene, mat, s.hit)).max).toBeGreaterThan(40);
  await expect(page.locator('.sl-stats')).not.toContainText('vertex copies');
});

test('crease angle on a large mesh (67,500 triangles): computed by a worker while the mesh stays drawn, then its faces flat, as the CPU lights the cube', async ({ page }) => {
  await interceptWorkers(page);
  await openApp(page, `model=cube&${BASE}&cam=35,25,4&ks=0.4`);
  await loadText(page, latticeCubeOff(75), 'lattice-cube.off');
  const cube = bundledMesh('cube'); // the same surface in 12 triangles: lit by its face normals, what 30° should give
  const check = async () => {
    const g = await grab(page);
    const { scene, rc, mat } = setup(g, cube);
    const list = samples(rc, g, 4);
    expect(list.length).toBeGreaterThan(1500);
    return worst(g, list, (s) => phong(mat, faceNormal(rc, scene, s.hit), scene.lightDir, s.hit.worldPos, scene.cameraPos));
  };
  // smooth: the normals lean along the cube's edges
  expect((await check()).max).toBeGreaterThan(20);
  const before = await page.evaluate(() => (window as any).workersMade);
  // the worker's normals held back: the page goes on drawing the mesh as it was
  await page.evaluate(() => {
    const w = window as any;
    w.onWorkerReply = (data: object, deliver: () => void) => ('creased' in data ? (w.held = deliver) : deliver());
  });
  await set(page, { crease: 30 });
  await page.waitForFunction(() => (window as any).held);
  expect(await page.evaluate(() => (window as any).workersMade)).toBe(before + 1);
  expect((await check()).max).toBeGreaterThan(20);
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  await expect(page.locator('.sl-stats')).toContainText('crease angle 30°: computing the normals…');
  await page.evaluate(() => (window as any).held());
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  const w = await check();
  expect(w.max, w.at).toBeLessThanOrEqual(3);
  // each of the 12 edges' 74 inner vertices split in two, each corner in three
  await expect(page.locator('.sl-stats')).toContainText('crease angle 30°: 904 vertex copies at creases');
});

test('a crease job whose worker fails: the error is said, the mesh stays drawn as it was, the panel says the angle is not applied, and the next angle works', async ({ page }) => {
  await interceptWorkers(page);
  await openApp(page, `model=cube&${BASE}&cam=35,25,4&ks=0.4&crease=40`);
  await loadText(page, latticeCubeOff(75), 'lattice-cube.off');
  await page.locator('.sl-panel-toggle').click(); // the panel starts collapsed in a small viewport
  await expect(page.locator('.sl-stats')).toContainText('crease angle 40°: 904 vertex copies at creases');
  const before = await grab(page);
  // the worker really throws: it is asked with no arrays
  await page.evaluate(() => {
    (window as any).onWorkerRequest = (data: any) => ('crease' in data ? { ...data, crease: null } : data);
  });
  const made = await page.evaluate(() => (window as any).workersMade);
  await set(page, { crease: 30 });
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  expect(await page.evaluate(() => (window as any).workersMade)).toBe(made + 1);
  await expect(page.locator('.sl-message')).toContainText("The crease angle's normals could not be computed");
  await expect(page.locator('.sl-stats')).toContainText('crease angle 30°: not applied, the normals could not be computed (the mesh is drawn as it was)');
  await expect(page.locator('.sl-stats')).not.toContainText('computing the normals');
  // the 40° mesh is still the one drawn: the same pixels
  const after = await grab(page);
  let differ = 0;
  for (let i = 0; i < after.data.length; i++) if (after.data[i] !== before.data[i]) differ++;
  expect(differ).toBe(0);
  // the page goes on working: the next angle is computed
  await page.evaluate(() => delete (window as any).onWorkerRequest);
  await set(page, { crease: 180 });
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  await expect(page.locator('.sl-stats')).not.toContainText('crease angle');
  await set(page, { crease: 30 });
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  await expect(page.locator('.sl-stats')).toContainText('crease angle 30°: 904 vertex copies at creases');
  expect(await page.evaluate(() => (window as any).workersMade)).toBe(made + 2);
});

test('a crease angle that splits no vertex writes the normals alone over the ones on the GPU: two faces over vertices of their own, folded 20°, shade as one surface at 30°', async ({ page }) => {
  // the two triangles share an edge by position only; at 30° its points are welded for the sum
  const s = Math.sin((20 * Math.PI) / 180), k = Math.cos((20 * Math.PI) / 180);
  const text = `OFF\n6 2 0\n0 0 0\n0 1 0\n-1 0 0\n0 0 0\n${k} 0 ${s}\n0 1 0\n3 2 0 1\n3 3 4 5\n`;
  await openApp(page, `model=cube&${BASE}&cam=0,0,2.2&light=-20,20`);
  await loadText(page, text, 'fold.off');
  // by hand: the shared edge's points get the normal halfway between the faces (each face's angle
  // there is the same: 90° at the bottom, 45° at the top), the outer ones their own face's
  const half = normalize([-s, 0, 1 + k]);
  // (positions around the middle of their box, as the page holds them)
  const middle = [(k - 1) / 2, 0.5, s / 2];
  const hand = (welded: boolean) => ({
    positions: [0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0, k, 0, s, 0, 1, 0].map((x, i) => x - middle[i % 3]),
    normals: [...(welded ? [...half, ...half] : [0, 0, 1, 0, 0, 1]), 0, 0, 1, ...(welded ? half : [-s, 0, k]), -s, 0, k, ...(welded ? half : [-s, 0, k])],
    indices: [2, 0, 1, 3, 4, 5],
  });
  const against = async (welded: boolean) => {
    const g = await grab(page);
    const scene = { ...hand(welded), ...g.m, width: g.width, height: g.height };
    const rc = new RayCaster(scene);
    const list = samples(rc, g, 4);
    expect(list.length).toBeGreaterThan(1000);
    return worst(g, list, (x) => phongShadingAt(rc, scene, materialOf(g.settings), x.hit));
  };
  const smooth = await against(false);
  expect(smooth.max, smooth.at).toBeLessThanOrEqual(3);
  expect((await against(true)).max).toBeGreaterThan(6);
  await page.evaluate(() => ((window as any).before = (window as any).shadingLab.viewer.renderer.buffers));
  await set(page, { crease: 30 });
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  const w = await against(true);
  expect(w.max, w.at).toBeLessThanOrEqual(3);
  // the same GPU buffers, their normals written over (no vertex was split)
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.renderer.buffers === (window as any).before)).toBe(true);
  expect(await page.evaluate(() => (window as any).shadingLab.viewer.creaseCopies)).toBe(0);
});

test("animated at a crease angle, the cube stays closed: a corner's copies move together, along its point's smooth normal, and each face is lit by its own", async ({ page }) => {
  const [amp, speed, time] = [0.1, 0.5, 0.4];
  await openApp(page, `model=cube&${BASE}&cam=35,25,4&crease=30&anim=1&amp=${amp}&speed=${speed}&time=${time}&wirecolor=ff0000`);
  // by hand, from the cube as loaded: every corner of every triangle a vertex of its own, moved
  // along its point's diagonal (the normal over its three faces) and lit by its face's normal
  const cube = bundledMesh('cube');
  const positions: number[] = [], normals: number[] = [], indices: number[] = [];
  for (let t = 0; t < cube.indices.length / 3; t++) {
    const [a, b, c] = [0, 1, 2].map((k) => Array.from(cube.positions.subarray(cube.indices[t * 3 + k] * 3, cube.indices[t * 3 + k] * 3 + 3)) as V3);
    const face = normalize(cross([b[0] - a[0], b[1] - a[1], b[2] - a[2]], [c[0] - a[0], c[1] - a[1], c[2] - a[2]]));
    for (const p of [a, b, c]) {
      positions.push(...waved(p, p, { amp, speed, time, radius: cube.radius })); // (the diagonal: p itself, the cube centred)
      normals.push(...face);
      indices.push(indices.length);
    }
  }
  for (const wire of ['off', 'overlay'] as const) {
    await set(page, { wire });
    const g = await grab(page);
    const scene = { positions, normals, indices, ...g.m, width: g.width, height: g.height };
    const rc = new RayCaster(scene);
    // pixels whose neighbours are on the same face (a pixel centre on the line between two faces
    // may go either way), and in overlay, the edges' pixels left out (red)
    const face = (x: number, y: number) => Math.floor((rc.cast(x, y)?.triangle ?? -2) / 2); // (two triangles a face, in order)
    const list = samples(rc, g, 4).filter((x) => [[1, 0], [-1, 0], [0, 1], [0, -1]].every(([dx, dy]) => face(x.x + dx, x.y + dy) === face(x.x, x.y)))
      .filter((x) => !(wire === 'overlay' && pixel(g, x.x, x.y)[0] > 2 * pixel(g, x.x, x.y)[1] + 20));
    expect(list.length).toBeGreaterThan(1500);
    const w = worst(g, list, (x) => phongShadingAt(rc, scene, materialOf(g.settings), x.hit));
    expect(w.max, `${wire}: ${w.at}`).toBeLessThanOrEqual(3);
  }
});
