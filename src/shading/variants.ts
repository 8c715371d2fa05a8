import type { Settings } from '../settings';
import { variantKey, type Defines } from './assemble';

/** Every 0/1 flag the surface shaders know, always defined (tested with #if, never #ifdef). */
export const SURFACE_FLAGS = [
  'GOURAUD', 'FLAT', 'FACET', 'UNLIT', 'BLINN', 'TOON', 'VERTEX_COLOR', 'COLOR_NORMAL', 'ANIMATE', 'DEBUG_NORMAL', 'DEBUG_LIGHT', 'DEBUG_VIEW', 'WIRE',
  'NORMAL_MATRIX', 'TWO_SIDED', 'ALPHA',
] as const;

type VariantSettings = Pick<Settings, 'shading' | 'specular' | 'toon' | 'colors' | 'anim' | 'debug' | 'wire'> & { scale: readonly number[]; twoside?: boolean; alpha?: boolean };

const bit = (b: boolean): 0 | 1 => (b ? 1 : 0);

/**
 * Settings → the surface program's defines. Uniform-only settings (terms, N, headlight) are not here.
 * `fileColors`: whether the mesh has colours of its own; without them (or with `colors=none`) the
 * albedo is white and no colour is passed from vertex to fragment. `fileAlpha`: whether any of them
 * is less than opaque (see blendsAlpha).
 */
export function surfaceDefines(s: VariantSettings, fileColors = true, fileAlpha = true): Defines {
  const unlit = s.shading === 'unlit';
  // the vertex normal is read by every variant but these two (facet shading takes its normal from
  // the position's derivatives; unlit shows no normal unless it colours by it)
  const vertexNormal = s.shading !== 'facet' && !(unlit && s.colors !== 'normal');
  return {
    GOURAUD: bit(s.shading === 'gouraud'),
    FLAT: bit(s.shading === 'flat'),
    FACET: bit(s.shading === 'facet'),
    UNLIT: bit(unlit),
    // no lighting, no lobe and no bands: one unlit program whatever these say
    BLINN: bit(s.specular === 'blinn' && !unlit),
    TOON: bit(s.toon > 0 && !unlit),
    // a face seen from behind lit with its normal turned round: nothing to turn where nothing is lit,
    // nor in the views of l and e, which show no normal
    TWO_SIDED: bit(!!s.twoside && !unlit && s.debug !== 'light' && s.debug !== 'view'),
    VERTEX_COLOR: bit((s.colors === 'file' && fileColors) || s.colors === 'noise'),
    COLOR_NORMAL: bit(s.colors === 'normal'),
    ALPHA: bit(blendsAlpha(s, fileColors, fileAlpha)),
    ANIMATE: bit(s.anim),
    DEBUG_NORMAL: bit(s.debug === 'normal'),
    DEBUG_LIGHT: bit(s.debug === 'light'),
    DEBUG_VIEW: bit(s.debug === 'view'),
    // the overlay wireframe is drawn inside the surface pass (edges alone use the edge program)
    WIRE: bit(s.wire === 'overlay'),
    // Normals through the normal matrix only where the scale is not uniform. The model matrix is a
    // translation and a scale (src/camera/orbit.ts: the camera orbits, the model never turns; a
    // unit test in tests/unit/camera.test.ts holds it to that), so under a uniform scale it turns
    // no direction and the mesh's normals are already the world's: the vertex stage passes them on
    // as they are, a 3x3 product and a normalisation fewer a vertex.
    NORMAL_MATRIX: bit(vertexNormal && !isUniformScale(s.scale)),
  };
}

/**
 * Whether faces are blended by the alpha of the file's colours: transparency is on, the colours are
 * the file's, some of them are less than opaque (else blending would change nothing and cost a
 * second pass), and the view shows a surface (the views of n, l and e show vectors).
 */
export function blendsAlpha(s: Pick<VariantSettings, 'colors' | 'debug' | 'alpha'>, fileColors: boolean, fileAlpha: boolean): boolean {
  return !!s.alpha && s.colors === 'file' && fileColors && fileAlpha && s.debug === 'none';
}

/** blendsAlpha for a mesh known by its stats (the panel's and the probe's words): whether the view as set shows it translucent. */
export function showsTranslucent(s: Pick<VariantSettings, 'colors' | 'debug' | 'alpha'>, stats: { colors: string; minAlpha: number }): boolean {
  return blendsAlpha(s, stats.colors !== 'none', stats.minAlpha < 1);
}

/** Whether a model scale scales every axis alike (its normal matrix is then a multiple of the identity). */
export function isUniformScale(scale: readonly number[]): boolean {
  return scale[0] === scale[1] && scale[1] === scale[2];
}

/** Every define combination the UI can reach (for the "every variant links" test). */
export function allSurfaceVariants(): Defines[] {
  const out = new Map<string, Defines>();
  for (const shading of ['gouraud', 'phong', 'flat', 'facet', 'unlit'] as const)
    for (const specular of ['phong', 'blinn'] as const)
      for (const toon of [0, 3])
        for (const colors of ['none', 'file', 'normal'] as const)
          for (const anim of [false, true])
            for (const debug of ['none', 'normal', 'light', 'view'] as const)
              for (const wire of ['off', 'overlay'] as const)
                for (const scale of [[1, 1, 1], [1, 2, 1]])
                  for (const twoside of [false, true])
                    for (const alpha of [false, true]) {
                      const d = surfaceDefines({ shading, specular, toon, colors, anim, debug, wire, scale, twoside, alpha });
                      out.set(variantKey(d), d);
                    }
  return [...out.values()];
}
