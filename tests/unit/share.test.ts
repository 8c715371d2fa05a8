import { describe, expect, it } from 'vitest';
import { defaultSettings, parseHash, parseSetting, type Settings } from '../../src/settings';
import { elementLine, iframeLine, servedLocally, viewLink } from '../../src/ui/share';

const tuned = (): Settings => ({
  ...defaultSettings(),
  model: 'https://example.org/models/a "b" & c.off',
  shading: 'gouraud',
  ks: 0.8,
  light: [-20, 45],
  wire: 'overlay',
  normallines: true,
  panes: ['phong', 'toon'],
});

/** The attributes of the one element of an HTML line, decoded as a browser reads them. */
function attributes(line: string): Map<string, string> {
  const out = new Map<string, string>();
  for (const m of line.matchAll(/ ([a-z]+)="([^"]*)"/g)) out.set(m[1], m[2].replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&amp;/g, '&'));
  return out;
}

describe('what the copy buttons copy', () => {
  it('a link: the page with the settings that are not the default in its hash, none for the defaults', () => {
    expect(viewLink('https://u.edu/tp4/index.html#model=cube', defaultSettings())).toBe('https://u.edu/tp4/index.html');
    const link = viewLink('https://u.edu/tp4/#old', tuned());
    expect(link.startsWith('https://u.edu/tp4/#')).toBe(true);
    expect({ ...defaultSettings(), ...parseHash(new URL(link).hash) }).toEqual(tuned());
  });

  it('an iframe line: the app with ?embed (after a query the page had), its hash the view, its & escaped', () => {
    const line = iframeLine('https://u.edu/tp4/index.html#shading=flat', tuned(), 'Shading Lab: a "b" & c.off');
    expect(line).toMatch(/^<iframe src="[^"]+" width="640" height="480" style="border:0;max-width:100%" title="[^"]+" allowfullscreen><\/iframe>$/);
    expect(line).not.toMatch(/&(?!amp;|quot;|lt;)/); // every & of the URL written as &amp;
    const a = attributes(line);
    expect(a.get('title')).toBe('Shading Lab: a "b" & c.off');
    const src = new URL(a.get('src')!);
    expect(src.origin + src.pathname + src.search).toBe('https://u.edu/tp4/index.html?embed');
    expect({ ...defaultSettings(), ...parseHash(src.hash) }).toEqual(tuned());
    expect(new URL(attributes(iframeLine('https://u.edu/tp4/?lang=fr', defaultSettings(), 't')).get('src')!).href).toBe('https://u.edu/tp4/?lang=fr&embed');
    // the grids of panes get a wider frame
    expect(iframeLine('https://u.edu/', { ...defaultSettings(), layout: 'compare' }, 't')).toContain('width="960" height="540"');
  });

  it('an element line: src always, every other setting that is not the default as an attribute, which the element reads back', () => {
    expect(elementLine(defaultSettings())).toBe('<shading-viewer src="bunny"></shading-viewer>');
    const line = elementLine(tuned());
    expect(line).toMatch(/^<shading-viewer src="[^"]+"( [a-z]+="[^"]*")+><\/shading-viewer>$/);
    const a = attributes(line);
    expect([...a.keys()].sort()).toEqual(['light', 'normallines', 'panes', 'shading', 'ks', 'src', 'wire'].sort());
    // read back as the element reads its attributes (src is the model)
    const back: Record<string, unknown> = { ...defaultSettings() };
    for (const [name, value] of a) back[name === 'src' ? 'model' : name] = parseSetting((name === 'src' ? 'model' : name) as keyof Settings, value, []);
    expect(back).toEqual(tuned());
  });
});

describe('a page served from this computer (servedLocally)', () => {
  it('localhost, loopback addresses and files are; a course site, or a name that only starts so, is not', () => {
    for (const page of ['http://localhost:5173/', 'http://127.0.0.1:4173/index.html#model=cube', 'http://[::1]:5173/', 'http://0.0.0.0:5173/', 'http://app.localhost/', 'file:///home/t/dist/index.html']) expect(servedLocally(page), page).toBe(true);
    for (const page of ['https://u.edu/tp4/index.html', 'http://192.168.1.20:5173/', 'https://localhost.example.org/', 'https://127.example.org/']) expect(servedLocally(page), page).toBe(false);
  });
});
