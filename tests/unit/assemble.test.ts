import { describe, expect, it } from 'vitest';
import { assemble, formatShaderError, parseCompileLog, variantKey } from '../../src/shading/assemble';
import { allSurfaceVariants, surfaceDefines } from '../../src/shading/variants';
import { SHADER_SOURCES } from '../../src/shading/sources';

describe('shader assembly', () => {
  const sources = {
    'a.vert.glsl': 'void f();\n#include "lib/x.glsl"\nvoid main() {}\n',
    'lib/x.glsl': 'float x;\nfloat y;\n',
  };
  it('#version is the very first line, then precision and sorted defines', () => {
    const { source } = assemble('a.vert.glsl', sources, { B: 1, A: 0 });
    const lines = source.split('\n');
    expect(lines[0]).toBe('#version 300 es');
    expect(lines.indexOf('#define A 0')).toBeLessThan(lines.indexOf('#define B 1'));
  });
  it('includes get #line directives that map back to their file and line', () => {
    const { source, files } = assemble('a.vert.glsl', sources, {});
    expect(files).toEqual(['<prologue>', 'a.vert.glsl', 'lib/x.glsl']);
    const lines = source.split('\n');
    const at = lines.indexOf('#line 1 2');
    expect(lines[at + 1]).toBe('float x;');
    // after the include, line 3 of a.vert.glsl comes back under its own number
    const back = lines.indexOf('#line 3 1');
    expect(lines[back + 1]).toBe('void main() {}');
  });
  it('compile logs map to "file:line: message" with context', () => {
    const { files } = assemble('a.vert.glsl', sources, {});
    const errs = parseCompileLog("ERROR: 2:2: 'y' : redefinition\nERROR: 1 compilation errors.  No code generated.\n", files);
    expect(errs).toEqual([{ file: 'lib/x.glsl', line: 2, message: "'y' : redefinition" }]);
    expect(formatShaderError(errs[0], sources)).toMatch(/^shaders\/lib\/x\.glsl:2: 'y' : redefinition\n.*\n> {4}2 \| float y;/);
  });
  it('refuses #version in a file, unknown includes and cycles', () => {
    expect(() => assemble('v', { v: '#version 300 es\n' }, {})).toThrow(/must not contain #version/);
    expect(() => assemble('v', { v: '#include "nope.glsl"\n' }, {})).toThrow(/not found: nope\.glsl/);
    expect(() => assemble('v', { v: '#include "v"\n' }, {})).toThrow(/cycle/);
  });
  it('variant keys are canonical', () => {
    expect(variantKey({ B: 1, A: 0 })).toBe(variantKey({ A: 0, B: 1 }));
    expect(variantKey(surfaceDefines({ shading: 'gouraud' }))).not.toBe(variantKey(surfaceDefines({ shading: 'phong' })));
  });
  it('the real shaders assemble for every variant, with every flag defined', () => {
    for (const d of allSurfaceVariants()) {
      for (const entry of ['surface.vert.glsl', 'surface.frag.glsl']) {
        const { source } = assemble(entry, SHADER_SOURCES, d);
        for (const m of source.matchAll(/#if !?(\w+)/g)) expect(Object.keys(d)).toContain(m[1]);
        expect(source).not.toMatch(/#ifdef/);
      }
    }
  });
});
