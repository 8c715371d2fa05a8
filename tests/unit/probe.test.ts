import { describe, expect, it } from 'vitest';
import { parseOff } from '../../src/off/parse-off';
import { prepareMesh } from '../../src/mesh/mesh-data';
import { frameMatrices } from '../../src/camera/orbit';
import { defaultSettings, type Settings } from '../../src/settings';
import { pickPoint, probeValues } from '../../src/shading/probe';
import { fittedFont, probeBoxCorner, probeBoxPlace, probeText } from '../../src/ui/probe-box';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { RayCaster, waved as wave, type V3 } from '../reference/cpu-phong';

// one triangle in the z = 0 plane, wound counter-clockwise seen from +z (where the camera starts)
const triangle = (order: string) => prepareMesh(parseOff(new TextEncoder().encode(`OFF\n3 1 0\n-1 -1 0\n1 -1 0\n0 1 0\n3 ${order}\n`)));

describe('the probe', () => {
  const s = (p: Partial<Settings> = {}): Settings => ({ ...defaultSettings(), colors: 'none', ...p });
  it('picks the point under the pointer, with its barycentric weights; the lab\'s culling hides a face seen from behind', () => {
    const front = triangle('0 1 2'), back = triangle('0 2 1');
    const m = frameMatrices(s(), front, 1);
    const hit = pickPoint(front, m, s(), 0, 0, 0)!;
    expect(hit.triangle).toBe(0);
    expect(hit.bary.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 9);
    expect(hit.bary.every((w) => w > 0)).toBe(true);
    expect(pickPoint(front, m, s(), 0, 0.99, 0.99)).toBeNull(); // beside the triangle
    expect(pickPoint(back, m, s(), 0, 0, 0)).not.toBeNull();
    expect(pickPoint(back, m, s({ cull: true }), 0, 0, 0)).toBeNull();
    expect(pickPoint(front, m, s({ cull: true }), 0, 0, 0)).not.toBeNull();
  });

  it('animated: picks the triangle the waved surface puts under the pointer, as a ray against the waved triangles does (the test reference)', () => {
    const mesh = prepareMesh(parseOff(readFileSync(join(__dirname, '../../public/models/sphere.off'))));
    const set = s({ anim: true, amp: 0.2, speed: 0.5, scale: [1.3, 0.8, 1] });
    const time = 0.7;
    const [W, H] = [200, 150];
    const m = frameMatrices(set, mesh, W / H);
    // the wave of shaders/lib/wave.glsl, written out (tests/reference): along the unit normal
    const waved = Float64Array.from(mesh.positions);
    for (let i = 0; i < mesh.positions.length; i += 3) {
      const at = (a: ArrayLike<number>): V3 => [a[i], a[i + 1], a[i + 2]];
      waved.set(wave(at(mesh.positions), at(mesh.normals), { ...set, time, radius: mesh.radius }), i);
    }
    const scene = (positions: ArrayLike<number>) => ({ positions, normals: mesh.normals, indices: mesh.indices, model: m.model, normalMatrix: m.normalMatrix, viewProj: m.viewProj, cameraPos: [m.cameraPos[0], m.cameraPos[1], m.cameraPos[2]] as [number, number, number], lightDir: [0, 0, -1] as [number, number, number], width: W, height: H });
    const rc = new RayCaster(scene(waved)), still = new RayCaster(scene(mesh.positions));
    let hits = 0, moved = 0;
    for (let y = 5; y < H; y += 13) {
      for (let x = 5; x < W; x += 17) {
        const want = rc.cast(x, y);
        const got = pickPoint(mesh, m, set, time, ((x + 0.5) / W) * 2 - 1, ((y + 0.5) / H) * 2 - 1);
        expect(got?.triangle, `pixel ${x},${y}`).toBe(want?.triangle);
        if (!want || !got) continue;
        hits++;
        for (let k = 0; k < 3; k++) expect(got.bary[k]).toBeCloseTo(want.bary[k], 4);
        if (still.cast(x, y)?.triangle !== want.triangle) moved++;
      }
    }
    expect(hits).toBeGreaterThan(40);
    expect(moved).toBeGreaterThan(10); // the wave moves what is under the pointer: the test can tell
  });

  it('evaluates the formula with the light and eye straight in front: ambient + diffuse + the full highlight', () => {
    const mesh = triangle('0 1 2');
    const set = s({ light: [0, 0], ka: 0.1, kd: 0.6, ks: 0.3 });
    const m = frameMatrices(set, mesh, 1);
    const v = probeValues(mesh, set, m, pickPoint(mesh, m, set, 0, 0, 0)!, 0)!;
    expect(v.here.n[2]).toBeCloseTo(1, 3); // facing +z
    expect(v.here.cosLight).toBeCloseTo(1, 3);
    expect(v.here.ambient[0]).toBeCloseTo(0.1, 6);
    expect(v.here.diffuse[0]).toBeCloseTo(0.6, 3);
    // r·e is 1 only on the axis; the pick at the view's centre is on it
    expect(v.here.specular[0]).toBeCloseTo(0.3, 2);
    expect(v.shown[0]).toBeCloseTo(1, 2);
    expect(v.how).toBe('fragment');
    // from behind (the camera and the light turned round), one-sided lighting lights the face with
    // its winding's normal, away from both: the ambient term alone; two-sided lights it as in front
    const behind = { ...set, cam: [180, 0, 3] as [number, number, number], light: [180, 0] as [number, number] };
    const mb = frameMatrices(behind, mesh, 1);
    const vb = probeValues(mesh, behind, mb, pickPoint(mesh, mb, behind, 0, 0, 0)!, 0)!;
    expect(vb.behind).toBe(true);
    expect(vb.here.diffuse[0]).toBe(0);
    const two = { ...behind, twoside: true };
    const vt = probeValues(mesh, two, frameMatrices(two, mesh, 1), vb.point, 0)!;
    expect(vt.here.diffuse[0]).toBeCloseTo(0.6, 3);
  });

  it('says it in words: the vectors, the terms, and what the pixel shows', () => {
    const mesh = triangle('0 1 2');
    const set = s({ light: [0, 0], shading: 'gouraud' });
    const m = frameMatrices(set, mesh, 1);
    const text = probeText(probeValues(mesh, set, m, pickPoint(mesh, m, set, 0, 0, 0)!, 0)!, set);
    for (const words of ['n  = (', '−l = (', 'e  = (', 'r  = (', 'ρa·La', 'ρd·Ld·max(−n·l, 0)', 'ρs·Ls·max(r·e, 0)^32', 'corner 3: Lf', "pixel: Gouraud: the corners' Lf interpolated → rgb("]) {
      expect(text).toContain(words);
    }
  });
  it("puts its box in the first corner that leaves the probed pane in sight, else one that leaves the point", () => {
    const view = { w: 900, h: 600 }, box = { w: 280, h: 150 };
    // a 3x2 grid of 300x300 panes, labelled: the box goes below the labels
    const pane = (col: number, row: number) => ({ x: col * 300, y: row * 300, w: 300, h: 300 });
    expect(probeBoxCorner(view, box, pane(1, 0), [{ x: 450, y: 150 }], true)).toEqual({ x: 8, y: 36 }); // top left: over the first pane only
    expect(probeBoxCorner(view, box, pane(0, 0), [{ x: 150, y: 150 }], true)).toEqual({ x: 612, y: 36 }); // top right
    // the middle top pane with a wider box: both top corners reach into it; bottom right does not
    expect(probeBoxCorner(view, { w: 420, h: 150 }, pane(1, 0), [{ x: 450, y: 150 }], true)).toEqual({ x: 472, y: 410 }); // (above the help button)
    // the single view: every corner is over the pane, so the first that leaves the point (and its marker) clear
    const all = { x: 0, y: 0, w: 900, h: 600 };
    expect(probeBoxCorner(view, box, all, [{ x: 450, y: 300 }], false)).toEqual({ x: 8, y: 8 });
    expect(probeBoxCorner(view, box, all, [{ x: 100, y: 100 }], false)).toEqual({ x: 612, y: 8 });
    expect(probeBoxCorner(view, box, all, [{ x: 295, y: 100 }], false)).toEqual({ x: 612, y: 8 }); // 7 px beyond the box: the marker's room counts
    expect(probeBoxCorner(view, box, all, [{ x: 305, y: 100 }], false)).toEqual({ x: 8, y: 8 });
    // the point clear of the top left, but one of its vectors reaching under it: top right
    expect(probeBoxCorner(view, box, all, [{ x: 400, y: 300 }, { x: 450, y: 250 }, { x: 200, y: 100 }], false)).toEqual({ x: 612, y: 8 });
    // a view smaller than the box: the top left, never off the view's left or top
    expect(probeBoxCorner({ w: 200, h: 100 }, box, { x: 0, y: 0, w: 200, h: 100 }, [{ x: 100, y: 50 }], false)).toEqual({ x: 8, y: 8 });
  });
  it('moves its box out from under what floats over the view (a narrow viewer\'s panel button), and says when every corner hides the point', () => {
    const view = { w: 390, h: 844 }, all = { x: 0, y: 0, w: 390, h: 844 };
    const button = { x: 290, y: 8, w: 92, h: 32 };
    // a box of the view's width: the top left is under the button, so it goes below it (4 px gap)
    expect(probeBoxCorner(view, { w: 374, h: 150 }, all, [{ x: 200, y: 500 }], false, [button])).toEqual({ x: 8, y: 44 });
    // a box that ends before the button stays where it was
    expect(probeBoxCorner(view, { w: 270, h: 150 }, all, [{ x: 200, y: 500 }], false, [button])).toEqual({ x: 8, y: 8 });
    // the point below the button: the moved top corners would hide it, so the bottom right
    expect(probeBoxCorner(view, { w: 374, h: 150 }, all, [{ x: 200, y: 100 }], false, [button])).toEqual({ x: 8, y: 654 });
    // a panel opened over most of the view, which no corner clears: the corners as they are
    const open = { x: 112, y: 8, w: 270, h: 828 };
    expect(probeBoxCorner(view, { w: 374, h: 150 }, all, [{ x: 200, y: 500 }], false, [open])).toEqual({ x: 8, y: 8 });
    // a small view where every corner hides the point: the one that hides least of it, said
    const small = { w: 480, h: 300 };
    const place = probeBoxPlace(small, { w: 400, h: 200 }, { x: 0, y: 0, w: 480, h: 300 }, [{ x: 240, y: 100 }, { x: 260, y: 60 }], false);
    expect(place).toEqual({ x: 72, y: 60, hides: true }); // bottom right: it covers the point's room from y 60 (top left: from y 48)
    expect(probeBoxPlace(small, { w: 200, h: 100 }, { x: 0, y: 0, w: 480, h: 300 }, [{ x: 240, y: 150 }], false).hides).toBe(false);
  });
  it('fits its font to a narrow view, in quarter pixels, never below the smallest', () => {
    expect(fittedFont(400, 11, 500, 7)).toBe(11);
    expect(fittedFont(440, 11, 374, 7)).toBe(9.25); // 11 · 374 / 440 = 9.35, down to the quarter below: it fits
    expect(fittedFont(1000, 11, 374, 7)).toBe(7);
  });
});
