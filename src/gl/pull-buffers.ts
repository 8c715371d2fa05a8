import { greyToRgba, meshNoise, type MeshData } from '../mesh/mesh-data';
import { dataTexture } from './data-texture';

/** Texture units of the wireframe-in-the-surface pass (shaders/lib/pull.glsl). */
export const PULL_UNITS = { indices: 2, positions: 3, normals: 4, colors: 5, sides: 6 } as const;

/**
 * The surface as textures, for the overlay wireframe drawn inside the surface pass: the shader
 * pulls corner t·3+k's vertex index, then its position, normal and colour, so every triangle has
 * its own three corners (and barycentric coordinates) without a de-indexed copy in buffers.
 * Built the first time the overlay is shown; about 33 bytes a triangle.
 */
export class PullBuffers {
  readonly corners: number;
  private readonly textures: WebGLTexture[] = [];
  private readonly vao: WebGLVertexArrayObject;
  private readonly colors: Partial<Record<'file' | 'noise', WebGLTexture>> = {};
  private disposed = false;

  constructor(private readonly gl: WebGL2RenderingContext, private readonly mesh: MeshData) {
    this.corners = mesh.indices.length;
    this.vao = gl.createVertexArray()!;
    this.add(PULL_UNITS.indices, mesh.indices, 1, gl.R32UI, gl.RED_INTEGER, gl.UNSIGNED_INT);
    this.add(PULL_UNITS.positions, mesh.positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    this.add(PULL_UNITS.normals, mesh.normals, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    this.add(PULL_UNITS.sides, mesh.sideFlags, 1, gl.R8UI, gl.RED_INTEGER, gl.UNSIGNED_BYTE);
    // no colour source: one white texel for every vertex (the shader reads index 0 modulo 1)
    this.white = dataTexture(gl, new Uint8Array([255, 255, 255, 255]), 4, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE);
    this.textures.push(this.white);
  }

  private readonly white: WebGLTexture;

  private units = new Map<number, WebGLTexture>();

  private add(unit: number, data: Float32Array | Uint32Array | Uint8Array, comps: number, internal: number, format: number, type: number): void {
    const t = dataTexture(this.gl, data, comps, internal, format, type);
    this.textures.push(t);
    this.units.set(unit, t);
  }

  /** Binds the textures, and the colour source's (a single white texel when there is none). */
  bind(source: 'none' | 'file' | 'noise' | 'normal'): void {
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    for (const [unit, t] of this.units) {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, t);
    }
    const which = source === 'file' && this.mesh.fileColors ? 'file' : source === 'noise' ? 'noise' : null;
    if (which && !this.colors[which]) {
      const rgba = which === 'noise' ? greyToRgba(meshNoise(this.mesh)) : this.mesh.fileColors!;
      const t = dataTexture(gl, rgba, 4, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE);
      this.textures.push(t);
      this.colors[which] = t;
    }
    gl.activeTexture(gl.TEXTURE0 + PULL_UNITS.colors);
    gl.bindTexture(gl.TEXTURE_2D, which ? this.colors[which]! : this.white);
    gl.activeTexture(gl.TEXTURE0);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const t of this.textures) this.gl.deleteTexture(t);
    this.gl.deleteVertexArray(this.vao);
  }
}
