// renderModule(url, options) imports a module brdf-emit --target=threejs
// wrote, draws brdf-render's sphere with its material (default camera and
// light, or options.light, options.parameters) and returns the pixels as
// base64 RGBA (row 0 at the top) with any shader error three.js reported,
// and the sources three.js compiled (its prefix included).
import * as THREE from 'three';
import { makeCamera, makeRenderer, makeSphere, readPixelsBase64, renderDefaults } from '../lib/scene.mjs';

const canvas = document.getElementById('canvas');
let renderer = null;
const sphere = makeSphere();

window.renderModule = async (url, options = {}) => {
  const size = options.size ?? renderDefaults.size;
  if (!renderer)
    renderer = makeRenderer(canvas, size, size);
  renderer.setSize(size, size, false);
  const errors = [], sources = [];
  renderer.debug.onShaderError = (gl, program, vertex, fragment) => {
    errors.push(`${gl.getProgramInfoLog(program)}\n${gl.getShaderInfoLog(vertex)}\n${gl.getShaderInfoLog(fragment)}`);
  };
  const gl = renderer.getContext(), shaderSource = gl.shaderSource.bind(gl);
  gl.shaderSource = (shader, source) => { sources.push(source); shaderSource(shader, source); };
  const module = await import(url);
  const material = module.createMaterial({ parameters: options.parameters ?? {}, lightPosition: options.light });
  const scene = new THREE.Scene();
  const mesh = new THREE.Mesh(sphere, material);
  scene.add(mesh);
  renderer.render(scene, makeCamera(size, size));
  const image = readPixelsBase64(renderer);
  gl.shaderSource = shaderSource;
  material.dispose();
  return { ...image, errors, sources,
           shaders: [module.vertexShader, module.fragmentShader] };
};
window.renderPageReady = true;
