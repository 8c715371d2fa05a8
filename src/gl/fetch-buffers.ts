import { dataTexture } from './data-texture';

/**
 * Data that a shader fetches from gl_VertexID alone, with no vertex attributes: the edges (their two
 * vertex indices, RG32UI, and the positions) and the normals drawn as lines (the positions and the
 * normals, RGB32F, and for the faces' normals the triangles, RGB32UI), each drawn as 6 vertices (a screen-space quad) per item by one plain drawArrays
 * call (instancing is slow under SwiftShader: one draw per instance). Built on first use.
 */
export class FetchBuffers {
  private readonly vao: WebGLVertexArrayObject;
  private disposed = false;

  private constructor(private readonly gl: WebGL2RenderingContext, readonly count: number, private readonly textures: WebGLTexture[]) {
    this.vao = gl.createVertexArray()!; // empty: WebGL2 still wants one bound
  }

  /**
   * The polygon edges: positions on unit 0, the edges' vertex pairs on unit 1, and where given the
   * normals, which the animation's wave moves the vertices along, on unit 2 (shaders/edge.vert.glsl).
   */
  static edges(gl: WebGL2RenderingContext, positions: Float32Array, edges: Uint32Array, normals?: Float32Array): FetchBuffers {
    return new FetchBuffers(gl, edges.length / 2, [
      dataTexture(gl, positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT),
      dataTexture(gl, edges, 2, gl.RG32UI, gl.RG_INTEGER, gl.UNSIGNED_INT),
      ...(normals ? [dataTexture(gl, normals, 3, gl.RGB32F, gl.RGB, gl.FLOAT)] : []),
    ]);
  }

  /** Edges built with their normals (see edges), which can be drawn animated. */
  get waves(): boolean {
    return this.textures.length > 2;
  }

  /**
   * The vertex normals as lines: positions on unit 0, normals on unit 1, and on unit 2 the
   * directions the wave moves the vertices, where they are not the normals (shaders/normals.vert.glsl).
   */
  static normalLines(gl: WebGL2RenderingContext, positions: Float32Array, normals: Float32Array, wave?: Float32Array): FetchBuffers {
    const n = dataTexture(gl, normals, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    return new FetchBuffers(gl, positions.length / 3, [dataTexture(gl, positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT), n, wave ? dataTexture(gl, wave, 3, gl.RGB32F, gl.RGB, gl.FLOAT) : n]);
  }

  /** The faces' normals as lines: positions on unit 0, the directions the wave moves the vertices on unit 1, each triangle's three vertex indices on unit 2. */
  static faceNormalLines(gl: WebGL2RenderingContext, positions: Float32Array, normals: Float32Array, indices: Uint32Array): FetchBuffers {
    return new FetchBuffers(gl, indices.length / 3, [
      dataTexture(gl, positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT),
      dataTexture(gl, normals, 3, gl.RGB32F, gl.RGB, gl.FLOAT),
      dataTexture(gl, indices, 3, gl.RGB32UI, gl.RGB_INTEGER, gl.UNSIGNED_INT),
    ]);
  }

  /** Binds the empty VAO and the textures on units 0, 1, …; the caller draws 6 × count vertices. */
  bind(): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    this.textures.forEach((t, unit) => {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, t);
    });
    gl.activeTexture(gl.TEXTURE0);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const t of new Set(this.textures)) this.gl.deleteTexture(t);
    this.gl.deleteVertexArray(this.vao);
  }
}
