/**
 * Normals as 10:10:10:2 signed normalised integers (gl.INT_2_10_10_10_REV): 4 bytes a vertex instead
 * of 12, with a step of 1/511 per component (under 0.1° of direction). quantizeNormals snaps the
 * float normals to exactly what the GPU will decode, so the CPU side (and the tests' CPU reference)
 * sees the same normals as the shaders.
 */
const S = 511;

function snorm(v: number): number {
  return Math.round(Math.max(-1, Math.min(1, v)) * S);
}

/** The 10:10:10:2 words of unit normals. */
export function packNormals(n: Float32Array): Int32Array {
  const out = new Int32Array(n.length / 3);
  for (let i = 0; i < out.length; i++) {
    const x = snorm(n[i * 3]) & 1023, y = snorm(n[i * 3 + 1]) & 1023, z = snorm(n[i * 3 + 2]) & 1023;
    out[i] = x | (y << 10) | (z << 20);
  }
  return out;
}

/** In place: each component becomes the value a 10-bit snorm decodes to. */
export function quantizeNormals(n: Float32Array): void {
  for (let i = 0; i < n.length; i++) n[i] = snorm(n[i]) / S;
}

/** Both in one pass (a million vertices: one loop instead of two): packs, and snaps `n` in place. */
export function packAndQuantizeNormals(n: Float32Array): Int32Array {
  const out = new Int32Array(n.length / 3);
  for (let i = 0; i < out.length; i++) {
    const x = snorm(n[i * 3]), y = snorm(n[i * 3 + 1]), z = snorm(n[i * 3 + 2]);
    n[i * 3] = x / S;
    n[i * 3 + 1] = y / S;
    n[i * 3 + 2] = z / S;
    out[i] = (x & 1023) | ((y & 1023) << 10) | ((z & 1023) << 20);
  }
  return out;
}
