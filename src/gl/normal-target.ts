import { MAKE_UNIT } from './data-texture';

/** The texture unit lighting once a pixel reads the normals from (see NormalTarget). */
export const NORMAL_BUFFER_UNIT = 8;

/**
 * What the normals' texels are cleared to: no pair of 16-bit signed normalised numbers packs to it
 * (shaders/pixel-lighting.frag.glsl tests for the same value).
 */
export const NO_SURFACE = 0x80008000;

/**
 * Lighting once a pixel's first pass draws into this, the size of the drawing buffer: a normal a
 * pixel in one 32-bit unsigned texel (two 16-bit numbers, see shaders/lib/octahedral.glsl), and a
 * 24-bit depth, 8 bytes a pixel (6 MB at 1024x768).
 */
export class NormalTarget {
  readonly normals: WebGLTexture;
  readonly fb: WebGLFramebuffer;
  private readonly depth: WebGLRenderbuffer;

  constructor(private readonly gl: WebGL2RenderingContext, readonly width: number, readonly height: number) {
    this.normals = gl.createTexture()!;
    gl.activeTexture(gl.TEXTURE0 + MAKE_UNIT); // (unbinds none of a draw's textures)
    gl.bindTexture(gl.TEXTURE_2D, this.normals);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.R32UI, width, height);
    // an integer texture is incomplete with a filter that blends: it would read as zero
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.activeTexture(gl.TEXTURE0);
    this.depth = gl.createRenderbuffer()!;
    gl.bindRenderbuffer(gl.RENDERBUFFER, this.depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
    this.fb = gl.createFramebuffer()!;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.normals, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, this.depth);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  get bytes(): number {
    return this.width * this.height * 8;
  }

  dispose(): void {
    const gl = this.gl;
    gl.deleteFramebuffer(this.fb);
    gl.deleteTexture(this.normals);
    gl.deleteRenderbuffer(this.depth);
  }
}
