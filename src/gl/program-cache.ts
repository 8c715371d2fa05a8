import { variantKey, type Defines } from '../shading/assemble';
import { Program } from './program';

/** One program per variant, keyed by the sorted define string: switching back compiles nothing. */
export class ProgramCache {
  private readonly programs = new Map<string, Program>();
  private readonly parallel: KHR_parallel_shader_compile | null;
  /** How many programs were built (tests read it to prove cache hits). */
  compiles = 0;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly sources: Record<string, string>,
  ) {
    this.parallel = gl.getExtension('KHR_parallel_shader_compile');
  }

  /** The program, compiled and linked; waits for the driver if it is still compiling. */
  get(vert: string, frag: string, defines: Defines): Program {
    const key = `${vert}|${frag}|${variantKey(defines)}`;
    const p = this.start(key, vert, frag, defines);
    try {
      p.finish();
    } catch (e) {
      // not kept: the next use reports the error again
      this.programs.delete(key);
      p.dispose();
      throw e;
    }
    return p;
  }

  /**
   * The program, its compile started if it had not (nothing waits for the driver). Its `complete`
   * tells whether `get` would return at once; a failed compile reads as complete (`get` reports it).
   */
  prepare(vert: string, frag: string, defines: Defines): Program {
    return this.start(`${vert}|${frag}|${variantKey(defines)}`, vert, frag, defines);
  }

  private start(key: string, vert: string, frag: string, defines: Defines): Program {
    let p = this.programs.get(key);
    if (!p) {
      p = new Program(this.gl, this.sources, vert, frag, defines, this.parallel);
      this.compiles++;
      this.programs.set(key, p);
    }
    return p;
  }

  get size(): number {
    return this.programs.size;
  }

  dispose(): void {
    for (const p of this.programs.values()) p.dispose();
    this.programs.clear();
  }
}
