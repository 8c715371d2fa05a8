// The library entry (dist/shading-viewer.js): the custom element, createViewer, and the OFF parser.
// The same file is the viewers' mesh worker (start-worker.lib.ts): there, with no document, it
// answers their requests and defines no element.
import { defineShadingViewer } from './element';
import { serveMeshRequests } from './load/mesh-service';

export { ShadingViewerElement, createViewer, defineShadingViewer } from './element';
export { parseOff } from './off/parse-off';
export { OffParseError } from './off/off-error';
export type { OffMesh } from './off/off-mesh';
export type { Settings } from './settings';

if (typeof document === 'undefined') serveMeshRequests();
else defineShadingViewer();
