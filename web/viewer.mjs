// The web viewer: any module brdf-emit --target=threejs writes, on
// brdf-render's sphere (or torus), with brdf-render's camera and light to
// start from. The GUI is built from the module's reflection alone: a
// slider per float (logarithmic where the reflection's scale says so), a
// colour picker per colour, a checkbox per bool; the light's position and
// intensity; the mesh and the background. Drag to orbit the camera.
//
// URL options: ?module=URL (load it at start), &size=WxH (a fixed canvas,
// as the tests use), &mesh=sphere|torus, &background=black|grey. window.viewer exposes the state
// for tests: { ready, module, material, gui, render(), load(url), pixels() }.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { makeCamera, makeRenderer, makeSphere, makeTorus, readPixelsBase64, renderDefaults } from './lib/scene.mjs';

const query = new URLSearchParams(location.search);
const fixedSize = query.get('size')?.split('x').map(Number);
const canvas = document.getElementById('canvas'), status = document.getElementById('status');
const size = () => fixedSize ? [fixedSize[0], fixedSize[1] ?? fixedSize[0]] : [innerWidth, innerHeight];
const renderer = makeRenderer(canvas, ...size());
const camera = makeCamera(...size());
const scene = new THREE.Scene();
const meshes = { sphere: makeSphere(), torus: makeTorus() };
const mesh = new THREE.Mesh(meshes.sphere, new THREE.MeshBasicMaterial({ color: 0x444444 }));
scene.add(mesh);
const controls = new OrbitControls(camera, canvas);
controls.addEventListener('change', () => render());

const settings = {
  mesh: meshes[query.get('mesh')] ? query.get('mesh') : 'sphere',
  background: query.get('background') === 'grey' ? 'grey' : 'black',
  lightX: renderDefaults.light[0], lightY: renderDefaults.light[1], lightZ: renderDefaults.light[2],
  lightIntensity: Math.PI,
  open: () => fileInput.click(),
};
const backgrounds = { black: [0, 0, 0], grey: [0.18, 0.18, 0.18] }; // linear, as brdf-render's
const gui = new GUI({ title: 'brdfc viewer' });
gui.add(settings, 'open').name('Open a .mjs module…');
gui.add(settings, 'mesh', Object.keys(meshes)).onChange(() => { mesh.geometry = meshes[settings.mesh]; render(); });
gui.add(settings, 'background', Object.keys(backgrounds)).onChange(() => render());
const lightFolder = gui.addFolder('Light (world space)');
for (const axis of ['X', 'Y', 'Z'])
  lightFolder.add(settings, 'light' + axis, -10, 10, 0.01).name(axis.toLowerCase()).onChange(() => render());
lightFolder.add(settings, 'lightIntensity', 0, 20, 0.01).name('intensity').onChange(() => render());
let parameterFolder = null;

const fileInput = Object.assign(document.createElement('input'), { type: 'file', accept: '.mjs,.js' });
fileInput.addEventListener('change', () => {
  const file = fileInput.files[0];
  if (file)
    file.text().then((text) => load(URL.createObjectURL(new Blob([text], { type: 'text/javascript' })), file.name));
});

// The canvas as RGBA bytes, row 0 at the top, in base64.
function pixels() {
  render();
  return readPixelsBase64(renderer);
}

export const viewer = { module: null, material: null, gui, render, load, pixels, ready: null };
window.viewer = viewer;

function render() {
  const [w, h] = size();
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  renderer.setClearColor(new THREE.Color().setRGB(...backgrounds[settings.background], THREE.LinearSRGBColorSpace), 1);
  const light = viewer.module?.reflection.threejs.uniforms.light_position;
  if (viewer.material) {
    viewer.material.uniforms[light].value.set(settings.lightX, settings.lightY, settings.lightZ);
    viewer.material.uniforms[viewer.module.reflection.threejs.uniforms.light_intensity].value.setScalar(settings.lightIntensity);
  }
  renderer.render(scene, camera);
}

// A slider for a float: linear over its range, or over log10 of it where
// the reflection says `scale: log` (brdf-studio's rule); a number box for
// a float with no range.
function addFloat(folder, p, set) {
  const state = { value: Number(p.default) };
  if (!p.range)
    return folder.add(state, 'value').name(p.name).onChange(set);
  const [lo, hi] = p.range;
  if (p.scale !== 'log')
    return folder.add(state, 'value', lo, hi, (hi - lo) / 1000).name(p.name).onChange(set);
  // The slider moves over log10 of the value; its number box shows and
  // takes the value itself (issue #37: `c = 32` read 1.505149).
  const log = { exponent: Math.log10(state.value) };
  const [a, b] = [Math.log10(lo), Math.log10(hi)];
  const controller = folder.add(log, 'exponent', a, b, (b - a) / 1000).name(p.name)
    .onChange(() => set(10 ** log.exponent));
  const shown = () => String(Number((10 ** log.exponent).toPrecision(6)));
  const display = controller.updateDisplay.bind(controller);
  controller.updateDisplay = () => {
    display();
    if (!controller._inputFocused)
      controller.$input.value = shown();
    return controller;
  };
  const input = controller.$input;
  input.addEventListener('input', (e) => {
    e.stopImmediatePropagation(); // lil-gui would read the typed value as the exponent
    const value = parseFloat(input.value);
    if (value > 0)
      controller.setValue(Math.min(Math.max(Math.log10(value), a), b));
  }, { capture: true });
  for (const type of ['keydown', 'wheel']) // lil-gui's arrow keys and wheel step the box's number
    input.addEventListener(type, (e) => {
      if (type === 'wheel' || e.code === 'ArrowUp' || e.code === 'ArrowDown')
        e.stopImmediatePropagation();
    }, { capture: true });
  controller.updateDisplay();
  return controller;
}

function buildParameters(module, material) {
  parameterFolder?.destroy();
  parameterFolder = gui.addFolder(`${module.reflection.name}: parameters`);
  for (const p of module.reflection.parameters) {
    const set = (value) => { module.setParameter(material, p.name, value); render(); };
    let controller;
    if (p.type === 'color') {
      // The picker shows sRGB; the uniform holds linear values (THREE.Color converts).
      const state = { value: '#' + new THREE.Color(...p.default).getHexString() };
      controller = parameterFolder.addColor(state, 'value').name(p.name).onChange((hex) => set(new THREE.Color(hex)));
    } else if (p.type === 'bool') {
      controller = parameterFolder.add({ value: Boolean(p.default) }, 'value').name(p.name).onChange(set);
    } else {
      controller = addFloat(parameterFolder, p, set);
    }
    controller.domElement.dataset.parameter = p.name;
    if (p.doc)
      controller.domElement.title = p.doc;
  }
}

async function load(url, label = url) {
  try {
    const module = await import(url);
    if (typeof module.createMaterial !== 'function' || !module.reflection?.threejs)
      throw new Error('not a module brdf-emit --target=threejs wrote (no createMaterial or reflection)');
    const material = module.createMaterial();
    viewer.material?.dispose();
    Object.assign(viewer, { module, material });
    mesh.material = material;
    settings.lightIntensity = module.reflection.threejs.light_intensity;
    lightFolder.controllers.forEach((c) => c.updateDisplay());
    buildParameters(module, material);
    render();
    status.className = '';
    status.textContent = `${module.reflection.name} (${label})`;
  } catch (e) {
    status.className = 'error';
    status.textContent = `cannot load ${label}: ${e.message}`;
    throw e;
  }
}

addEventListener('resize', () => { if (!fixedSize) render(); });
// ?module= names a module on this server (a path, relative or absolute):
// a data: URL or another origin's script would run as the page (issue #34,
// G24), so it is refused before it is imported; the Content-Security-Policy
// of index.html refuses it again.
function sameOriginModule(spec) {
  const url = new URL(spec, location.href);
  if (url.origin !== location.origin || !['http:', 'https:'].includes(url.protocol))
    throw new Error(`only a module on this server loads (a path such as ?module=out/ggx.mjs), not ${spec}`);
  return url.href;
}

function loadFromQuery(spec) {
  try {
    return load(sameOriginModule(spec), spec);
  } catch (e) {
    status.className = 'error';
    status.textContent = `cannot load ${spec}: ${e.message}`;
    return Promise.reject(e);
  }
}

viewer.ready = query.get('module') ? loadFromQuery(query.get('module')) : Promise.resolve(render());
