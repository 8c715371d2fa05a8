import { MAKE_UNIT } from './data-texture';

/** The texture unit a translucent surface's pass reads the last layer's depth from (edges use 0 and 1, the overlay 3 to 5). */
export const PEEL_DEPTH_UNIT = 2;
/** The unit the composite pass reads a layer (or the layers so far) from. */
export const COMPOSITE_UNIT = 6;

/**
 * The images of depth peeling (Everitt's, front to back), the size of the drawing buffer: two depth
 * textures taking turns (the layer being drawn writes one and is tested against the other, the
 * last layer's), the layer's colour, and the layers so far, put one under the other. 32-bit float
 * depth, so a fragment of the last layer compares equal to the depth it stored and is peeled.
 */
export class PeelTargets {
  readonly depth: [WebGLTexture, WebGLTexture];
  readonly layer: WebGLTexture;
  readonly accum: WebGLTexture;
  /** The layer's colour with depth[0], and with depth[1]. */
  readonly layerFb: [WebGLFramebuffer, WebGLFramebuffer];
  readonly accumFb: WebGLFramebuffer;

  constructor(private readonly gl: WebGL2RenderingContext, readonly width: number, readonly height: number) {
    this.depth = [this.texture(gl.DEPTH_COMPONENT32F), this.texture(gl.DEPTH_COMPONENT32F)];
    this.layer = this.texture(gl.RGBA8);
    this.accum = this.texture(gl.RGBA8);
    this.layerFb = [this.framebuffer(this.layer, this.depth[0]), this.framebuffer(this.layer, this.depth[1])];
    this.accumFb = this.framebuffer(this.accum, null);
  }

  private texture(format: number): WebGLTexture {
    const gl = this.gl;
    const t = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + MAKE_UNIT); // (unbinds none of a draw's textures)
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texStorage2D(gl.TEXTURE_2D, 1, format, this.width, this.height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.activeTexture(gl.TEXTURE0);
    return t;
  }

  private framebuffer(color: WebGLTexture, depth: WebGLTexture | null): WebGLFramebuffer {
    const gl = this.gl;
    const fb = gl.createFramebuffer()!;
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, 0);
    if (depth) gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depth, 0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return fb;
  }

  dispose(): void {
    const gl = this.gl;
    for (const fb of [...this.layerFb, this.accumFb]) gl.deleteFramebuffer(fb);
    for (const t of [...this.depth, this.layer, this.accum]) gl.deleteTexture(t);
  }
}
