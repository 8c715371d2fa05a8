import { expect, test, type Page } from '@playwright/test';
import { BASE, bundledMesh, grab, openApp, pixel, samples, setup, worst, type Grab } from './helpers';
import { interpolatedColor, phongShadingAt, waved as wave, type V3 } from '../reference/cpu-phong';

const EDGE = [255, 0, 255];
const BG = [0, 0, 0];
const set = (page: Page, partial: object) => page.evaluate((p) => (window as any).shadingLab.viewer.set(p), partial);

/** Model-space point → readPixels coordinates (bottom row 0), with the page's own matrices. */
function project(g: Grab, p: number[]): [number, number] {
  const m = g.m.model, vp = g.m.viewProj;
  const w = [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  const c = [0, 1, 2, 3].map((r) => vp[r] * w[0] + vp[4 + r] * w[1] + vp[8 + r] * w[2] + vp[12 + r]);
  return [((c[0] / c[3] + 1) / 2) * g.width, ((c[1] / c[3] + 1) / 2) * g.height];
}

const near = (a: number[], b: number[], tol = 2) => a.every((v, i) => Math.abs(v - b[i]) <= tol);
const at = (g: Grab, [x, y]: [number, number]) => pixel(g, Math.floor(x), Math.floor(y));
const mid = (a: number[], b: number[], t = 0.5) => a.map((v, i) => v + (b[i] - v) * t);

const QUAD = 'OFF\n4 1 0\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n4 0 1 2 3\n';
const STYLE = 'bg=000000&wirecolor=ff00ff&colors=none&ks=0&light=0,0&cull=0';

async function loadText(page: Page, text: string, name: string) {
  await page.evaluate(async ([t, n]) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new TextEncoder().encode(t).buffer, n);
    await v.ready();
  }, [text, name]);
}

test('a quad face-on in overlay: its border is edge-coloured, its diagonal face-coloured', async ({ page }) => {
  await openApp(page, `model=cube&wire=overlay&wirewidth=2&${STYLE}`);
  await loadText(page, QUAD, 'quad.off');
  const g = await grab(page);
  const c = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]];
  const p = c.map((q) => q.map((v) => v)); // the quad is centred, so model = file coordinates
  for (let k = 0; k < 4; k++) {
    for (const t of [0.25, 0.5, 0.75]) {
      expect(at(g, project(g, mid(p[k], p[(k + 1) % 4], t))), `side ${k} at ${t}`).toEqual(EDGE);
    }
  }
  // both possible diagonals: neither is drawn
  for (const t of [0.3, 0.5, 0.7]) {
    for (const [a, b] of [[0, 2], [1, 3]]) {
      const px = at(g, project(g, mid(p[a], p[b], t)));
      expect(near(px, EDGE, 40)).toBe(false);
      expect(px[0]).toBeGreaterThan(100); // lit face
    }
  }
});

test('a cube in overlay hides its back edges; edges-only shows them, unless back edges are hidden', async ({ page }) => {
  await openApp(page, `model=cube&cam=35,25,4&wire=overlay&wirewidth=2&${STYLE}`);
  const g = await grab(page);
  // with the camera at yaw 35, pitch 25 the corner (-1,-1,-1) is the hidden one: its three edges are back edges
  const hidden = [-1, -1, -1];
  const backEdges = [[1, -1, -1], [-1, 1, -1], [-1, -1, 1]].map((o) => project(g, mid(hidden, o)));
  const frontEdge = project(g, mid([1, 1, 1], [-1, 1, 1]));
  for (const e of backEdges) expect(near(at(g, e), EDGE, 40)).toBe(false);
  expect(at(g, frontEdge)).toEqual(EDGE);

  await set(page, { wire: 'only' });
  const only = await grab(page);
  for (const e of backEdges) expect(at(only, e)).toEqual(EDGE);
  await set(page, { backedges: false });
  const hiddenLines = await grab(page);
  for (const e of backEdges) expect(at(hiddenLines, e)).toEqual(BG);
  expect(at(hiddenLines, frontEdge)).toEqual(EDGE);
});

for (const dpr of [1, 2]) {
  test.describe(`devicePixelRatio ${dpr}`, () => {
    test.use({ deviceScaleFactor: dpr });
    test(`width 1 vs 3: the edge is ${dpr} and ${3 * dpr} device pixels thick (1 and 3 CSS pixels)`, async ({ page }) => {
      await widths(page, dpr);
    });
  });
}

async function widths(page: Page, dpr: number): Promise<void> {
  await openApp(page, `model=cube&wire=only&${STYLE}`);
  await loadText(page, QUAD, 'quad.off');
  const thickness = async (w: number) => {
    await set(page, { wirewidth: w });
    const g = await grab(page);
    // across the bottom side, in the middle column
    const [x, y] = project(g, [0, -1, 0]);
    let n = 0;
    for (let yy = Math.floor(y) - 8; yy <= Math.floor(y) + 8; yy++) if (near(pixel(g, Math.floor(x), yy), EDGE, 2)) n++;
    return n;
  };
  expect(await thickness(1)).toBe(dpr);
  expect(await thickness(3)).toBe(3 * dpr);
}

test('no z-fighting: across a slowly rotating sphere every visible edge pixel stays edge-coloured', async ({ page }) => {
  await openApp(page, `model=sphere-colors&wire=overlay&wirewidth=2&${STYLE}`);
  const m = bundledMesh('sphere-colors');
  let checked = 0;
  for (let yaw = 0; yaw < 20; yaw += 2.5) {
    await set(page, { cam: [yaw, 10, 3] });
    const g = await grab(page);
    const eye = g.m.cameraPos;
    for (let e = 0; e < m.edges.length; e += 2) {
      const a = Array.from(m.positions.subarray(m.edges[e] * 3, m.edges[e] * 3 + 3));
      const b = Array.from(m.positions.subarray(m.edges[e + 1] * 3, m.edges[e + 1] * 3 + 3));
      const c = mid(a, b).map((v, i) => v - m.center[i]);
      // facing the camera clearly (the sphere is centred and of radius ~1 after normalisation)
      const len = Math.hypot(...c);
      const toEye = eye.map((v, i) => v - c[i] / m.radius);
      if ((c[0] * toEye[0] + c[1] * toEye[1] + c[2] * toEye[2]) / (len * Math.hypot(...toEye)) < 0.3) continue;
      expect(at(g, project(g, mid(a, b))), `yaw ${yaw} edge ${e / 2}`).toEqual(EDGE);
      checked++;
    }
  }
  expect(checked).toBeGreaterThan(2000);
});

test("the overlay over a file's colours: the frame shown lights each face as the CPU reference does", async ({ page }) => {
  // the overlay reads the vertices from textures; a file's colours become one the first time they
  // are shown, and that must not unbind the normals' texture from the frame that shows them
  await openApp(page, `model=cube-face-colors&cam=35,25,4&${BASE}&colors=file&wire=overlay&wirecolor=ff00ff`);
  const shown = () => page.locator('canvas').screenshot();
  const first = await shown();
  await page.evaluate(() => (window as any).shadingLab.viewer.render());
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(first.equals(await shown()), 'the first frame shown is the one drawn again').toBe(true);

  const g = await grab(page);
  const mesh = bundledMesh('cube-face-colors');
  const { scene, rc, mat } = setup(g, mesh);
  const all = samples(rc, g, 6);
  const faces = all.filter((s) => !near(pixel(g, s.x, s.y), EDGE, 0)); // the samples an edge does not cover
  expect(faces.length).toBeGreaterThan(0.9 * all.length);
  expect(faces.length).toBeGreaterThan(500);
  const w = worst(g, faces, (s) => phongShadingAt(rc, scene, mat, s.hit, undefined, interpolatedColor(mesh.fileColors!, scene, s.hit)));
  expect(w.max, w.at).toBeLessThanOrEqual(2);
});

// two quads sharing the edge y = 0, and two more sharing x = 0: edges through the view's centre,
// which falls on a pixel corner, where a line 1 (or 3) pixels wide has pixel centres on its sides
const GRID = `OFF\n9 4 0\n${[-1, 0, 1].flatMap((y) => [-1, 0, 1].map((x) => `${x} ${y} 0`)).join('\n')}\n4 0 1 4 3\n4 1 2 5 4\n4 3 4 7 6\n4 4 5 8 7\n`;

/** Lets the overlay draw every edge as a quad over the surface pass's, or the border's alone (see Renderer.edgeQuads). */
const overlayQuadEdges = (page: Page, n: number) => page.evaluate((k) => {
  const v = (window as any).shadingLab.viewer;
  v.renderer.overlayQuadEdges = k;
  v.render();
}, n);

const ways = [['overlay', 'surface pass'], ['overlay', 'surface pass and quads'], ['only', 'quads']] as const;
for (const [[wire, way], width] of ways.flatMap((w) => [1, 2, 3].map((n) => [w, n] as const))) {
  test(`edges along the pixel grid through the view's centre are whole and ${width} pixel${width > 1 ? 's' : ''} thick (wire ${wire}, ${way}, width ${width})`, async ({ page }) => {
    await openApp(page, `model=cube&wire=${wire}&wirewidth=${width}&${STYLE}`);
    await loadText(page, GRID, 'grid.off');
    // the grid's interior edges: in the surface pass alone, or with quads too (a small mesh's default)
    if (way === 'surface pass') await overlayQuadEdges(page, 0);
    const g = await grab(page);
    const [cx, cy] = project(g, [0, 0, 0]);
    // the case in question: the centre lines on pixel boundaries
    for (const c of [cx, cy]) expect(Math.abs(c - Math.round(c))).toBeLessThan(1e-3);
    const [x0, y0] = project(g, [-1, -1, 0]);
    const [x1, y1] = project(g, [1, 1, 0]);
    const counts = (along: 'row' | 'column') => {
      const out: number[] = [];
      const [from, to] = along === 'row' ? [x0, x1] : [y0, y1];
      for (let t = Math.ceil(from) + 4; t < Math.floor(to) - 4; t++) {
        // the edge at the centre line; skip where the other centre line crosses it
        if (Math.abs(t - (along === 'row' ? cx : cy)) < 4) continue;
        let n = 0;
        for (let d = -6; d <= 6; d++) {
          const px = along === 'row' ? pixel(g, t, Math.floor(cy) + d) : pixel(g, Math.floor(cx) + d, t);
          if (near(px, EDGE, 2)) n++;
        }
        out.push(n);
      }
      return out;
    };
    const horizontal = counts('row'), vertical = counts('column');
    expect(horizontal.length).toBeGreaterThan(100);
    expect(vertical.length).toBeGreaterThan(100);
    expect(horizontal.filter((n) => n !== width), `columns across y = 0 not ${width} edge pixels`).toEqual([]);
    expect(vertical.filter((n) => n !== width), `rows across x = 0 not ${width} edge pixels`).toEqual([]);
  });
}

// A face-on cube: its front face's four sides are the silhouette, with no face drawn beyond them.
for (const width of [1, 2, 3]) {
  test(`a face-on cube in overlay has its whole outline, ${width} pixel${width > 1 ? 's' : ''} thick, like its interior edges (width ${width})`, async ({ page }) => {
    await openApp(page, `model=cube&wire=overlay&wirewidth=${width}&${STYLE}`);
    const g = await grab(page);
    const [x0, y0] = project(g, [-1, -1, 1]);
    const [x1, y1] = project(g, [1, 1, 1]);
    expect(x1 - x0).toBeGreaterThan(200);
    // edge pixels across each side, along the rows (left and right sides) and columns (top and bottom)
    const across = (c: number, along: 'row' | 'column') => {
      const out: number[] = [];
      const [from, to] = along === 'row' ? [y0, y1] : [x0, x1];
      for (let t = Math.ceil(from) + 6; t < Math.floor(to) - 6; t++) {
        let n = 0;
        for (let d = -6; d <= 6; d++) if (near(along === 'row' ? pixel(g, Math.floor(c) + d, t) : pixel(g, t, Math.floor(c) + d), EDGE, 2)) n++;
        out.push(n);
      }
      return out;
    };
    for (const [name, c, along] of [['left', x0, 'row'], ['right', x1, 'row'], ['bottom', y0, 'column'], ['top', y1, 'column']] as const) {
      const counts = across(c, along);
      expect(counts.length).toBeGreaterThan(200);
      expect(counts.filter((n) => n !== width), `${name} side: not ${width} edge pixels`).toEqual([]);
    }
  });
}

test('edges alone move with the animated surface: each edge is drawn between its waved vertices', async ({ page }) => {
  const [time, amp, speed] = [0.3, 0.2, 0.5];
  // drawn still first: the edges' buffers are built without the normals, which the wave then adds
  await openApp(page, `model=sphere-low&wire=only&backedges=1&wirewidth=3&anim=0&time=${time}&amp=${amp}&speed=${speed}&${STYLE}`);
  await set(page, { anim: true });
  const g = await grab(page);
  const m = bundledMesh('sphere-low');
  // the wave of shaders/lib/wave.glsl, along each vertex's unit normal
  const still = (v: number) => Array.from(m.positions.subarray(v * 3, v * 3 + 3)) as V3;
  const waved = (v: number) => wave(still(v), Array.from(m.normals.subarray(v * 3, v * 3 + 3)) as V3, { amp, speed, time, radius: m.radius });
  const edges = Array.from({ length: m.edges.length / 2 }, (_, e) => [m.edges[2 * e], m.edges[2 * e + 1]]);
  const onEdge = (pos: (v: number) => number[]) => edges.filter(([a, b]) => near(at(g, project(g, mid(pos(a), pos(b)))), EDGE, 2)).length;
  expect(edges.length).toBe(120);
  // every waved edge's middle is an edge pixel; the still edges' middles mostly are not (the test can tell)
  expect(onEdge(waved)).toBe(edges.length);
  expect(onEdge(still)).toBeLessThan(0.6 * edges.length);
});

test("edges alone on an animated cube at a crease angle: each edge is drawn between its corners moved along their diagonals, as the surface's copies of them are", async ({ page }) => {
  const [time, amp, speed] = [0.3, 0.2, 0.5];
  await openApp(page, `model=cube&crease=30&wire=only&backedges=1&wirewidth=3&anim=1&time=${time}&amp=${amp}&speed=${speed}&cam=35,25,4&${STYLE}`);
  const g = await grab(page);
  const m = bundledMesh('cube'); // (the 8 corners as loaded: the polygon edges index them)
  // the wave along each corner's diagonal, the normal over its three faces, by hand
  const moved = (along: (p: V3) => V3) => (v: number) => {
    const p = Array.from(m.positions.subarray(v * 3, v * 3 + 3)) as V3;
    return wave(p, along(p), { amp, speed, time, radius: m.radius });
  };
  const edges = Array.from({ length: m.edges.length / 2 }, (_, e) => [m.edges[2 * e], m.edges[2 * e + 1]]);
  const onEdge = (pos: (v: number) => number[]) => edges.filter(([a, b]) => near(at(g, project(g, mid(pos(a), pos(b)))), EDGE, 2)).length;
  expect(edges.length).toBe(12);
  expect(onEdge(moved((p) => p))).toBe(12);
  // along one of each corner's face normals instead (the crease's own normal of its first copy): most middles miss
  expect(onEdge(moved((p) => [p[0], 0, 0]))).toBeLessThan(9);
});
