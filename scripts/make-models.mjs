// Writes the generated models of public/models/ (run: node scripts/make-models.mjs). The bunny is
// copied from the corpus; see public/models/README.md for sources and licences.
import { writeFileSync, copyFileSync } from 'node:fs';
import { icosphere, toOff } from './icosphere.mjs';

const dir = new URL('../public/models/', import.meta.url);
const write = (name, text) => writeFileSync(new URL(name, dir), text);

const cube = {
  v: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]],
  f: [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]],
};
write('cube.off', toOff(cube, { comment: 'unit cube, 6 quads, counter-clockwise seen from outside' }));
write('cube-face-colors.off', toOff(cube, {
  comment: 'cube with one RGB colour per face (ints 0..255, as OpenSCAD and MeshLab write them)',
  faceExtra: (_f, i) => ['230 57 70', '42 157 143', '233 196 106', '38 70 83', '244 162 97', '131 56 236'][i],
}));
write('sphere-low.off', toOff(icosphere(1), { comment: 'icosphere, 80 triangles: Gouraud and Phong differ at the highlight' }));
write('sphere.off', toOff(icosphere(5), { comment: 'icosphere, 20480 triangles: Gouraud and Phong agree' }));
write('sphere-colors.off', toOff(icosphere(3), {
  header: 'COFF',
  comment: 'icosphere, 1280 triangles, RGBA float vertex colours from the position',
  vertexExtra: (p) => [...p.map((x) => ((x + 1) / 2).toFixed(3)), '1'].join(' '),
}));

// a torus of quads (the OFF polygons are quads: wireframe shows 4 sides, never the diagonal)
const R = 1, r = 0.4, nu = 48, nv = 24;
const torus = { v: [], f: [] };
for (let i = 0; i < nu; i++) {
  for (let j = 0; j < nv; j++) {
    const u = (i / nu) * 2 * Math.PI, w = (j / nv) * 2 * Math.PI;
    // in the XY plane, so the default camera on +Z sees the hole
    torus.v.push([(R + r * Math.cos(w)) * Math.cos(u), (R + r * Math.cos(w)) * Math.sin(u), r * Math.sin(w)]);
    const a = i * nv + j, b = ((i + 1) % nu) * nv + j, c = ((i + 1) % nu) * nv + ((j + 1) % nv), d = i * nv + ((j + 1) % nv);
    torus.f.push([a, b, c, d]); // counter-clockwise seen from outside
  }
}
write('torus-quads.off', toOff(torus, { comment: `torus of ${nu * nv} quads` }));

copyFileSync(new URL('../../shared/off/corpus/libigl_bunny.off', import.meta.url), new URL('bunny.off', dir));
