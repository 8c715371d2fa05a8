import { describe, expect, it } from 'vitest';
import { vec3, vec4 } from 'gl-matrix';
import { defaultSettings } from '../../src/settings';
import { eyeRayMatrix, frameMatrices } from '../../src/camera/orbit';
import { wrapDegrees } from '../../src/camera/controls';

describe('eye ray (e per fragment from its pixel)', () => {
  // world points projected forward with viewProj to window coordinates: E·(x, y, 1) must point
  // from each point towards the eye, whatever the point's depth
  const cases = [
    { cam: [0, 0, 3], viewport: [0, 0, 1024, 768] },
    { cam: [35, -20, 2.2], viewport: [512, 0, 512, 384] }, // a pane of the compare layout
    { cam: [-120, 60, 5], viewport: [10, 300, 300, 700] }, // portrait, offset
  ] as const;
  for (const { cam, viewport } of cases) {
    it(`cam ${cam.join(',')}, viewport ${viewport.join(',')}`, () => {
      const [vx, vy, vw, vh] = viewport;
      const s = { ...defaultSettings(), cam: [...cam] as [number, number, number], scale: [1.4, 0.7, 1] as [number, number, number] };
      const m = frameMatrices(s, { center: [0.3, -0.2, 0.1], radius: 2 }, vw / vh);
      const E = eyeRayMatrix(m, vx, vy, vw, vh);
      let checked = 0;
      for (const p of [[0, 0, 0], [0.9, 0.1, -0.3], [-0.5, 0.6, 0.7], [0.2, -0.95, 0.1], [1.3, 0.4, -0.6]] as const) {
        const clip = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], m.viewProj);
        if (clip[3] <= 0) continue;
        const x = vx + ((clip[0] / clip[3] + 1) / 2) * vw;
        const y = vy + ((clip[1] / clip[3] + 1) / 2) * vh;
        const e = vec3.normalize(vec3.create(), [E[0] * x + E[3] * y + E[6], E[1] * x + E[4] * y + E[7], E[2] * x + E[5] * y + E[8]]);
        const want = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), m.cameraPos, p as unknown as vec3));
        for (let i = 0; i < 3; i++) expect(e[i]).toBeCloseTo(want[i], 5);
        checked++;
      }
      expect(checked).toBeGreaterThanOrEqual(4);
    });
  }
});

describe('the normal matrix under a uniform scale', () => {
  // the shaders skip it there (NORMAL_MATRIX = 0, src/shading/variants.ts): that is right only while
  // it turns no direction, that is, while it is a positive multiple of the identity
  // (the camera plays no part in it: the model matrix is made from the scale and the mesh's bounds)
  const meshes = [
    { center: [0, 0, 0], radius: 1 },
    { center: [0.3, -0.2, 0.1], radius: 2 },
    { center: [-40, 12, 7.5], radius: 0.01 },
  ];
  for (const normals of ['correct', 'naive'] as const) {
    for (const bounds of meshes) {
      it(`${normals} normals, bounds at ${bounds.center.join(',')} radius ${bounds.radius}`, () => {
        for (const scale of [[1, 1, 1], [2.5, 2.5, 2.5], [0.3, 0.3, 0.3]] as [number, number, number][]) {
          const s = { ...defaultSettings(), scale, normals };
          const { normalMatrix: n } = frameMatrices(s, bounds, 4 / 3);
          expect(n[0]).toBeGreaterThan(0);
          for (let i = 0; i < 9; i++) expect(n[i]).toBeCloseTo(i % 4 === 0 ? n[0] : 0, 12);
        }
      });
    }
  }
});

describe('clip planes', () => {
  // (for a camera outside it) the farthest a drawn point can be from the origin, by the settings' meaning: the unit sphere
  // scaled, the wave's crest amp radii beyond it (before the scale), the normals' tips beyond that
  const cases = [
    { anim: false, amp: 0.05, normallines: false, scale: [1, 1, 1], cam: [0, 0, 3] },
    { anim: true, amp: 0.05, normallines: false, scale: [1, 1, 1], cam: [0, 0, 3] }, // the defaults, animated
    { anim: true, amp: 0.5, normallines: true, scale: [1.5, 0.5, 1], cam: [30, 40, 3] },
    { anim: false, amp: 0.2, normallines: true, scale: [0.5, 0.5, 0.5], cam: [-90, 10, 1.2] },
    { anim: true, amp: 0.1, normallines: true, probe: true, scale: [1, 1, 1], cam: [40, 15, 3] }, // the probe's vectors reach farther
  ] as const;
  for (const c of cases) {
    it(`keep every drawn point between them: ${JSON.stringify(c)}`, () => {
      const s = { ...defaultSettings(), ...c, scale: [...c.scale] as [number, number, number], cam: [...c.cam] as [number, number, number] };
      const m = frameMatrices(s, { center: [0, 0, 0], radius: 1 }, 4 / 3);
      const r = Math.max(...c.scale) * (1 + (c.anim ? c.amp : 0)) + ('probe' in c && c.probe ? 0.35 : c.normallines ? 0.15 : 0);
      let nearest = Infinity;
      for (let i = 0; i <= 36; i++)
        for (let j = 0; j < 72; j++) {
          const th = (Math.PI * i) / 36, ph = (2 * Math.PI * j) / 72;
          const p = vec4.transformMat4(vec4.create(), [r * Math.sin(th) * Math.cos(ph), r * Math.cos(th), r * Math.sin(th) * Math.sin(ph), 1], m.viewProj);
          expect(p[2], `(${th}, ${ph})`).toBeGreaterThan(-p[3]);
          expect(p[2]).toBeLessThan(p[3]);
          nearest = Math.min(nearest, (p[2] / p[3] + 1) / 2);
        }
      // and not much more: the near plane is close to the nearest point (depth precision)
      expect(nearest).toBeLessThan(0.05);
    });
  }
});

describe("the pointer orbit's yaw, wrapped", () => {
  it('stays in (−180, 180] and gives the same camera as the angle it wraps', () => {
    for (const a of [0, 180, -180, 181, -181, 359.5, 360, 725.25, -3601, 1e5 + 0.5]) {
      const w = wrapDegrees(a);
      expect(w).toBeGreaterThan(-180);
      expect(w).toBeLessThanOrEqual(180);
      expect(Math.abs(w - a) % 360).toBeCloseTo(0, 6);
      const m = (yaw: number) => frameMatrices({ ...defaultSettings(), cam: [yaw, 20, 3] }, { center: [0, 0, 0], radius: 1 }, 1).view;
      const [mw, ma] = [m(w), m(a)];
      for (let i = 0; i < 16; i++) expect(mw[i]).toBeCloseTo(ma[i], 6);
    }
  });
});
