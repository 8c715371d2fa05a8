import { vec3, type mat4 } from 'gl-matrix';

/**
 * The lab's "mouse position → light direction": the pointer, in -1..1 over the canvas, is a point on
 * a virtual hemisphere facing the viewer, (x, y, sqrt(1 − x² − y²)); outside the disc it sits on the
 * rim. The direction is turned from view space to world space and written as azimuth/elevation.
 */
export function pointerToLight(nx: number, ny: number, view: mat4): [number, number] {
  let x = nx, y = ny;
  const r2 = x * x + y * y;
  if (r2 > 1) {
    const r = Math.sqrt(r2);
    x /= r;
    y /= r;
  }
  const z = Math.sqrt(Math.max(0, 1 - x * x - y * y));
  // view → world: the transpose of the view rotation (its rows are the camera axes)
  const d = vec3.fromValues(
    view[0] * x + view[1] * y + view[2] * z,
    view[4] * x + view[5] * y + view[6] * z,
    view[8] * x + view[9] * y + view[10] * z,
  );
  vec3.normalize(d, d);
  return directionToAzEl(d);
}

/** Unit vector → [azimuth about +Y from +Z towards +X, elevation towards +Y], degrees. */
export function directionToAzEl(d: ArrayLike<number>): [number, number] {
  const el = (Math.asin(Math.max(-1, Math.min(1, d[1]))) * 180) / Math.PI;
  const az = Math.abs(d[0]) < 1e-12 && Math.abs(d[2]) < 1e-12 ? 0 : (Math.atan2(d[0], d[2]) * 180) / Math.PI;
  return [Math.round(az * 100) / 100, Math.round(el * 100) / 100];
}
