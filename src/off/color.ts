import { CMAP, CMAP_SIZE } from './cmap';
import type { WarningSet } from './off-mesh';

/** The spec's default for faces left uncoloured when other faces have a colour. */
export const DEFAULT_FACE_GREY = 0.666;

/**
 * Writes an RGBA 0..1 colour from `n` numbers (3 or 4) at out[o..o+3], by SPEC.md row 13:
 * a token written as a float means 0..1; all-integer colours are 0..255 when any is > 1,
 * otherwise (only 0s and 1s) they are taken as 0..1 like Geomview does. 3 numbers: alpha 1.
 * A `nan` among them makes no colour: `fallback` (grey level, alpha 1) is written and the result
 * is false, for the caller's warning. Out of range (`inf` too) is clamped.
 */
export function writeRgba(v: ArrayLike<number>, n: number, anyFloat: boolean, out: Float32Array, o: number, fallback: number): boolean {
  let scale = 1;
  for (let i = 0; i < n; i++) {
    if (Number.isNaN(v[i])) {
      out[o] = out[o + 1] = out[o + 2] = fallback;
      out[o + 3] = 1;
      return false;
    }
    if (!anyFloat && v[i] > 1) scale = 1 / 255;
  }
  for (let i = 0; i < 3; i++) out[o + i] = clamp01(v[i] * scale);
  out[o + 3] = n >= 4 ? clamp01(v[3] * scale) : 1;
  return true;
}

/** Geomview colormap entry; false when the index is out of range. */
export function writeColormap(index: number, out: Float32Array, o: number): boolean {
  if (!Number.isInteger(index) || index < 0 || index >= CMAP_SIZE) return false;
  for (let i = 0; i < 4; i++) out[o + i] = CMAP[index * 4 + i];
  return true;
}

export function writeGrey(out: Float32Array, o: number): void {
  out[o] = out[o + 1] = out[o + 2] = DEFAULT_FACE_GREY;
  out[o + 3] = 1;
}

function clamp01(x: number): number {
  return x < 0 ? 0 : x > 1 ? 1 : x;
}

/** The warnings for a colour writeRgba could not make. */
export function nanVertexColour(line: number, warnings: WarningSet): void {
  warnings.add('nanvcolor', line, (c) => `${c} vertex colours with nan components: white used`);
}

export function nanFaceColour(line: number, warnings: WarningSet): void {
  warnings.add('nanfcolor', line, (c) => `${c} face colours with nan components: grey used`);
}
