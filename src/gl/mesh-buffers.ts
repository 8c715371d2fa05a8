import { greyToRgba, meshNoise, type MeshData, type MeshSizes } from '../mesh/mesh-data';
import type { ColorSource } from '../settings';
import { COLOR_LOCATION, NORMAL_LOCATION, POSITION_LOCATION, WAVE_LOCATION } from './locations';

/** A new buffer of `bytes` zeros (the GPU side clears it), left bound to `target`. */
function emptyBuffer(gl: WebGL2RenderingContext, target: number, bytes: number): WebGLBuffer {
  const b = gl.createBuffer()!;
  gl.bindBuffer(target, b);
  gl.bufferData(target, bytes, gl.STATIC_DRAW);
  return b;
}

/**
 * GPU buffers made, empty, before their mesh is here, from the sizes a file's counts announce:
 * the GPU side clears a new buffer's memory when it is made (for SwiftShader, 20 MB cost about
 * 75 ms), and while the file downloads that costs the first frame nothing. MeshBuffers takes the
 * one of each target and size it needs; what it does not take is deleted.
 */
export class ReservedBuffers {
  private readonly list: { target: number; bytes: number; buffer: WebGLBuffer }[] = [];

  constructor(private readonly gl: WebGL2RenderingContext, sizes: MeshSizes) {
    const v = sizes.vertices;
    // positions, packed normals, vertex colours (as MeshBuffers lays them out), triangle indices
    const wanted: [number, number][] = [[gl.ARRAY_BUFFER, v * 12], [gl.ARRAY_BUFFER, v * 4], [gl.ELEMENT_ARRAY_BUFFER, sizes.triangles * 12]];
    if (sizes.vertexColors) wanted.push([gl.ARRAY_BUFFER, v * 4]);
    for (const [target, bytes] of wanted) {
      if (bytes === 0) continue;
      gl.bindVertexArray(null); // an element buffer bound here must not land in a VAO
      this.list.push({ target, bytes, buffer: emptyBuffer(gl, target, bytes) });
    }
  }

  /** A reserved buffer of this target and size, or null. */
  take(target: number, bytes: number): WebGLBuffer | null {
    const i = this.list.findIndex((r) => r.target === target && r.bytes === bytes);
    return i < 0 ? null : this.list.splice(i, 1)[0].buffer;
  }

  dispose(): void {
    for (const r of this.list.splice(0)) this.gl.deleteBuffer(r.buffer);
  }
}

/**
 * The mesh on the GPU: one VAO over positions, normals and the colour streams and a triangle index
 * buffer (the wireframe has its own, FetchBuffers). Switching the colour source only re-points
 * attribute 2; the noise colours are uploaded the first time they are shown, then kept.
 */
export class MeshBuffers {
  readonly triangleCount: number;
  readonly vertexCount: number;
  private readonly gl: WebGL2RenderingContext;
  private readonly vao: WebGLVertexArrayObject;
  private readonly buffers: WebGLBuffer[] = [];
  private readonly fileColors: WebGLBuffer | null;
  private noise: WebGLBuffer | null = null;
  private mesh: MeshData;
  private readonly normals: WebGLBuffer;
  /** Bytes uploaded for the surface (positions, normals, colours, indices), for the memory figure. */
  bytes = 0;
  /** How many of its buffers were made before the mesh came (ReservedBuffers). */
  reusedBuffers = 0;
  private colorSource: ColorSource | null = null;
  private disposed = false;

  constructor(gl: WebGL2RenderingContext, mesh: MeshData, private readonly reserved: ReservedBuffers | null = null) {
    this.gl = gl;
    this.vao = gl.createVertexArray()!;
    gl.bindVertexArray(this.vao);
    this.attribute(POSITION_LOCATION, mesh.positions, 3, gl.FLOAT, false);
    // 4 bytes a normal instead of 12: the surface fits in 20 bytes a triangle
    this.normals = this.attribute(NORMAL_LOCATION, mesh.packedNormals, 4, gl.INT_2_10_10_10_REV, true);
    // the wave's directions: a buffer of their own where a crease angle split vertices, else the normals'
    if (mesh.packedWaveNormals) this.attribute(WAVE_LOCATION, mesh.packedWaveNormals, 4, gl.INT_2_10_10_10_REV, true);
    else {
      gl.enableVertexAttribArray(WAVE_LOCATION);
      gl.vertexAttribPointer(WAVE_LOCATION, 4, gl.INT_2_10_10_10_REV, true, 0, 0); // (the normals' buffer is bound)
    }
    this.fileColors = mesh.fileColors ? this.buffer(gl.ARRAY_BUFFER, mesh.fileColors) : null;
    this.mesh = mesh; // the noise colours are made and uploaded on first use: most views never show them
    this.buffer(gl.ELEMENT_ARRAY_BUFFER, mesh.indices); // stays bound to the VAO
    gl.bindVertexArray(null);
    this.triangleCount = mesh.indices.length / 3;
    this.vertexCount = mesh.positions.length / 3;
  }

  /** Polygon edges of the mesh (0 until a worker load has found them). */
  get edgeCount(): number {
    return this.mesh.edges.length / 2;
  }

  /** Uploads still to do: a buffer's bytes, sent in slices by upload(). */
  private readonly queue: { target: number; buffer: WebGLBuffer; data: Uint8Array; sent: number }[] = [];

  /** Allocates the buffer now; its bytes go in slices (upload), so no single task copies them all. */
  private buffer(target: number, data: ArrayBufferView): WebGLBuffer {
    const gl = this.gl;
    const reserved = this.reserved?.take(target, data.byteLength) ?? null;
    if (reserved) this.reusedBuffers++;
    const b = reserved ?? emptyBuffer(gl, target, data.byteLength);
    gl.bindBuffer(target, b);
    this.queue.push({ target, buffer: b, data: new Uint8Array(data.buffer, data.byteOffset, data.byteLength), sent: 0 });
    this.buffers.push(b);
    this.bytes += data.byteLength;
    return b;
  }

  /**
   * Sends up to `budget` bytes of what is not on the GPU yet (all of it by default); true once
   * everything is. The browser copies each slice through a bounded staging area, so tens of
   * megabytes in one go keep the page's thread waiting on the GPU process.
   */
  upload(budget = Infinity): boolean {
    const gl = this.gl;
    gl.bindVertexArray(null); // the element buffer binding below must not land in a VAO
    while (this.queue.length && budget > 0) {
      const q = this.queue[0];
      const n = Math.min(q.data.length - q.sent, budget);
      const target = q.target === gl.ELEMENT_ARRAY_BUFFER ? gl.COPY_WRITE_BUFFER : q.target;
      gl.bindBuffer(target, q.buffer);
      gl.bufferSubData(target, q.sent, q.data, q.sent, n);
      q.sent += n;
      budget -= n;
      if (q.sent === q.data.length) this.queue.shift();
    }
    return this.queue.length === 0;
  }

  private attribute(loc: number, data: ArrayBufferView, size: number, type: number, normalized: boolean): WebGLBuffer {
    const gl = this.gl;
    const b = this.buffer(gl.ARRAY_BUFFER, data);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, size, type, normalized, 0, 0);
    return b;
  }

  /**
   * Whether `mesh` differs from the one uploaded in its normals alone (the same vertex, colour and
   * index arrays: a crease angle that split no vertex, or back to 180°), which replaceNormals sends.
   */
  sameButNormals(mesh: MeshData): boolean {
    const m = this.mesh;
    const same = mesh.positions === m.positions && mesh.indices === m.indices && mesh.fileColors === m.fileColors && mesh.packedNormals.length === m.packedNormals.length;
    return same && this.queue.length === 0 && !mesh.packedWaveNormals && !m.packedWaveNormals;
  }

  /** Writes the normals of such a mesh over the ones on the GPU, in one go (4 bytes a vertex: 4 MB at a million). */
  replaceNormals(mesh: MeshData): void {
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.normals);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, mesh.packedNormals);
    this.mesh = mesh;
  }

  /** Binds the VAO with attribute 2 fed by the chosen colour source (white when there is none). */
  bind(source: ColorSource): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    // 'normal' computes the albedo in the shader: the attribute is not read
    const effective = (source === 'file' && !this.fileColors) || source === 'normal' ? 'none' : source;
    if (effective !== this.colorSource) {
      this.colorSource = effective;
      if (effective === 'none') {
        gl.disableVertexAttribArray(COLOR_LOCATION);
      } else {
        if (effective === 'noise' && !this.noise) {
          this.noise = this.buffer(gl.ARRAY_BUFFER, greyToRgba(meshNoise(this.mesh)));
          this.upload();
          gl.bindVertexArray(this.vao);
        }
        gl.bindBuffer(gl.ARRAY_BUFFER, effective === 'file' ? this.fileColors : this.noise);
        gl.enableVertexAttribArray(COLOR_LOCATION);
        gl.vertexAttribPointer(COLOR_LOCATION, 4, gl.UNSIGNED_BYTE, true, 0, 0);
      }
    }
    // a disabled attribute reads this constant: white albedo
    gl.vertexAttrib4f(COLOR_LOCATION, 1, 1, 1, 1);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const b of this.buffers) this.gl.deleteBuffer(b);
    this.gl.deleteVertexArray(this.vao);
  }
}
