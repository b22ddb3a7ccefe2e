// The web viewer: any module brdf-emit --target=threejs writes (index.html:
// WebGLRenderer) or --target=threejs-tsl writes (webgpu.html: three.js's
// WebGPURenderer, on WebGPU or, by the `backend` switch, on its WebGL 2
// backend), on brdf-render's sphere (or torus), with brdf-render's camera
// and light to start from. The GUI is built from the module's reflection alone: a
// slider per float (logarithmic where the reflection's scale says so), a
// colour picker per colour, a checkbox per bool; the light's position and
// intensity; the mesh and the background. Drag to orbit the camera.
//
// URL options: ?module=URL (load it at start), &size=WxH (a fixed canvas,
// as the tests use), &mesh=sphere|torus, &background=black|grey; webgpu.html also
// &backend=webgpu|webgl. window.viewer exposes the state for tests: { ready,
// module, material, gui, render(), load(url), pixels(), backend() }.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import GUI from 'lil-gui';
import { makeCamera, makeNodeRenderer, makeRenderer, makeSphere, makeTorus, readPixelsBase64, renderDefaults,
         renderNodePixelsBase64 } from './lib/scene.mjs';

// webgpu.html maps 'three' to three.js's WebGPU build: node materials
// (threejs-tsl modules), lit by the scene's lights; index.html to the WebGL
// build: ShaderMaterials (threejs modules) that hold their light's uniforms.
const nodePage = typeof THREE.WebGPURenderer === 'function';
const moduleKind = nodePage
  ? { material: 'NodeMaterial', target: 'threejs-tsl', other: 'index.html', otherTarget: 'threejs' }
  : { material: 'ShaderMaterial', target: 'threejs', other: 'webgpu.html', otherTarget: 'threejs-tsl' };

const query = new URLSearchParams(location.search);
const fixedSize = query.get('size')?.split('x').map(Number);
let canvas = document.getElementById('canvas');
const status = document.getElementById('status');
const size = () => fixedSize ? [fixedSize[0], fixedSize[1] ?? fixedSize[0]] : [innerWidth, innerHeight];
const backends = { webgpu: 'WebGPU', webgl: 'WebGL 2' };
const camera = makeCamera(...size());
const scene = new THREE.Scene();
const meshes = { sphere: makeSphere(), torus: makeTorus() };
const mesh = new THREE.Mesh(meshes.sphere, new THREE.MeshBasicMaterial({ color: 0x444444 }));
scene.add(mesh);
// A node material's light is the scene's: brdf-render's point light, no falloff.
const pointLight = nodePage ? new THREE.PointLight(0xffffff, Math.PI, 0, 0) : null;
if (pointLight)
  scene.add(pointLight);
let renderer = null, controls = null;
// A fresh canvas for each renderer: a canvas that had a WebGL context
// cannot give a WebGPU one, nor the other way round.
async function startRenderer(backend) {
  if (renderer) {
    renderer.dispose();
    controls.dispose();
    const fresh = canvas.cloneNode();
    canvas.replaceWith(fresh);
    canvas = fresh;
  }
  renderer = nodePage ? await makeNodeRenderer(canvas, ...size(), { webgl: backend === 'webgl' })
                      : makeRenderer(canvas, ...size());
  controls = new OrbitControls(camera, canvas);
  controls.addEventListener('change', () => render());
}

const settings = {
  mesh: meshes[query.get('mesh')] ? query.get('mesh') : 'sphere',
  background: query.get('background') === 'grey' ? 'grey' : 'black',
  lightX: renderDefaults.light[0], lightY: renderDefaults.light[1], lightZ: renderDefaults.light[2],
  lightIntensity: Math.PI,
  backend: query.get('backend') === 'webgl' ? 'webgl' : 'webgpu',
  open: () => fileInput.click(),
  other: () => { location.href = moduleKind.other; },
};
const backgrounds = { black: [0, 0, 0], grey: [0.18, 0.18, 0.18] }; // linear, as brdf-render's
const gui = new GUI({ title: 'brdfc viewer' });
gui.add(settings, 'open').name('Open a .mjs module…');
if (nodePage) {
  const switched = gui.add(settings, 'backend', Object.fromEntries(Object.entries(backends).map(([k, v]) => [v, k])))
    .name('renderer backend');
  switched.domElement.dataset.control = 'backend';
  switched.onChange(async () => {
    await startRenderer(settings.backend);
    render();
    status.textContent = status.textContent.replace(/ on (WebGPU|WebGL 2)$/, '') + ` on ${backendName()}`;
  });
}
gui.add(settings, 'other').name(nodePage ? 'WebGL viewer (threejs modules)' : 'WebGPU viewer (threejs-tsl modules)');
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

// The canvas as RGBA bytes, row 0 at the top, in base64 (WebGPURenderer's
// picture drawn again into a render target: a WebGPU canvas cannot be read).
function pixels() {
  render();
  if (nodePage)
    return renderNodePixelsBase64(renderer, scene, camera, ...size());
  return readPixelsBase64(renderer);
}

// What draws: WebGPU or WebGL 2 (WebGPURenderer falls back to WebGL 2 where
// the browser has no WebGPU adapter).
function backendName() {
  return !nodePage || !renderer.backend.isWebGPUBackend ? 'WebGL 2' : 'WebGPU';
}

export const viewer = { module: null, material: null, gui, render, load, pixels, backend: backendName, ready: null };
window.viewer = viewer;

function render() {
  if (!renderer)
    return; // still starting
  const [w, h] = size();
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  renderer.setClearColor(new THREE.Color().setRGB(...backgrounds[settings.background], THREE.LinearSRGBColorSpace), 1);
  if (pointLight) {
    pointLight.position.set(settings.lightX, settings.lightY, settings.lightZ);
    pointLight.intensity = settings.lightIntensity;
  } else if (viewer.material) {
    const light = viewer.module.reflection.threejs.uniforms.light_position;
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
    const module = await import(url).catch((e) => {
      // A threejs-tsl module imports three/webgpu, which only webgpu.html maps.
      if (!nodePage && /three\/(webgpu|tsl)/.test(e.message))
        throw new Error('this page draws modules brdf-emit --target=threejs writes; this one imports three/webgpu ' +
                        '(--target=threejs-tsl): open it in webgpu.html');
      throw e;
    });
    if (typeof module.createMaterial !== 'function' || !module.reflection?.threejs)
      throw new Error(`not a module brdf-emit --target=${moduleKind.target} wrote (no createMaterial or reflection)`);
    if (module.reflection.threejs.material !== moduleKind.material)
      throw new Error(`this page draws modules brdf-emit --target=${moduleKind.target} writes; this one is ` +
                      `--target=${moduleKind.otherTarget}'s: open it in ${moduleKind.other}`);
    const material = module.createMaterial();
    viewer.material?.dispose();
    Object.assign(viewer, { module, material });
    mesh.material = material;
    settings.lightIntensity = nodePage ? module.reflection.threejs.light.intensity : module.reflection.threejs.light_intensity;
    lightFolder.controllers.forEach((c) => c.updateDisplay());
    buildParameters(module, material);
    render();
    status.className = '';
    status.textContent = `${module.reflection.name} (${label})` + (nodePage ? ` on ${backendName()}` : '');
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

viewer.ready = startRenderer(settings.backend)
  .then(() => query.get('module') ? loadFromQuery(query.get('module')) : render());
