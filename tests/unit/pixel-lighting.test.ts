import { describe, expect, it } from 'vitest';
import { vec4 } from 'gl-matrix';
import { defaultSettings, type Settings } from '../../src/settings';
import { frameMatrices, modelScreenRect } from '../../src/camera/orbit';
import { surfaceDefines } from '../../src/shading/variants';
import { litPerPixel, pixelLightingDefines } from '../../src/shading/pixel-lighting';
import { lcg } from './random-off';

describe('the part of a view the model can cover (modelScreenRect)', () => {
  // the model in its unit sphere, scaled, pushed out by the wave: the points it can reach
  const reachOf = (s: Settings) => Math.max(...s.scale) * (1 + (s.anim ? s.amp : 0));
  const unit = { center: [0, 0, 0], radius: 1 };

  it('holds every point of the model\'s sphere seen in the view, and no more than a few pixels around its outline', () => {
    const rand = lcg(7);
    for (let k = 0; k < 200; k++) {
      const s: Settings = {
        ...defaultSettings(),
        cam: [rand() * 360 - 180, rand() * 178 - 89, 1.2 + rand() * 10],
        scale: [0.3 + rand() * 2, 0.3 + rand() * 2, 0.3 + rand() * 2],
        anim: rand() < 0.5,
        amp: rand() * 0.3,
      };
      const [x, y, w, h] = k % 2 ? [0, 0, 1024, 768] : [300, 301, 300, 300];
      const m = frameMatrices(s, unit, w / h);
      const r = modelScreenRect(s, m.proj, x, y, w, h);
      const R = reachOf(s);
      if (s.cam[2] <= R) {
        expect(r).toEqual({ x, y, w, h }); // the eye inside: all of it
        continue;
      }
      let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
      for (let i = 0; i < 2000; i++) {
        // a point of the sphere of radius R about the origin (the model lies inside it)
        const z = rand() * 2 - 1, a = rand() * 2 * Math.PI, q = Math.sqrt(1 - z * z);
        const c = vec4.transformMat4(vec4.create(), [R * q * Math.cos(a), R * q * Math.sin(a), R * z, 1], m.viewProj);
        if (c[3] <= 0) continue;
        const px = x + ((c[0] / c[3] + 1) / 2) * w, py = y + ((c[1] / c[3] + 1) / 2) * h;
        if (px < x || px > x + w || py < y || py > y + h) continue; // outside the view: not drawn
        x0 = Math.min(x0, px); x1 = Math.max(x1, px); y0 = Math.min(y0, py); y1 = Math.max(y1, py);
      }
      if (x0 === Infinity) continue;
      const where = JSON.stringify(s);
      expect(x0, where).toBeGreaterThanOrEqual(r.x);
      expect(x1, where).toBeLessThanOrEqual(r.x + r.w);
      expect(y0, where).toBeGreaterThanOrEqual(r.y);
      expect(y1, where).toBeLessThanOrEqual(r.y + r.h);
      // tight: the sampled points come within a few pixels of each side the outline does not pass
      // (of the view's width, 2000 points on the sphere leave up to about 1% between them and it)
      const slack = 3 + w / 100;
      if (r.x > x) expect(x0 - r.x, where).toBeLessThan(slack);
      if (r.x + r.w < x + w) expect(r.x + r.w - x1, where).toBeLessThan(slack);
      if (r.y > y) expect(y0 - r.y, where).toBeLessThan(slack);
      if (r.y + r.h < y + h) expect(r.y + r.h - y1, where).toBeLessThan(slack);
      expect(r.x >= x && r.y >= y && r.x + r.w <= x + w && r.y + r.h <= y + h).toBe(true);
    }
  });

  it('is about a third of a 1024x768 view for the model seen whole at the default distance', () => {
    const s = defaultSettings();
    const r = modelScreenRect(s, frameMatrices(s, unit, 1024 / 768).proj, 0, 0, 1024, 768);
    // the outline's radius: tan(asin(1/3)) over tan(22.5°), times half the view's height
    const radius = (Math.tan(Math.asin(1 / 3)) / Math.tan(Math.PI / 8)) * 384;
    expect(Math.abs(r.w - 2 * radius)).toBeLessThan(5);
    expect(Math.abs(r.h - 2 * radius)).toBeLessThan(5);
    expect(r.x + r.w / 2).toBeCloseTo(512, 0);
    expect((r.w * r.h) / (1024 * 768)).toBeGreaterThan(0.5);
    expect((r.w * r.h) / (1024 * 768)).toBeLessThan(0.6);
  });
});

describe('which views are lit once a pixel (litPerPixel)', () => {
  const base = { triangles: 1_000_000, pixels: 1024 * 768, from: 0.5, normalLines: false, antialiased: false };
  const d = (o: Partial<Settings> = {}, fileColors = false) => surfaceDefines({ ...defaultSettings(), ...o }, fileColors, false);

  it('per-fragment Phong, Blinn-Phong and toon, lit on both sides, scaled, waved, coloured by the normal', () => {
    for (const o of [{}, { specular: 'blinn' }, { toon: 4 }, { twoside: true }, { scale: [1, 2, 1] }, { anim: true }, { colors: 'normal' }, { colors: 'file' }] as Partial<Settings>[]) {
      expect(litPerPixel(d(o), base), JSON.stringify(o)).toBe(true);
    }
  });

  it('not what its second pass cannot draw, nor with too few triangles for the view', () => {
    const no: Partial<Settings>[] = [
      { shading: 'gouraud' }, { shading: 'flat' }, { shading: 'facet' }, { shading: 'unlit' },
      { debug: 'normal' }, { debug: 'light' }, { debug: 'view' }, { wire: 'overlay' }, { colors: 'noise' },
    ];
    for (const o of no) expect(litPerPixel(d(o), base), JSON.stringify(o)).toBe(false);
    expect(litPerPixel(d({ colors: 'file' }, true), base)).toBe(false); // the file's colours
    expect(litPerPixel(surfaceDefines({ ...defaultSettings(), alpha: true, colors: 'file' }, true, true), base)).toBe(false);
    expect(litPerPixel(d(), { ...base, normalLines: true })).toBe(false);
    expect(litPerPixel(d(), { ...base, antialiased: true })).toBe(false);
    expect(litPerPixel(d(), { ...base, triangles: 393_215 })).toBe(false);
    expect(litPerPixel(d(), { ...base, triangles: 393_216 })).toBe(true);
    expect(litPerPixel(d(), { ...base, triangles: 0, from: 0 })).toBe(false); // a point cloud
  });

  it('its second pass takes the lobe, the bands and the albedo of the variant, and no vertex colour', () => {
    expect(pixelLightingDefines(d({ specular: 'blinn', toon: 3, colors: 'normal' }))).toEqual({ BLINN: 1, TOON: 1, COLOR_NORMAL: 1, VERTEX_COLOR: 0 });
    expect(pixelLightingDefines(d())).toEqual({ BLINN: 0, TOON: 0, COLOR_NORMAL: 0, VERTEX_COLOR: 0 });
  });
});
