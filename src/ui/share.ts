import { defaultSettings, formatSetting, SETTING_KEYS, toHash, type Settings } from '../settings';

/**
 * What the panel's copy buttons put on the clipboard, for a teacher to paste into a course page:
 * a link to the app, an `<iframe>` line that shows the view there (course platforms that strip
 * scripts from a page keep an iframe), or, in a viewer on a course page, the `<shading-viewer>`
 * line of the view as tuned in its panel. Each reproduces the view: the model and every setting
 * that is not the default.
 */

/** The app page's link to this view (`page`: the app page's URL; its hash is replaced). */
export function viewLink(page: string, s: Settings): string {
  const hash = toHash(s);
  return page.split('#')[0] + (hash ? `#${hash}` : '');
}

/**
 * An `<iframe>` line that shows this view without the panel (the app's `?embed`). Its width gives
 * way to a narrower column (a phone's), as an image's does; its height stays (the view fits any
 * shape), since `height:auto` with an aspect ratio becomes 150 px where a platform's filter
 * drops `aspect-ratio` (HTMLPurifier, as Moodle's, knows CSS 2.1).
 */
export function iframeLine(page: string, s: Settings, title: string): string {
  const url = new URL(page);
  url.hash = '';
  url.search = url.search ? `${url.search}&embed` : '?embed';
  const hash = toHash(s);
  const src = url.href + (hash ? `#${hash}` : '');
  const [w, h] = s.layout === 'single' ? [640, 480] : [960, 540];
  return `<iframe src="${attr(src)}" width="${w}" height="${h}" style="border:0;max-width:100%" title="${attr(title)}" allowfullscreen></iframe>`;
}

/** The `<shading-viewer>` line of this view: `src` and every setting that is not the default, as attributes. */
export function elementLine(s: Settings): string {
  const d = defaultSettings();
  const attrs = [`src="${attr(formatSetting('model', s.model))}"`];
  for (const key of SETTING_KEYS) {
    if (key === 'model') continue;
    const v = formatSetting(key, s[key]);
    if (v !== formatSetting(key, d[key])) attrs.push(`${key}="${attr(v)}"`);
  }
  return `<shading-viewer ${attrs.join(' ')}></shading-viewer>`;
}

/**
 * Whether `page` is served from the computer it is open on (`npm start`, a file): a link or an
 * iframe line copied there opens on that computer alone, not for a course page's students.
 */
export function servedLocally(page: string): boolean {
  const { protocol, hostname } = new URL(page);
  return protocol === 'file:' || hostname === 'localhost' || hostname.endsWith('.localhost') || /^127(\.\d{1,3}){3}$/.test(hostname) || hostname === '[::1]' || hostname === '0.0.0.0';
}

/** Said beside a copy button's purpose where the page is served locally (see servedLocally). */
export const LOCAL_NOTE = 'This page is served from this computer, so what is copied opens here alone: copy it from the app on your course site';

/** Text as an HTML attribute's value, in double quotes. */
function attr(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}
