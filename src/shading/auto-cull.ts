import { modelBeyondNearPlane } from '../camera/orbit';
import type { Settings } from '../settings';

/** What the rule needs of the mesh: MeshData has it, and so do the panel's stats (through the viewer). */
export interface CullableSurface {
  /** One closed, consistently wound surface (see MeshData.sealed). */
  sealed: boolean;
  /** The sign of the volume it encloses: +1 wound counter-clockwise seen from outside, −1 inside out, 0 flat. */
  volumeSign: number;
}

type CullSettings = Pick<Settings, 'cull' | 'anim' | 'cam' | 'scale'>;

/**
 * Culling that changes no pixel, for speed: the mesh is one closed, consistently wound surface
 * enclosing a volume, wholly beyond the near plane (so seen from outside), not deformed by the
 * animation, and opaque (`translucent`: the view blends its faces, so the far side shows). Each face
 * turned away from the eye then lies behind one turned towards it. Its winding seen from outside
 * (the sign of its volume) says which side is hidden: 'back' for a mesh wound counter-clockwise,
 * 'front' for one wound inside out. Null where it does not apply, or where the lab's own back-face
 * culling (`cull`) is on.
 */
export function autoCullSide(s: CullSettings, mesh: CullableSurface, translucent: boolean): 'back' | 'front' | null {
  if (s.cull || translucent || !mesh.sealed || mesh.volumeSign === 0 || s.anim || !modelBeyondNearPlane(s)) return null;
  return mesh.volumeSign > 0 ? 'back' : 'front';
}

/**
 * Why a sealed surface's hidden faces are drawn in this view after all, in words for the panel
 * ("animated"), or null where they are culled (by the rule above or the lab's culling).
 */
export function whyHiddenFacesDrawn(s: CullSettings, mesh: CullableSurface, translucent: boolean): string | null {
  if (!mesh.sealed || s.cull || autoCullSide(s, mesh, translucent)) return null;
  if (mesh.volumeSign === 0) return 'no volume';
  if (translucent) return 'translucent';
  if (s.anim) return 'animated';
  return 'camera inside';
}
