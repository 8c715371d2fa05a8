import { greyToRgba, meshNoise, type MeshData } from '../mesh/mesh-data';
import { dataTexture } from './data-texture';
import { CORNER_LOCATION } from './locations';

/** Texture units of the wireframe-in-the-surface pass (shaders/lib/pull.glsl). */
export const PULL_UNITS = { positions: 3, normals: 4, colors: 5, wave: 6 } as const;

/** Vertex indices below this fit the corner word beside the other 5 bits (2^27: 134 million). */
export const MAX_PULL_VERTICES = 1 << 27;

/**
 * The corner words of the overlay pass: corner t·3+k's vertex index (bits 0..26), k (27..28) and
 * triangle t's polygon sides (sideFlags, 3 bits: 29..31). One attribute a corner instead of two
 * texture reads, and k without `gl_VertexID % 3` (SwiftShader has no vector integer division: it
 * would divide once per lane, for every corner).
 */
export function cornerWords(indices: Uint32Array, sideFlags: Uint8Array): Uint32Array {
  const out = new Uint32Array(indices.length);
  for (let t = 0, c = 0; c < indices.length; t++) {
    const sides = sideFlags[t] << 29;
    for (let k = 0; k < 3; k++, c++) out[c] = (indices[c] | (k << 27) | sides) >>> 0;
  }
  return out;
}

/**
 * The surface for the overlay wireframe drawn inside the surface pass: a buffer of corner words
 * (vertex index, place in the triangle and side flags, see cornerWords) and the vertices as textures, which the shader
 * pulls by index, so every triangle has its own three corners (and barycentric coordinates)
 * without a de-indexed copy of the vertices. Built the first time the overlay is shown; about
 * 12 bytes a triangle and 24 a vertex.
 */
export class PullBuffers {
  readonly corners: number;
  private readonly textures: WebGLTexture[] = [];
  private readonly vao: WebGLVertexArrayObject;
  private readonly colors: Partial<Record<'file' | 'noise', WebGLTexture>> = {};
  private disposed = false;

  constructor(private readonly gl: WebGL2RenderingContext, private readonly mesh: MeshData) {
    this.corners = mesh.indices.length;
    if (mesh.positions.length / 3 > MAX_PULL_VERTICES) throw new Error(`the overlay wireframe takes at most ${MAX_PULL_VERTICES} vertices`);
    this.vao = gl.createVertexArray()!;
    gl.bindVertexArray(this.vao);
    this.corner = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.corner);
    gl.bufferData(gl.ARRAY_BUFFER, cornerWords(mesh.indices, mesh.sideFlags), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(CORNER_LOCATION);
    gl.vertexAttribIPointer(CORNER_LOCATION, 1, gl.UNSIGNED_INT, 0, 0);
    gl.bindVertexArray(null);
    this.add(PULL_UNITS.positions, mesh.positions, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    this.add(PULL_UNITS.normals, mesh.normals, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    // the wave's directions: the normals themselves, unless a crease angle split vertices
    if (mesh.waveNormals) this.add(PULL_UNITS.wave, mesh.waveNormals, 3, gl.RGB32F, gl.RGB, gl.FLOAT);
    else this.units.set(PULL_UNITS.wave, this.units.get(PULL_UNITS.normals)!);
    // no colour source: one white texel for every vertex (the shader reads index 0 modulo 1)
    this.white = dataTexture(gl, new Uint8Array([255, 255, 255, 255]), 4, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE);
    this.textures.push(this.white);
  }

  private readonly white: WebGLTexture;
  private readonly corner: WebGLBuffer;

  private units = new Map<number, WebGLTexture>();

  private add(unit: number, data: Float32Array | Uint32Array | Uint8Array, comps: number, internal: number, format: number, type: number): void {
    const t = dataTexture(this.gl, data, comps, internal, format, type);
    this.textures.push(t);
    this.units.set(unit, t);
  }

  /** Binds the textures, and the colour source's (a single white texel when there is none). */
  bind(source: 'none' | 'file' | 'noise' | 'normal'): void {
    const gl = this.gl;
    const which = source === 'file' && this.mesh.fileColors ? 'file' : source === 'noise' ? 'noise' : null;
    if (which && !this.colors[which]) {
      const rgba = which === 'noise' ? greyToRgba(meshNoise(this.mesh)) : this.mesh.fileColors!;
      const t = dataTexture(gl, rgba, 4, gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE);
      this.textures.push(t);
      this.colors[which] = t;
    }
    gl.bindVertexArray(this.vao);
    for (const [unit, t] of this.units) {
      gl.activeTexture(gl.TEXTURE0 + unit);
      gl.bindTexture(gl.TEXTURE_2D, t);
    }
    gl.activeTexture(gl.TEXTURE0 + PULL_UNITS.colors);
    gl.bindTexture(gl.TEXTURE_2D, which ? this.colors[which]! : this.white);
    gl.activeTexture(gl.TEXTURE0);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const t of this.textures) this.gl.deleteTexture(t);
    this.gl.deleteBuffer(this.corner);
    this.gl.deleteVertexArray(this.vao);
  }
}
