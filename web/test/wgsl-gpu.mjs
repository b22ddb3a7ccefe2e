// What the WGSL target's browser tests share: the tools (brdf-emit,
// brdf-render) run from node, a WebGPU device in headless Chromium
// (browser.mjs), the sphere, camera and tone curve brdf-render uses
// (lib/Render/Mesh.cpp, Camera.cpp, Image.cpp), a PNG reader and PSNR.
// A missing Chromium or web/node_modules is a skip (exit 77), never a pass.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';

const here = path.dirname(fileURLToPath(import.meta.url));
export const sourceDir = path.resolve(here, '..', '..');

export function skip(reason) {
  console.log(`SKIP: ${reason}`);
  process.exit(77);
}

// browser.mjs imports puppeteer-core, so it loads only once web/node_modules is there.
export async function openGpuPage() {
  if (!fs.existsSync(path.join(sourceDir, 'web', 'node_modules', 'puppeteer-core')))
    skip('web/node_modules is missing (run `npm ci` in web/)');
  const { launchBrowser, requireChromium } = await import('./browser.mjs');
  requireChromium();
  const browser = await launchBrowser();
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') console.log('browser:', m.text()); });
  await page.goto('file://' + path.join(here, 'wgsl-page.html'));
  const adapter = await page.evaluate(async () => {
    if (!navigator.gpu) return 'navigator.gpu is undefined';
    const a = await navigator.gpu.requestAdapter();
    if (!a) return 'requestAdapter() gave null';
    window.brdfDevice = await a.requestDevice();
    return '';
  });
  if (adapter) {
    await browser.close();
    skip(`Chromium has no WebGPU adapter here (${adapter})`);
  }
  return { browser, page };
}

// "--build DIR" from the command line, with bin/brdf-emit in it.
export function buildDir() {
  const i = process.argv.indexOf('--build');
  const dir = path.resolve(i > 0 ? process.argv[i + 1] : path.join(sourceDir, 'build'));
  if (!fs.existsSync(path.join(dir, 'bin', 'brdf-emit'))) {
    console.error(`no ${dir}/bin/brdf-emit: pass --build BUILD_DIR`);
    process.exit(2);
  }
  return dir;
}

export function tool(build, name, args) {
  // stderr is kept (a warning about an implicit parameter is no failure)
  // and shown when the tool fails.
  try {
    return execFileSync(path.join(build, 'bin', name), args,
                        { encoding: 'utf8', maxBuffer: 1 << 26, stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    throw new Error(`${name} ${args.join(' ')} failed:\n${e.stderr || e.message}`);
  }
}

export function examples() {
  const out = [];
  const walk = (dir) => {
    for (const e of fs.readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
      const p = path.join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (e.name.endsWith('.brdf')) out.push(p);
    }
  };
  walk(path.join(sourceDir, 'examples'));
  return out;
}

export const tempDir = () => fs.mkdtempSync(path.join(os.tmpdir(), 'brdf-wgsl-'));

// brdf-render's sphere (makeSphere(64, 32)): positions, normals and
// tangents (w = 1), as Float32Arrays, and the triangle indices.
export function sphere(slices = 64, stacks = 32) {
  const pos = [], nrm = [], tan = [], idx = [];
  for (let j = 0; j <= stacks; ++j) {
    const theta = (Math.PI * j) / stacks;
    for (let i = 0; i <= slices; ++i) {
      const phi = (2 * Math.PI * i) / slices;
      const x = Math.sin(theta) * Math.cos(phi), y = Math.cos(theta), z = Math.sin(theta) * Math.sin(phi);
      pos.push(x, y, z);
      nrm.push(x, y, z);
      tan.push(-Math.sin(phi), 0, Math.cos(phi), 1);
    }
  }
  for (let j = 0; j < stacks; ++j)
    for (let i = 0; i < slices; ++i) {
      const a = j * (slices + 1) + i, b = a + slices + 1;
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  return { positions: [...new Float32Array(pos)], normals: [...new Float32Array(nrm)],
           tangents: [...new Float32Array(tan)], indices: idx };
}

// Column-major 4x4 products, as lib/Render/Camera.cpp.
function multiply(a, b) {
  const r = new Array(16).fill(0);
  for (let c = 0; c < 4; ++c)
    for (let row = 0; row < 4; ++row)
      for (let k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}

// brdf-render's camera (look at the origin, +y up, 45 degrees, near 0.1,
// far 100) with WebGPU's clip depth in [0, 1] instead of GL's [-1, 1]: x,
// y and w, so the pixels, are GL's.
export function viewProjection(camera, width, height, fovDegrees = 45) {
  const norm = (v) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const eye = camera, f = norm(eye.map((x) => -x));
  const up = Math.abs(f[1]) > 0.999 ? [0, 0, -1] : [0, 1, 0];
  const side = norm(cross(f, up)), u = cross(side, f);
  const view = [side[0], u[0], -f[0], 0, side[1], u[1], -f[1], 0, side[2], u[2], -f[2], 0,
                -dot(side, eye), -dot(u, eye), dot(f, eye), 1];
  const aspect = width / height, n = 0.1, fa = 100;
  const t = 1 / Math.tan((fovDegrees * Math.PI) / 360);
  const projection = [t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, fa / (n - fa), -1, 0, 0, (fa * n) / (n - fa), 0];
  return multiply(projection, view);
}

// The scene buffer's bytes at the offsets the reflection gives
// (interface.scene_buffer): identity model and normal matrices (no
// rotation), the camera, the light and its intensity.
export function sceneBytes(reflection, s) {
  const buffer = reflection.interface.scene_buffer;
  const f = new Float32Array(buffer.size / 4);
  const at = Object.fromEntries(buffer.members.map((m) => [m.name, m.offset / 4]));
  const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  f.set(identity, at.model_matrix);
  f.set(viewProjection(s.camera, s.width, s.height), at.view_projection_matrix);
  f.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0], at.normal_matrix); // columns 16 bytes apart
  f.set(s.light, at.light_position);
  f.set(s.camera, at.camera_position);
  f.set([s.intensity, s.intensity, s.intensity], at.light_intensity);
  return [...f];
}

// The parameter buffer filled from the reflection's offsets alone: a
// colour is three floats, a bool a float 1 or 0. `values` maps a source
// name to a number, a bool or three numbers (default: the reflection's).
export function parameterBytes(reflection, values = {}, offsetsOf = (p) => p.offset) {
  const b = reflection.parameter_buffer;
  if (!b) return null;
  const f = new Float32Array(b.size / 4);
  for (const p of reflection.parameters) {
    const v = p.name in values ? values[p.name] : p.default;
    const numbers = Array.isArray(v) ? v : [typeof v === 'boolean' ? (v ? 1 : 0) : v];
    f.set(numbers, offsetsOf(p) / 4);
  }
  return [...f];
}

// brdf-render's defaults (lib/Render and its --help): 256 x 256, light
// (2.5, 3, 4), camera (0, 0, 3.2), intensity pi for f_r and 1 for an
// @cosine file.
export function defaultSettings(reflection) {
  return { width: 256, height: 256, light: [2.5, 3, 4], camera: [0, 0, 3.2],
           intensity: reflection.cosine_included ? 1 : Math.PI };
}

// In the page: compile `code`, report every compilation message, build the
// render pipeline (layout 'auto'), and with `draw` render the sphere into
// an rgba32float target and read it back with copyTextureToBuffer. Returns
// { messages, pipelineError, pixels (linear RGBA floats, row 0 at the
// top; alpha 0 where no triangle covers), drawError }.
export async function runModule(page, code, reflection, options = {}) {
  return page.evaluate(async (code, reflection, o) => {
    const device = window.brdfDevice;
    const result = { messages: [], pipelineError: null, pixels: null, drawError: null };
    device.pushErrorScope('validation');
    const module = device.createShaderModule({ code });
    const info = await module.getCompilationInfo();
    result.messages = info.messages.map((m) => `${m.type} ${m.lineNum}:${m.linePos} ${m.message}`);
    const attributes = reflection.interface.attributes;
    const pipeline = device.createRenderPipeline({
      layout: 'auto',
      vertex: {
        module, entryPoint: reflection.interface.vertex_entry_point,
        buffers: attributes.map((a) => ({
          arrayStride: a.format === 'float32x4' ? 16 : 12,
          attributes: [{ shaderLocation: a.location, offset: 0, format: a.format }],
        })),
      },
      fragment: { module, entryPoint: reflection.interface.fragment_entry_point, targets: [{ format: 'rgba32float' }] },
      primitive: { topology: 'triangle-list', cullMode: 'none' },
      depthStencil: { format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'less' },
    });
    const pipelineError = await device.popErrorScope();
    result.pipelineError = pipelineError ? pipelineError.message : null;
    if (result.pipelineError) return result;
    if (o.checkSizes) {
      // The reflection's sizes are the module's own minimum binding sizes:
      // a buffer of that size binds and one 4 bytes smaller does not.
      result.sizeProblems = [];
      const buffers = [[1, reflection.interface.scene_buffer.size]];
      if (reflection.parameter_buffer) buffers.push([0, reflection.parameter_buffer.size]);
      for (const [binding, size] of buffers)
        for (const tried of [size, size - 4]) {
          device.pushErrorScope('validation');
          const buffer = device.createBuffer({ size: tried, usage: GPUBufferUsage.UNIFORM });
          // Only the entry under test varies; the other gets a large buffer.
          const entries = buffers.map(([b, s]) => ({ binding: b, resource: { buffer: b === binding ? buffer
            : device.createBuffer({ size: s, usage: GPUBufferUsage.UNIFORM }) } }));
          device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries });
          const error = await device.popErrorScope();
          if ((tried === size) !== !error)
            result.sizeProblems.push(`binding ${binding}: a ${tried}-byte buffer ${error ? 'is refused: ' + error.message : 'binds'}` +
                                     ` (the reflection says ${size})`);
        }
    }
    if (!o.draw) return result;

    device.pushErrorScope('validation');
    const W = o.settings.width, H = o.settings.height;
    const upload = (data, usage, Type = Float32Array) => {
      const array = new Type(data);
      const buffer = device.createBuffer({ size: Math.ceil(array.byteLength / 4) * 4, usage: usage | GPUBufferUsage.COPY_DST });
      device.queue.writeBuffer(buffer, 0, array);
      return buffer;
    };
    const vertexData = { position: o.mesh.positions, normal: o.mesh.normals, tangent: o.mesh.tangents };
    const vertexBuffers = attributes.map((a) => upload(vertexData[a.name], GPUBufferUsage.VERTEX));
    const indexBuffer = upload(o.mesh.indices, GPUBufferUsage.INDEX, Uint32Array);
    const entries = [{ binding: 1, resource: { buffer: upload(o.scene, GPUBufferUsage.UNIFORM) } }];
    if (o.parameters) {
      // Exactly parameter_buffer.size bytes (o.parameterBufferSize to try another size).
      const size = o.parameterBufferSize ?? reflection.parameter_buffer.size;
      const buffer = device.createBuffer({ size, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
      const bytes = new Float32Array(o.parameters);
      device.queue.writeBuffer(buffer, 0, bytes, 0, Math.min(bytes.length, size / 4));
      entries.push({ binding: 0, resource: { buffer } });
    }
    const bindGroup = device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries });
    const color = device.createTexture({ size: [W, H], format: 'rgba32float',
                                         usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
    const depth = device.createTexture({ size: [W, H], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT });
    const readback = device.createBuffer({ size: W * H * 16, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const encoder = device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [{ view: color.createView(), clearValue: [0, 0, 0, 0], loadOp: 'clear', storeOp: 'store' }],
      depthStencilAttachment: { view: depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store' },
    });
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, bindGroup);
    vertexBuffers.forEach((b, i) => pass.setVertexBuffer(i, b));
    pass.setIndexBuffer(indexBuffer, 'uint32');
    pass.drawIndexed(o.mesh.indices.length);
    pass.end();
    encoder.copyTextureToBuffer({ texture: color }, { buffer: readback, bytesPerRow: W * 16 }, [W, H]);
    device.queue.submit([encoder.finish()]);
    const drawError = await device.popErrorScope();
    result.drawError = drawError ? drawError.message : null;
    if (result.drawError) return result;
    await readback.mapAsync(GPUMapMode.READ);
    result.pixels = Array.from(new Float32Array(readback.getMappedRange()));
    readback.unmap();
    return result;
  }, code, reflection, options);
}

// brdf-render's tone curve (lib/Render/Image.cpp toneMap): exposure 1,
// clamp, NaN as black, the sRGB curve, background black where uncovered.
export function toneMap(pixels, width, height) {
  const out = new Uint8Array(width * height * 3);
  for (let i = 0; i < width * height; ++i)
    for (let c = 0; c < 3; ++c) {
      let v = pixels[i * 4 + 3] !== 0 ? pixels[i * 4 + c] : 0;
      v = Number.isFinite(v) ? Math.min(Math.max(v, 0), 1) : 0;
      const e = v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
      out[i * 3 + c] = Math.round(e * 255);
    }
  return out;
}

// An 8-bit RGB or RGBA, non-interlaced PNG (what stb_image_write writes)
// as RGB bytes.
export function readPng(file) {
  const data = fs.readFileSync(file);
  let width = 0, height = 0, channels = 0;
  const idat = [];
  for (let p = 8; p < data.length;) {
    const length = data.readUInt32BE(p), type = data.toString('latin1', p + 4, p + 8);
    const body = data.subarray(p + 8, p + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0 || (body[9] !== 2 && body[9] !== 6))
        throw new Error(`${file}: only 8-bit RGB(A) non-interlaced PNGs are read here`);
      channels = body[9] === 6 ? 4 : 3;
    } else if (type === 'IDAT') idat.push(body);
    p += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    for (let x = 0; x < stride; ++x) {
      const v = raw[y * (stride + 1) + 1 + x];
      const a = x >= channels ? rows[y * stride + x - channels] : 0;
      const b = y > 0 ? rows[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? rows[(y - 1) * stride + x - channels] : 0;
      let predictor = 0;
      if (filter === 1) predictor = a;
      else if (filter === 2) predictor = b;
      else if (filter === 3) predictor = (a + b) >> 1;
      else if (filter === 4) {
        const pa = Math.abs(b - c), pb = Math.abs(a - c), pc = Math.abs(a + b - 2 * c);
        predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      rows[y * stride + x] = (v + predictor) & 255;
    }
  }
  const rgb = new Uint8Array(width * height * 3);
  for (let i = 0; i < width * height; ++i)
    for (let c = 0; c < 3; ++c) rgb[i * 3 + c] = rows[i * channels + c];
  return { width, height, rgb };
}

// Peak signal-to-noise ratio of two 8-bit RGB images, in dB (Infinity when equal).
export function psnr(a, b) {
  let sum = 0;
  for (let i = 0; i < a.length; ++i) sum += (a[i] - b[i]) ** 2;
  const mse = sum / a.length;
  return mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse);
}
