/** Texture width for data fetched by index (height grows with the count). */
export const DATA_TEX_WIDTH = 2048;

export type TexData = Float32Array | Uint32Array | Uint8Array;

/**
 * An array as a texture that shaders read at texel (index mod width, index div width), through
 * dataTexel (shaders/lib/data-texel.glsl: a mask and a shift, width being a power of two): no
 * filtering, rows of DATA_TEX_WIDTH texels, padded to a full last row. It is made on the active
 * texture unit, whose 2D binding it leaves empty: make textures before binding a draw's.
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
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.texImage2D(gl.TEXTURE_2D, 0, internal, w, h, 0, format, type, texels);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return t;
}
