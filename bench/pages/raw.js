// The limit for a frame: fetch, minimal scanner, one upload, a constant-colour draw. No lighting.
import { minimalScan } from '../minimal-scanner.mjs';

const canvas = document.getElementById('c');
canvas.width = canvas.clientWidth;
canvas.height = canvas.clientHeight;
const gl = canvas.getContext('webgl2', { antialias: false });
const vs = `#version 300 es
layout(location = 0) in vec3 p; uniform mat4 m;
void main() { gl_Position = m * vec4(p, 1.0); }`;
const fs = `#version 300 es
precision highp float; out vec4 c; void main() { c = vec4(0.8, 0.8, 0.8, 1.0); }`;
function program(vs, fs) {
  const p = gl.createProgram();
  for (const [t, s] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
    const sh = gl.createShader(t);
    gl.shaderSource(sh, s);
    gl.compileShader(sh);
    gl.attachShader(p, sh);
  }
  gl.linkProgram(p);
  return p;
}
const prog = program(vs, fs);

// The least a forward Phong shading can do, for the frame-time reference (not the first frame's):
// a normal per vertex packed in 4 bytes (INT_2_10_10_10_REV, as the 20 bytes/triangle budget asks),
// passed as one vec3 varying, normalised and lit per fragment with the lab's formula (a directional
// light, e from the pixel), nothing else: no colours, no settings, no variants.
const litVs = `#version 300 es
layout(location = 0) in vec3 p; layout(location = 1) in vec3 n; uniform mat4 m; out vec3 vN;
void main() { vN = n; gl_Position = m * vec4(p, 1.0); }`;
const litFs = `#version 300 es
precision highp float; in vec3 vN; out vec4 c;
uniform vec3 uL, uA, uD, uS; uniform float uSh; uniform mat3 uEyeRay;
void main() {
  vec3 n = normalize(vN);
  vec3 e = normalize(uEyeRay[0] * gl_FragCoord.x + uEyeRay[1] * gl_FragCoord.y + uEyeRay[2]);
  float d = max(-dot(n, uL), 0.0);
  float s = d > 0.0 ? pow(max(dot(reflect(uL, n), e), 0.0), uSh) : 0.0;
  c = vec4(uA + d * uD + s * uS, 1.0);
}`;
let litProg = null;

// the same camera as the viewer's default: distance 3 radii, 45°
function matrix(aspect) {
  const f = 1 / Math.tan(Math.PI / 8), near = 1.99, far = 4.01;
  const pm = [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0];
  pm[14] += pm[10] * -3; // translate z by -3 (view), folded in
  pm[15] += pm[11] * -3;
  return pm;
}

let count = 0;
let lastPositions = null; // kept from load() for prepareLit()
window.rawBench = {
  async load(url) {
    const bytes = new Uint8Array(await (await fetch(url)).arrayBuffer());
    window.rawTimes = { fetched: performance.now() };
    const { positions, indices } = minimalScan(bytes);
    window.rawTimes.scanned = performance.now();
    this.upload(positions, indices);
  },
  /** The least page that keeps its thread free: fetch and scan in a worker (raw-worker.js). */
  async loadInWorker(url) {
    const worker = new Worker(new URL('raw-worker.js', import.meta.url), { type: 'module' });
    const { positions, indices } = await new Promise((resolve) => {
      worker.onmessage = ({ data }) => resolve(data);
      worker.postMessage(new URL(url, location.href).href);
    });
    worker.terminate();
    this.upload(positions, indices);
  },
  upload(positions, indices) {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const b = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, positions, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    const ib = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
    count = indices.length;
    lastPositions = positions;
  },
  /**
   * For the Phong reference: the icosphere's normals (a unit sphere's: its positions, normalised),
   * packed. Not part of the first frame's page, which draws a constant colour.
   */
  prepareLit() {
    const positions = lastPositions;
    const packed = new Int32Array(positions.length / 3);
    const q = (v) => Math.round(Math.max(-1, Math.min(1, v)) * 511) & 1023;
    for (let i = 0; i < packed.length; i++) {
      const x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2];
      const l = Math.hypot(x, y, z) || 1;
      packed[i] = q(x / l) | (q(y / l) << 10) | (q(z / l) << 20);
    }
    const nb = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, nb);
    gl.bufferData(gl.ARRAY_BUFFER, packed, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(1);
    gl.vertexAttribPointer(1, 4, gl.INT_2_10_10_10_REV, true, 0, 0);
    litProg = program(litVs, litFs);
    gl.useProgram(litProg);
    const u = (name) => gl.getUniformLocation(litProg, name);
    const l = [0.4, -0.5, -0.77], len = Math.hypot(...l);
    gl.uniform3f(u('uL'), l[0] / len, l[1] / len, l[2] / len);
    gl.uniform3f(u('uA'), 0.15, 0.15, 0.15); // the app's default material: ka 0.15, kd 0.7, ks 0.5, s 32, white lights
    gl.uniform3f(u('uD'), 0.7, 0.7, 0.7);
    gl.uniform3f(u('uS'), 0.5, 0.5, 0.5);
    gl.uniform1f(u('uSh'), 32);
    // the ray through pixel (x, y) reversed, for the camera of matrix(): at z = 1 in front of the eye
    const f = 1 / Math.tan(Math.PI / 8), h = canvas.height, w = canvas.width;
    gl.uniformMatrix3fv(u('uEyeRay'), false, [-2 / (h * f), 0, 0, 0, -2 / (h * f), 0, w / (h * f), 1 / f, 1]);
    lastPositions = null;
  },
  /** One frame: the constant colour (every face drawn, as in the first frame), or with `culled`
   * the faces turned away culled, and with `lit` the Phong reference above. */
  frame({ culled = false, lit = false } = {}) {
    gl.viewport(0, 0, canvas.width, canvas.height);
    gl.clearColor(0, 0, 0, 1);
    gl.enable(gl.DEPTH_TEST);
    if (culled) gl.enable(gl.CULL_FACE);
    else gl.disable(gl.CULL_FACE);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const p = lit ? litProg : prog;
    gl.useProgram(p);
    gl.uniformMatrix4fv(gl.getUniformLocation(p, 'm'), false, matrix(canvas.width / canvas.height));
    gl.drawElements(gl.TRIANGLES, count, gl.UNSIGNED_INT, 0);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4)); // wait for the GPU
  },
};

// first-frame mode: raw.html#model=<url> loads and draws once, then records the time
// (raw.html#model=<url>&worker: fetched and scanned in a worker)
const m = /model=([^&]+)/.exec(location.hash);
if (m) {
  const url = decodeURIComponent(m[1]);
  await (/[#&]worker(&|$)/.test(location.hash) ? window.rawBench.loadInWorker(url) : window.rawBench.load(url));
  window.rawBench.frame();
  window.firstFrame = performance.now();
}
