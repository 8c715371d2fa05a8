import { OffParseError } from './off-error';
import type { VertexLayout } from './header';
import { WarningSet } from './off-mesh';
import { DEFAULT_FACE_GREY, nanFaceColour, nanVertexColour, writeGrey, writeRgba } from './color';
import { badVertexWarning, fitsFloat32, greyFaces, skippedFaceWarning, type RawMesh } from './parse-ascii';

/**
 * `OFF BINARY`: 32-bit ints and floats. The spec says big-endian with a colour count per face;
 * PMP writes little-endian without it. Each layout is tried and the one that ends exactly at the end
 * of the data wins (SPEC.md rows 36-37).
 */
export function parseBinaryBody(bytes: Uint8Array, start: number, layout: VertexLayout, line: number, warnings: WarningSet): RawMesh {
  const view = new DataView(bytes.buffer, bytes.byteOffset + start, bytes.length - start);
  const tries: [boolean, boolean, string][] = [
    [false, true, ''],
    [true, true, 'little-endian binary OFF (the spec says big-endian)'],
    [true, false, 'little-endian binary OFF without face colour counts (as PMP writes it)'],
    [false, false, 'binary OFF without face colour counts'],
  ];
  let why = '';
  for (const [le, ncolor, warning] of tries) {
    // a layout's oddities are counted on their own and told only for the layout that wins
    const odd = new WarningSet();
    const r = tryLayout(view, layout, le, ncolor, line, odd);
    if (typeof r === 'string') {
      why ||= r;
      continue;
    }
    if (warning) warnings.add('binary', line, () => warning);
    warnings.merge(odd);
    return r;
  }
  throw new OffParseError(line, `unrecognised binary OFF layout (${why})`);
}

/**
 * One layout's reading, or why it does not fit. What the ASCII reader forgives is forgiven here
 * too, with the same warnings: nan/inf positions (left out of the bounds, their faces dropped),
 * faces of 1 or 2 vertices (skipped), colours out of 0..1 (clamped) or with a nan (the default).
 */
function tryLayout(view: DataView, layout: VertexLayout, le: boolean, ncolor: boolean, line: number, warnings: WarningSet): RawMesh | string {
  const size = view.byteLength;
  if (size < 12) return `only ${size} bytes of binary data, the counts need 12`;
  const nv = view.getInt32(0, le);
  const nf = view.getInt32(4, le);
  if (nv < 0 || nf < 0) return `negative counts ${nv} ${nf}`;
  const floats = layout.dim + (layout.normal ? 3 : 0) + (layout.color ? 4 : 0) + (layout.texcoord ? 2 : 0);
  if (12 + nv * floats * 4 + nf * 16 > size) return `counts ${nv} vertices and ${nf} faces do not fit in ${size} bytes`;
  const positions = new Float32Array(nv * 3); // binary data is float32 already: no base needed
  const normals = layout.normal ? new Float32Array(nv * 3) : undefined;
  const colors = layout.color ? new Float32Array(nv * 4) : undefined;
  let badVertex: Uint8Array | undefined;
  const rgba = [0, 0, 0, 0];
  let p = 12;
  for (let i = 0; i < nv; i++) {
    const w = layout.dim === 4 ? view.getFloat32(p + 12, le) : 1;
    if (w === 0) return `vertex ${i} has w = 0`;
    const x = view.getFloat32(p, le) / w;
    const y = view.getFloat32(p + 4, le) / w;
    const z = view.getFloat32(p + 8, le) / w;
    positions[i * 3] = x;
    positions[i * 3 + 1] = y;
    positions[i * 3 + 2] = z;
    if (!fitsFloat32(x, y, z)) {
      badVertex ??= new Uint8Array(nv);
      badVertex[i] = 1;
      badVertexWarning(line, warnings);
    }
    p += layout.dim * 4;
    for (const part of layout.order) {
      if (part === 'N') for (let c = 0; c < 3; c++, p += 4) normals![i * 3 + c] = view.getFloat32(p, le);
      else if (part === 'C') {
        for (let c = 0; c < 4; c++, p += 4) rgba[c] = view.getFloat32(p, le);
        if (!writeRgba(rgba, 4, true, colors!, i * 4, 1)) nanVertexColour(line, warnings);
      } else p += 8;
    }
  }
  const starts = new Uint32Array(nf + 1);
  const indices: number[] = [];
  let faceColors: Float32Array | undefined;
  let kept = 0;
  for (let f = 0; f < nf; f++) {
    if (p + 4 > size) return `data ends in face ${f}`;
    const n = view.getInt32(p, le);
    p += 4;
    if (n <= 0 || p + n * 4 > size) return `face ${f} has vertex count ${n}`;
    let dropped = false;
    for (let k = 0; k < n; k++, p += 4) {
      const v = view.getInt32(p, le);
      if (v < 0 || v >= nv) return `face ${f}: vertex index ${v} out of range 0..${nv - 1}`;
      if (badVertex && badVertex[v]) dropped = true;
      indices.push(v);
    }
    let nc = 0;
    if (ncolor) {
      if (p + 4 > size) return `data ends in face ${f}`;
      nc = view.getInt32(p, le);
      p += 4;
      if (nc < 0 || nc > 4 || p + nc * 4 > size) return `face ${f} has ${nc} colour components`;
      for (let c = 0; c < nc; c++) rgba[c] = view.getFloat32(p + c * 4, le);
      p += nc * 4;
    }
    if (n < 3 || dropped) {
      indices.length -= n;
      skippedFaceWarning(n < 3, line, warnings);
      continue;
    }
    if (nc >= 3) {
      faceColors ??= greyFaces(nf, kept);
      if (!writeRgba(rgba, nc, true, faceColors, kept * 4, DEFAULT_FACE_GREY)) nanFaceColour(line, warnings);
    } else if (faceColors) writeGrey(faceColors, kept * 4);
    kept++;
    starts[kept] = indices.length;
  }
  if (p !== size) return `${size - p} bytes left after the last face`;
  return {
    positions,
    base: [0, 0, 0],
    vertexCount: nv,
    faceStarts: kept === nf ? starts : starts.slice(0, kept + 1),
    faceIndices: Uint32Array.from(indices),
    vertexColors: colors,
    faceColors: faceColors && kept < nf ? faceColors.slice(0, kept * 4) : faceColors,
    vertexNormals: normals,
    badVertex,
  };
}
