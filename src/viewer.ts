import { vec3, vec4 } from 'gl-matrix';
import { checkSettings, defaultSettings, lightDirection, type Settings } from './settings';
import { frameMatrices, type FrameMatrices } from './camera/orbit';
import { PointerControls } from './camera/controls';
import { pointerToLight } from './camera/trackball';
import { NoWebGL2Error, Renderer, type PaneView } from './gl/renderer';
import { paneLayout, type Pane } from './layout';
import { ShaderCompileError } from './gl/program';
import { SHADER_SOURCES } from './shading/sources';
import { showsTranslucent } from './shading/variants';
import { loadMesh, LoadError, type MeshSource } from './load/load-mesh';
import { modelUrl } from './load/model-url';
import type { EdgeData, MeshData, MeshSizes, MeshStats } from './mesh/mesh-data';
import { creaseJob } from './load/crease-job';
import { sharpCorners } from './mesh/crease';
import { MessageBox } from './ui/message-box';
import { ProgressBox } from './ui/progress-box';
import { HelpOverlay } from './ui/help-overlay';
import { shortcutFor } from './ui/keys';
import { PaneLabels } from './ui/pane-labels';
import { exportFileName, pixelsToCanvas, pixelsToPng } from './ui/png-export';
import { ProbeBox, probeText } from './ui/probe-box';
import { PassingHint } from './ui/passing-hint';
import { FullscreenButton } from './ui/fullscreen-button';
import { describeView } from './ui/description';
import { pickPoint, probeArrows, probeValues, PROBE_VECTOR_LENGTH, type ProbeArrows, type ProbePoint, type ProbeValues } from './shading/probe';

/** How long the light's dot stays after an arrow key moved the light. */
const GIZMO_AFTER_KEY_MS = 1000;
/** Viewers made on this page (each canvas's description has an id of its own). */
let descriptions = 0;
/** What a wheel turn left to the page says (a view that shares its page: PointerControls). */
export const WHEEL_HINT = 'Click the view to zoom with the wheel (or hold Ctrl)';

/** Bytes of a mesh upload sent per task. */
const UPLOAD_SLICE = 2 << 20;

/** What the panel shows about the current model. */
export interface ViewerStats extends MeshStats {
  name: string;
  bytes: number;
  loadMs: number;
  warnings: string[];
  worker: boolean;
  /** The share of corners whose face leans far from the smooth normal there (see sharpCorners): 0 for normals from the file. */
  sharpCorners: number;
}

/**
 * The composition root: one canvas, its renderer, the settings, the pointer controls and the loader.
 * It draws on demand (a setting, a resize, input), never in a perpetual loop. Events: `change`
 * (settings), `load` (a model is shown), `mesh` (a crease angle's normals are drawn, or could not
 * be made), `error` (detail: LoadError or ShaderCompileError), `frame`.
 */
export class Viewer extends EventTarget {
  readonly canvas: HTMLCanvasElement;
  readonly root: HTMLElement;
  /** Frames drawn so far; also written to the root's data-frame attribute. */
  frame = 0;
  stats: ViewerStats | null = null;
  private state: Settings;
  private renderer: Renderer | null = null;
  private controls: PointerControls | null = null;
  private readonly message: MessageBox;
  /** The note: settings the page asked for and did not get (a mistyped key or value), or which of several dropped files shows. */
  private readonly noticeBox: MessageBox;
  private readonly progress: ProgressBox;
  readonly help: HelpOverlay;
  private readonly labels: PaneLabels;
  private readonly passingHint: PassingHint;
  private readonly description: HTMLElement;
  /** The settings and model the description was last written for (both replaced, never changed in place). */
  private described: { state: Settings | null; stats: ViewerStats | null } = { state: null, stats: null };
  readonly fullscreen: FullscreenButton;
  private readonly sharesPage: boolean;
  private abort: AbortController | null = null;
  private readonly gizmo: HTMLElement;
  /** Whether the light is being dragged, and the timer that hides the gizmo after an arrow key's move. */
  private lightDrag = false;
  private gizmoTimer = 0;
  private readonly resize: ResizeObserver;
  private rafId = 0;
  private dirty = false;
  private warmedUp = false;
  private loading: Promise<void> | null = null;
  private loadToken = 0;
  /** The `model` setting whose mesh is shown; null while a file or bytes given to load() are. */
  private loadedModel: string | null = '';
  private bounds: { center: ArrayLike<number>; radius: number } = { center: [0, 0, 0], radius: 1 };
  private readonly base: string;
  private idleWaiters: (() => void)[] = [];
  private disposed = false;

  /**
   * `sharesPage`: the view is part of a page that scrolls (an element on a course page, the app in
   * an iframe), whose scrolling the wheel and a finger's vertical swipe leave to it (PointerControls).
   */
  constructor(container: HTMLElement, initial: Partial<Settings> = {}, opts: { base?: string; sharesPage?: boolean } = {}) {
    super();
    this.base = opts.base ?? document.baseURI;
    this.sharesPage = opts.sharesPage ?? false;
    const problems: string[] = [];
    this.state = { ...defaultSettings(), ...checkSettings(initial as Record<string, unknown>, problems) };
    // a reader who asked for less motion sees the wave stopped at its start until Space plays it
    // (a wave turned on later, by the panel or the page, is one asked for, and runs)
    if (this.state.anim && this.state.time < 0 && window.matchMedia?.('(prefers-reduced-motion: reduce)').matches) this.state.time = 0;
    this.root = document.createElement('div');
    this.root.className = 'sl-viewer';
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'sl-canvas';
    this.canvas.tabIndex = 0;
    // a widget that takes keys and the pointer (a canvas has no role, and its label would go unread)
    this.canvas.setAttribute('role', 'application');
    this.canvas.setAttribute('aria-roledescription', '3D view');
    this.canvas.setAttribute('aria-label', 'Shaded 3D model: drag or the arrow keys move the light, right-drag, Shift+drag or Shift+arrows orbit, the wheel zooms, Space pauses a wave; ? lists the keys');
    // what the view shows, in words, for a screen reader (updated with the frames: see frameShown)
    this.description = document.createElement('div');
    this.description.className = 'sl-sr-only';
    this.description.id = `sl-description-${++descriptions}`;
    this.canvas.setAttribute('aria-describedby', this.description.id);
    this.gizmo = document.createElement('div');
    this.gizmo.className = 'sl-gizmo';
    this.gizmo.hidden = true;
    this.root.append(this.canvas, this.gizmo, this.description);
    container.append(this.root);
    const messages = document.createElement('div');
    messages.className = 'sl-messages';
    this.root.append(messages);
    this.noticeBox = new MessageBox(messages, 'sl-notice');
    this.message = new MessageBox(messages);
    this.ignored(problems);
    this.progress = new ProgressBox(this.root);
    this.help = new HelpOverlay(this.root, this.sharesPage);
    this.passingHint = new PassingHint(this.root);
    this.fullscreen = new FullscreenButton(this.root, container, (m) => this.report(m));
    this.labels = new PaneLabels(this.root);
    this.probeBox = new ProbeBox(this.root);
    // keys act only while this viewer has focus (a press on it gives it: PointerControls): an
    // embedded viewer must not take a course page's keys
    this.canvas.addEventListener('keydown', this.onKey);
    // Not displayed until its first frame is drawn: a software compositor reads a displayed
    // canvas back (a hidden one too) every frame it changes, a new context's first frame included,
    // and that read would wait for the GPU's set-up and compiles. The viewer's box, which the
    // canvas fills, keeps its size and shows the background colour meanwhile.
    this.canvas.style.display = 'none';
    // The context is made in a task of its own once the page has laid the canvas out (after the
    // next frame): its size must be known first, and reading it here would force that layout into
    // this task, which with the context's set-up made one long task (150 ms under SwiftShader).
    requestAnimationFrame(() => setTimeout(() => this.start(), 0));
    this.canvas.addEventListener('webglcontextlost', this.onLost);
    this.canvas.addEventListener('webglcontextrestored', this.onRestored);
    this.paintBackground();
    // The box, not the canvas: showing the canvas with its first frame resizes it from nothing to
    // the box's size, and a large mesh would be drawn a second time for the same pixels.
    this.resize = new ResizeObserver(() => this.requestRender());
    this.resize.observe(this.root);
    window.addEventListener('beforeprint', this.onBeforePrint);
    window.addEventListener('afterprint', this.onAfterPrint);
    this.loadModel(this.state.model);
  }

  /** Creates the renderer (not while suspended: resume does it then), and hands it what has loaded. */
  private start(): void {
    if (this.renderer || this.disposed || this.suspended || this.noWebGL) return;
    try {
      // sized before the context exists: a later resize waits for the GPU to reallocate the buffers
      this.sizeCanvas();
      this.renderer = new Renderer(this.canvas, SHADER_SOURCES);
      this.controls = new PointerControls(this.canvas, {
        settings: () => this.state,
        update: (p) => this.apply(p),
        lightFromPointer: (nx, ny) => this.lightFromPointer(nx, ny),
        dragging: (on) => {
          this.lightDrag = on;
          this.showGizmo(on);
        },
        probeAt: (nx, ny) => this.probeAt(nx, ny),
        wheelLeft: () => this.passingHint.show(WHEEL_HINT),
      }, this.sharesPage);
    } catch (e) {
      if (!(e instanceof NoWebGL2Error)) throw e;
      this.noWebGL = true;
      this.message.show(e.message + ' Try a recent Chrome, Firefox or Safari, with hardware acceleration on.', 'fatal');
      return this.render(); // nothing will be drawn: release whoever waits for a frame
    }
    if (this.shown) {
      // a model that loaded before there was a context
      this.renderer.setMesh(this.shown);
      this.pumpUpload();
    }
    this.requestRender();
  }

  private suspended = false;
  private noWebGL = false;
  /** The mesh of the last load that delivered one (kept for a renderer made after it, and for another crease angle). */
  private meshData: MeshData | null = null;
  /** That mesh as drawn: with the crease angle's normals (meshData itself at 180°). */
  private shown: MeshData | null = null;

  /** The vertices the crease angle split off (copies drawn with another normal). */
  get creaseCopies(): number {
    return Math.max(0, (this.shown?.positions.length ?? 0) - (this.meshData?.positions.length ?? 0)) / 3;
  }

  /** Whether a worker is computing the crease angle's normals (the mesh is drawn as it was meanwhile). */
  get creasePending(): boolean {
    return this.creasing !== null;
  }

  /** Why the crease angle set could not be applied (its worker failed): the mesh is drawn as it was. */
  get creaseFailure(): string | null {
    return this.creaseError;
  }

  private creaseError: string | null = null;

  private creaseAbort: AbortController | null = null;
  /** A large mesh's crease-angle normals on their way from a worker (ready() waits for them). */
  private creasing: Promise<void> | null = null;

  /**
   * Shows the mesh loaded with the crease angle set: at once for a small mesh, and for a large one
   * once a worker has computed it (the mesh as it was stays drawn meanwhile). Fires `mesh`, but
   * for the load's own (`announce` false: its `load` event follows).
   */
  private showCreased(announce = true): void {
    const mesh = this.meshData;
    if (!mesh) return;
    // a job still on its way is superseded: ready() no longer waits for it
    this.creaseAbort?.abort();
    this.creasing = null;
    this.creaseError = null;
    const abort = (this.creaseAbort = new AbortController());
    let job: MeshData | Promise<MeshData>;
    try {
      job = creaseJob(mesh, this.state.crease, abort.signal);
    } catch (e) {
      // (on the page's thread: out of memory, say) the load's own mesh is then drawn as it is
      return this.creaseFailed(e, announce);
    }
    if (!(job instanceof Promise)) return this.showMesh(job, announce);
    const tracked: Promise<void> = job.then(
      (m) => {
        if (this.creaseOver(tracked, abort) && mesh === this.meshData) this.showMesh(m);
      },
      (e: unknown) => {
        if (this.creaseOver(tracked, abort)) this.creaseFailed(e, true);
      },
    );
    this.creasing = tracked;
  }

  /** The crease angle's normals could not be computed: said, and the mesh stays drawn as it was. */
  private creaseFailed(e: unknown, announce: boolean): void {
    this.creaseError = String((e as Error)?.message ?? e);
    this.message.show(`The crease angle's normals could not be computed: ${this.creaseError}`, 'error');
    if (announce) this.dispatchEvent(new CustomEvent('mesh'));
  }

  /**
   * A crease job is over: no longer pending, which is done before `mesh` fires (the panel it
   * refreshes reads creasePending). False where the job was stopped (a newer angle, a new mesh).
   */
  private creaseOver(job: Promise<void>, abort: AbortController): boolean {
    if (this.creasing === job) this.creasing = null;
    return !abort.signal.aborted;
  }

  /** Draws this form of the mesh loaded (see shown). */
  private showMesh(shown: MeshData, announce = true): void {
    if (shown === this.shown) return;
    this.shown = shown;
    this.renderer?.setMesh(shown);
    this.pumpUpload();
    if (announce) this.dispatchEvent(new CustomEvent('mesh'));
  }

  /** Whether a model is on the GPU (the first frame that shows one may already be on screen). */
  get showsMesh(): boolean {
    return this.renderer?.hasMesh ?? false;
  }

  /** A copy of the current settings. */
  get settings(): Settings {
    return structuredClone(this.state);
  }

  /**
   * Partial update; a new `model` starts a load. Fires `change`. Values are checked as the hash's
   * are (checkSettings): a key or value that is not one leaves the setting as it was, and the note
   * (and the console) say why, so a course page's script cannot break the view.
   */
  set(partial: Partial<Settings>): void {
    const problems: string[] = [];
    const checked = checkSettings(partial as Record<string, unknown>, problems);
    this.ignored(problems);
    this.apply(checked);
  }

  /** Settings given from script and left out: told where its author looks (the console) and in the view. */
  private ignored(problems: string[]): void {
    if (!problems.length) return;
    for (const p of problems) console.warn(`shading-lab: ${p}`);
    this.notice(problems);
  }

  /** set() for values made here (the pointer, the keys), which need no check. */
  private apply(partial: Partial<Settings>): void {
    const before = this.state;
    this.state = { ...this.state, ...partial };
    if (partial.model !== undefined && partial.model !== before.model) this.loadModel(partial.model);
    if (partial.crease !== undefined && partial.crease !== before.crease) this.showCreased();
    this.placeGizmo();
    this.paintBackground();
    this.requestRender();
    this.dispatchEvent(new CustomEvent('change', { detail: this.settings }));
  }

  /** The `model` setting whose mesh is shown, or null while a file or bytes given to load() are shown. */
  get modelShown(): string | null {
    return this.loadedModel;
  }

  /**
   * Sets `model` and shows it, even where the setting names it already while a file is shown (the
   * panel's model picker, after a file was opened).
   */
  showModel(model: string): void {
    if (model === this.state.model && this.loadedModel !== model) this.loadModel(model);
    else this.set({ model });
  }

  /** Loads a URL, a File or bytes; on failure the previous mesh stays and `error` fires. */
  load(source: MeshSource, name?: string): Promise<void> {
    return this.startLoad(source, name);
  }

  private startLoad(source: MeshSource, name?: string, model?: string): Promise<void> {
    const label = name ?? (typeof source === 'string' ? source.split('/').pop()! : source instanceof File ? source.name : 'model.off');
    const token = ++this.loadToken;
    this.abort?.abort(); // (its workers stop: a verdict the shown mesh waited for will not come)
    this.sealedWait = null;
    this.edgesWhenShown = null;
    const abort = (this.abort = new AbortController());
    // the bar appears only for loads that take a while (progressDelay), then follows the download
    let last: [string, number | null] = [`Loading ${label}…`, null];
    let visible = false;
    let early: MeshData | null = null;
    const timer = setTimeout(() => {
      // nothing to show once this load's mesh is drawn, though a worker load still finds its edges
      if (token !== this.loadToken || early) return;
      visible = true;
      this.progress.show(last[0], last[1], () => abort.abort());
    }, this.progressDelay);
    const onProgress = (stage: 'fetch' | 'parse', loaded: number, total: number) => {
      // while parsing, the bar stays full (the file is in) rather than animate: the parse is one
      // call in the worker, with no progress to tell, and an animated bar keeps the page
      // repainting, which under a software compositor takes CPU from the parse (see ProgressBox)
      last = stage === 'fetch'
        ? [`Loading ${label}: ${(loaded / 1048576).toFixed(1)} MB`, total > 0 ? loaded / total : null]
        : [`Parsing ${label}…`, 1];
      if (visible && !early && token === this.loadToken) this.progress.show(last[0], last[1], () => abort.abort());
    };
    // a worker load hands the mesh over before its edges are found: upload and draw it at once
    const onMesh = (mesh: MeshData, sealedToCome = false, edgesNow?: () => void) => {
      if (token !== this.loadToken || this.disposed) return;
      early = mesh;
      // its worker finds the rest of its edges once the mesh is shown: at once where nothing draws
      if (this.renderer) this.edgesWhenShown = edgesNow ?? null;
      else edgesNow?.();
      this.sealedWait = sealedToCome ? { until: 0 } : null;
      this.meshData = mesh;
      this.probed = null; // a point of the mesh before
      clearTimeout(timer);
      this.progress.hide();
      this.bounds = { center: mesh.center, radius: mesh.radius };
      // a small mesh creased at once, a large one drawn as it is until its creased copy comes
      this.shown = null;
      this.showCreased(false);
      if (!this.shown) this.showMesh(mesh, false);
    };
    // a large file's GPU buffers are made while it downloads, from the sizes its counts announce
    const onSizes = (sizes: MeshSizes) => {
      if (token === this.loadToken && !this.disposed) this.renderer?.reserveBuffers(sizes);
    };
    // the verdict a first frame may be waiting for (see sealedWaitMs): the next tick draws it
    const onSealed = () => {
      if (token === this.loadToken) this.sealedWait = null;
    };
    const job = loadMesh(source, label, { signal: abort.signal, onProgress, onMesh, onSealed, onSizes }).then(
      (r) => {
        if (token !== this.loadToken || this.disposed) return;
        this.sealedWait = null;
        // a worker load's mesh is up already and its edges just came; any other load uploads now
        const edgesCame = early === r.mesh;
        if (edgesCame) {
          // the creased copy indexes the same vertices first: the edges hold for it too
          if (this.shown !== r.mesh) Object.assign(this.shown!, edgeData(r.mesh));
          this.renderer?.edgesChanged();
        }
        else onMesh(r.mesh);
        const sharp = r.mesh.stats.normalsFromFile ? 0 : sharpCorners(r.mesh);
        this.stats = { ...r.mesh.stats, name: r.name, bytes: r.bytes, loadMs: r.loadMs, warnings: r.warnings, worker: r.worker, sharpCorners: sharp };
        this.loadedModel = model ?? null;
        this.message.hide();
        // the edges change the image only where edges are drawn (the culling they may allow changes
        // no pixel): no second draw of a large mesh just after its first
        if (!edgesCame || this.panes().some((p) => p.settings.wire !== 'off')) this.requestRender();
        this.dispatchEvent(new CustomEvent('load', { detail: this.stats }));
      },
      (e: unknown) => {
        if (token !== this.loadToken || this.disposed) return;
        this.progress.hide();
        this.renderer?.dropReservedBuffers();
        const err = e instanceof LoadError ? e : new LoadError(label, String((e as Error)?.message ?? e));
        this.message.show(err.message, 'error');
        // the previous mesh stays: put its name back so the hash and panel tell the truth
        if (this.loadedModel && this.state.model !== this.loadedModel) {
          this.state = { ...this.state, model: this.loadedModel };
          this.dispatchEvent(new CustomEvent('change', { detail: this.settings }));
        }
        this.dispatchEvent(new CustomEvent('error', { detail: err }));
        this.requestRender();
      },
    );
    const tracked = job.finally(() => {
      clearTimeout(timer);
      if (this.loading === tracked) this.loading = null;
    });
    this.loading = tracked;
    return tracked;
  }

  private loadModel(model: string): void {
    void this.startLoad(modelUrl(model, this.base), model, model);
  }

  /**
   * Resolves once no load is pending and the frame that shows the current state is drawn (at once
   * for a viewer without a context, e.g. off-screen: scroll it into view and await ready again).
   */
  async ready(): Promise<void> {
    while (this.loading || this.creasing) await (this.loading ?? this.creasing);
    // the current state is on screen already: drawing it again would only cost time
    if (this.frame > 0 && !this.dirty && !this.renderer?.inFlight) return;
    await new Promise<void>((resolve) => {
      this.idleWaiters.push(resolve);
      // a frame already on its way will do; otherwise draw one (a still viewer has none scheduled)
      if (this.dirty || this.renderer?.inFlight) this.schedule();
      else this.requestRender();
    });
    if (this.loading || this.creasing) return this.ready();
  }

  /**
   * Frames that draw at least this many triangles (summed over panes, edges counted twice) are drawn
   * offscreen and shown once the GPU has finished them, so the page stays responsive while a slow
   * GPU (or SwiftShader) draws a large mesh. Lighter frames draw straight to the canvas.
   */
  deferAbove = 150_000;

  /**
   * How long (ms) a mesh's first frame, when it is deferred (a heavy one, see deferAbove, or one
   * that draws with a program for the first time) and the GPU draws in software, may wait once the
   * mesh is on the GPU for the edge worker's word on whether the surface is sealed, when that is
   * still to come. A sealed surface is drawn with its faces turned away culled, which under
   * SwiftShader takes about 0.2 s off a million-triangle frame; the word mostly comes while the mesh
   * uploads, and when it does not, within a few tens of milliseconds.
   * A hardware GPU draws that frame in milliseconds, culled or not: it does not wait.
   */
  sealedWaitMs = 100;

  /** The first frame of the mesh just loaded waits for its sealed verdict (until: the deadline, 0 = not started). */
  private sealedWait: { until: number } | null = null;

  /**
   * Tells the worker of the mesh just loaded that it is shown (see LoadOptions.onMesh): called with
   * the first frame drawn from it. Under SwiftShader that frame's draw takes both cores for a few
   * tenths of a second for a million triangles, and the edge lists found beside it slowed it.
   */
  private edgesWhenShown: (() => void) | null = null;

  /** A load shows its progress box once it has taken this long (ms): quick loads show none. */
  progressDelay = 300;

  /**
   * Feeds a pending mesh upload to the GPU a slice per task (a few megabytes), then draws: a million
   * triangles are 20 MB, and sent at once they would hold the page's thread for most of 0.1 s.
   */
  private pumpUpload(): void {
    const r = this.renderer;
    if (!r || this.disposed || r.gl.isContextLost()) return;
    if (r.uploadStep(UPLOAD_SLICE)) this.requestRender();
    else setTimeout(() => this.pumpUpload(), 0);
  }

  requestRender(): void {
    this.dirty = true;
    this.schedule();
  }

  private schedule(): void {
    if (this.rafId || this.disposed) return;
    this.rafId = requestAnimationFrame(this.tick);
  }

  /**
   * One animation frame: show a deferred frame the GPU has finished, or draw the current state if it
   * changed. Nothing here waits for the GPU: while programs compile or a deferred frame is drawn,
   * the canvas keeps its last image and the next frame looks again.
   */
  private readonly tick = (): void => {
    this.rafId = 0;
    const r = this.renderer;
    if (!r || this.disposed || r.gl.isContextLost()) return this.render();
    if (!r.started) return this.schedule();
    if (r.uploading) return; // the upload pump asks for the frame when the mesh is on the GPU
    if (!this.warmedUp) {
      // Before the first frame: run once what showing a frame runs (a clear, a full-size copy to
      // the canvas, a read back: the first use of each costs SwiftShader a compile), and wait until
      // the GPU is done with it, so the first frame's own read back waits for nothing else. Only
      // while the canvas is not displayed: the copy lands in its buffer.
      this.warmedUp = true;
      if (this.frame === 0) r.warmUp(this.canvas.width, this.canvas.height);
    }
    if (!r.warmed) return this.schedule();
    if (r.inFlight) {
      if (!r.present()) return this.schedule();
      this.frameShown();
      // the next frame is drawn in the next tick, so this one's presentation does not wait for it
      if (this.dirty) this.schedule();
      return;
    }
    if (!this.dirty) return;
    const { width, height } = this.sizeCanvas();
    const views = this.paneViews(width, height);
    if (!r.prepare(views)) return this.schedule();
    // the first model is still loading (the viewer's box shows the background colour): the
    // programs are compiled meanwhile, and the load draws when it lands
    if (!r.hasMesh && this.loading) return;
    // light frames go straight to the canvas, but not one that draws with a program for the first
    // time in software: that draw compiles its routines, and the page would wait for it
    if (r.frameCost(views) < this.deferAbove && !(r.firstDraw && r.software)) return this.drawDirect(r, views, width, height);
    if (this.sealedWait && r.software) {
      // a deferred first frame drawn in software: give the sealed verdict its moment (the ticks go on
      // meanwhile, and the first after it comes draws)
      const now = performance.now();
      this.sealedWait.until ||= now + this.sealedWaitMs;
      if (now < this.sealedWait.until) return this.schedule();
      this.sealedWait = null;
    }
    this.dirty = false;
    const hidden = this.canvas.style.display === 'none'; // (see drawHidden)
    const [time, dpr] = [this.animationTime(), window.devicePixelRatio || 1];
    this.drawing(() => (hidden ? r.drawHidden(views, width, height, time, dpr) : r.drawDeferred(views, width, height, time, dpr)));
    this.schedule();
  };

  /** Says in the view what went wrong with something the user asked for (Save PNG, say). */
  report(message: string): void {
    this.message.show(message, 'error');
  }

  private drawing(draw: () => void): void {
    try {
      draw();
    } catch (e) {
      if (!(e instanceof ShaderCompileError)) throw e;
      this.message.show(e.message, 'error');
      this.dispatchEvent(new CustomEvent('error', { detail: e }));
    }
  }

  /**
   * A note in the view's corner: what was ignored of the settings a page gave (lines from parseHash
   * or parseSetting, under a heading that counts them), or the lines under `heading`; none hides it.
   * It stays until dismissed or replaced: a load does not hide it.
   */
  notice(lines: string[], heading?: string): void {
    if (!lines.length) return this.noticeBox.hide();
    heading ??= lines.length === 1 ? 'A setting was ignored:' : `${lines.length} settings were ignored:`;
    this.noticeBox.show([heading, ...lines.map((p) => `• ${p}`)].join('\n'), 'notice');
  }

  /** Draws now, straight to the canvas (tests read pixels right after, in the same task). */
  render(): void {
    if (!this.renderer || this.disposed || this.renderer.gl.isContextLost()) {
      // nothing can be drawn (no WebGL2, or an off-screen viewer that gave its context back):
      // do not keep `ready` waiting for a frame that will not come; a context about to be made
      // (start) draws one
      const starting = !this.renderer && !this.disposed && !this.noWebGL && (!this.suspended || this.visibilityPending);
      if (!this.loading && !starting) for (const w of this.idleWaiters.splice(0)) w();
      return;
    }
    const r = this.renderer;
    r.uploadStep(); // what is loaded is what is drawn: finish a pending upload now
    const { width, height } = this.sizeCanvas();
    this.drawDirect(r, this.paneViews(width, height), width, height);
  }

  /** Draws these views straight to the canvas (the tick's light frames come with theirs made). */
  private drawDirect(r: Renderer, views: PaneView[], width: number, height: number): void {
    r.cancelDeferred(); // an older deferred image must not land over this one
    this.dirty = false;
    this.drawing(() => r.drawPanes(views, width, height, this.animationTime(), window.devicePixelRatio || 1));
    this.frameShown();
  }

  private readonly probeBox: ProbeBox;
  /** The point the probe shows (probe mode), in the pane it was picked in. */
  private probed: { pane: number; point: ProbePoint } | null = null;
  /** The probe as the frame last drawn has it (its vectors drawn), for the box shown with that frame: evaluated once. */
  private drawnProbe: { values: ProbeValues; arrows: ProbeArrows; view: Pane & PaneView } | null = null;

  /** Probe mode: picks the surface point under the pointer (−1..1 over the canvas), or none off the model. */
  private probeAt(nx: number, ny: number): void {
    const mesh = this.shown;
    if (!mesh) return;
    const { index, pane, x, y } = this.paneAt(nx, ny);
    const point = pickPoint(mesh, this.matrices(pane), pane.settings, this.animationTime(), x, y);
    this.probed = point ? { pane: index, point } : null;
    this.requestRender(); // its vectors are drawn with the frame, which shows the box too
  }

  /** The probe's values at its point for the view as set and drawn; null without a point (or with probe mode off). */
  get probe(): ProbeValues | null {
    return this.probeIn(this.panes(), (p) => this.matrices(p))?.values ?? null;
  }

  /** The probe's values in the pane of these it was picked in, with that pane's matrices; null without a point. */
  private probeIn<P extends Pane>(panes: P[], matrices: (p: P) => FrameMatrices): { values: ProbeValues; pane: P } | null {
    const pane = this.probed && this.state.probe && this.shown ? panes[this.probed.pane] : undefined;
    const values = pane && probeValues(this.shown!, pane.settings, matrices(pane), this.probed!.point, this.animationTime());
    return values ? { values, pane: pane! } : null;
  }

  /** The probe's box and marker, for the frame shown. */
  private showProbe(): void {
    if (!this.state.probe) return this.probeBox.show(null);
    const labelled = this.state.layout !== 'single';
    const drawn = this.drawnProbe;
    if (!drawn) return this.probeBox.show('hint', labelled);
    const v = drawn.values;
    const pane = drawn.view; // the pane as that frame drew it, with its matrices
    const viewProj = pane.matrices.viewProj;
    const scale = this.canvas.clientWidth / Math.max(1, this.canvas.width); // CSS px per drawing-buffer px
    // a world point on the screen, in CSS px from the view's top left
    const onScreen = (p: ArrayLike<number>) => {
      const clip = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], viewProj);
      return { x: (pane.x + ((clip[0] / clip[3] + 1) / 2) * pane.w) * scale, y: this.canvas.clientHeight - (pane.y + ((clip[1] / clip[3] + 1) / 2) * pane.h) * scale };
    };
    const { x, y } = onScreen(v.position);
    const tips = drawn.arrows.dirs.map((d) => onScreen(v.position.map((c, k) => c + PROBE_VECTOR_LENGTH * d[k])));
    const s = this.stats;
    const translucent = !!s && showsTranslucent(pane.settings, s);
    // the pane's rectangle from the top left, in CSS px (pane.y counts from the bottom, as GL does)
    const rect = { x: pane.x * scale, y: this.canvas.clientHeight - (pane.y + pane.h) * scale, w: pane.w * scale, h: pane.h * scale };
    this.probeBox.show({ text: probeText(v, pane.settings, labelled ? pane.label : '', translucent), x, y, pane: rect, tips }, labelled);
  }

  /** Where the probe's box is shown, in CSS px from the view's top left; null while it is hidden. */
  get probeBoxRect(): { x: number; y: number; w: number; h: number } | null {
    return this.state.probe ? this.probeBox.rect : null;
  }

  private frameShown(): void {
    this.showProbe();
    // displayed with its first frame: until then the compositor has nothing to read back
    this.canvas.style.display = '';
    this.frame++;
    this.root.dataset.frame = String(this.frame);
    // (written again only where the settings or the model changed: not for each frame of a wave)
    if (this.described.state !== this.state || this.described.stats !== this.stats) {
      this.described = { state: this.state, stats: this.stats };
      const words = describeView(this.state, this.stats);
      if (this.description.textContent !== words) this.description.textContent = words;
    }
    this.dispatchEvent(new CustomEvent('frame', { detail: this.frame }));
    if (this.edgesWhenShown && !this.renderer?.uploading) {
      const now = this.edgesWhenShown;
      this.edgesWhenShown = null;
      now();
    }
    // `ready` waits for the frame that shows the current state: not one that changed while drawing
    if (!this.loading && !this.dirty) for (const w of this.idleWaiters.splice(0)) w();
    // a running animation is the one case that draws continuously; a still viewer draws nothing
    if (this.state.anim && this.state.time < 0) this.requestRender();
  }

  /**
   * Pointer (−1..1 over the canvas) → light=az,el. In a layout the position is taken inside the
   * pane under the pointer, so dragging in any pane moves the one light all panes share.
   */
  private lightFromPointer(nx: number, ny: number): [number, number] {
    const { pane, x, y } = this.paneAt(nx, ny);
    return pointerToLight(x, y, this.matrices(pane).view);
  }

  /** The pane under the pointer (−1..1 over the canvas; the first where none is), and the pointer in it (−1..1). */
  private paneAt(nx: number, ny: number): { index: number; pane: Pane; x: number; y: number } {
    const w = this.canvas.width, h = this.canvas.height;
    const px = ((nx + 1) / 2) * w, py = ((ny + 1) / 2) * h; // bottom-left origin, like the panes
    const panes = this.panes();
    const index = Math.max(0, panes.findIndex((q) => px >= q.x && px < q.x + q.w && py >= q.y && py < q.y + q.h));
    const pane = panes[index];
    return { index, pane, x: ((px - pane.x) / pane.w) * 2 - 1, y: ((py - pane.y) / pane.h) * 2 - 1 };
  }

  /** Seconds: the fixed `time` setting, or the clock since the page started when time = -1. */
  animationTime(): number {
    return this.state.time >= 0 ? this.state.time : performance.now() / 1000 - this.clockOffset;
  }

  /** Seconds the clock is behind the page's: a wave played again after a pause goes on from where it stopped. */
  private clockOffset = 0;

  /** Space: the wave stopped where it is (a fixed `time`, which a link keeps), or running again from there. */
  private playPause(): void {
    if (this.state.time < 0) return this.apply({ time: Math.round(this.animationTime() * 100) / 100 });
    this.clockOffset = performance.now() / 1000 - this.state.time;
    this.apply({ time: -1 });
  }

  /** The matrices of the current view (tests use them for the CPU reference); `pane` for a layout's pane. */
  matrices(pane?: Pane): FrameMatrices {
    const w = pane ? pane.w : this.canvas.width;
    const h = pane ? pane.h : this.canvas.height;
    return frameMatrices(pane ? pane.settings : this.state, this.bounds, w > 0 && h > 0 ? w / h : 1);
  }

  /** The panes of the current layout (one for `single`), in drawing-buffer pixels. */
  panes(width = this.canvas.width, height = this.canvas.height): Pane[] {
    return paneLayout(this.state, width, height);
  }

  private paneViews(width: number, height: number): PaneView[] {
    const panes = this.panes(width, height);
    this.labels.place(panes, width, height);
    const views: (Pane & PaneView)[] = panes.map((p) => ({ ...p, matrices: this.matrices(p) }));
    // the probe, evaluated with the matrices the frame draws with
    const at = this.probeIn(views, (v) => v.matrices);
    this.drawnProbe = at && { values: at.values, arrows: probeArrows(at.values), view: at.pane };
    if (at) at.pane.probe = this.drawnProbe!.arrows;
    return views;
  }


  /** Draws and returns the canvas pixels (RGBA, bottom row first). */
  readPixels(): { width: number; height: number; data: Uint8Array } {
    this.render();
    const { width, height } = this.canvas;
    return { width, height, data: this.renderer ? this.renderer.readPixels(width, height) : new Uint8Array(width * height * 4) };
  }

  /** Testing and teaching aids: compile every variant; count compiles; compile with patched files. */
  get renderStats(): { compiles: number; uploads: number; surfaceBytes: number; peelBytes: number; pixelLightingBytes: number; autoCulled: number; litPerPixel: number; reusedBuffers: number; software: boolean } {
    const r = this.renderer;
    return { compiles: r?.compiles ?? 0, uploads: r?.uploads ?? 0, surfaceBytes: r?.surfaceBytes ?? 0, peelBytes: r?.peelBytes ?? 0, pixelLightingBytes: r?.pixelLightingBytes ?? 0, autoCulled: r?.autoCulled ?? 0, litPerPixel: r?.litPerPixel ?? 0, reusedBuffers: r?.reusedBuffers ?? 0, software: r?.software ?? false };
  }
  compileAllVariants(): number {
    return this.renderer?.compileAll() ?? 0;
  }
  tryCompile(overrides: Record<string, string>, defines: Record<string, 0 | 1> = {}): void {
    this.renderer?.tryCompile(this.state, overrides, defines);
  }

  private sizeCanvas(): { width: number; height: number } {
    const dpr = window.devicePixelRatio || 1;
    // the canvas fills the viewer's box (which has its size even while the canvas is not displayed)
    const w = Math.max(1, Math.round(this.root.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.root.clientHeight * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    return { width: w, height: h };
  }

  /** The canvas's CSS background is the clear colour: what shows before the first frame lands. */
  private paintBackground(): void {
    const [r, g, b] = this.state.bg.map((c) => Math.round(c * 255));
    this.root.style.backgroundColor = this.canvas.style.backgroundColor = `rgb(${r}, ${g}, ${b})`;
  }

  /** The light gizmo shown or hidden (and placed). */
  private showGizmo(on: boolean): void {
    clearTimeout(this.gizmoTimer);
    this.gizmo.hidden = !on;
    this.placeGizmo();
  }

  /** The light gizmo: a dot where the light direction meets the view (shown while dragging, and for a moment after an arrow key). */
  private placeGizmo(): void {
    if (this.gizmo.hidden) return;
    const d = lightDirection(this.state.light);
    const v = this.matrices().view;
    const dir = vec3.transformMat4(vec3.create(), d, v);
    vec3.sub(dir, dir, vec3.transformMat4(vec3.create(), [0, 0, 0], v));
    this.gizmo.style.left = `${50 + dir[0] * 50}%`;
    this.gizmo.style.top = `${50 - dir[1] * 50}%`;
    this.gizmo.classList.toggle('sl-behind', dir[2] < 0);
  }

  private readonly onKey = (e: KeyboardEvent): void => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === '?') this.help.toggle();
    else if (e.key === 'Escape') this.help.toggle(false);
    else if (e.key === 'f') this.fullscreen.toggle();
    else if (e.key === ' ') {
      if (!this.state.anim) return; // (the page's own Space)
      this.playPause();
    } else {
      const change = shortcutFor(e.key, this.state, e.shiftKey);
      if (!change) return;
      this.apply(change);
      // where an arrow key moved the light to, for a moment
      if (change.light && !this.lightDrag) {
        this.showGizmo(true);
        this.gizmoTimer = window.setTimeout(() => this.showGizmo(this.lightDrag), GIZMO_AFTER_KEY_MS);
      }
    }
    e.preventDefault();
  };

  /**
   * A PNG of the current view at `scale` times the canvas size, drawn again offscreen at that size
   * (not upscaled): for lab reports.
   */
  async toBlob(scale = 1): Promise<Blob> {
    if (!this.renderer) throw new Error('no WebGL2: nothing to save');
    this.renderer.uploadStep(); // save what is loaded, not the model before it
    this.sizeCanvas();
    const w = this.canvas.width * scale;
    const h = this.canvas.height * scale;
    const dpr = (window.devicePixelRatio || 1) * scale;
    const views = this.offscreenViews(w, h);
    const pixels = this.renderer.drawOffscreen(views, w, h, this.animationTime(), dpr);
    return pixelsToPng(pixels, w, h, views.length > 1 ? views : [], dpr);
  }

  /** The panes of an image drawn offscreen at this size (Save PNG, print), with their matrices. */
  private offscreenViews(width: number, height: number) {
    return this.panes(width, height).map((p) => ({ ...p, matrices: this.matrices(p) }));
  }

  /** A file name for Save PNG: model and mode, e.g. `bunny-phong-blinn-toon3.png`. */
  fileName(scale = 1): string {
    return exportFileName(this.state, this.stats?.name ?? this.state.model, scale);
  }

  /** Gives the WebGL context back (off-screen viewers: browsers keep only about 16 alive). */
  suspend(): void {
    this.suspended = true;
    this.renderer?.releaseContext();
  }

  /**
   * Suspended until the page says whether the viewer is on screen (an element's first visibility
   * report, a frame later): `ready` waits for that report, where a viewer known to be off-screen
   * resolves it at once. Then resume() or visibilityKnown().
   */
  suspendUntilSeen(): void {
    this.suspend();
    this.visibilityPending = true;
  }

  /** The first visibility report said off-screen: whoever waits for a frame is released. */
  visibilityKnown(): void {
    if (!this.visibilityPending) return;
    this.visibilityPending = false;
    if (this.suspended) this.render();
  }

  private visibilityPending = false;

  /** Takes a context again after suspend(); everything is rebuilt from the kept mesh data. */
  resume(): void {
    this.visibilityPending = false;
    this.suspended = false;
    if (this.renderer) this.renderer.reacquireContext();
    else this.start(); // it was off-screen from the start: its context is made now
  }

  /** What a printed page shows in the canvas's place (viewer.css): a WebGL canvas prints blank, its image gone once shown. */
  private printCopy: HTMLCanvasElement | null = null;

  /**
   * Before the page prints (or is saved as a PDF), the view drawn again into a 2D canvas that
   * prints in its place: the live context draws it, and a viewer without one (off-screen: never
   * seen, or its context given back) draws it with a context of its own for the moment.
   */
  private readonly onBeforePrint = (): void => {
    if (this.disposed || this.noWebGL || !this.shown) return;
    const { width, height } = this.sizeCanvas();
    let pixels: Uint8Array;
    try {
      pixels = this.printPixels(width, height);
    } catch {
      return; // the page prints without this view's image rather than not at all
    }
    const copy = pixelsToCanvas(pixels, width, height, (this.printCopy ??= document.createElement('canvas')));
    copy.className = 'sl-print'; // (viewer.css shows it in print alone)
    if (!copy.isConnected) this.canvas.after(copy);
  };

  private readonly onAfterPrint = (): void => {
    this.printCopy?.remove();
    this.printCopy = null;
  };

  /** The view's pixels at this size (RGBA, bottom row first), for print. */
  private printPixels(width: number, height: number): Uint8Array {
    const views = this.offscreenViews(width, height);
    const [time, dpr] = [this.animationTime(), window.devicePixelRatio || 1];
    const live = this.renderer && !this.suspended && !this.renderer.gl.isContextLost() ? this.renderer : null;
    if (live) {
      live.uploadStep(); // what is loaded is what prints
      return live.drawOffscreen(views, width, height, time, dpr);
    }
    const r = new Renderer(document.createElement('canvas'), SHADER_SOURCES);
    try {
      r.setMesh(this.shown!);
      r.uploadStep();
      return r.drawOffscreen(views, width, height, time, dpr);
    } finally {
      r.dispose();
      r.releaseContext();
    }
  }

  private readonly onLost = (e: Event): void => {
    e.preventDefault(); // without this the browser never restores the context
    cancelAnimationFrame(this.rafId);
    this.rafId = 0;
  };

  private readonly onRestored = (): void => {
    this.renderer?.restore();
    this.requestRender();
  };

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    cancelAnimationFrame(this.rafId);
    clearTimeout(this.gizmoTimer);
    this.resize.disconnect();
    window.removeEventListener('beforeprint', this.onBeforePrint);
    window.removeEventListener('afterprint', this.onAfterPrint);
    this.fullscreen.dispose();
    this.passingHint.dispose();
    this.controls?.dispose();
    this.abort?.abort();
    this.creaseAbort?.abort();
    this.canvas.removeEventListener('keydown', this.onKey);
    this.canvas.removeEventListener('webglcontextlost', this.onLost);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored);
    this.renderer?.dispose();
    this.renderer?.releaseContext(); // frees the context at once instead of waiting for garbage collection
    this.renderer = null;
    for (const w of this.idleWaiters.splice(0)) w();
    this.root.remove();
  }
}

/** A mesh's polygon edges (see EdgeData). */
function edgeData(m: MeshData): EdgeData {
  return { edges: m.edges, boundaryEdges: m.boundaryEdges, sealed: m.sealed, flippedEdges: m.flippedEdges, repeatedFaces: m.repeatedFaces };
}
