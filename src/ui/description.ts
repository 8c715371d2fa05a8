import type { Settings } from '../settings';
import { countText } from './units';

const SHADING: Record<Settings['shading'], string> = {
  gouraud: 'Gouraud shading (per vertex)',
  phong: 'Phong shading (per fragment)',
  flat: 'flat shading',
  facet: 'facet shading (the face normal)',
  unlit: 'no lighting',
};

/**
 * What the view shows, in words, for a screen reader (the canvas's description): the model, the
 * shading and its highlight, the light's direction and the layout. Pure: tested in Node.
 */
export function describeView(s: Settings, model: { name: string; triangles: number } | null): string {
  const parts = [model ? `${model.name}: ${countText(model.triangles)} triangles` : 'no model yet'];
  const lit = s.shading !== 'unlit';
  let how = SHADING[s.shading];
  if (lit) how += `, ${s.specular === 'blinn' ? 'Blinn-Phong' : 'Phong'} highlight, shininess ${s.shininess}`;
  if (s.toon > 0 && lit) how += `, toon with ${s.toon} levels`;
  if (s.term !== 'total' && lit) how += `, the ${s.term} term alone`;
  parts.push(how);
  if (lit) parts.push(`light from azimuth ${s.light[0]}°, elevation ${s.light[1]}°${s.headlight ? ' (headlight: in the camera\'s axes)' : ''}`);
  if (s.wire !== 'off') parts.push(s.wire === 'overlay' ? 'edges drawn over the faces' : 'edges alone');
  if (s.layout === 'compare') parts.push(`compare layout: ${s.panes.join(', ')}`);
  if (s.layout === 'terms') parts.push('terms layout: ambient, diffuse, specular and total side by side');
  if (s.anim) parts.push(s.time < 0 ? 'a wave runs along the normals (Space pauses it)' : 'a wave along the normals, paused');
  return parts.join('; ') + '.';
}
