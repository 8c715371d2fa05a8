import { defaultSettings, parseHash, toHash, type Settings } from './settings';
import { defineShadingViewer, type ShadingViewerElement } from './element';
import { chooseDrop } from './ui/drop';
import { ARCHIVE_NAME, OFF_NAME } from './load/archive-entry';

/**
 * The app page: one <shading-viewer> (the same element course pages embed), with the panel unless
 * `?embed`, the URL hash kept in step with its settings, and drag-and-drop of .off files.
 * `fromHash`: the settings the page's hash gave (main.ts read them), `problems`: what of the hash
 * was ignored, and why (the page shows it).
 */
export function startApp(fromHash: Partial<Settings>, problems: string[] = []): void {
  defineShadingViewer();
  // The viewer (its element, panel and first load) is made in a task of its own, after this
  // module's, so that task is the script's evaluation alone. The viewer makes its WebGL context
  // later still, in a task of its own (Viewer.start).
  setTimeout(() => start(fromHash, problems), 0);
}

function start(fromHash: Partial<Settings>, problems: string[]): void {
  const app = document.getElementById('app')!;
  const el = document.createElement('shading-viewer') as ShadingViewerElement;
  // `?embed` (or `#embed`): the chrome-free view for iframes and screenshot tests
  const embed = new URLSearchParams(location.search).has('embed') || /(^#|&)embed(&|=|$)/.test(location.hash);
  if (!embed) el.setAttribute('controls', '');
  el.appPage = true;
  el.ownsPage = !embed; // in an iframe (`?embed`) the course page around it scrolls
  el.settings = { ...defaultSettings(), ...fromHash };
  app.append(el);
  const viewer = el.viewer!;
  viewer.notice(problems);

  let hashTimer = 0;
  let writing = false;
  el.addEventListener('change', () => {
    // debounced: a drag writes dozens of settings per second
    clearTimeout(hashTimer);
    hashTimer = window.setTimeout(() => {
      const hash = toHash(viewer.settings);
      writing = true;
      history.replaceState(null, '', hash ? `#${hash}` : location.pathname + location.search);
      writing = false;
    }, 150);
  });
  window.addEventListener('hashchange', () => {
    if (writing) return;
    const problems: string[] = [];
    viewer.set({ ...defaultSettings(), ...parseHash(location.hash, problems) });
    viewer.notice(problems);
  });

  // drop a .off file anywhere on the page
  viewer.help.addGesture('drop a .off file (or a .zip, .tar.gz) on the page', 'open it (a broken one is named with its line; the mesh shown stays)');
  app.addEventListener('dragover', (e) => {
    e.preventDefault();
    app.classList.add('sl-drop');
  });
  app.addEventListener('dragleave', () => app.classList.remove('sl-drop'));
  app.addEventListener('drop', (e) => {
    e.preventDefault();
    app.classList.remove('sl-drop');
    const d = e.dataTransfer;
    if (!d) return;
    const files = [...d.files];
    const choice = chooseDrop(files.map((f) => f.name), d.getData('text/uri-list'), d.getData('text/plain'));
    if (choice && 'url' in choice) viewer.set({ model: choice.url });
    else if (choice) {
      if (choice.of > 1) {
        const name = files[choice.file].name;
        const why = OFF_NAME.test(name) ? 'the OFF file among them' : ARCHIVE_NAME.test(name) ? 'none is named .off: the first archive' : 'none is named .off: the first';
        viewer.notice([`showing ${name} (${why}); drop one file to choose`], `${choice.of} files dropped:`);
      }
      void viewer.load(files[choice.file]);
    }
  });

  // the benchmark's "first frame after navigation": the first frame that shows a model
  viewer.addEventListener('frame', () => {
    if (viewer.showsMesh && (window as any).firstFrame === undefined) (window as any).firstFrame = performance.now();
  });

  // tests and the browser console reach the viewer here
  Object.assign(window, { shadingLab: { viewer, element: el } });
}
