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
