/** Texture width for data fetched by index (height grows with the count). */
const TEX_WIDTH = 2048;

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
    this.positions = this.texture(positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    this.edges = this.texture(edges, 2, gl.RG32UI, gl.RG_INTEGER, gl.UNSIGNED_INT);
  }

  private texture(data: Float32Array | Uint32Array, comps: number, internal: number, format: number, type: number): WebGLTexture {
    const gl = this.gl;
    const n = data.length / comps;
    const w = Math.min(TEX_WIDTH, Math.max(1, n));
    const h = Math.max(1, Math.ceil(n / w));
    let texels = data;
    if (w * h * comps !== data.length) {
      texels = new (data.constructor as Float32ArrayConstructor | Uint32ArrayConstructor)(w * h * comps);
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
