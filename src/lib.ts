// The library entry (dist/shading-viewer.js): the custom element, createViewer, and the OFF parser.
import { defineShadingViewer } from './element';

export { ShadingViewerElement, createViewer, defineShadingViewer } from './element';
export { parseOff } from './off/parse-off';
export { OffParseError } from './off/off-error';
export type { OffMesh } from './off/off-mesh';
export type { Settings } from './settings';

defineShadingViewer();
