// brdf-render's scene in three.js (include/brdf/Render.h, lib/Render/Mesh.cpp,
// lib/Render/Camera.cpp): the same UV sphere and torus, vertex for vertex
// with the same tangents (the same triangles too, wound counter-clockwise
// seen from outside, as three.js's front faces are: brdf-render draws both
// sides, three.js's default material only the front), the camera looking at the origin from (0, 0, 3.2)
// with a 45° field of view, and the light at (2.5, 3, 4). The viewer starts
// from it and the browser tests compare its pictures with brdf-render's.
import * as THREE from 'three';

export const renderDefaults = Object.freeze({
  size: 256, camera: [0, 0, 3.2], fovDegrees: 45, near: 0.1, far: 100, light: [2.5, 3.0, 4.0],
});

function geometry(positions, normals, tangents, indices) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  g.setAttribute('normal', new THREE.Float32BufferAttribute(normals, 3));
  g.setAttribute('tangent', new THREE.Float32BufferAttribute(tangents, 4));
  g.setIndex(indices);
  return g;
}

// makeSphere(64, 32): radius 1, T along +phi (d/dphi of the position).
export function makeSphere(slices = 64, stacks = 32) {
  const p = [], n = [], t = [], index = [];
  for (let j = 0; j <= stacks; ++j) {
    const theta = Math.PI * j / stacks;
    for (let i = 0; i <= slices; ++i) {
      const phi = 2 * Math.PI * i / slices;
      const x = Math.sin(theta) * Math.cos(phi), y = Math.cos(theta), z = Math.sin(theta) * Math.sin(phi);
      p.push(x, y, z);
      n.push(x, y, z);
      t.push(-Math.sin(phi), 0, Math.cos(phi), 1);
    }
  }
  for (let j = 0; j < stacks; ++j)
    for (let i = 0; i < slices; ++i) {
      const a = j * (slices + 1) + i, b = a + slices + 1;
      index.push(a, a + 1, b, a + 1, b + 1, b);
    }
  return geometry(p, n, t, index);
}

// makeTorus(96, 48): about +y, radii 0.7 and 0.3, T along the big circle.
export function makeTorus(rings = 96, sides = 48) {
  const p = [], n = [], t = [], index = [];
  for (let j = 0; j <= sides; ++j) {
    const v = 2 * Math.PI * j / sides;
    for (let i = 0; i <= rings; ++i) {
      const u = 2 * Math.PI * i / rings;
      const nx = Math.cos(v) * Math.cos(u), ny = Math.sin(v), nz = Math.cos(v) * Math.sin(u);
      p.push(0.7 * Math.cos(u) + 0.3 * nx, 0.3 * ny, 0.7 * Math.sin(u) + 0.3 * nz);
      n.push(nx, ny, nz);
      t.push(-Math.sin(u), 0, Math.cos(u), 1);
    }
  }
  for (let j = 0; j < sides; ++j)
    for (let i = 0; i < rings; ++i) {
      const a = j * (rings + 1) + i, b = a + rings + 1;
      index.push(a, b, a + 1, a + 1, b, b + 1);
    }
  return geometry(p, n, t, index);
}

// brdf-render's camera: a GL perspective projection and a look-at view
// with +y up.
export function makeCamera(width, height, eye = renderDefaults.camera) {
  const camera = new THREE.PerspectiveCamera(renderDefaults.fovDegrees, width / height, renderDefaults.near,
                                             renderDefaults.far);
  camera.position.set(...eye);
  camera.lookAt(0, 0, 0);
  return camera;
}

// A renderer as brdf-render draws: no antialiasing, one sample per pixel,
// no tone mapping, sRGB output; the drawing buffer kept so that tests can
// read it back.
export function makeRenderer(canvas, width, height) {
  return asBrdfRender(new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true }), width, height);
}

function asBrdfRender(renderer, width, height) {
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.setClearColor(0x000000, 1);
  return renderer;
}

// The drawing buffer as RGBA bytes, row 0 at the top (as a PNG).
export function readPixels(renderer) {
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const bottomUp = new Uint8Array(w * h * 4), out = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, bottomUp);
  for (let y = 0; y < h; ++y)
    out.set(bottomUp.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
  return { width: w, height: h, rgba: out };
}

// The same as base64, to hand from the page to a test through puppeteer.
export function readPixelsBase64(renderer) {
  const image = readPixels(renderer);
  return { width: image.width, height: image.height, rgba: base64(image.rgba) };
}

function base64(bytes) {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000)
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary);
}

// The same for three.js's WebGPURenderer, on a page where 'three' is
// three.js's WebGPU build (web/webgpu.html, web/test/tsl-render.html): on
// WebGPU, or on its WebGL 2 backend with `webgl`.
export async function makeNodeRenderer(canvas, width, height, { webgl = false } = {}) {
  const renderer = asBrdfRender(new THREE.WebGPURenderer({ canvas, antialias: false, forceWebGL: webgl }), width, height);
  await renderer.init();
  return renderer;
}

// What a WebGPURenderer draws of `scene`, as brdf-render encodes it
// (lib/Render/Image.cpp, toneMap: clamp, NaN as black, the sRGB curve), as
// base64 RGBA with row 0 at the top. A WebGPU canvas cannot be read back
// once presented (and headless Chromium presents none to a reader), so the
// picture is drawn into a float render target and encoded here.
export async function renderNodePixelsBase64(renderer, scene, camera, width, height) {
  const target = new THREE.RenderTarget(width, height, { type: THREE.FloatType });
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  const linear = await renderer.readRenderTargetPixelsAsync(target, 0, 0, width, height);
  renderer.setRenderTarget(null);
  target.dispose();
  const bottomUp = !renderer.backend.isWebGPUBackend; // WebGL's rows start at the bottom
  const rgba = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; ++y)
    for (let x = 0; x < width; ++x) {
      const from = ((bottomUp ? height - 1 - y : y) * width + x) * 4, to = (y * width + x) * 4;
      for (let c = 0; c < 3; ++c) {
        let v = linear[from + c];
        v = Number.isFinite(v) ? Math.min(Math.max(v, 0), 1) : 0;
        rgba[to + c] = Math.round(255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055));
      }
      rgba[to + 3] = 255;
    }
  return { width, height, rgba: base64(rgba) };
}
