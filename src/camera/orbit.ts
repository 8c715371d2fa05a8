import { mat3, mat4, vec3 } from 'gl-matrix';
import type { Settings } from '../settings';
import { lightDirection } from '../settings';
import { NORMAL_LINE_MAX } from '../shading/normal-lines';
import { PROBE_VECTOR_LENGTH } from '../shading/probe';

/** Everything a frame needs from the settings and the mesh bounds: matrices and vectors, world space. */
export interface FrameMatrices {
  model: mat4;
  view: mat4;
  proj: mat4;
  viewProj: mat4;
  /** viewProj · model, formed once a frame: a vertex's clip position in one product, not two. */
  modelViewProj: mat4;
  normalMatrix: mat3;
  /** The eye, from inverse(view) (the lab's way: the camera's world matrix holds it in its last column). */
  cameraPos: vec3;
  /** l: the direction the light travels (minus the direction towards the light). */
  lightDir: vec3;
}

export const FOVY_DEGREES = 45;

/**
 * Whether the whole model lies beyond the near plane (see frameMatrices): the eye is then outside
 * its bounding sphere, and the near plane cuts nothing of it open.
 */
export function modelBeyondNearPlane(s: ReachSettings & Pick<Settings, 'cam'>): boolean {
  const distance = s.cam[2];
  return clipPlanes(distance, drawnReach(s)).near < distance - surfaceReach(s);
}

type ReachSettings = Pick<Settings, 'scale'> & Partial<Pick<Settings, 'anim' | 'amp' | 'normallines' | 'probe'>>;

/**
 * The farthest a point of the surface is from the origin: the scaled model (in its unit sphere),
 * pushed out by the animation's wave (`amp` radii along the normal, before the scale).
 */
function surfaceReach(s: ReachSettings): number {
  const { scale } = s;
  return Math.max(scale[0], scale[1], scale[2]) * (1 + (s.anim ? s.amp ?? 0 : 0));
}

/**
 * The part of a viewport (x, y, w, h in pixels, bottom-left origin, as gl.viewport's) that the
 * model can cover, with a pixel to spare: the model lies within surfaceReach of the origin, at which
 * the camera looks, so on the screen it lies within that sphere's outline, a circle centred in the
 * view whose radius on the image plane at distance 1 is tan(asin(R / distance)). The whole viewport
 * where the eye is inside the sphere.
 */
export function modelScreenRect(s: ReachSettings & Pick<Settings, 'cam'>, proj: ArrayLike<number>, x: number, y: number, w: number, h: number): { x: number; y: number; w: number; h: number } {
  const reach = surfaceReach(s) * 1.001, distance = s.cam[2];
  if (!(distance > reach)) return { x, y, w, h };
  const t = reach / Math.sqrt(distance * distance - reach * reach);
  const hx = (proj[0] * t * w) / 2 + 1, hy = (proj[5] * t * h) / 2 + 1;
  const x0 = Math.max(x, Math.floor(x + w / 2 - hx)), x1 = Math.min(x + w, Math.ceil(x + w / 2 + hx));
  const y0 = Math.max(y, Math.floor(y + h / 2 - hy)), y1 = Math.min(y + h, Math.ceil(y + h / 2 + hy));
  return { x: x0, y: y0, w: Math.max(0, x1 - x0), h: Math.max(0, y1 - y0) };
}

/** The farthest a point drawn is: the surface, and the tips of the normals drawn as lines and of the probe's vectors (world units). */
function drawnReach(s: ReachSettings): number {
  return surfaceReach(s) + Math.max(s.normallines ? NORMAL_LINE_MAX : 0, s.probe ? PROBE_VECTOR_LENGTH : 0);
}

/** Near and far planes that keep everything within `reach` of the origin between them. */
function clipPlanes(distance: number, reach: number): { near: number; far: number } {
  return { near: Math.max(distance - reach * 1.01, distance * 0.01), far: distance + reach * 1.01 };
}

/**
 * Model: centre the mesh and divide by its radius (as the base code does), then the model scale.
 * View: an orbit camera at `distance` radii, on +Z at yaw = pitch = 0, looking at the origin.
 */
export function frameMatrices(
  s: Pick<Settings, 'cam' | 'light' | 'normals' | 'headlight'> & ReachSettings,
  bounds: { center: ArrayLike<number>; radius: number },
  aspect: number,
): FrameMatrices {
  const model = mat4.create();
  mat4.scale(model, model, s.scale);
  mat4.scale(model, model, [1 / bounds.radius, 1 / bounds.radius, 1 / bounds.radius]);
  mat4.translate(model, model, [-bounds.center[0], -bounds.center[1], -bounds.center[2]]);

  const [yaw, pitch, distance] = s.cam;
  const y = (yaw * Math.PI) / 180;
  const p = (pitch * Math.PI) / 180;
  const eye = vec3.fromValues(distance * Math.cos(p) * Math.sin(y), distance * Math.sin(p), distance * Math.cos(p) * Math.cos(y));
  const view = mat4.lookAt(mat4.create(), eye, [0, 0, 0], [0, 1, 0]);
  // keep all that is drawn between the clip planes (see drawnReach)
  const { near, far } = clipPlanes(distance, drawnReach(s));
  // 45° across the shorter side, so a portrait phone sees the whole model too
  const half = (FOVY_DEGREES * Math.PI) / 360;
  const fovy = aspect >= 1 ? 2 * half : 2 * Math.atan(Math.tan(half) / aspect);
  const proj = mat4.perspective(mat4.create(), fovy, aspect, near, far);
  const viewProj = mat4.multiply(mat4.create(), proj, view);

  const normalMatrix = mat3.create();
  if (s.normals === 'naive') mat3.fromMat4(normalMatrix, model); // the artefact: normals bent by the scale
  else mat3.normalFromMat4(normalMatrix, model); // inverse-transpose
  const camWorld = mat4.invert(mat4.create(), view)!; // a lookAt matrix is always invertible
  const cameraPos = vec3.fromValues(camWorld[12], camWorld[13], camWorld[14]);
  const toLight = vec3.fromValues(...lightDirection(s.light));
  // a headlight reads light=az,el in view space (the camera's own axes): it turns with the camera
  if (s.headlight) vec3.transformMat3(toLight, toLight, mat3.fromMat4(mat3.create(), camWorld));
  const lightDir = vec3.fromValues(-toLight[0], -toLight[1], -toLight[2]);
  const modelViewProj = mat4.multiply(mat4.create(), viewProj, model);
  return { model, view, proj, viewProj, modelViewProj, normalMatrix, cameraPos, lightDir };
}

/**
 * e per fragment without a varying: the matrix E with E·(x, y, 1) pointing from the surface seen
 * at window pixel (x, y) (gl_FragCoord.xy, the viewport at vx, vy, vw, vh) towards the eye, not
 * normalised. That point lies on the pixel's ray, so the direction to the eye is the ray's, reversed:
 * the eye minus the ray's point on the far plane. Under a perspective projection that point is an
 * affine function of (x, y) (its w depends on depth alone), so three pixels fix E exactly.
 */
export function eyeRayMatrix(m: Pick<FrameMatrices, 'viewProj' | 'cameraPos'>, vx: number, vy: number, vw: number, vh: number): mat3 {
  // in float64: E's first two columns are differences of nearby far-plane points
  const inv = mat4.invert(new Float64Array(16) as unknown as mat4, m.viewProj);
  if (!inv) return mat3.create();
  const toEye = (x: number, y: number): vec3 => {
    const far = vec3.transformMat4(new Float64Array(3) as unknown as vec3, [((x - vx) / vw) * 2 - 1, ((y - vy) / vh) * 2 - 1, 1], inv);
    return vec3.subtract(far, m.cameraPos, far);
  };
  const o = toEye(0, 0);
  const dx = toEye(1, 0);
  const dy = toEye(0, 1);
  vec3.subtract(dx, dx, o);
  vec3.subtract(dy, dy, o);
  return mat3.fromValues(dx[0], dx[1], dx[2], dy[0], dy[1], dy[2], o[0], o[1], o[2]);
}

/**
 * The eye in the mesh's own coordinates (before the model matrix), into `out`, for the runs of
 * faces turned away (src/mesh/clusters.ts); returns the side a culled side becomes there: −1 where
 * the model matrix mirrors (a negative determinant turns the faces' winding round), else 1. Null
 * where the matrix cannot be inverted.
 */
export function eyeInModel(m: Pick<FrameMatrices, 'model' | 'cameraPos'>, out: vec3): 1 | -1 | null {
  const inverse = mat4.invert(mat4.create(), m.model);
  if (!inverse) return null;
  vec3.transformMat4(out, m.cameraPos, inverse);
  return mat3.determinant(mat3.fromMat4(mat3.create(), m.model)) < 0 ? -1 : 1;
}
