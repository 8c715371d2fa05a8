import './style.css';
import { defaultSettings, parseHash } from './settings';
import { modelUrl } from './load/model-url';
import { startEarlyLoad } from './load/early-load';

/**
 * The app page's entry: small, so that it runs as soon as the page is parsed. It starts the
 * model's download in a worker at once (see early-load.ts), then loads the app itself (app.ts),
 * which takes that download over, and hands it the settings the URL's hash gave.
 */
const problems: string[] = [];
const fromHash = parseHash(location.hash, problems);
startEarlyLoad(modelUrl(fromHash.model ?? defaultSettings().model, document.baseURI));
void import('./app').then(
  (app) => app.startApp(fromHash, problems),
  // (a site updated since this page was cached names code that is gone, or the network failed)
  (e: unknown) => {
    const p = document.createElement('p');
    p.className = 'sl-boot-error';
    p.setAttribute('role', 'alert');
    p.textContent = `Shading Lab could not load its code (${(e as Error)?.message ?? e}). Reload the page; if it happens again, the site may be in the middle of an update.`;
    document.getElementById('app')?.append(p);
  },
);
