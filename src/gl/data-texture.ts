/** Texture width for data fetched by index (height grows with the count). */
export const DATA_TEX_WIDTH = 2048;

export type TexData = Float32Array | Uint32Array | Uint8Array;

/** The unit textures are made on, which no draw samples (edges use 0 and 1, the overlay 3 to 5, depth peeling 2 and 6). */
export const MAKE_UNIT = 7;

/**
 * An array as a texture that shaders read at texel (index mod width, index div width), through
 * dataTexel (shaders/lib/data-texel.glsl: a mask and a shift, width being a power of two): no
 * filtering, rows of DATA_TEX_WIDTH texels, padded to a full last row. It is made on a texture
 * unit of its own (MAKE_UNIT), so making one between a draw's bindings unbinds none of them; the
 * active unit is TEXTURE0 afterwards, as every binder in src/gl/ leaves it.
 */
export function dataTexture(gl: WebGL2RenderingContext, data: TexData, comps: number, internal: number, format: number, type: number): WebGLTexture {
  const n = data.length / comps;
  const w = Math.min(DATA_TEX_WIDTH, Math.max(1, n));
  const h = Math.max(1, Math.ceil(n / w));
  let texels = data;
  if (w * h * comps !== data.length) {
    texels = new (data.constructor as { new (n: number): TexData })(w * h * comps);
    texels.set(data);
  }
  const t = gl.createTexture()!;
  gl.activeTexture(gl.TEXTURE0 + MAKE_UNIT);
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.texImage2D(gl.TEXTURE_2D, 0, internal, w, h, 0, format, type, texels);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.activeTexture(gl.TEXTURE0);
  return t;
}
