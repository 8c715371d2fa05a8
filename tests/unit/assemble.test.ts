import { describe, expect, it } from 'vitest';
import { assemble, formatShaderError, parseCompileLog, variantKey } from '../../src/shading/assemble';
import { allSurfaceVariants, isUniformScale, SURFACE_FLAGS, surfaceDefines } from '../../src/shading/variants';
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
    const base = { shading: 'phong', specular: 'phong', toon: 0, colors: 'file', anim: false, debug: 'none', wire: 'off', scale: [1, 1, 1] } as const;
    expect(variantKey(surfaceDefines({ ...base, shading: 'gouraud' }))).not.toBe(variantKey(surfaceDefines(base)));
  });
  it('normals go through the normal matrix only under a non-uniform scale, and only where a variant reads them', () => {
    const base = { shading: 'phong', specular: 'phong', toon: 0, colors: 'none', anim: false, debug: 'none', wire: 'off', scale: [1, 1, 1] } as const;
    const nm = (o: object) => surfaceDefines({ ...base, ...o }).NORMAL_MATRIX;
    expect(nm({})).toBe(0);
    expect(nm({ scale: [3, 3, 3] })).toBe(0);
    for (const shading of ['phong', 'gouraud', 'flat'] as const) expect(nm({ shading, scale: [1, 2, 1] })).toBe(1);
    expect(nm({ scale: [1, 1, 1.5] })).toBe(1);
    expect(nm({ debug: 'normal', scale: [2, 1, 1] })).toBe(1);
    // no vertex normal read: one program whatever the scale
    expect(nm({ shading: 'facet', scale: [1, 2, 1] })).toBe(0);
    expect(nm({ shading: 'unlit', scale: [1, 2, 1] })).toBe(0);
    expect(nm({ shading: 'unlit', colors: 'normal', scale: [1, 2, 1] })).toBe(1);
    expect(isUniformScale([0.5, 0.5, 0.5])).toBe(true);
    expect(isUniformScale([0.5, 0.5, 0.50001])).toBe(false);
  });
  it('the real shaders assemble for every variant, with every flag defined', () => {
    // (one expect at the end: thousands of variants, each with dozens of names)
    const wrong: string[] = [];
    const flags = [...SURFACE_FLAGS].sort().join();
    for (const d of allSurfaceVariants()) {
      if (Object.keys(d).sort().join() !== flags) wrong.push(`flags ${Object.keys(d).sort().join()}`);
      for (const entry of ['surface.vert.glsl', 'surface.frag.glsl']) {
        const { source } = assemble(entry, SHADER_SOURCES, d);
        // a name in #if is a flag, or a macro the shaders define from flags (a typo would read as 0)
        const known = new Set([...Object.keys(d), ...[...source.matchAll(/^#define (\w+) \(/gm)].map((m) => m[1])]);
        for (const m of source.matchAll(/^#(?:el)?if (.*)$/gm)) {
          for (const name of m[1].match(/[A-Za-z_]\w*/g) ?? []) if (!known.has(name)) wrong.push(`${entry}: ${name}`);
        }
        if (/#ifdef/.test(source)) wrong.push(`${entry}: #ifdef`);
      }
    }
    expect([...new Set(wrong)]).toEqual([]);
  });
});

describe('include once', () => {
  it('a file included twice expands once, and the line mapping stays right', () => {
    const { source, files } = assemble('m', { m: '#include "a"\n#include "a"\nvoid main() {}\n', a: 'float a;\n' }, {});
    expect(source.match(/float a;/g)).toHaveLength(1);
    expect(files).toEqual(['<prologue>', 'm', 'a']);
    const lines = source.split('\n');
    expect(lines[lines.indexOf('#line 3 1') + 1]).toBe('void main() {}');
  });
});

describe('data textures and the overlay corner words', () => {
  it('the shaders address data textures with the width src/gl/data-texture.ts gives them', async () => {
    const { DATA_TEX_WIDTH } = await import('../../src/gl/data-texture');
    const m = /const int DATA_TEX_SHIFT = (\d+);/.exec(SHADER_SOURCES['lib/data-texel.glsl']);
    expect(m).not.toBeNull();
    expect(1 << Number(m![1])).toBe(DATA_TEX_WIDTH);
    // every shader that fetches by index goes through dataTexel, not a division of its own
    for (const file of ['lib/pull.glsl', 'edge.vert.glsl', 'normals.vert.glsl']) {
      expect(SHADER_SOURCES[file]).toContain('#include "lib/data-texel.glsl"');
      expect(SHADER_SOURCES[file]).not.toMatch(/size\.x|textureSize\([^)]*\)\.x/);
    }
  });
  it('a corner word holds its vertex index, its place in the triangle and the side flags, up to the largest index', async () => {
    const { cornerWords, MAX_PULL_VERTICES } = await import('../../src/gl/pull-buffers');
    const indices = new Uint32Array([0, 1, 2, MAX_PULL_VERTICES - 1, 5, 7, 3, 4, MAX_PULL_VERTICES - 2]);
    const sides = new Uint8Array([7, 0, 5]);
    const w = cornerWords(indices, sides);
    for (let c = 0; c < indices.length; c++) {
      expect(w[c] & (MAX_PULL_VERTICES - 1)).toBe(indices[c]); // what the shader's mask reads
      expect((w[c] >>> 27) & 3).toBe(c % 3); // its corner k
      expect(w[c] >>> 29).toBe(sides[Math.floor(c / 3)]); // and its shift
    }
    // the shader's mask and shifts are these
    expect(SHADER_SOURCES['lib/pull.glsl']).toContain(`aCorner & 0x${(MAX_PULL_VERTICES - 1).toString(16)}u`);
    expect(SHADER_SOURCES['lib/pull.glsl']).toContain('(aCorner >> 27) & 3u');
    expect(SHADER_SOURCES['lib/pull.glsl']).not.toMatch(/gl_VertexID\s*%/);
  });
});
