import { zeroed } from '../mem/zeroed';

/**
 * Normals as 10:10:10:2 signed normalised integers (gl.INT_2_10_10_10_REV): 4 bytes a vertex instead
 * of 12, with a step of 1/511 per component (under 0.1° of direction). The float normals are snapped
 * to exactly what the GPU will decode, so the CPU side (and the tests' CPU reference) sees the same
 * normals as the shaders.
 */
const S = 511;

function snorm(v: number): number {
  return Math.round(Math.max(-1, Math.min(1, v)) * S);
}

/** The 10:10:10:2 words of unit normals; snaps `n` in place to what those words decode to. */
export function packAndQuantizeNormals(n: Float32Array): Int32Array {
  const out = zeroed(Int32Array, n.length / 3);
  for (let i = 0; i < out.length; i++) {
    const x = snorm(n[i * 3]), y = snorm(n[i * 3 + 1]), z = snorm(n[i * 3 + 2]);
    n[i * 3] = x / S;
    n[i * 3 + 1] = y / S;
    n[i * 3 + 2] = z / S;
    out[i] = (x & 1023) | ((y & 1023) << 10) | ((z & 1023) << 20);
  }
  return out;
}

/** One unit normal's 10:10:10:2 word (the loop above, for one: that loop runs on every load, kept free of calls). */
export function packNormal(x: number, y: number, z: number): number {
  return (snorm(x) & 1023) | ((snorm(y) & 1023) << 10) | ((snorm(z) & 1023) << 20);
}

/** What the GPU decodes a 10:10:10:2 word to, written at `out[at..at+2]`. */
export function unpackNormal(word: number, out: Float32Array, at: number): void {
  out[at] = ((word << 22) >> 22) / S;
  out[at + 1] = ((word << 12) >> 22) / S;
  out[at + 2] = ((word << 2) >> 22) / S;
}
