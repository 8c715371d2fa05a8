import type { Settings } from '../settings';
import { ARCHIVE_NAME, OFF_NAME } from '../load/archive-entry';

interface Labelled {
  label: string;
  x: number;
  y: number;
  w: number;
  h: number;
}

/**
 * RGBA rows from readPixels (bottom row first) → a PNG, with the panes' labels drawn in (the saved
 * grid of a layout carries them, as the page does).
 */
export function pixelsToPng(pixels: Uint8Array, w: number, h: number, labels: Labelled[], dpr: number): Promise<Blob> {
  const out = pixelsToCanvas(pixels, w, h, document.createElement('canvas'));
  const ctx = out.getContext('2d')!;
  ctx.font = `${13 * dpr}px system-ui, sans-serif`;
  ctx.textBaseline = 'top';
  for (const p of labels) {
    const top = h - p.y - p.h;
    const tw = ctx.measureText(p.label).width;
    ctx.fillStyle = 'rgba(16, 19, 26, 0.75)';
    ctx.fillRect(p.x + 6 * dpr, top + 6 * dpr, tw + 12 * dpr, 20 * dpr);
    ctx.fillStyle = '#e8e8e8';
    ctx.fillText(p.label, p.x + 12 * dpr, top + 10 * dpr);
  }
  return new Promise((resolve, reject) => out.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG encoding failed'))), 'image/png'));
}

/** RGBA rows from readPixels (bottom row first) drawn into a 2D canvas, sized to them (Save PNG's, and the view's copy for print). */
export function pixelsToCanvas(pixels: Uint8Array, w: number, h: number, out: HTMLCanvasElement): HTMLCanvasElement {
  out.width = w;
  out.height = h;
  const ctx = out.getContext('2d')!;
  const img = ctx.createImageData(w, h);
  // readPixels rows run bottom-up; an image runs top-down
  for (let y = 0; y < h; y++) img.data.set(pixels.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
  ctx.putImageData(img, 0, 0);
  return out;
}

/** A file name for Save PNG: model and mode, e.g. `bunny-phong-blinn-toon3-2x.png`. */
export function exportFileName(s: Settings, modelName: string, scale = 1): string {
  const model = modelName.replace(ARCHIVE_NAME, '').replace(OFF_NAME, '').replace(/[^\w-]+/g, '_');
  const parts = [model, s.shading];
  if (s.specular === 'blinn') parts.push('blinn');
  if (s.toon) parts.push(`toon${s.toon}`);
  if (s.term !== 'total') parts.push(s.term);
  if (s.wire !== 'off') parts.push(`wire-${s.wire}`);
  if (s.layout !== 'single') parts.push(s.layout);
  if (scale !== 1) parts.push(`${scale}x`);
  return `${parts.join('-')}.png`;
}
