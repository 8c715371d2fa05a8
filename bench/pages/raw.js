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
const prog = gl.createProgram();
for (const [t, s] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]]) {
  const sh = gl.createShader(t);
  gl.shaderSource(sh, s);
  gl.compileShader(sh);
  gl.attachShader(prog, sh);
}
gl.linkProgram(prog);

// the same camera as the viewer's default: distance 3 radii, 45°
function matrix(aspect) {
  const f = 1 / Math.tan(Math.PI / 8), near = 1.99, far = 4.01;
  const pm = [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0];
  pm[14] += pm[10] * -3; // translate z by -3 (view), folded in
  pm[15] += pm[11] * -3;
  return pm;
}

let count = 0;
window.rawBench = {
  async load(url) {
    const bytes = new Uint8Array(await (await fetch(url)).arrayBuffer());
    window.rawTimes = { fetched: performance.now() };
    const { positions, indices } = minimalScan(bytes);
    window.rawTimes.scanned = performance.now();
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
  },
  frame() {
    gl.viewport(0, 0, canvas.width, canvas.height);
    gl.clearColor(0, 0, 0, 1);
    gl.enable(gl.DEPTH_TEST);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.useProgram(prog);
    gl.uniformMatrix4fv(gl.getUniformLocation(prog, 'm'), false, matrix(canvas.width / canvas.height));
    gl.drawElements(gl.TRIANGLES, count, gl.UNSIGNED_INT, 0);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4)); // wait for the GPU
  },
};

// first-frame mode: raw.html#model=<url> loads and draws once, then records the time
const m = /model=([^&]+)/.exec(location.hash);
if (m) {
  await window.rawBench.load(decodeURIComponent(m[1]));
  window.rawBench.frame();
  window.firstFrame = performance.now();
}
