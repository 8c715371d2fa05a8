import { describe, expect, it } from 'vitest';
import { defaultSettings, type Settings } from '../../src/settings';
import { describeView } from '../../src/ui/description';

const s = (p: Partial<Settings> = {}): Settings => ({ ...defaultSettings(), ...p });

describe('the view in words (a screen reader reads it as the canvas\'s description)', () => {
  it('names the model, the shading and its highlight, the light, and what else is on', () => {
    expect(describeView(s(), { name: 'bunny', triangles: 6966 })).toBe(
      'bunny: 6,966 triangles; Phong shading (per fragment), Phong highlight, shininess 32; light from azimuth 35°, elevation 30°.',
    );
    expect(describeView(s({ shading: 'gouraud', specular: 'blinn', toon: 3, term: 'specular', headlight: true, wire: 'overlay', layout: 'terms', anim: true }), { name: 'cube.off', triangles: 12 })).toBe(
      "cube.off: 12 triangles; Gouraud shading (per vertex), Blinn-Phong highlight, shininess 32, toon with 3 levels, the specular term alone; light from azimuth 35°, elevation 30° (headlight: in the camera's axes); edges drawn over the faces; terms layout: ambient, diffuse, specular and total side by side; a wave runs along the normals (Space pauses it).",
    );
  });
  it('leaves out what does not apply: no light where nothing is lit, no model before one loads', () => {
    expect(describeView(s({ shading: 'unlit', toon: 4, wire: 'only', layout: 'compare', panes: ['gouraud', 'phong'], anim: true, time: 2 }), null)).toBe(
      'no model yet; no lighting; edges alone; compare layout: gouraud, phong; a wave along the normals, paused.',
    );
  });
});
