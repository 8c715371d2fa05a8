/** The vertex normals drawn as lines (`normallines`): their colour, and the longest they are (world units). */
export const NORMAL_LINE_COLOR: [number, number, number] = [0.2, 0.8, 1];
export const NORMAL_LINE_MAX = 0.15;

/**
 * Their length in world units (the model's radius is 1 before its scale): about the spacing of
 * `vertices` points spread over a unit sphere, so that a dense mesh does not vanish under them, and
 * at most NORMAL_LINE_MAX.
 */
export function normalLineLength(vertices: number): number {
  return Math.min(NORMAL_LINE_MAX, Math.sqrt((4 * Math.PI) / Math.max(1, vertices)));
}
