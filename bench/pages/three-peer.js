// The three.js peer (bundled into bench/generated/three-peer.js by the benchmark; src/ never imports three).
import * as THREE from 'three';
import { splitParse } from '../minimal-scanner.mjs';

const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 1.99, 4.01);
camera.position.set(0, 0, 3);
const light = new THREE.DirectionalLight(0xffffff, 1);
light.position.set(1, 1, 1);
scene.add(light, new THREE.AmbientLight(0xffffff, 0.15));
let mesh = null;

window.threeBench = {
  async load(url) {
    const { positions, indices } = splitParse(new Uint8Array(await (await fetch(url)).arrayBuffer()));
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    g.setIndex(new THREE.BufferAttribute(indices, 1));
    g.computeVertexNormals();
    mesh = new THREE.Mesh(g, new THREE.MeshPhongMaterial({ color: 0xcccccc, shininess: 32 }));
    scene.add(mesh);
  },
  mode(wire) {
    mesh.material.wireframe = wire;
  },
  frame() {
    renderer.render(scene, camera);
    const gl = renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  },
  bytesPerTriangle() {
    const g = mesh.geometry;
    const bytes = g.attributes.position.array.byteLength + g.attributes.normal.array.byteLength + g.index.array.byteLength;
    return bytes / (g.index.count / 3);
  },
};
const m = /model=([^&]+)/.exec(location.hash);
if (m) {
  await window.threeBench.load(decodeURIComponent(m[1]));
  window.threeBench.frame();
  window.firstFrame = performance.now();
}
