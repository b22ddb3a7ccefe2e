// renderTslModule(url, options) imports a module brdf-emit
// --target=threejs-tsl wrote and draws brdf-render's sphere with its
// material under the light its reflection names (brdf-render's), with
// three.js's WebGPURenderer: on WebGPU, or on its WebGL 2 backend with
// options.webgl. It returns the picture as base64 RGBA (row 0 at the top,
// brdf-render's tone curve), the backend that drew, and every error and
// warning three.js or the browser's WebGPU reported meanwhile.
import * as THREE from 'three/webgpu';
import { makeCamera, makeNodeRenderer, makeSphere, renderDefaults, renderNodePixelsBase64 } from '../lib/scene.mjs';

const sphere = makeSphere();
const messages = [];
for (const level of ['error', 'warn']) {
  const original = console[level].bind(console);
  console[level] = (...args) => { messages.push(args.map(String).join(' ')); original(...args); };
}

// One renderer per backend, made on first use and kept: a WebGPU canvas
// is configured once, and a WebGL 2 canvas cannot become a WebGPU one.
const renderers = {};
async function rendererFor(webgl) {
  const key = webgl ? 'webgl' : 'webgpu';
  if (!renderers[key]) {
    const renderer = await makeNodeRenderer(undefined, 1, 1, { webgl });
    renderer.backend.device?.addEventListener('uncapturederror', (e) => messages.push(`WebGPU: ${e.error.message}`));
    renderers[key] = renderer;
  }
  return renderers[key];
}

window.renderTslModule = async (url, options = {}) => {
  const size = options.size ?? renderDefaults.size;
  const renderer = await rendererFor(options.webgl === true);
  messages.length = 0;
  const module = await import(url);
  const material = module.createMaterial({ parameters: options.parameters ?? {} });
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(sphere, material));
  const light = module.reflection.threejs.light;
  const pointLight = new THREE.PointLight(0xffffff, light.intensity, 0, light.decay);
  pointLight.position.set(...(options.light ?? light.position));
  scene.add(pointLight);
  const image = await renderNodePixelsBase64(renderer, scene, makeCamera(size, size), size, size);
  material.dispose();
  return { ...image, backend: renderer.backend.isWebGPUBackend ? 'WebGPU' : 'WebGL2', errors: [...messages] };
};
window.renderPageReady = true;
