import type { Defines } from './assemble';

/**
 * Lighting once a pixel: a view of a mesh of many small triangles is lit in two passes (see the
 * renderer's drawLitPerPixel): the surface stores its normal at each pixel, then the lab's formula
 * runs once at each pixel. Lit per fragment, the formula runs for every fragment of a 2x2 block a
 * triangle touches, and where triangles are about a pixel or smaller, as a million are at 1024x768,
 * most of those blocks hold one or two of the triangle's pixels: the formula then runs several
 * times a pixel. The image is the same to within 1/255 (the normal is stored in 32 bits, see
 * shaders/lib/octahedral.glsl).
 */

/**
 * From how many triangles a pixel of the view a view is lit that way (a 1024x768 view: 393,216
 * triangles). Under SwiftShader it pays from somewhere between 0.13 and 0.32 (bench/RESULTS.md,
 * "Lighting once a pixel"): this leaves a margin.
 */
export const PIXEL_LIGHTING_FROM = 0.5;

/**
 * Whether a view is lit once a pixel: a per-fragment Phong variant (its defines) with nothing the
 * two passes leave out: no vertex colours (the second pass knows the normal alone), no translucency,
 * no overlaid edges, no normals drawn as lines nor antialiasing (they need the surface's depth or
 * samples in the image), and enough triangles for its pixels (`from`: triangles a pixel).
 */
export function litPerPixel(d: Defines, o: { triangles: number; pixels: number; from: number; normalLines: boolean; antialiased: boolean }): boolean {
  const perFragmentPhong = !d.GOURAUD && !d.FLAT && !d.UNLIT && !d.FACET && !d.DEBUG_NORMAL && !d.DEBUG_LIGHT && !d.DEBUG_VIEW;
  const nothingElse = !d.VERTEX_COLOR && !d.ALPHA && !d.WIRE && !o.normalLines && !o.antialiased;
  return perFragmentPhong && nothingElse && o.triangles > 0 && o.triangles >= o.pixels * o.from;
}

/** The second pass's defines: the lobe, the bands and the albedo of the surface variant's. */
export function pixelLightingDefines(d: Defines): Defines {
  return { BLINN: d.BLINN ?? 0, TOON: d.TOON ?? 0, COLOR_NORMAL: d.COLOR_NORMAL ?? 0, VERTEX_COLOR: 0 };
}
