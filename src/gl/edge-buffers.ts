import { dataTexture } from './data-texture';

/**
 * The wireframe's GPU side: the polygon edges (two vertex indices per texel, RG32UI) and the
 * positions (RGB32F) as textures that the edge shader fetches from gl_VertexID: one drawArrays of
 * 6 vertices per edge, no attributes, no instancing.
 */
export class EdgeBuffers {
  readonly count: number;
  private readonly vao: WebGLVertexArrayObject;
  private readonly edges: WebGLTexture;
  private readonly positions: WebGLTexture;
  private disposed = false;

  constructor(private readonly gl: WebGL2RenderingContext, positions: Float32Array, edges: Uint32Array) {
    this.count = edges.length / 2;
    this.vao = gl.createVertexArray()!; // empty: WebGL2 still wants one bound
    this.positions = dataTexture(gl, positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    this.edges = dataTexture(gl, edges, 2, gl.RG32UI, gl.RG_INTEGER, gl.UNSIGNED_INT);
  }

  /** Binds the empty VAO, the positions on unit 0 and the edges on unit 1; the caller draws 6 × count vertices. */
  bind(): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.positions);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, this.edges);
    gl.activeTexture(gl.TEXTURE0);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.gl.deleteTexture(this.positions);
    this.gl.deleteTexture(this.edges);
    this.gl.deleteVertexArray(this.vao);
  }
}
