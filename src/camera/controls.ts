import type { Settings } from '../settings';

/** What a gesture asks the viewer to change; the viewer owns the settings. */
export interface ControlTarget {
  settings(): Settings;
  update(partial: Partial<Settings>): void;
  /** Pointer in -1..1 (x right, y up) → light=az,el for the current view. */
  lightFromPointer(nx: number, ny: number): [number, number];
  /** Shows or hides the light gizmo while dragging. */
  dragging(on: boolean): void;
  /** Probe mode (the `probe` setting): the pointer (−1..1) picks the point the probe shows. */
  probeAt(nx: number, ny: number): void;
  /** A wheel turn over a view that shares its page and has no focus, left to the page (to say how to zoom). */
  wheelLeft(): void;
}

/**
 * Pointer events on the canvas (mouse, touch, pen): a plain drag moves the light (in probe mode,
 * the probe's point), a press too, except the mouse press that gives the view focus; right-drag, or a
 * drag with Shift/Ctrl/Alt, or two fingers, orbits the camera; the wheel or a pinch zooms.
 * The wheel is only taken over the canvas, so an embedding page still scrolls elsewhere.
 *
 * A view that shares its page (an element on a course page, or the app in an iframe) leaves the
 * page its scrolling, as embedded maps and model viewers do: over it, the wheel zooms once the view
 * has focus (a click gives it, as for the keys) or with Ctrl (a trackpad's pinch), and scrolls the
 * page otherwise; a finger's swipe that starts up or down scrolls the page (`touch-action: pan-y`),
 * and a touch moves the light only once the browser has left the gesture to the view (it moves
 * sideways first, or lifts: a tap), so that scrolling past a view does not move its light.
 */
export class PointerControls {
  private readonly pointers = new Map<number, { x: number; y: number }>();
  private mode: 'light' | 'orbit' | 'probe' | null = null;
  private pinch = 0;
  /** Where a mouse press that focused the view went down, until it drags FOCUS_SLOP pixels. */
  private focusPress: { x: number; y: number } | null = null;
  private readonly off: (() => void)[] = [];

  /** Where a touch press went down whose light (or probe) waits until the browser leaves the gesture to the view (see the class). */
  private touchPress: { x: number; y: number } | null = null;

  constructor(private readonly canvas: HTMLCanvasElement, private readonly target: ControlTarget, private readonly sharesPage = false) {
    const on = <K extends keyof HTMLElementEventMap>(type: K, fn: (e: HTMLElementEventMap[K]) => void, opts?: AddEventListenerOptions) => {
      canvas.addEventListener(type, fn as EventListener, opts);
      this.off.push(() => canvas.removeEventListener(type, fn as EventListener, opts));
    };
    canvas.style.touchAction = sharesPage ? 'pan-y' : 'none';
    on('contextmenu', (e) => e.preventDefault());
    on('pointerdown', (e) => this.down(e));
    on('pointermove', (e) => this.move(e));
    on('pointerup', (e) => this.up(e));
    // the browser took the gesture (a touch that scrolls the page): a press that waited does nothing
    on('pointercancel', (e) => {
      this.touchPress = null;
      this.up(e);
    });
    on('wheel', (e) => this.wheel(e), { passive: false });
  }

  private normalized(e: PointerEvent): [number, number] {
    const r = this.canvas.getBoundingClientRect();
    return [((e.clientX - r.left) / r.width) * 2 - 1, 1 - ((e.clientY - r.top) / r.height) * 2];
  }

  private down(e: PointerEvent): void {
    const root = this.canvas.getRootNode() as Document | ShadowRoot;
    const focusing = root.activeElement !== this.canvas;
    // the view's keys act while it has focus; a press gives it
    this.canvas.focus({ preventScroll: true });
    this.canvas.setPointerCapture?.(e.pointerId);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (this.pointers.size === 2) {
      this.mode = 'orbit';
      this.touchPress = null;
      this.pinch = this.spread();
      this.focusPress = null;
      this.target.dragging(false);
      return;
    }
    this.mode = e.button === 2 || e.shiftKey || e.ctrlKey || e.altKey || e.metaKey ? 'orbit' : this.target.settings().probe ? 'probe' : 'light';
    this.touchPress = this.sharesPage && e.pointerType === 'touch' && this.mode !== 'orbit' ? { x: e.clientX, y: e.clientY } : null;
    if (this.touchPress) return;
    if (this.mode === 'probe') this.probe(e);
    if (this.mode === 'light') {
      // A mouse press that gives the view focus (for its keys, as the help says: "click it") is
      // not taken as a wish to move the light: the light follows only once that press drags.
      if (e.pointerType === 'mouse' && focusing) this.focusPress = { x: e.clientX, y: e.clientY };
      else this.startLight(e);
    }
  }

  private startLight(e: PointerEvent): void {
    this.focusPress = null;
    this.target.dragging(true);
    this.light(e);
  }

  private move(e: PointerEvent): void {
    const p = this.pointers.get(e.pointerId);
    if (!p || !this.mode) return;
    const dx = e.clientX - p.x, dy = e.clientY - p.y;
    p.x = e.clientX;
    p.y = e.clientY;
    if (this.touchPress) {
      if (!this.touchIsTheViews(e, this.touchPress)) return;
      this.leftToView(e);
    }
    if (this.mode === 'light') {
      const f = this.focusPress;
      if (!f) this.light(e);
      else if (Math.hypot(e.clientX - f.x, e.clientY - f.y) >= FOCUS_SLOP) this.startLight(e);
      return;
    }
    if (this.mode === 'probe') {
      this.probe(e);
      return;
    }
    const [yaw, pitch, dist] = this.target.settings().cam;
    let d = dist;
    if (this.pointers.size === 2) {
      const s = this.spread();
      if (this.pinch > 0 && s > 0) d = clampDistance(dist * (this.pinch / s));
      this.pinch = s;
    }
    // half a degree per pixel; dragging right turns the model right (the camera goes left)
    const f = this.pointers.size === 2 ? 0.25 : 0.5;
    this.target.update({ cam: [round(wrapDegrees(yaw - dx * f)), Math.max(-89, Math.min(89, round(pitch + dy * f))), round(d)] });
  }

  /**
   * Whether a touch that waited is the view's: the browser sends the moves of its first few pixels
   * before it decides to scroll (and then cancels the pointer), so a move up or down is left to it
   * until it has gone far enough that a scroll would have begun; a sideways one, which `pan-y` never
   * scrolls, is the view's once past a click's jitter.
   */
  private touchIsTheViews(e: PointerEvent, from: { x: number; y: number }): boolean {
    const dx = Math.abs(e.clientX - from.x), dy = Math.abs(e.clientY - from.y);
    const d = Math.hypot(dx, dy);
    return d >= TOUCH_SLOP && (dx > dy || d >= 4 * TOUCH_SLOP);
  }

  /** A touch press that waited: the gesture is the view's (it moved sideways, the browser did not take it, or it was a tap). */
  private leftToView(e: PointerEvent): void {
    this.touchPress = null;
    if (this.mode === 'probe') this.probe(e);
    if (this.mode === 'light') this.startLight(e);
  }

  private up(e: PointerEvent): void {
    if (this.touchPress && this.pointers.has(e.pointerId)) this.leftToView(e); // a tap
    this.pointers.delete(e.pointerId);
    if (this.pointers.size === 0) {
      if (this.mode === 'light' && !this.focusPress) this.target.dragging(false);
      this.focusPress = null;
      this.mode = null;
    }
  }

  private probe(e: PointerEvent): void {
    const [nx, ny] = this.normalized(e);
    this.target.probeAt(nx, ny);
  }

  private light(e: PointerEvent): void {
    const [nx, ny] = this.normalized(e);
    this.target.update({ light: this.target.lightFromPointer(nx, ny) });
  }

  private wheel(e: WheelEvent): void {
    if (this.sharesPage && !e.ctrlKey && (this.canvas.getRootNode() as Document | ShadowRoot).activeElement !== this.canvas) {
      this.target.wheelLeft(); // the page scrolls
      return;
    }
    e.preventDefault();
    const [yaw, pitch, dist] = this.target.settings().cam;
    this.target.update({ cam: [yaw, pitch, zoomedDistance(dist, Math.exp(e.deltaY * 0.001))] });
  }

  private spread(): number {
    const [a, b] = [...this.pointers.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  }

  dispose(): void {
    for (const f of this.off.splice(0)) f();
  }
}

/** How far (CSS pixels) a focusing press must move before it moves the light: a click's jitter does not. */
const FOCUS_SLOP = 4;

/** How far (CSS pixels) a touch on a view that shares its page moves before it is read as a drag (see touchIsTheViews). */
const TOUCH_SLOP = 10;

function clampDistance(d: number): number {
  return Math.max(1.05, Math.min(50, d));
}

/** The camera's distance (model radii) times `factor`, within its range (just outside the model to 50), as a setting holds it. */
export function zoomedDistance(d: number, factor: number): number {
  return round(clampDistance(d * factor));
}

function round(v: number): number {
  return Math.round(v * 100) / 100;
}

/** An angle in degrees brought into (−180, 180]: the same camera, and a link that does not grow as one orbits. */
export function wrapDegrees(a: number): number {
  const w = a - 360 * Math.floor(a / 360); // [0, 360)
  return w > 180 ? w - 360 : w;
}
