import { describe, expect, it, vi } from 'vitest';
import { checkSettings, defaultSettings, editDistance, lightDirection, nearestKey, parseHash, SETTING_KEYS, toHash, type Settings } from '../../src/settings';
import { paneLayout } from '../../src/layout';
import { exportFileName } from '../../src/ui/png-export';
import { countText, durationText, sizeText } from '../../src/ui/units';
import { shortcutFor } from '../../src/ui/keys';

describe('settings ↔ hash', () => {
  it('defaults write an empty hash, and an empty hash reads as defaults', () => {
    expect(toHash(defaultSettings())).toBe('');
    expect(parseHash('')).toEqual({});
  });
  it('round-trips every key', () => {
    const s: Settings = {
      ...defaultSettings(),
      model: 'models/cube.off', shading: 'gouraud', ka: 0.3, kd: 0.4, ks: 0.9,
      la: [1, 0, 0], ld: [0, 1, 0], ls: [0, 0, 1], shininess: 77, cull: true, light: [-20, 45],
      cam: [30, -10, 4.5], scale: [2, 1, 0.5], normals: 'naive', normallines: true, probe: true, colors: 'noise', alpha: true, bg: [1, 1, 1],
      specular: 'blinn', toon: 5, headlight: true, twoside: true, term: 'diffuse', anim: true, time: 2.5, speed: 1.5, amp: 0.1, debug: 'view',
      wire: 'only', wirewidth: 3, wirecolor: [1, 0, 1], backedges: false, layout: 'terms', panes: ['facet', 'toon'], aa: true, crease: 35,
    };
    // every key differs from its default, so every key is written and read back
    for (const k of Object.keys(s) as (keyof Settings)[]) expect(JSON.stringify(s[k]), k).not.toBe(JSON.stringify(defaultSettings()[k]));
    const hash = toHash(s);
    expect(hash).toContain('shading=gouraud');
    expect(hash).toContain('light=-20,45');
    expect(hash).toContain('ld=00ff00');
    expect({ ...defaultSettings(), ...parseHash('#' + hash) }).toEqual(s);
  });
  it('bad values are ignored with a warning, never thrown', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const p = parseHash('#shading=toonish&ka=abc&ld=zzz&light=1&cull=maybe&bogus=1&kd=0.25');
    expect(p).toEqual({ kd: 0.25 });
    expect(warn).toHaveBeenCalledTimes(6);
    // a broken %-escape (a link cut short) loses its pair alone
    expect(parseHash('#model=a%E0%A4&kd=0.5&%zz=1')).toEqual({ kd: 0.5 });
    expect(warn).toHaveBeenCalledTimes(8);
    warn.mockRestore();
  });
  it('with a list given, each key or value ignored gets a line that says why, and nothing goes to the console', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    const problems: string[] = [];
    const p = parseHash('#shadng=phong&shading=phongg&ka=abc&light=1&cull=maybe&toon=9&bg=red&panes=phong&embed&wireframe=1&kd=0.25&%zz=1', problems);
    expect(p).toEqual({ kd: 0.25 });
    expect(warn).not.toHaveBeenCalled();
    warn.mockRestore();
    expect(problems).toEqual([
      "'shadng' is not a setting: ignored (did you mean 'shading'?)",
      "shading: 'phongg' ignored; it takes one of gouraud, phong, flat, facet, unlit",
      "ka: 'abc' ignored; it takes a number from 0 to 1",
      "light: '1' ignored; it takes 2 numbers separated by commas (-360 to 360, -90 to 90)",
      "cull: 'maybe' ignored; it takes 1 or 0 (true or false)",
      "toon: '9' ignored; it takes 0 (off) or a whole number of levels from 2 to 8",
      "bg: 'red' ignored; it takes a colour as 6 hex digits, like ff8800",
      "panes: 'phong' ignored; it takes 2 to 6 of gouraud, phong, flat, facet, unlit, blinn, toon, separated by commas",
      "'wireframe' is not a setting: ignored (did you mean 'wire'?)",
      "'%zz=1' is not a valid URL-encoded setting (a % not followed by two hex digits): ignored",
    ]);
    // every line a value gets names what its key takes: each field says it
    for (const key of SETTING_KEYS.filter((k) => k !== 'model')) {
      const lines: string[] = [];
      parseHash(`#${key}=%E2%88%85`, lines); // "∅", a value no setting takes
      expect(lines, key).toEqual([expect.stringMatching(new RegExp(`^${key}: '∅' ignored; it takes \\S`))]);
    }
  });
  it('a mistyped key is matched to the setting it most likely meant, and a far one to none', () => {
    expect(editDistance('shading', 'shading')).toBe(0);
    expect(editDistance('shadng', 'shading')).toBe(1);
    expect(editDistance('shaidng', 'shading')).toBe(1); // two letters swapped
    expect(editDistance('kitten', 'sitting')).toBe(3);
    expect(nearestKey('Shading')).toBe('shading');
    expect(nearestKey('shinyness')).toBe('shininess');
    expect(nearestKey('specualr')).toBe('specular');
    expect(nearestKey('wirewdith')).toBe('wirewidth');
    expect(nearestKey('src')).toBe('model');
    expect(nearestKey('colour')).toBe('colors');
    expect(nearestKey('anima')).toBe('anim'); // one letter more
    expect(nearestKey('kq')).toBe('ka'); // two letters: one off, the first of the nearest
    expect(nearestKey('zoom')).toBe('cam'); // the camera's distance is cam's third number
    expect(nearestKey('size')).toBeUndefined(); // two letters off time: too many for four
    expect(nearestKey('xy')).toBeUndefined();
    expect(nearestKey('texture')).toBeUndefined();
  });
  it('settings from script are checked as the hash is: typed values or hash strings, the rest left out with a reason', () => {
    const problems: string[] = [];
    const got = checkSettings({
      shading: 'gouraud', ks: 7, light: '45,30', cam: [10, 120, 2], bg: [0, 0.5, 2], twoside: 1, wire: undefined, toon: 3,
      panes: ['phong', 'toon'], model: ' models/cube.off ', alpha: 'true', la: 'ff0000',
      // the bad ones
      specular: 'blin', kd: 'much', ka: NaN, light2: 5, scale: [1, 2], toonish: 1, normals: null, ld: [1, 1], panes2: 0,
    }, problems);
    expect(got).toEqual({
      shading: 'gouraud', ks: 1, light: [45, 30], cam: [10, 89, 2], bg: [0, 0.5, 1], twoside: true, toon: 3,
      panes: ['phong', 'toon'], model: 'models/cube.off', alpha: true, la: [1, 0, 0],
    });
    expect(problems).toEqual([
      "specular: 'blin' ignored; it takes one of phong, blinn",
      "kd: 'much' ignored; it takes a number from 0 to 1",
      'ka: null ignored; it takes a number from 0 to 1', // (NaN, as JSON writes it)
      "'light2' is not a setting: ignored (did you mean 'light'?)",
      'scale: [1,2] ignored; it takes 3 numbers separated by commas (0.05 to 20, 0.05 to 20, 0.05 to 20)',
      "'toonish' is not a setting: ignored (did you mean 'toon'?)", // a setting's name and more
      'normals: null ignored; it takes one of correct, naive',
      'ld: [1,1] ignored; it takes a colour as 6 hex digits, like ff8800',
      "'panes2' is not a setting: ignored (did you mean 'panes'?)",
    ]);
    // every value the defaults hold passes as it is: nothing a page reads back is refused when set again
    expect(checkSettings({ ...defaultSettings() }, problems)).toEqual(defaultSettings());
    expect(problems).toHaveLength(9);
    // each field refuses a value of the wrong type, and says what it takes
    for (const key of SETTING_KEYS) {
      const lines: string[] = [];
      expect(checkSettings({ [key]: { wrong: true } }, lines), key).toEqual({});
      expect(lines, key).toEqual([expect.stringMatching(new RegExp(`^${key}: \\{"wrong":true\\} ignored; it takes \\S`))]);
    }
  });
  it('numbers are clamped to their range', () => {
    expect(parseHash('#ks=7&shininess=0&cam=0,120,1')).toEqual({ ks: 1, shininess: 1, cam: [0, 89, 1.05] });
  });
  it('toon takes 0 or 2..8 only', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    expect(parseHash('#toon=1')).toEqual({});
    expect(parseHash('#toon=9')).toEqual({});
    expect(parseHash('#toon=2.5')).toEqual({});
    expect(parseHash('#toon=8')).toEqual({ toon: 8 });
    warn.mockRestore();
  });
  it('light=az,el: 0,0 points at the default camera (+Z), 90,0 at +X, 0,90 at +Y', () => {
    const close = (v: number[], w: number[]) => v.forEach((x, i) => expect(x).toBeCloseTo(w[i], 12));
    close(lightDirection([0, 0]), [0, 0, 1]);
    close(lightDirection([90, 0]), [1, 0, 0]);
    close(lightDirection([0, 90]), [0, 1, 0]);
  });
});

describe('layouts', () => {
  it('panes= takes 2 to 6 known names', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    expect(parseHash('#panes=phong')).toEqual({});
    expect(parseHash('#panes=phong,gouraud,nope')).toEqual({});
    expect(parseHash('#panes=phong,gouraud,flat,facet,blinn,toon,phong')).toEqual({});
    expect(parseHash('#panes=toon,blinn')).toEqual({ panes: ['toon', 'blinn'] });
    warn.mockRestore();
  });
  it('panes are equal whole-pixel rectangles from the top-left, a short last row centred', () => {
    const s = { ...defaultSettings(), layout: 'compare' as const };
    const p = paneLayout(s, 901, 601);
    expect(p).toHaveLength(5);
    expect(p.map((q) => [q.x, q.y, q.w, q.h])).toEqual([
      [0, 301, 300, 300], [300, 301, 300, 300], [600, 301, 300, 300], [150, 1, 300, 300], [450, 1, 300, 300],
    ]);
    // a tall canvas: 2 columns, the fifth pane alone in the middle of the last row
    expect(paneLayout(s, 400, 900).map((q) => [q.x, q.y])).toEqual([[0, 600], [200, 600], [0, 300], [200, 300], [100, 0]]);
    expect(p[3].settings).toMatchObject({ shading: 'phong', specular: 'blinn', toon: 0, cam: s.cam, light: s.light });
    expect(p[4].settings.toon).toBe(3);
    const t = paneLayout({ ...s, layout: 'terms' }, 800, 600);
    expect(t.map((q) => q.settings.term)).toEqual(['ambient', 'diffuse', 'specular', 'total']);
    // each label starts with its name, which is what a narrow viewer shows: distinct in each layout
    for (const list of [p, t, paneLayout({ ...s, panes: ['flat', 'facet', 'gouraud'] }, 900, 300)]) {
      expect(list.every((q) => q.label.startsWith(q.name) && q.name.length > 0)).toBe(true);
      expect(new Set(list.map((q) => q.name)).size).toBe(list.length);
    }
    expect(paneLayout(defaultSettings(), 640, 480)).toEqual([{ label: '', name: '', settings: defaultSettings(), x: 0, y: 0, w: 640, h: 480 }]);
  });
});

describe('Save PNG file names (exportFileName)', () => {
  it('the model without its file extension (.off, .off.gz, .zip, .tar.gz, .tgz), then the mode', () => {
    const s = defaultSettings();
    expect(exportFileName({ ...s, specular: 'blinn', toon: 3 }, 'bunny', 2)).toBe('bunny-phong-blinn-toon3-2x.png');
    expect(exportFileName(s, 'Bunny.OFF')).toBe('Bunny-phong.png');
    expect(exportFileName(s, 'scan.off.gz')).toBe('scan-phong.png');
    expect(exportFileName({ ...s, shading: 'gouraud' }, 'tp4 models.zip')).toBe('tp4_models-gouraud.png');
    expect(exportFileName(s, 'tp4.tar.gz')).toBe('tp4-phong.png');
    expect(exportFileName(s, 'tp4.tgz')).toBe('tp4-phong.png');
  });
});

describe("the panel's units (sizeText, durationText, countText)", () => {
  it('sizes in B, KiB, then MiB; durations in ms up to 10 s, then s', () => {
    expect([0, 1023, 1024, 226202, 1048575, 1048576, 154158341].map(sizeText)).toEqual(['0 B', '1023 B', '1.0 KiB', '220.9 KiB', '1.0 MiB', '1.0 MiB', '147.0 MiB']);
    expect([0.4, 467.2, 9999.4, 10000, 13155.1].map(durationText)).toEqual(['0 ms', '467 ms', '9999 ms', '10.0 s', '13.2 s']);
    // counts grouped by thousands, as toLocaleString('en') writes them (without its locale data)
    const counts = [0, 7, 999, 1000, 6966, 69451, 100000, 1003520, 4014080, 2147483647];
    expect(counts.map(countText)).toEqual(counts.map((n) => n.toLocaleString('en')));
  });
});

describe('arrow keys (shortcutFor)', () => {
  it('turn the light 5° (the azimuth wrapped to (−180, 180], the elevation held to ±90°), and with Shift the camera (its pitch held to ±89°), as hash values', () => {
    const s: Settings = { ...defaultSettings(), light: [178, 88], cam: [-178, 87, 4] };
    expect(shortcutFor('ArrowRight', s)).toEqual({ light: [-177, 88] });
    expect(shortcutFor('ArrowUp', s)).toEqual({ light: [178, 90] });
    expect(shortcutFor('ArrowDown', { ...s, light: [0, -88] })).toEqual({ light: [0, -90] });
    // as a drag that way: right turns the yaw down, down the pitch up
    expect(shortcutFor('ArrowRight', s, true)).toEqual({ cam: [177, 87, 4] });
    expect(shortcutFor('ArrowDown', s, true)).toEqual({ cam: [-178, 89, 4] });
    const problems: string[] = [];
    const cam = shortcutFor('ArrowLeft', s, true)!;
    expect(checkSettings(cam, problems)).toEqual(cam);
    expect(problems).toEqual([]);
    // Shift is part of other keys' characters: '+' is the shininess either way
    expect(shortcutFor('+', s, true)).toEqual(shortcutFor('+', s));
    expect(shortcutFor('x', s)).toBeNull();
  });
  it('Page Up and Page Down zoom as a wheel notch does (e^±0.1), within the camera\'s range, as hash values', () => {
    const s: Settings = { ...defaultSettings(), cam: [10, 20, 3] };
    expect(shortcutFor('PageUp', s)).toEqual({ cam: [10, 20, Math.round((3 / Math.exp(0.1)) * 100) / 100] }); // 2.71
    expect(shortcutFor('PageDown', s)).toEqual({ cam: [10, 20, 3.32] });
    expect(shortcutFor('PageUp', { ...s, cam: [10, 20, 1.1] })).toEqual({ cam: [10, 20, 1.05] }); // just outside the model
    expect(shortcutFor('PageDown', { ...s, cam: [10, 20, 48] })).toEqual({ cam: [10, 20, 50] });
    const problems: string[] = [];
    const cam = shortcutFor('PageDown', s)!;
    expect(checkSettings(cam, problems)).toEqual(cam);
    expect(problems).toEqual([]);
  });
});
