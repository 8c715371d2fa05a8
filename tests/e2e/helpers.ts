import { expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { parseOff } from '../../src/off/parse-off';
import { prepareMesh, type MeshData } from '../../src/mesh/mesh-data';
import { defaultSettings, type Settings } from '../../src/settings';
import { RayCaster, toByte, type Hit, type Material, type Scene, type V3 } from '../reference/cpu-phong';

/**
 * From the page's next load on: every reply a worker sends the page goes through
 * `window.onWorkerReply(data, deliver)` where a test has set one (deliver() hands it on, now, later
 * or never), and `window.workersMade` counts the workers started. Call before the page opens.
 */
export async function interceptWorkers(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const Base = window.Worker;
    const w = window as any;
    w.workersMade = 0;
    w.workerScripts = [];
    window.Worker = class extends Base {
      constructor(url: string | URL, opts?: WorkerOptions) {
        super(url, opts);
        w.workersMade++;
        w.workerScripts.push(String(url));
      }
      postMessage(data: unknown, transfer?: any) {
        // a test may change what the page asks a worker (to make it fail, say)
        super.postMessage(w.onWorkerRequest ? w.onWorkerRequest(data) : data, transfer);
      }
      set onmessage(h: ((ev: MessageEvent) => void) | null) {
        super.onmessage = h && ((ev: MessageEvent) => {
          const deliver = () => h(ev);
          if (w.onWorkerReply) w.onWorkerReply(ev.data, deliver);
          else deliver();
        });
      }
    } as typeof Worker;
  });
}

/** Opens the app with a hash and waits until the model is loaded and its frame drawn. */
export async function openApp(page: Page, hash: string): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // a new hash on the same page is a same-document navigation that would race the hashchange
  // handler: load the page afresh every time
  if (page.url() !== 'about:blank') await page.goto('about:blank');
  await page.goto(`./#${hash}`);
  await page.waitForFunction(() => (window as any).shadingLab?.viewer?.stats);
  await page.evaluate(() => (window as any).shadingLab.viewer.ready());
  expect(errors).toEqual([]);
}

/** Loads an OFF file's text into the viewer, as bytes (as a dropped file is read), and waits for its frame. */
export async function loadText(page: Page, source: string, name: string): Promise<void> {
  await page.evaluate(async ([source, name]) => {
    const v = (window as any).shadingLab.viewer;
    await v.load(new TextEncoder().encode(source).buffer, name);
    await v.ready();
  }, [source, name] as const);
}

export interface Grab {
  width: number;
  height: number;
  /** RGBA, bottom row first (as readPixels returns it). */
  data: Uint8Array;
  settings: Settings;
  m: { model: number[]; viewProj: number[]; normalMatrix: number[]; cameraPos: V3; lightDir: V3 };
}

/** Renders now and reads the canvas pixels and the frame's matrices from the page. */
export async function grab(page: Page): Promise<Grab> {
  const r = await page.evaluate(() => {
    const v = (window as any).shadingLab.viewer;
    const { width, height, data } = v.readPixels();
    let bin = '';
    for (let i = 0; i < data.length; i += 0x8000) bin += String.fromCharCode(...data.subarray(i, i + 0x8000));
    const m = v.matrices();
    const arr = (a: ArrayLike<number>) => Array.from(a);
    return {
      width, height, b64: btoa(bin), settings: v.settings,
      m: { model: arr(m.model), viewProj: arr(m.viewProj), normalMatrix: arr(m.normalMatrix), cameraPos: arr(m.cameraPos), lightDir: arr(m.lightDir) },
    };
  });
  return { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.b64, 'base64')), settings: r.settings, m: r.m as Grab['m'] };
}

const meshes = new Map<string, MeshData>();
/** The bundled model, parsed and prepared in Node exactly as the page uploads it. */
export function bundledMesh(name: string): MeshData {
  let m = meshes.get(name);
  if (!m) {
    m = prepareMesh(parseOff(readFileSync(new URL(`../../public/models/${name}.off`, import.meta.url))));
    meshes.set(name, m);
  }
  return m;
}

export function sceneOf(g: Grab, mesh: MeshData): Scene {
  return { positions: mesh.positions, normals: mesh.normals, indices: mesh.indices, ...g.m, width: g.width, height: g.height };
}

export function materialOf(s: Settings = defaultSettings()): Material {
  return { ka: s.ka, kd: s.kd, ks: s.ks, la: s.la, ld: s.ld, ls: s.ls, shininess: s.shininess, blinn: s.specular === 'blinn' };
}

export function pixel(g: Grab, x: number, y: number): [number, number, number] {
  const i = (y * g.width + x) * 4;
  return [g.data[i], g.data[i + 1], g.data[i + 2]];
}

/** Black background and a light from the upper left, so every term shows on a sphere. */
export const BASE = 'bg=000000&light=-40,35&ka=0.1&kd=0.6&ks=0.6&shininess=24&colors=none';

export function setup(g: Grab, mesh: MeshData) {
  const scene = sceneOf(g, mesh);
  const rc = new RayCaster(scene);
  return { scene, rc, mat: materialOf(g.settings) };
}

export interface Sample {
  x: number;
  y: number;
  hit: Hit;
}

/** Pixels on a grid whose centre and 4 neighbours all hit the mesh (no silhouette pixels). */
export function samples(rc: RayCaster, g: Grab, step: number): Sample[] {
  const out: Sample[] = [];
  for (let y = step / 2; y < g.height; y += step) {
    for (let x = step / 2; x < g.width; x += step) {
      const hit = rc.cast(x, y);
      if (!hit) continue;
      if ([[1, 0], [-1, 0], [0, 1], [0, -1]].some(([dx, dy]) => !rc.cast(x + dx, y + dy))) continue;
      out.push({ x, y, hit });
    }
  }
  return out;
}

/** Largest channel difference between the GPU pixels and the CPU reference over the samples. */
export function worst(g: Grab, list: Sample[], shade: (s: Sample) => V3): { max: number; at: string } {
  let max = 0;
  let at = '';
  for (const s of list) {
    const ref = shade(s).map(toByte);
    const got = pixel(g, s.x, s.y);
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(ref[c] - got[c]);
      if (d > max) {
        max = d;
        at = `(${s.x},${s.y}) gpu ${got} cpu ${ref}`;
      }
    }
  }
  return { max, at };
}


