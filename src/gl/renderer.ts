import { vec3, type mat3 } from 'gl-matrix';
import { eyeInModel, eyeRayMatrix, modelScreenRect, type FrameMatrices } from '../camera/orbit';
import { CLUSTER_STRIDE, sentRanges } from '../mesh/clusters';
import type { MeshData, MeshSizes } from '../mesh/mesh-data';
import { defaultSettings, type Settings } from '../settings';
import { surfaceDefines, allSurfaceVariants, blendsAlpha } from '../shading/variants';
import { autoCullSide } from '../shading/auto-cull';
import { NORMAL_LINE_COLOR, normalLineLength } from '../shading/normal-lines';
import { litPerPixel, pixelLightingDefines, PIXEL_LIGHTING_FROM } from '../shading/pixel-lighting';
import { PROBE_VECTOR_COLORS, PROBE_VECTOR_LENGTH, type ProbeArrows } from '../shading/probe';
import { variantKey, type Defines } from '../shading/assemble';
import { MeshBuffers, ReservedBuffers } from './mesh-buffers';
import { FetchBuffers } from './fetch-buffers';
import { PullBuffers, PULL_UNITS } from './pull-buffers';
import { COMPOSITE_UNIT, PEEL_DEPTH_UNIT, PeelTargets } from './peel-targets';
import { NORMAL_BUFFER_UNIT, NO_SURFACE, NormalTarget } from './normal-target';
import { ProgramCache } from './program-cache';
import type { Program } from './program';

const VERT = 'surface.vert.glsl';
const FRAG = 'surface.frag.glsl';
/** Lighting once a pixel: its first pass's fragment stage (the normals), and its second pass. */
const NORMAL_FRAG = 'normal-buffer.frag.glsl';
const LIGHTING_VERT = 'composite.vert.glsl';
const LIGHTING_FRAG = 'pixel-lighting.frag.glsl';

/** Up to how many layers of a translucent surface a pixel blends (depth peeling); any farther are left out. */
export const PEEL_LAYERS = 8;

/** One view of the mesh: its settings and matrices, and its rectangle in the drawing buffer. */
export interface PaneView {
  settings: Settings;
  matrices: FrameMatrices;
  x: number;
  y: number;
  w: number;
  h: number;
  /** The probe's vectors, in the pane it was picked in. */
  probe?: ProbeArrows;
}

/** No WebGL2 in this browser (or it was refused). */
export class NoWebGL2Error extends Error {
  constructor() {
    super('This browser cannot create a WebGL2 context, which Shading Lab needs.');
    this.name = 'NoWebGL2Error';
  }
}

/** An offscreen image (Save PNG at 2x/4x) wider or higher than this GPU's renderbuffers can be. */
export class ImageTooLargeError extends Error {
  constructor(readonly width: number, readonly height: number, readonly max: number) {
    super(`${width}x${height} is larger than this GPU's ${max}px limit`);
    this.name = 'ImageTooLargeError';
  }
}

/**
 * The only place that draws. It reads the settings and the frame matrices and never writes them.
 * All GPU state derives from the mesh data and the shader sources, so a lost context is rebuilt.
 */
export class Renderer {
  readonly gl: WebGL2RenderingContext;
  private cache: ProgramCache;
  private buffers: MeshBuffers | null = null;
  private edges: FetchBuffers | null = null;
  private boundary: FetchBuffers | null = null;
  private pull: PullBuffers | null = null;
  private peel: PeelTargets | null = null;
  private normalTarget: NormalTarget | null = null;
  private normalLines: FetchBuffers | null = null;
  private faceNormalLines: FetchBuffers | null = null;
  private mesh: MeshData | null = null;
  private readonly sources: Record<string, string>;

  constructor(canvas: HTMLCanvasElement, sources: Record<string, string>) {
    const gl = canvas.getContext('webgl2', { antialias: false, alpha: false, depth: true, preserveDrawingBuffer: false });
    if (!gl) throw new NoWebGL2Error();
    this.gl = gl;
    this.sources = sources;
    this.cache = new ProgramCache(gl, sources);
    this.fenceNow('startup');
  }

  private softwareGpu: boolean | undefined;

  /**
   * Whether this context draws in software (SwiftShader, llvmpipe, Windows' WARP), where a million
   * triangles take a good part of a second to draw and work saved on the GPU is worth a short wait.
   * From the renderer's name (Chrome masks it unless asked through WEBGL_debug_renderer_info).
   */
  get software(): boolean {
    if (this.softwareGpu === undefined) {
      const gl = this.gl;
      let name = String(gl.getParameter(gl.RENDERER) ?? '');
      if (/^webkit webgl$/i.test(name)) {
        const info = gl.getExtension('WEBGL_debug_renderer_info');
        if (info) name = String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL) ?? name);
      }
      this.softwareGpu = /swiftshader|llvmpipe|softpipe|basic render driver|software/i.test(name);
    }
    return this.softwareGpu;
  }

  /** How many programs were compiled and linked so far. */
  get compiles(): number {
    return this.cache.compiles;
  }

  /** Meshes uploaded so far, and the bytes of the surface buffers of the current one. */
  uploads = 0;
  get surfaceBytes(): number {
    return this.buffers?.bytes ?? 0;
  }

  private pending: { buffers: MeshBuffers; mesh: MeshData } | null = null;

  /**
   * Starts uploading a mesh: its buffers are allocated now and filled by uploadStep() in slices,
   * while the old mesh (if any) is still the one drawn; the old one is released once the new one
   * is on the GPU. A mesh that differs from the one drawn in its normals alone has those written
   * over at once (see MeshBuffers.sameButNormals).
   */
  setMesh(mesh: MeshData): void {
    if (!this.pending && this.buffers?.sameButNormals(mesh)) {
      // another crease angle's normals for the same vertices: no new buffers, no upload of the rest
      this.buffers.replaceNormals(mesh);
      this.mesh = mesh;
      this.disposeWire(); // (the normal lines and the waved edges read the normals)
      this.uploads++;
      return;
    }
    this.pending?.buffers.dispose();
    this.pending = { buffers: new MeshBuffers(this.gl, mesh, this.reserved), mesh };
    this.dropReservedBuffers();
    this.uploads++;
  }

  private reserved: ReservedBuffers | null = null;

  /** Makes the next mesh's buffers now, from the sizes its file announces (see ReservedBuffers). */
  reserveBuffers(sizes: MeshSizes): void {
    this.dropReservedBuffers();
    this.reserved = new ReservedBuffers(this.gl, sizes);
    // the GPU side clears them (tens of milliseconds): no question to the driver until it is done
    this.fenceNow('queued');
  }

  /** Deletes buffers reserved for a mesh that did not come (or took none of them). */
  dropReservedBuffers(): void {
    this.reserved?.dispose();
    this.reserved = null;
  }

  /** How many of the current mesh's buffers were made before it came. */
  get reusedBuffers(): number {
    return (this.pending?.buffers ?? this.buffers)?.reusedBuffers ?? 0;
  }

  /** A mesh is still being uploaded. */
  get uploading(): boolean {
    return this.pending !== null;
  }

  /** Sends up to `budget` bytes of the pending mesh; true once it is on the GPU and drawn from. */
  uploadStep(budget = Infinity): boolean {
    const p = this.pending;
    if (!p) return true;
    if (!p.buffers.upload(budget)) return false;
    // the GPU side is still copying the last slices in: a question to the driver would wait for them
    this.fenceNow('queued');
    this.pending = null;
    this.buffers?.dispose();
    this.buffers = p.buffers;
    this.disposeWire();
    this.mesh = p.mesh;
    this.meshFrames = 0;
    return true;
  }

  /** The mesh's polygon edges arrived (after its first frame): the wireframe is built from them. */
  edgesChanged(): void {
    this.disposeWire();
  }

  /** Builds every program the UI can reach (surface variants and the edge program); returns how many. */
  compileAll(): number {
    const all: Defines[] = allSurfaceVariants();
    for (const d of all) this.cache.get(VERT, FRAG, d);
    // lighting once a pixel: the first pass for each variant it draws, the second for each of theirs
    const lit = all.filter((d) => litPerPixel(d, { triangles: 1, pixels: 0, from: 0, normalLines: false, antialiased: false }));
    for (const d of lit) this.cache.get(VERT, NORMAL_FRAG, d);
    const lighting = new Map(lit.map((d) => { const l = pixelLightingDefines(d); return [variantKey(l), l]; }));
    for (const l of lighting.values()) this.cache.get(LIGHTING_VERT, LIGHTING_FRAG, l);
    for (const ANIMATE of [0, 1] as const) this.cache.get('edge.vert.glsl', 'edge.frag.glsl', { ANIMATE });
    this.cache.get('composite.vert.glsl', 'composite.frag.glsl', {});
    this.cache.get('probe.vert.glsl', 'probe.frag.glsl', {});
    for (const ANIMATE of [0, 1] as const) for (const FACES of [0, 1] as const) this.cache.get(NORMALS_VERT, 'edge.frag.glsl', { ANIMATE, FACES });
    return all.length + lit.length + lighting.size + 8;
  }

  /**
   * Compiles the variant of `s` (with `defines` on top) with some shader files replaced: a test can
   * prove that a broken shader reports its own file and line.
   */
  tryCompile(s: Settings, overrides: Record<string, string>, defines: Defines = {}): void {
    const cache = new ProgramCache(this.gl, { ...this.sources, ...overrides });
    try {
      cache.get(VERT, FRAG, { ...surfaceDefines(s), ...defines });
    } finally {
      cache.dispose();
    }
  }

  /** Whether a mesh is on the GPU. */
  get hasMesh(): boolean {
    return this.buffers !== null;
  }

  /**
   * Starts compiling every program these panes draw with (both colour variants while no mesh is
   * known) and tells, without waiting, whether all are ready: until then the viewer keeps its last
   * image rather than block the page while the driver compiles.
   */
  prepare(panes: PaneView[]): boolean {
    const before = this.cache.compiles;
    const programs: Program[] = [];
    for (const p of panes) {
      const colors = this.mesh ? [!!this.mesh.fileColors] : [true, false];
      if (this.litOncePerPixel(p.settings, p, p.settings.aa)) {
        const d = this.surfaceDefinesOf(p.settings);
        programs.push(this.cache.prepare(VERT, NORMAL_FRAG, d), this.cache.prepare(LIGHTING_VERT, LIGHTING_FRAG, pixelLightingDefines(d)));
      } else for (const c of colors) programs.push(this.cache.prepare(VERT, FRAG, surfaceDefines(p.settings, c, this.fileAlpha())));
      if (this.edgeQuads(p.settings)) programs.push(this.cache.prepare('edge.vert.glsl', 'edge.frag.glsl', edgeDefines(p.settings)));
      if (this.translucent(p.settings)) programs.push(this.cache.prepare('composite.vert.glsl', 'composite.frag.glsl', {}));
      if (p.probe) programs.push(this.cache.prepare('probe.vert.glsl', 'probe.frag.glsl', {}));
      if (p.settings.normallines) programs.push(this.cache.prepare(NORMALS_VERT, 'edge.frag.glsl', normalLineDefines(p.settings, (this.mesh?.indices.length ?? 1) > 0)));
    }
    // Asking the driver anything waits for every command before the question. So new compiles get
    // a fence (as do new buffers and uploads, see reserveBuffers and uploadStep), and only once the
    // GPU has taken them in is the (then quick) completion status asked; where there is nothing to
    // ask (every program checked, the renderer's name known), nothing waits for that fence.
    if (this.cache.compiles !== before) this.fenceNow('queued');
    this.firstDraw = this.hasMesh && programs.some((p) => !p.drawn); // (without a mesh no program draws)
    if (programs.every((p) => p.checked) && this.softwareGpu !== undefined) return true;
    if (!this.passed('queued')) return false;
    if (!programs.every((p) => p.complete)) return false;
    // done compiling: check them and read their uniforms now, while the GPU has nothing queued (at
    // the first draw the question would wait behind the mesh's upload); a failure shows at that draw
    for (const p of programs) {
      try {
        p.finish();
      } catch {
        // reported by the draw that uses it
      }
    }
    void this.software; // the renderer's name, asked now for the same reason (the first draw reads it)
    return true;
  }

  /**
   * Whether the frame last prepared (prepare) draws with a program no draw has used yet. A software
   * GPU then compiles that program's routines as it draws (50–150 ms under SwiftShader), and a
   * frame drawn straight to a displayed canvas would hold the page's thread that long: the
   * software compositor reads the canvas back, and that read waits for the draw.
   */
  firstDraw = false;

  /**
   * False until the GPU has set the new context up: the first resize of the canvas, or any
   * question to the driver, would wait for that (a tenth of a second under SwiftShader).
   */
  get started(): boolean {
    return this.passed('startup');
  }

  private startup: WebGLSync | null = null;
  /** After commands the GPU side takes a while over (compiles, buffers it clears, uploads): see prepare(). */
  private queued: WebGLSync | null = null;
  private warm: WebGLSync | null = null;
  /** The deferred frame being drawn. */
  private drawn: WebGLSync | null = null;

  /** Whether the GPU has passed the named fence (deleted once passed); true when there is none. */
  private passed(name: Fence): boolean {
    const gl = this.gl;
    const sync = this[name];
    if (!sync) return true;
    if (gl.getSyncParameter(sync, gl.SYNC_STATUS) !== gl.SIGNALED) return false;
    gl.deleteSync(sync);
    this[name] = null;
    return true;
  }

  /** (Re)sets the named fence after every command so far, and sends them to the GPU. */
  private fenceNow(name: Fence): void {
    this.cancelSync(name);
    this[name] = this.gl.fenceSync(this.gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    this.gl.flush();
  }

  private cancelSync(name: Fence): void {
    const sync = this[name];
    if (sync) this.gl.deleteSync(sync);
    this[name] = null;
  }

  /** Triangles (and edge quads) a frame of these panes draws: what decides whether it is deferred. */
  frameCost(panes: PaneView[]): number {
    const b = this.buffers;
    if (!b) return 0;
    let cost = 0;
    for (const p of panes) {
      // A translucent view draws its surface once for the depth and once a layer, and passes over
      // its pixels twice a layer (see drawPeeled): in software, about 0.2 s at 1024x768 whatever
      // the mesh, so such a frame is always deferred there.
      const translucent = this.translucent(p.settings);
      if (translucent && this.software) return Infinity;
      cost += b.triangleCount * (translucent ? PEEL_LAYERS + 1 : 1) + (p.settings.wire !== 'off' ? 2 * b.edgeCount : 0);
      if (p.settings.normallines) cost += 2 * (normalLineDefines(p.settings, b.triangleCount > 0).FACES ? b.triangleCount : b.vertexCount);
    }
    return cost;
  }

  private back: ColorDepthTarget | null = null;

  /** A deferred frame is being drawn by the GPU and is not shown yet. */
  get inFlight(): boolean {
    return this.drawn !== null;
  }

  /**
   * Draws the panes into an offscreen image and returns at once; `present()` shows it once the GPU
   * is done. The canvas is not touched meanwhile, so the page never waits for a long draw: where the
   * browser composites in software it reads the canvas back every frame it changes, and that read
   * would wait for the whole draw (half a second for a million triangles under SwiftShader).
   */
  drawDeferred(panes: PaneView[], width: number, height: number, time = 0, dpr = 1): void {
    const gl = this.gl;
    const back = this.backBuffer(width, height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, back.fb);
    try {
      this.drawPanes(panes, width, height, time, dpr, back.fb);
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    this.fenceNow('drawn');
  }

  /**
   * Runs what showing a deferred frame runs (a clear, a copy, a read back), so that their first-use
   * cost (SwiftShader compiles each routine on first use) is not paid while the page waits for a
   * frame. For a canvas not displayed yet: it copies a cleared image into the canvas's buffer. Reads
   * into a buffer nobody waits for.
   */
  warmUp(width: number, height: number): void {
    const gl = this.gl;
    const back = this.backBuffer(width, height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, back.fb);
    gl.disable(gl.SCISSOR_TEST);
    gl.clearColor(0, 0, 0, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    // the very copy present() makes, at its full size: SwiftShader compiles a blit routine the
    // first time it copies between two formats (60–100 ms here); the canvas is not displayed yet,
    // so nothing reads this image back
    this.blitBack();
    const pbo = gl.createBuffer()!;
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, pbo);
    gl.bufferData(gl.PIXEL_PACK_BUFFER, 128, gl.STREAM_READ);
    gl.bindFramebuffer(gl.FRAMEBUFFER, back.fb);
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, 0);
    // and from the drawing buffer, as the compositor will when the canvas is first shown
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, 4, 4, gl.RGBA, gl.UNSIGNED_BYTE, 64);
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    gl.deleteBuffer(pbo);
    this.fenceNow('warm');
  }

  /** The GPU has done warmUp()'s work (true when it was never asked). */
  get warmed(): boolean {
    return this.passed('warm');
  }

  /** Forgets a deferred frame not shown yet (a direct draw replaces it). */
  cancelDeferred(): void {
    this.cancelSync('drawn');
    this.inPlace = false;
  }

  /** Copies the deferred image to the canvas if the GPU has finished it; false while it has not. */
  present(): boolean {
    if (!this.drawn) return true;
    if (!this.passed('drawn')) return false;
    if (!this.inPlace) this.blitBack();
    this.inPlace = false;
    return true;
  }

  /** The frame in flight was drawn into the canvas itself (drawHidden): nothing to copy. */
  private inPlace = false;

  /**
   * A deferred frame for a canvas not displayed yet (a viewer's first): drawn straight into it,
   * since nothing reads a canvas that is not displayed, and shown (displayed) once the GPU has
   * finished it, as a deferred frame is. So the routines a software GPU compiles for drawing into
   * the canvas itself are compiled then too, not at the first frame drawn straight to the
   * displayed canvas, whose read back by the compositor would wait for them (60–110 ms here).
   */
  drawHidden(panes: PaneView[], width: number, height: number, time = 0, dpr = 1): void {
    this.drawPanes(panes, width, height, time, dpr);
    this.fenceNow('drawn');
    this.inPlace = true;
  }

  private blitBack(): void {
    const gl = this.gl;
    const { fb, width, height } = this.back!;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fb);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  private backBuffer(width: number, height: number) {
    const gl = this.gl;
    if (this.back && this.back.width === width && this.back.height === height) return this.back;
    this.disposeBack();
    this.back = colorDepthTarget(gl, width, height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return this.back;
  }

  private disposeBack(): void {
    this.cancelSync('drawn');
    if (this.back) deleteTarget(this.gl, this.back);
    this.back = null;
  }

  /**
   * Draws several views of the same mesh into one context (viewport + scissor per pane): the
   * compare and terms layouts, and the single view as one pane. `target`: the framebuffer bound
   * (null: the canvas), which a translucent view's passes bind again after drawing elsewhere.
   * `aa`: antialiased (the panes' setting, unless the caller says otherwise).
   */
  drawPanes(panes: PaneView[], width: number, height: number, time = 0, dpr = 1, target: WebGLFramebuffer | null = null, aa = panes[0].settings.aa): void {
    // antialiased: drawn into a multisampled image of the same size, then resolved into the target
    const ms = aa ? this.multisampled(width, height) : null;
    this.antialiased = !!ms;
    if (!ms) return this.drawInto(panes, width, height, time, dpr, target);
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, ms.fb);
    this.drawInto(panes, width, height, time, dpr, ms.fb);
    // The resolve needs the same colour format on both sides: the image targets are RGBA8, but the
    // canvas's own buffer (no alpha) may not be, so it gets the resolved image by a plain copy.
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, ms.fb);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, target ?? this.backBuffer(width, height).fb);
    gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    if (!target) this.blitBack();
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
  }

  /** The frame being drawn is multisampled (see drawPanes). */
  private antialiased = false;

  /** drawPanes into the framebuffer bound, `target`. */
  private drawInto(panes: PaneView[], width: number, height: number, time: number, dpr: number, target: WebGLFramebuffer | null): void {
    const gl = this.gl;
    this.target = { fb: target, width, height };
    const bg = panes[0].settings.bg;
    gl.disable(gl.SCISSOR_TEST);
    gl.viewport(0, 0, width, height);
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    this.autoCulled = 0;
    this.litPerPixel = 0;
    if (!this.buffers) return;
    // The scissor keeps a pane's clears and full-pane passes (see drawPeeled) to its rectangle; a
    // single opaque view needs none, and goes without, as it always did.
    const scissor = panes.length > 1 || panes.some((p) => this.translucent(p.settings));
    this.paneScissor = scissor;
    if (scissor) gl.enable(gl.SCISSOR_TEST);
    for (const p of panes) {
      gl.viewport(p.x, p.y, p.w, p.h);
      gl.scissor(p.x, p.y, p.w, p.h);
      this.pane = p;
      this.drawView(p.settings, p.matrices, eyeRayMatrix(p.matrices, p.x, p.y, p.w, p.h), p.w, p.h, time, dpr);
      if (p.probe) this.drawProbe(p.probe, p.matrices, p.w, p.h, dpr);
    }
    gl.disable(gl.SCISSOR_TEST);
    gl.bindVertexArray(null);
    this.meshFrames++;
  }

  /** Frames drawn of the mesh on the GPU (see litOncePerPixel). */
  private meshFrames = 0;

  /**
   * The multisampled image an antialiased frame is drawn into (RGBA8 colour and 24-bit depth, 4
   * samples or the most the GPU has), made for this size the first time.
   */
  private multisampled(width: number, height: number): ColorDepthTarget {
    const gl = this.gl;
    if (this.ms && this.ms.width === width && this.ms.height === height) return this.ms;
    this.disposeMultisampled();
    return (this.ms = colorDepthTarget(gl, width, height, Math.min(4, gl.getParameter(gl.MAX_SAMPLES) as number)));
  }

  private ms: ColorDepthTarget | null = null;

  private disposeMultisampled(): void {
    if (this.ms) deleteTarget(this.gl, this.ms);
    this.ms = null;
  }

  /** The framebuffer drawPanes draws into, and its size. */
  private target: { fb: WebGLFramebuffer | null; width: number; height: number } = { fb: null, width: 1, height: 1 };

  /** The pane being drawn (drawInto), and whether the frame keeps each pane's draws to it by the scissor. */
  private pane: PaneView | null = null;
  private paneScissor = false;

  /** Panes of the last frame lit once a pixel (see drawLitPerPixel). */
  litPerPixel = 0;
  /** From how many triangles a pixel of a pane it is lit once a pixel (see litPerPixel); settable, for tests of both ways. */
  pixelLightingFrom = PIXEL_LIGHTING_FROM;

  /** Panes of the last frame drawn with the faces turned away culled for speed (see autoCull). */
  autoCulled = 0;
  /** Off: never cull automatically (so a test or the benchmark can compare the two). */
  autoCulling = true;

  /** The face side culled for speed in this view (see autoCullSide), or null. */
  private autoCull(s: Settings, mesh: MeshData): number | null {
    if (!this.autoCulling) return null;
    const side = autoCullSide(s, mesh, this.translucent(s));
    return side === null ? null : side === 'back' ? this.gl.BACK : this.gl.FRONT;
  }

  private drawView(s: Settings, m: FrameMatrices, eyeRay: mat3, width: number, height: number, time: number, dpr: number): void {
    const gl = this.gl;
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);
    const mesh = this.mesh!;
    // the lab's back-face culling (a teaching switch: it shows a mesh's wrongly wound faces), or
    // the automatic kind, which shows nothing
    const auto = this.autoCull(s, mesh);
    if (s.cull || auto !== null) gl.enable(gl.CULL_FACE);
    else gl.disable(gl.CULL_FACE);
    gl.cullFace(auto ?? gl.BACK);
    this.culledSide = !s.cull && auto === null ? 0 : auto === gl.FRONT ? -1 : 1;
    if (auto !== null) this.autoCulled++;
    const wire = this.buffers!.edgeCount > 0 ? s.wire : 'off';
    // Edges alone, drawn as quads, hide behind the surface's depth pushed back by a slope-scaled
    // offset, so that a visible edge always wins the depth test. The overlay needs none: see edgeQuads.
    const quads = wire === 'off' ? null : this.edgeQuads(s);
    if (wire === 'only') {
      gl.enable(gl.POLYGON_OFFSET_FILL);
      gl.polygonOffset(1, 1);
    }
    if (wire !== 'only') this.drawLayers(s, m, eyeRay, time, dpr);
    else if (!s.backedges) {
      // hidden-line removal: the surface in the depth buffer only (opaque: no colour shows)
      gl.colorMask(false, false, false, false);
      this.drawSurface({ ...s, wire: 'off', alpha: false }, m, eyeRay, time, dpr);
      gl.colorMask(true, true, true, true);
    }
    gl.disable(gl.POLYGON_OFFSET_FILL);
    if (quads) {
      if (wire === 'only' && s.backedges) gl.disable(gl.DEPTH_TEST);
      this.drawEdges(s, m, width, height, time, dpr, quads);
    }
    // over the surface, hidden by it where it is in front (with the back edges, like them, not)
    if (s.normallines) this.drawNormalLines(s, m, width, height, time, dpr);
  }

  /**
   * The normals as lines (shaders/normals.vert.glsl), built on first use: the vertex normals, or
   * under facet shading (and for a mesh of triangles) the faces' own normals, which it shades with.
   */
  private drawNormalLines(s: Settings, m: FrameMatrices, width: number, height: number, time: number, dpr: number): void {
    const gl = this.gl;
    const mesh = this.mesh!;
    const defines = normalLineDefines(s, mesh.indices.length > 0);
    const lines = defines.FACES
      ? (this.faceNormalLines ??= FetchBuffers.faceNormalLines(gl, mesh.positions, mesh.waveNormals ?? mesh.normals, mesh.indices))
      : (this.normalLines ??= FetchBuffers.normalLines(gl, mesh.positions, mesh.normals, mesh.waveNormals));
    const p = this.cache.get(NORMALS_VERT, 'edge.frag.glsl', defines);
    gl.useProgram(p.program);
    p.drawn = true;
    gl.uniformMatrix4fv(p.uniform('uModel'), false, m.model);
    gl.uniformMatrix4fv(p.uniform('uViewProj'), false, m.viewProj);
    gl.uniformMatrix3fv(p.uniform('uNormalMatrix'), false, m.normalMatrix);
    gl.uniform2f(p.uniform('uViewport'), width, height);
    gl.uniform1f(p.uniform('uWidth'), NORMAL_LINE_CSS_PX * dpr);
    gl.uniform1f(p.uniform('uLength'), normalLineLength(defines.FACES ? mesh.stats.triangles : mesh.stats.vertices));
    gl.uniform3fv(p.uniform('uEdgeColor'), NORMAL_LINE_COLOR);
    gl.uniform1f(p.uniform('uTime'), time);
    gl.uniform3f(p.uniform('uWave'), s.amp, s.speed, mesh.radius);
    gl.uniform1i(p.uniform('uPositions'), 0);
    gl.uniform1i(p.uniform('uNormals'), 1);
    gl.uniform1i(p.uniform('uTriangles'), 2);
    gl.uniform1i(p.uniform('uWaveNormals'), 2);
    lines.bind();
    gl.disable(gl.CULL_FACE);
    gl.drawArrays(gl.TRIANGLES, 0, 6 * lines.count);
  }

  /** The probe's vectors at its point, over everything, the last on top (shaders/probe.vert.glsl). */
  private drawProbe(a: ProbeArrows, m: FrameMatrices, width: number, height: number, dpr: number): void {
    const gl = this.gl;
    const p = this.cache.get('probe.vert.glsl', 'probe.frag.glsl', {});
    gl.useProgram(p.program);
    p.drawn = true;
    gl.uniform3fv(p.uniform('uPoint'), a.point);
    gl.uniform3fv(p.uniform('uDirs'), a.dirs.flat());
    gl.uniform3fv(p.uniform('uColors'), PROBE_VECTOR_COLORS.flat());
    gl.uniformMatrix4fv(p.uniform('uViewProj'), false, m.viewProj);
    gl.uniform2f(p.uniform('uViewport'), width, height);
    gl.uniform1f(p.uniform('uWidth'), PROBE_LINE_CSS_PX * dpr);
    gl.uniform1f(p.uniform('uLength'), PROBE_VECTOR_LENGTH);
    gl.bindVertexArray(this.emptyVao ??= gl.createVertexArray());
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.drawArrays(gl.TRIANGLES, 0, 6 * a.dirs.length);
    gl.enable(gl.DEPTH_TEST);
  }

  /** Bound for draws that fetch everything from gl_VertexID and uniforms. */
  private emptyVao: WebGLVertexArrayObject | null = null;

  /** The surface variant of `s` for the mesh shown (its colours, and whether any is translucent). */
  private surfaceDefinesOf(s: Settings): Defines {
    return surfaceDefines(s, !!this.mesh?.fileColors, this.fileAlpha());
  }

  /** Whether the mesh's colours have an alpha below 1. */
  private fileAlpha(): boolean {
    return (this.mesh?.stats.minAlpha ?? 1) < 1;
  }

  /**
   * Which polygon edges a view draws as screen-space quads (shaders/edge.vert.glsl), centred on
   * each edge and `wirewidth` wide: all of them for edges alone. The overlay draws its edges in the
   * surface pass (the WIRE variant), which marks the pixels of a face within half the width of its
   * sides: where no face is drawn beyond a side (the border of an open mesh, and the silhouette,
   * where the face beyond is turned away) that half is all, and at 1 pixel it breaks into dashes.
   * So the overlay also draws quads, with the plain depth test, for their half beyond the face: the
   * border's, and for a mesh of at most `overlayQuadEdges` edges that is not translucent every
   * edge's, as it cannot tell the silhouette's. Over the face a quad meets the surface's depth and
   * may or may not win, but the surface pass paints those pixels the edge's colour already
   * (lib/line-nudge.glsl puts both on the same pixels); an edge hidden behind a face stays hidden,
   * with no depth offset to let it through where faces are seen at a grazing angle.
   * Why a limit: under a software GPU quads cost about 1.5–2 µs an edge at 1024x768 (the bunny's
   * 10k edges 13 ms, the sphere's 31k 57 ms, against 11 and 27 for their whole overlay frame
   * without them), and for a million triangles several times the surface. A translucent mesh's
   * edges go into its peeled layers.
   */
  private edgeQuads(s: Settings): 'all' | 'boundary' | null {
    if (s.wire === 'only') return 'all';
    const mesh = this.mesh;
    if (s.wire !== 'overlay' || !mesh) return null;
    if (mesh.edges.length / 2 <= this.overlayQuadEdges && !this.translucent(s)) return 'all';
    return mesh.boundaryEdges.length > 0 ? 'boundary' : null;
  }

  /** The most edges an overlay draws as quads (see edgeQuads); settable, for tests of both ways. */
  overlayQuadEdges = 1 << 15;

  /** Whether this view blends the faces by their alpha (see blendsAlpha). */
  private translucent(s: Settings): boolean {
    return blendsAlpha(s, !!this.mesh?.fileColors, this.fileAlpha());
  }

  /**
   * The surface: opaque, one pass; translucent, by depth peeling (Everitt, "Interactive
   * Order-Independent Transparency", 2001): PEEL_LAYERS passes, each drawing the nearest surface
   * behind the last one drawn (the shader discards what is not behind the depth the last pass
   * stored), each such layer put under the layers in front of it, then all of them over the image.
   * So every pixel blends its faces in depth order, front and back faces alike, up to PEEL_LAYERS of
   * them (a convex mesh has two, the bunny up to about eight). The image's alpha is kept (1), so a
   * saved PNG stays opaque. With the lab's back-face culling on, the faces turned towards the eye alone.
   */
  private drawLayers(s: Settings, m: FrameMatrices, eyeRay: mat3, time: number, dpr: number): void {
    if (this.translucent(s)) this.drawPeeled(s, m, eyeRay, time, dpr);
    else if (this.pane && this.litOncePerPixel(s, this.pane, this.antialiased)) this.drawLitPerPixel(s, m, eyeRay, time, dpr);
    else this.drawSurface(s, m, eyeRay, time, dpr);
  }

  /**
   * Whether a view of the mesh in a pane of this size is lit once a pixel (see litPerPixel). Not
   * in a mesh's first frame, the one its load waits for: a software GPU builds the routines of the
   * two passes and of their target the first time it draws them: a million triangles' first frame
   * took about 60 ms more under SwiftShader than lit per fragment, which then takes only 3–8% more
   * than lit once a pixel. The next frame pays that once, drawn off the page's way (see prepare).
   */
  private litOncePerPixel(s: Settings, pane: { w: number; h: number }, antialiased: boolean): boolean {
    const b = this.buffers;
    if (!b || this.meshFrames === 0) return false;
    const d = this.surfaceDefinesOf(s);
    return litPerPixel(d, { triangles: b.triangleCount, pixels: pane.w * pane.h, from: this.pixelLightingFrom, normalLines: s.normallines, antialiased });
  }

  /**
   * Lighting once a pixel (src/shading/pixel-lighting.ts says when and why): the surface, with the
   * Phong variant's vertex stage, depth-tested into a NormalTarget, where each pixel keeps its
   * nearest normal; then one triangle lights each pixel that has a normal, with the Phong variant's
   * formula, into the image. Both passes, and the target's clears, keep to the part of the pane the
   * model can cover (the scissor, see modelScreenRect): 55% of a 1024x768 view for a model seen
   * whole at the default distance. The image's depth is left as cleared: a view lit this way draws
   * nothing after its surface that tests against it (no edges, no normal lines; the probe's vectors
   * test no depth).
   */
  private drawLitPerPixel(s: Settings, m: FrameMatrices, eyeRay: mat3, time: number, dpr: number): void {
    const gl = this.gl;
    const { fb: target, width, height } = this.target;
    const pane = this.pane!;
    if (this.normalTarget && (this.normalTarget.width !== width || this.normalTarget.height !== height)) this.disposeNormalTarget();
    const t = (this.normalTarget ??= new NormalTarget(gl, width, height));
    const r = modelScreenRect(s, m.proj, pane.x, pane.y, pane.w, pane.h);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(r.x, r.y, r.w, r.h);
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
    gl.clearBufferuiv(gl.COLOR, 0, [NO_SURFACE, 0, 0, 0]);
    gl.clear(gl.DEPTH_BUFFER_BIT);
    this.drawSurface(s, m, eyeRay, time, dpr, NORMAL_FRAG);
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    const defines = pixelLightingDefines(this.surfaceDefinesOf(s));
    const p = this.cache.get(LIGHTING_VERT, LIGHTING_FRAG, defines);
    gl.useProgram(p.program);
    p.drawn = true;
    setUniforms(gl, p, s, m, eyeRay, time, this.mesh?.radius ?? 1, dpr);
    gl.uniform1i(p.uniform('uNormalBuffer'), NORMAL_BUFFER_UNIT);
    gl.activeTexture(gl.TEXTURE0 + NORMAL_BUFFER_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, t.normals);
    gl.activeTexture(gl.TEXTURE0);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.bindVertexArray(this.emptyVao ??= gl.createVertexArray());
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.enable(gl.DEPTH_TEST);
    gl.scissor(pane.x, pane.y, pane.w, pane.h);
    if (!this.paneScissor) gl.disable(gl.SCISSOR_TEST);
    gl.activeTexture(gl.TEXTURE0 + NORMAL_BUFFER_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, null); // (a texture bound while it is drawn into is a feedback loop)
    gl.activeTexture(gl.TEXTURE0);
    this.litPerPixel++;
  }

  private drawPeeled(s: Settings, m: FrameMatrices, eyeRay: mat3, time: number, dpr: number): void {
    const gl = this.gl;
    const { fb: target, width, height } = this.target;
    if (this.peel && (this.peel.width !== width || this.peel.height !== height)) this.disposePeel();
    const t = (this.peel ??= new PeelTargets(gl, width, height));
    // "nothing peeled yet": a depth of 0 everywhere, against which every fragment is behind
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.layerFb[1]);
    gl.clearDepth(0);
    gl.clear(gl.DEPTH_BUFFER_BIT);
    gl.clearDepth(1);
    gl.activeTexture(gl.TEXTURE0 + PEEL_DEPTH_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, t.depth[1]);
    gl.activeTexture(gl.TEXTURE0);
    // the nearest surface's depth in the image, which the edges drawn after it are tested against
    // (pushed back as the opaque surface is where the border's edges are drawn over it)
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    gl.colorMask(false, false, false, false);
    this.drawSurface(s, m, eyeRay, time, dpr);
    gl.colorMask(true, true, true, true);
    gl.disable(gl.POLYGON_OFFSET_FILL); // (the layers compare depths they wrote themselves: none pushed)
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.accumFb);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    for (let i = 0; i < PEEL_LAYERS; i++) {
      // the layer writes depth[i % 2] and is tested against the other, the last layer's
      gl.bindFramebuffer(gl.FRAMEBUFFER, t.layerFb[i % 2]);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.activeTexture(gl.TEXTURE0 + PEEL_DEPTH_UNIT);
      gl.bindTexture(gl.TEXTURE_2D, t.depth[(i + 1) % 2]);
      gl.activeTexture(gl.TEXTURE0);
      this.drawSurface(s, m, eyeRay, time, dpr);
      // under the layers before it: colour += (1 − alpha so far) · its alpha · its colour
      gl.bindFramebuffer(gl.FRAMEBUFFER, t.accumFb);
      this.composite(t.layer, true, gl.ONE_MINUS_DST_ALPHA, gl.ONE, gl.ONE_MINUS_DST_ALPHA, gl.ONE);
    }
    // all of them over the image: colour = layers + (1 − their alpha) · image; the image's alpha kept
    gl.bindFramebuffer(gl.FRAMEBUFFER, target);
    gl.disable(gl.DEPTH_TEST);
    this.composite(t.accum, false, gl.ONE, gl.ONE_MINUS_SRC_ALPHA, gl.ZERO, gl.ONE);
    gl.enable(gl.DEPTH_TEST);
  }

  /**
   * One full-pane pass of the composite program: `image` (premultiplied by its alpha first, or
   * already) blended into the framebuffer bound. Its triangle is front-facing, so the lab's
   * back-face culling keeps it.
   */
  private composite(image: WebGLTexture, premultiply: boolean, srcRgb: number, dstRgb: number, srcA: number, dstA: number): void {
    const gl = this.gl;
    const p = this.cache.get('composite.vert.glsl', 'composite.frag.glsl', {});
    gl.useProgram(p.program);
    p.drawn = true;
    gl.uniform1i(p.uniform('uLayer'), COMPOSITE_UNIT);
    gl.uniform1i(p.uniform('uPremultiply'), premultiply ? 1 : 0);
    gl.activeTexture(gl.TEXTURE0 + COMPOSITE_UNIT);
    gl.bindTexture(gl.TEXTURE_2D, image);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindVertexArray(this.emptyVao ??= gl.createVertexArray());
    gl.enable(gl.BLEND);
    gl.blendFuncSeparate(srcRgb, dstRgb, srcA, dstA);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.disable(gl.BLEND);
  }

  /** The surface with the variant of `s`; `frag`: another fragment stage for its vertex stage (see drawLitPerPixel). */
  private drawSurface(s: Settings, m: FrameMatrices, eyeRay: mat3, time: number, dpr: number, frag = FRAG): void {
    const gl = this.gl;
    const buffers = this.buffers!;
    const p = this.cache.get(VERT, frag, this.surfaceDefinesOf(s));
    gl.useProgram(p.program);
    p.drawn = true;
    setUniforms(gl, p, s, m, eyeRay, time, this.mesh?.radius ?? 1, dpr);
    if (this.translucent(s)) gl.uniform1i(p.uniform('uPeelDepth'), PEEL_DEPTH_UNIT);
    if (s.wire === 'overlay' && buffers.triangleCount > 0) {
      this.pull ??= new PullBuffers(gl, this.mesh!);
      this.pull.bind(s.colors);
      for (const [name, unit] of Object.entries(PULL_UNITS)) gl.uniform1i(p.uniform(`uPull${name[0].toUpperCase()}${name.slice(1)}`), unit);
      gl.uniform3fv(p.uniform('uEdgeColor'), edgeColor(s));
      gl.uniform1f(p.uniform('uWireHalfWidth'), (s.wirewidth * dpr) / 2);
      // (three corners a triangle, in the triangles' order)
      this.drawRanges(s, m, (first, count) => gl.drawArrays(gl.TRIANGLES, 3 * first, 3 * count));
      return;
    }
    buffers.bind(s.colors);
    if (buffers.triangleCount > 0) this.drawRanges(s, m, (first, count) => gl.drawElements(gl.TRIANGLES, 3 * count, gl.UNSIGNED_INT, 12 * first));
    else gl.drawArrays(gl.POINTS, 0, buffers.vertexCount); // a point cloud
  }

  /** Off: a culled frame sends every face (tests compare the two ways). */
  clusterCulling = true;
  /** Triangles the last surface draw sent, of the mesh's (see drawRanges). */
  sentTriangles = 0;
  /** The side of the faces culled in the view being drawn (set by drawView): 1 the back, −1 the front, 0 none. */
  private culledSide: 0 | 1 | -1 = 0;
  private ranges = new Uint32Array(0);
  private readonly eye = vec3.create();

  /**
   * Draws the mesh's triangles with `draw(first, count)`: all at once, or, in a view that culls a
   * side (and moves no vertex: the wave would move them off the bounds), only the runs that may
   * hold a face the GPU would not cull (src/mesh/clusters.ts). The faces left out are all culled
   * faces: the image is the same.
   */
  private drawRanges(s: Settings, m: FrameMatrices, draw: (first: number, count: number) => void): void {
    const c = this.mesh?.clusters;
    const all = this.buffers!.triangleCount;
    const side = this.culledSide && c && c.triangles === all && !s.anim && this.clusterCulling ? eyeInModel(m, this.eye) : null;
    if (!side) {
      this.sentTriangles = all;
      return draw(0, all);
    }
    const runs = c!.bounds.length / CLUSTER_STRIDE;
    if (this.ranges.length < 2 * runs) this.ranges = new Uint32Array(2 * runs);
    const pairs = sentRanges(c!, this.eye, (side * this.culledSide) as 1 | -1, this.ranges);
    let sent = 0;
    for (let i = 0; i < pairs; i++) {
      draw(this.ranges[2 * i], this.ranges[2 * i + 1]);
      sent += this.ranges[2 * i + 1];
    }
    this.sentTriangles = sent;
  }

  private drawEdges(s: Settings, m: FrameMatrices, width: number, height: number, time: number, dpr: number, which: 'all' | 'boundary'): void {
    const gl = this.gl;
    const mesh = this.mesh!;
    // built on first use: a viewer that never shows the wireframe pays nothing, and one that does
    // not animate it holds no normals for it (they are added the first time it is animated)
    let edges = which === 'all' ? this.edges : this.boundary;
    if (!edges || (s.anim && !edges.waves)) {
      edges?.dispose();
      edges = FetchBuffers.edges(gl, mesh.positions, which === 'all' ? mesh.edges : mesh.boundaryEdges, s.anim ? (mesh.waveNormals ?? mesh.normals) : undefined);
      if (which === 'all') this.edges = edges;
      else this.boundary = edges;
    }
    const p = this.cache.get('edge.vert.glsl', 'edge.frag.glsl', edgeDefines(s));
    gl.useProgram(p.program);
    p.drawn = true;
    gl.uniformMatrix4fv(p.uniform('uModelViewProj'), false, m.modelViewProj);
    gl.uniform2f(p.uniform('uViewport'), width, height);
    gl.uniform1f(p.uniform('uWidth'), s.wirewidth * dpr);
    gl.uniform3fv(p.uniform('uEdgeColor'), edgeColor(s));
    gl.uniform1i(p.uniform('uPositions'), 0);
    gl.uniform1i(p.uniform('uEdges'), 1);
    gl.uniform1i(p.uniform('uNormals'), 2);
    gl.uniform1f(p.uniform('uTime'), time);
    gl.uniform3f(p.uniform('uWave'), s.amp, s.speed, mesh.radius);
    edges.bind();
    gl.disable(gl.CULL_FACE);
    gl.drawArrays(gl.TRIANGLES, 0, 6 * edges.count);
  }

  /** Draws into an offscreen framebuffer of any size (Save PNG at 2x/4x) and returns its RGBA rows, bottom first. */
  drawOffscreen(panes: PaneView[], width: number, height: number, time: number, dpr: number): Uint8Array {
    const gl = this.gl;
    const max = gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number;
    if (width > max || height > max) throw new ImageTooLargeError(width, height, max);
    const image = colorDepthTarget(gl, width, height);
    const peel = this.peel;
    const ms = this.ms;
    const normals = this.normalTarget;
    // antialiased, except where the multisampled image would take more than 256 MB (4 samples of
    // 8 bytes: 4x a 1024x768 canvas would take 384 MB), which is drawn without
    const aa = panes[0].settings.aa && width * height * 4 * 8 <= 1 << 28;
    try {
      this.drawPanes(panes, width, height, time, dpr, image.fb, aa);
      return this.readPixels(width, height);
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      deleteTarget(gl, image);
      // depth peeling's textures made for this image's size (at 4x, 16 bytes a pixel: about 200 MB
      // at 4096x3072) go with it; the next translucent frame on screen makes its own again
      if (this.peel !== peel) this.disposePeel();
      if (this.ms !== ms) this.disposeMultisampled(); // (likewise)
      if (this.normalTarget !== normals) this.disposeNormalTarget(); // (likewise)
    }
  }

  /** GPU bytes held by lighting once a pixel's target (a 32-bit normal and a 24-bit depth a pixel). */
  get pixelLightingBytes(): number {
    return this.normalTarget?.bytes ?? 0;
  }

  /** GPU bytes held by depth peeling's textures (two 32-bit depths and two RGBA8 colours a pixel). */
  get peelBytes(): number {
    return this.peel ? this.peel.width * this.peel.height * 16 : 0;
  }

  /** RGBA bytes of the drawing buffer, bottom row first (call in the same task as draw). */
  readPixels(width: number, height: number): Uint8Array {
    const out = new Uint8Array(width * height * 4);
    this.gl.readPixels(0, 0, width, height, this.gl.RGBA, this.gl.UNSIGNED_BYTE, out);
    return out;
  }

  private loseExt: WEBGL_lose_context | null = null;

  /** Loses the context on purpose (WEBGL_lose_context), freeing it for other viewers. */
  releaseContext(): void {
    if (!this.gl.isContextLost()) (this.loseExt ??= this.gl.getExtension('WEBGL_lose_context'))?.loseContext();
  }

  /** Asks for the context back after releaseContext(); `webglcontextrestored` follows, then restore(). */
  reacquireContext(): void {
    if (this.gl.isContextLost()) this.loseExt?.restoreContext();
  }

  /** After webglcontextrestored: every GPU object is rebuilt from the kept mesh data and sources. */
  restore(): void {
    this.cache = new ProgramCache(this.gl, this.sources);
    this.back = this.ms = this.peel = this.normalTarget = this.emptyVao = null; // their objects and the fences went with the old context
    for (const f of FENCES) this[f] = null;
    const mesh = this.pending?.mesh ?? this.mesh;
    this.buffers = this.pending = null;
    this.edges = this.boundary = this.pull = this.normalLines = this.faceNormalLines = null; // their GL objects went with the old context
    if (mesh) {
      this.setMesh(mesh);
      this.uploadStep();
    }
  }

  private disposePeel(): void {
    this.peel?.dispose();
    this.peel = null;
  }

  private disposeNormalTarget(): void {
    this.normalTarget?.dispose();
    this.normalTarget = null;
  }

  private disposeWire(): void {
    this.edges?.dispose();
    this.boundary?.dispose();
    this.pull?.dispose();
    this.normalLines?.dispose();
    this.faceNormalLines?.dispose();
    this.edges = this.boundary = this.pull = this.normalLines = this.faceNormalLines = null;
  }

  dispose(): void {
    this.buffers?.dispose();
    this.pending?.buffers.dispose();
    this.buffers = this.pending = null;
    this.dropReservedBuffers();
    this.disposeWire();
    this.disposeBack();
    this.disposeMultisampled();
    this.disposePeel();
    this.disposeNormalTarget();
    if (this.emptyVao) this.gl.deleteVertexArray(this.emptyVao);
    this.emptyVao = null;
    for (const f of FENCES) this.cancelSync(f);
    this.cache.dispose();
    this.mesh = null;
  }
}

/** The fences a renderer waits on without blocking (see passed()). */
const FENCES = ['startup', 'queued', 'warm', 'drawn'] as const;
type Fence = (typeof FENCES)[number];

/** A framebuffer with RGBA8 colour and 24-bit depth renderbuffers, multisampled if `samples` > 0, left bound. */
function colorDepthTarget(gl: WebGL2RenderingContext, width: number, height: number, samples = 0): ColorDepthTarget {
  const fb = gl.createFramebuffer()!;
  const color = gl.createRenderbuffer()!;
  const depth = gl.createRenderbuffer()!;
  gl.bindRenderbuffer(gl.RENDERBUFFER, color);
  gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.RGBA8, width, height);
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorageMultisample(gl.RENDERBUFFER, samples, gl.DEPTH_COMPONENT24, width, height);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  return { fb, color, depth, width, height };
}

interface ColorDepthTarget {
  fb: WebGLFramebuffer;
  color: WebGLRenderbuffer;
  depth: WebGLRenderbuffer;
  width: number;
  height: number;
}

function deleteTarget(gl: WebGL2RenderingContext, t: ColorDepthTarget): void {
  gl.deleteFramebuffer(t.fb);
  gl.deleteRenderbuffer(t.color);
  gl.deleteRenderbuffer(t.depth);
}

/** The edge colour: the default dark one reads on a lit surface, so edges alone take a light one. */
export function edgeColor(s: Settings): [number, number, number] {
  const d = defaultSettings().wirecolor;
  const isDefault = s.wirecolor.every((c, i) => Math.abs(c - d[i]) < 1 / 512);
  return s.wire === 'only' && isDefault ? [0.85, 0.87, 0.9] : s.wirecolor;
}

const TERMS: Record<Settings['term'], [number, number, number]> = {
  total: [1, 1, 1], ambient: [1, 0, 0], diffuse: [0, 1, 0], specular: [0, 0, 1],
};

const NORMALS_VERT = 'normals.vert.glsl';
/** The vertex normals drawn as lines: their width, in CSS pixels (colour and length: src/shading/normal-lines.ts). */
const NORMAL_LINE_CSS_PX = 1.5;
/** The probe's vectors: their width, in CSS pixels. */
const PROBE_LINE_CSS_PX = 2.5;

/** The edge quads' variant: waved with the surface (shaders/edge.vert.glsl). */
function edgeDefines(s: Settings): Defines {
  return { ANIMATE: s.anim ? 1 : 0 };
}

function normalLineDefines(s: Settings, triangles: boolean): Defines {
  return { ANIMATE: s.anim ? 1 : 0, FACES: s.shading === 'facet' && triangles ? 1 : 0 };
}

/** How wide a point cloud's points are drawn, in CSS pixels. */
const POINT_CSS_PX = 3;

function setUniforms(gl: WebGL2RenderingContext, p: Program, s: Settings, m: FrameMatrices, eyeRay: mat3, time: number, radius: number, dpr: number): void {
  gl.uniformMatrix4fv(p.uniform('uModel'), false, m.model);
  gl.uniformMatrix4fv(p.uniform('uModelViewProj'), false, m.modelViewProj);
  gl.uniformMatrix3fv(p.uniform('uNormalMatrix'), false, m.normalMatrix);
  // a point cloud's points: 3 CSS pixels across at any devicePixelRatio, as the edges' width is
  gl.uniform1f(p.uniform('uPointSize'), POINT_CSS_PX * dpr);
  const [a, d, sp] = TERMS[s.term];
  // the products ρ·L of each term, zero where the terms setting hides it
  scaledRgb(gl, p.uniform('uAmbient'), a * s.ka, s.la);
  scaledRgb(gl, p.uniform('uDiffuse'), d * s.kd, s.ld);
  scaledRgb(gl, p.uniform('uSpecular'), sp * s.ks, s.ls);
  gl.uniform1f(p.uniform('uShininess'), s.shininess);
  gl.uniform3fv(p.uniform('uLightDir'), m.lightDir);
  gl.uniform3fv(p.uniform('uCameraPos'), m.cameraPos);
  gl.uniformMatrix3fv(p.uniform('uEyeRay'), false, eyeRay);
  gl.uniform1f(p.uniform('uToonLevels'), Math.max(2, s.toon));
  gl.uniform1f(p.uniform('uTime'), time);
  gl.uniform3f(p.uniform('uWave'), s.amp, s.speed, radius);
}

function scaledRgb(gl: WebGL2RenderingContext, loc: WebGLUniformLocation | null, k: number, c: readonly number[]): void {
  gl.uniform3f(loc, k * c[0], k * c[1], k * c[2]);
}
