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

/** A linked program and its uniform locations (looked up once). */
export class Program {
  readonly gl: WebGL2RenderingContext;
  readonly program: WebGLProgram;
  private readonly uniforms = new Map<string, WebGLUniformLocation | null>();

  constructor(gl: WebGL2RenderingContext, sources: Record<string, string>, vert: string, frag: string, defines: Defines) {
    this.gl = gl;
    const vs = compile(gl, gl.VERTEX_SHADER, vert, sources, defines);
    const fs = compile(gl, gl.FRAGMENT_SHADER, frag, sources, defines);
    const program = gl.createProgram()!;
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.linkProgram(program);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
      const log = gl.getProgramInfoLog(program) ?? '';
      gl.deleteProgram(program);
      throw new ShaderCompileError([{ file: `${vert} + ${frag}`, line: 0, message: log }], `link error (${vert} + ${frag}): ${log}`);
    }
    this.program = program;
    const n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < n; i++) {
      const info = gl.getActiveUniform(program, i);
      if (info) this.uniforms.set(info.name, gl.getUniformLocation(program, info.name));
    }
  }

  /** The location of an active uniform, or null when this variant does not use it. */
  uniform(name: string): WebGLUniformLocation | null {
    return this.uniforms.get(name) ?? null;
  }

  dispose(): void {
    this.gl.deleteProgram(this.program);
  }
}

function compile(gl: WebGL2RenderingContext, type: number, entry: string, sources: Record<string, string>, defines: Defines): WebGLShader {
  const { source, files } = assemble(entry, sources, defines);
  const shader = gl.createShader(type)!;
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    const errors = parseCompileLog(log, files);
    throw new ShaderCompileError(errors, errors.map((e) => formatShaderError(e, sources)).join('\n') || log);
  }
  return shader;
}
