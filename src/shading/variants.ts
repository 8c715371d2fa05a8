import type { Settings } from '../settings';
import type { Defines } from './assemble';

/** Every 0/1 flag the surface shaders know, always defined (tested with #if, never #ifdef). */
export const SURFACE_FLAGS = [
  'GOURAUD', 'FLAT', 'FACET', 'BLINN', 'TOON', 'COLOR_NORMAL', 'ANIMATE', 'DEBUG_NORMAL', 'DEBUG_LIGHT', 'DEBUG_VIEW', 'WIRE',
] as const;

type VariantSettings = Pick<Settings, 'shading' | 'specular' | 'toon' | 'colors' | 'anim' | 'debug' | 'wire'>;

const bit = (b: boolean): 0 | 1 => (b ? 1 : 0);

/** Settings → the surface program's defines. Uniform-only settings (terms, N, headlight) are not here. */
export function surfaceDefines(s: VariantSettings): Defines {
  return {
    GOURAUD: bit(s.shading === 'gouraud'),
    FLAT: bit(s.shading === 'flat'),
    FACET: bit(s.shading === 'facet'),
    BLINN: bit(s.specular === 'blinn'),
    TOON: bit(s.toon > 0),
    COLOR_NORMAL: bit(s.colors === 'normal'),
    ANIMATE: bit(s.anim),
    DEBUG_NORMAL: bit(s.debug === 'normal'),
    DEBUG_LIGHT: bit(s.debug === 'light'),
    DEBUG_VIEW: bit(s.debug === 'view'),
    // the overlay wireframe is drawn inside the surface pass (edges alone use the edge program)
    WIRE: bit(s.wire === 'overlay'),
  };
}

/** Every define combination the UI can reach (for the "every variant links" test). */
export function allSurfaceVariants(): Defines[] {
  const out: Defines[] = [];
  for (const shading of ['gouraud', 'phong', 'flat', 'facet'] as const)
    for (const specular of ['phong', 'blinn'] as const)
      for (const toon of [0, 3])
        for (const colors of ['file', 'normal'] as const)
          for (const anim of [false, true])
            for (const debug of ['none', 'normal', 'light', 'view'] as const)
              for (const wire of ['off', 'overlay'] as const)
                out.push(surfaceDefines({ shading, specular, toon, colors, anim, debug, wire }));
  return out;
}
