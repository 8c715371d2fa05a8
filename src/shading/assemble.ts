/**
 * Shader assembly: the prologue (`#version 300 es` first, precision, the variant's 0/1 defines), then
 * the entry file with `#include "lib/x.glsl"` expanded. Each file gets a source-string number through
 * `#line <line> <file>`, so a compiler error `ERROR: 2:41:` maps back to `files[2]`, line 41.
 * A file is included once per shader (a second `#include` of it expands to nothing), so shared
 * uniforms can sit in their own file.
 */
export type Defines = Record<string, 0 | 1>;

export interface Assembled {
  source: string;
  /** files[n] is the path that source-string number n stands for (0 is the prologue). */
  files: string[];
}

const INCLUDE = /^[ \t]*#include[ \t]+"([^"]+)"[ \t]*$/;

/** The canonical define string: sorted names, so equal variants share one key. */
export function variantKey(defines: Defines): string {
  return Object.keys(defines).sort().map((k) => `${k}=${defines[k]}`).join(',');
}

export function assemble(entry: string, sources: Record<string, string>, defines: Defines): Assembled {
  const files = ['<prologue>'];
  const prologue = ['#version 300 es', 'precision highp float;', 'precision highp int;'];
  for (const k of Object.keys(defines).sort()) prologue.push(`#define ${k} ${defines[k]}`);
  const body = expand(entry, sources, files, []);
  return { source: `${prologue.join('\n')}\n${body}`, files };
}

function expand(path: string, sources: Record<string, string>, files: string[], stack: string[]): string {
  const text = sources[path];
  if (text === undefined) throw new Error(`shader file not found: ${path}${stack.length ? ` (included from ${stack[stack.length - 1]})` : ''}`);
  if (stack.includes(path)) throw new Error(`shader include cycle: ${[...stack, path].join(' → ')}`);
  if (files.includes(path)) return `// (${path} already included)`;
  if (/^\s*#version/m.test(text)) throw new Error(`${path}: shader files must not contain #version (the assembler writes it)`);
  const id = files.length;
  files.push(path);
  const out = [`#line 1 ${id}`];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const m = INCLUDE.exec(lines[i]);
    if (!m) {
      out.push(lines[i]);
      continue;
    }
    out.push(expand(m[1], sources, files, [...stack, path]));
    out.push(`#line ${i + 2} ${id}`);
  }
  return out.join('\n');
}

export interface ShaderError {
  file: string;
  line: number;
  message: string;
}

/** Parses a GLSL info log (`ERROR: 2:41: 'x' : undeclared identifier`) into file/line errors. */
export function parseCompileLog(log: string, files: string[]): ShaderError[] {
  const errors: ShaderError[] = [];
  for (const raw of log.split('\n')) {
    const m = /^ERROR:\s+(\d+):(\d+):\s*(.*)$/.exec(raw.trim());
    if (m) errors.push({ file: files[Number(m[1])] ?? `source ${m[1]}`, line: Number(m[2]), message: m[3] });
    else if (raw.trim() && !/^\s*$/.test(raw) && !/compilation errors/i.test(raw)) {
      errors.push({ file: files[0] ?? '?', line: 0, message: raw.trim() });
    }
  }
  return errors;
}

/** "shaders/lib/lighting.glsl:42: message", with a few lines of context and a `>` marker. */
export function formatShaderError(e: ShaderError, sources: Record<string, string>): string {
  const head = `shaders/${e.file}:${e.line}: ${e.message}`;
  const text = sources[e.file];
  if (!text || e.line < 1) return head;
  const lines = text.split(/\r?\n/);
  const from = Math.max(1, e.line - 2);
  const to = Math.min(lines.length, e.line + 2);
  const ctx: string[] = [];
  for (let l = from; l <= to; l++) ctx.push(`${l === e.line ? '>' : ' '} ${String(l).padStart(4)} | ${lines[l - 1]}`);
  return `${head}\n${ctx.join('\n')}`;
}
