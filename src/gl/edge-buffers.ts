import { EDGE_LOCATION } from './locations';

/** Texture width for vertex data fetched by index (height grows with the vertex count). */
const TEX_WIDTH = 2048;

/**
 * The wireframe's GPU side: the polygon edges as a per-instance (a, b) attribute, and the positions
 * in a float texture the edge shader fetches by index. One instanced draw of 6 vertices per edge.
 */
export class EdgeBuffers {
  readonly count: number;
  private readonly vao: WebGLVertexArrayObject;
  private readonly buffer: WebGLBuffer;
  readonly positions: WebGLTexture;
  private disposed = false;

  constructor(private readonly gl: WebGL2RenderingContext, positions: Float32Array, edges: Uint32Array) {
    this.count = edges.length / 2;
    this.vao = gl.createVertexArray()!;
    gl.bindVertexArray(this.vao);
    this.buffer = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, edges, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(EDGE_LOCATION);
    gl.vertexAttribIPointer(EDGE_LOCATION, 2, gl.UNSIGNED_INT, 0, 0);
    gl.vertexAttribDivisor(EDGE_LOCATION, 1);
    gl.bindVertexArray(null);

    const nv = positions.length / 3;
    const w = Math.min(TEX_WIDTH, Math.max(1, nv));
    const h = Math.max(1, Math.ceil(nv / w));
    const texels = new Float32Array(w * h * 3);
    texels.set(positions);
    this.positions = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, this.positions);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB32F, w, h, 0, gl.RGB, gl.FLOAT, texels);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /** Binds the VAO and the position texture on unit 0; the caller draws 6 vertices × count instances. */
  bind(): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.positions);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.gl.deleteBuffer(this.buffer);
    this.gl.deleteTexture(this.positions);
    this.gl.deleteVertexArray(this.vao);
  }
}
