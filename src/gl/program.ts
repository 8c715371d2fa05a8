import { assemble, formatShaderError, parseCompileLog, type Defines, type ShaderError } from '../shading/assemble';

/** A shader compile or link failure, mapped to shaders/<file>:<line>. */
export class ShaderCompileError extends Error {
  readonly errors: ShaderError[];
  constructor(errors: ShaderError[], text: string) {
    super(text);
    this.name = 'ShaderCompileError';
    this.errors = errors;
  }
}

interface Stage {
  shader: WebGLShader;
  files: string[];
}

/**
 * A program and its uniform locations. The constructor only sends the compile and link commands;
 * nothing waits for the driver until the program is first used (`finish`). With
 * KHR_parallel_shader_compile, `complete` tells without waiting whether that use would wait, so a
 * viewer can keep drawing its last image (or nothing) instead of blocking the page on a compile.
 */
export class Program {
  readonly gl: WebGL2RenderingContext;
  readonly program: WebGLProgram;
  private readonly uniforms = new Map<string, WebGLUniformLocation | null>();
  private stages: Stage[] | null;
  private readonly label: string;
  private readonly sources: Record<string, string>;
  private readonly parallel: KHR_parallel_shader_compile | null;

  constructor(gl: WebGL2RenderingContext, sources: Record<string, string>, vert: string, frag: string, defines: Defines,
    parallel: KHR_parallel_shader_compile | null = null) {
    this.gl = gl;
    this.sources = sources;
    this.parallel = parallel;
    this.label = `${vert} + ${frag}`;
    // assembly errors (a missing include) are ours, not the driver's: they throw here, at once
    const stages = [compile(gl, gl.VERTEX_SHADER, vert, sources, defines), compile(gl, gl.FRAGMENT_SHADER, frag, sources, defines)];
    const program = gl.createProgram()!;
    for (const s of stages) gl.attachShader(program, s.shader);
    gl.linkProgram(program);
    this.program = program;
    this.stages = stages;
  }

  /** Whether using the program now would not wait for the driver (always true without the extension). */
  get complete(): boolean {
    if (!this.stages || !this.parallel) return true;
    return this.gl.getProgramParameter(this.program, this.parallel.COMPLETION_STATUS_KHR) === true;
  }

  private error: ShaderCompileError | null = null;

  /**
   * Whether a draw has used the program yet. A software GPU (SwiftShader) compiles a program's
   * drawing routines at its first draw, which takes 50–150 ms: see Renderer.firstDraw.
   */
  drawn = false;

  /** Whether finish() has checked the program (and read its uniforms), so using it asks the driver nothing. */
  get checked(): boolean {
    return this.stages === null;
  }

  /**
   * Checks compile and link (waiting for the driver if it is not done) and reads the uniforms, once;
   * a failure throws, then and on every later call.
   */
  finish(): void {
    if (this.error) throw this.error;
    const stages = this.stages;
    if (!stages) return;
    this.stages = null;
    const gl = this.gl;
    try {
      if (!gl.getProgramParameter(this.program, gl.LINK_STATUS) && !gl.isContextLost()) {
        // a failed link usually comes from a failed compile: report that one, with file and line
        for (const s of stages) {
          if (gl.getShaderParameter(s.shader, gl.COMPILE_STATUS)) continue;
          const log = gl.getShaderInfoLog(s.shader) ?? '';
          const errors = parseCompileLog(log, s.files);
          throw (this.error = new ShaderCompileError(errors, errors.map((e) => formatShaderError(e, this.sources)).join('\n') || log));
        }
        const log = gl.getProgramInfoLog(this.program) ?? '';
        throw (this.error = new ShaderCompileError([{ file: this.label, line: 0, message: log }], `link error (${this.label}): ${log}`));
      }
    } finally {
      for (const s of stages) gl.deleteShader(s.shader);
    }
    const n = gl.getProgramParameter(this.program, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < n; i++) {
      const info = gl.getActiveUniform(this.program, i);
      // an array is listed as `name[0]`: it is set whole through `name`
      if (info) this.uniforms.set(info.name.replace(/\[0\]$/, ''), gl.getUniformLocation(this.program, info.name));
    }
  }

  /** The location of an active uniform, or null when this variant does not use it. */
  uniform(name: string): WebGLUniformLocation | null {
    return this.uniforms.get(name) ?? null;
  }

  dispose(): void {
    if (this.stages) for (const s of this.stages) this.gl.deleteShader(s.shader);
    this.stages = null;
    this.gl.deleteProgram(this.program);
  }
}

function compile(gl: WebGL2RenderingContext, type: number, entry: string, sources: Record<string, string>, defines: Defines): Stage {
  const { source, files } = assemble(entry, sources, defines);
  const shader = gl.createShader(type)!;
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  return { shader, files };
}
