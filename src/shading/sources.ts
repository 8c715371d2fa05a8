/** The GLSL files of shaders/, by path relative to it ('lib/lighting.glsl'), bundled as text by Vite. */
const raw = import.meta.glob('../../shaders/**/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

export const SHADER_SOURCES: Record<string, string> = Object.fromEntries(
  Object.entries(raw).map(([path, text]) => [path.replace(/^.*\/shaders\//, ''), text]),
);
