import type { Settings } from '../settings';
import type { Defines } from './assemble';

/** Every 0/1 flag the surface shaders know, always defined (tested with #if, never #ifdef). */
export const SURFACE_FLAGS = ['GOURAUD'] as const;

/** Settings → the surface program's defines. */
export function surfaceDefines(s: Pick<Settings, 'shading'>): Defines {
  return { GOURAUD: s.shading === 'gouraud' ? 1 : 0 };
}

/** Every define combination the UI can reach (for the "every variant links" test). */
export function allSurfaceVariants(): Defines[] {
  const out: Defines[] = [];
  for (let m = 0; m < 1 << SURFACE_FLAGS.length; m++) {
    const d: Defines = {};
    SURFACE_FLAGS.forEach((f, i) => (d[f] = ((m >> i) & 1) as 0 | 1));
    out.push(d);
  }
  return out;
}
