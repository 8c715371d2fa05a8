import { dataTexture } from './data-texture';

/**
 * The vertex normals drawn as lines (shaders/normals.vert.glsl): the positions and the normals of
 * the mesh's vertices as RGB32F textures that the shader fetches from gl_VertexID, one drawArrays of
 * 6 vertices a normal. Built the first time they are shown.
 */
export class NormalLineBuffers {
  readonly count: number;
  private readonly vao: WebGLVertexArrayObject;
  private readonly positions: WebGLTexture;
  private readonly normals: WebGLTexture;
  private disposed = false;

  constructor(private readonly gl: WebGL2RenderingContext, positions: Float32Array, normals: Float32Array) {
    this.count = positions.length / 3;
    this.vao = gl.createVertexArray()!; // empty: WebGL2 still wants one bound
    this.positions = dataTexture(gl, positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    this.normals = dataTexture(gl, normals, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
  }

  /** Binds the empty VAO, the positions on unit 0 and the normals on unit 1; the caller draws 6 × count vertices. */
  bind(): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.positions);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, this.normals);
    gl.activeTexture(gl.TEXTURE0);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.gl.deleteTexture(this.positions);
    this.gl.deleteTexture(this.normals);
    this.gl.deleteVertexArray(this.vao);
  }
}
