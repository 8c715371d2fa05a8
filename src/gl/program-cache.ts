import { variantKey, type Defines } from '../shading/assemble';
import { Program } from './program';

/** One program per variant, keyed by the sorted define string: switching back compiles nothing. */
export class ProgramCache {
  private readonly programs = new Map<string, Program>();
  /** How many programs were built (tests read it to prove cache hits). */
  compiles = 0;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly sources: Record<string, string>,
  ) {}

  get(vert: string, frag: string, defines: Defines): Program {
    const key = `${vert}|${frag}|${variantKey(defines)}`;
    let p = this.programs.get(key);
    if (!p) {
      p = new Program(this.gl, this.sources, vert, frag, defines);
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
