import { describe, expect, it } from 'vitest';
import { vec4 } from 'gl-matrix';
import { defaultSettings, type Settings } from '../../src/settings';
import { frameMatrices } from '../../src/camera/orbit';
import { autoCullSide, whyHiddenFacesDrawn } from '../../src/shading/auto-cull';

const sphere = { sealed: true, volumeSign: 1 };
const insideOut = { sealed: true, volumeSign: -1 };
const set = (p: Partial<Settings>): Settings => ({ ...defaultSettings(), ...p });

/**
 * Independently of the rule's own arithmetic: whether every point of the ball that holds the scaled
 * model (its unit sphere scaled by the model scale lies within a radius of the largest factor) is
 * beyond the near plane, by projecting points of its sphere (clip z > −w).
 */
function sphereBeyondNear(s: Settings): boolean {
  const m = frameMatrices(s, { center: [0, 0, 0], radius: 1 }, 1);
  const r = Math.max(...s.scale);
  for (let i = 0; i <= 24; i++)
    for (let j = 0; j < 48; j++) {
      const th = (Math.PI * i) / 24, ph = (2 * Math.PI * j) / 48;
      const p = vec4.fromValues(r * Math.sin(th) * Math.cos(ph), r * Math.cos(th), r * Math.sin(th) * Math.sin(ph), 1);
      vec4.transformMat4(p, p, m.viewProj);
      if (p[2] <= -p[3]) return false;
    }
  return true;
}

describe('automatic culling of a sealed surface (autoCullSide) and the panel\'s words for it', () => {
  it('culls the side the winding hides: back faces for a mesh wound counter-clockwise, front faces for one wound inside out', () => {
    expect(autoCullSide(set({}), sphere, false)).toBe('back');
    expect(autoCullSide(set({}), insideOut, false)).toBe('front');
    expect(whyHiddenFacesDrawn(set({}), sphere, false)).toBeNull();
  });

  it('culls nothing of an open surface, a flat one, a translucent or animated view, or under the lab\'s own culling', () => {
    expect(autoCullSide(set({}), { sealed: false, volumeSign: 1 }, false)).toBeNull();
    expect(autoCullSide(set({}), { sealed: true, volumeSign: 0 }, false)).toBeNull();
    expect(autoCullSide(set({}), sphere, true)).toBeNull();
    expect(autoCullSide(set({ anim: true }), sphere, false)).toBeNull();
    expect(autoCullSide(set({ cull: true }), sphere, false)).toBeNull();
    expect(whyHiddenFacesDrawn(set({}), { sealed: true, volumeSign: 0 }, false)).toBe('no volume');
    expect(whyHiddenFacesDrawn(set({}), sphere, true)).toBe('translucent');
    expect(whyHiddenFacesDrawn(set({ anim: true }), insideOut, false)).toBe('animated');
    // an open surface has no hidden faces to speak of; the lab's culling takes the back faces itself
    expect(whyHiddenFacesDrawn(set({}), { sealed: false, volumeSign: 1 }, false)).toBeNull();
    expect(whyHiddenFacesDrawn(set({ cull: true }), sphere, false)).toBeNull();
  });

  it('culls only while the whole model is beyond the near plane, by projecting its bounding sphere', () => {
    let inside = 0;
    for (const distance of [1.01, 1.05, 1.2, 1.5, 2, 3, 6])
      for (const scale of [[1, 1, 1], [1.5, 1.5, 1.5], [0.5, 2, 1], [3, 0.25, 0.25]] as [number, number, number][])
        for (const cam of [[0, 0, distance], [40, -30, distance]] as [number, number, number][]) {
          const s = set({ cam, scale });
          const beyond = sphereBeyondNear(s);
          if (!beyond) inside++;
          // culled only where the projection agrees (the rule keeps a 1% margin, so it may decline a few more)
          if (autoCullSide(s, sphere, false) !== null) expect(beyond, JSON.stringify({ cam, scale })).toBe(true);
          if (beyond && autoCullSide(s, sphere, false) === null) expect(distance / Math.max(...scale), JSON.stringify({ cam, scale })).toBeLessThan(1.02);
          expect(whyHiddenFacesDrawn(s, sphere, false)).toBe(autoCullSide(s, sphere, false) === null ? 'camera inside' : null);
        }
    expect(inside).toBeGreaterThan(4); // the sweep has cameras inside too
  });
});
