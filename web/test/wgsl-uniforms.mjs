// The WGSL parameter buffer filled from the reflection's offsets alone, in
// Chromium's WebGPU: a BRDF whose floats, colours and bools need WGSL's
// padding (test/render/Inputs/mixed-parameters.brdf), drawn with values
// unlike its defaults, matches `brdf-render --param ...` at those values
// (PSNR >= 35 dB). Controls, so that the check can fail: the defaults draw
// something else than those values, the same values at HLSL's offsets draw
// something else, and a buffer 4 bytes under parameter_buffer.size is
// refused by WebGPU (the size is the module's own minimum).
// usage: node web/test/wgsl-uniforms.mjs --build BUILD
import path from 'node:path';
import { buildDir, defaultSettings, openGpuPage, parameterBytes, psnr, readPng, runModule, sceneBytes,
         sourceDir, sphere, tempDir, toneMap, tool } from './wgsl-gpu.mjs';

const PSNR_BAR = 35;
const build = buildDir();
const file = path.join(sourceDir, 'test', 'render', 'Inputs', 'mixed-parameters.brdf');
const values = { a: 0.9, kd: [0.1, 0.7, 0.4], on: false, ks: 0.6, tint: [0.5, 0.1, 0.6], c: 4, off: true,
                 gain: [0.3, 0.9, 0.5] };
const work = tempDir();
const render = (name, args) => {
  const png = path.join(work, name + '.png');
  tool(build, 'brdf-render', ['--size=256', ...args, file, '-o', png]);
  return readPng(png).rgb;
};
const paramArgs = Object.entries(values).flatMap(([k, v]) => ['--param', `${k}=${Array.isArray(v) ? v.join(',') : v}`]);
const expected = render('values', paramArgs), defaults = render('defaults', []);

const { browser, page } = await openGpuPage();
const code = tool(build, 'brdf-emit', ['-O2', '--target=wgsl', file]);
const reflection = JSON.parse(tool(build, 'brdf-emit', ['-O2', '--target=wgsl', '--emit=reflection', file]));
const hlsl = JSON.parse(tool(build, 'brdf-emit', ['-O2', '--target=hlsl', '--emit=reflection', file]));
const hlslOffset = Object.fromEntries(hlsl.parameters.map((p) => [p.name, p.offset]));
const settings = defaultSettings(reflection);
const draw = async (parameters, extra = {}) => {
  const r = await runModule(page, code, reflection, { draw: true, settings, mesh: sphere(), scene: sceneBytes(reflection, settings),
                                                     parameters, ...extra });
  return r;
};
let failures = 0;
const check = (ok, text) => { console.log(`${ok ? 'ok' : 'FAIL'} ${text}`); if (!ok) ++failures; };

const layout = reflection.parameters.map((p) => `${p.name}@${p.offset}`).join(' ');
console.log(`wgsl-uniform ${reflection.parameter_buffer.size} bytes: ${layout}`);
const atOffsets = await draw(parameterBytes(reflection, values));
check(!atOffsets.messages.length && !atOffsets.pipelineError && !atOffsets.drawError,
      `the module compiles and draws ${[...atOffsets.messages, atOffsets.pipelineError, atOffsets.drawError].filter(Boolean).join('; ')}`);
if (atOffsets.pixels) {
  const image = toneMap(atOffsets.pixels, settings.width, settings.height);
  const db = psnr(image, expected);
  check(db >= PSNR_BAR, `values at the reflection's offsets: PSNR ${db.toFixed(2)} dB against brdf-render --param ...`);
  const control = psnr(defaults, expected);
  check(control < PSNR_BAR, `control: brdf-render's defaults are ${control.toFixed(2)} dB from those values`);
}
const wrong = await draw(parameterBytes(reflection, values, (p) => hlslOffset[p.name]));
if (wrong.pixels) {
  const db = psnr(toneMap(wrong.pixels, settings.width, settings.height), expected);
  check(db < PSNR_BAR, `control: the same values at HLSL's offsets are ${db.toFixed(2)} dB from them`);
} else check(false, `control draw failed: ${wrong.drawError}`);
const small = await draw(parameterBytes(reflection, values), { parameterBufferSize: reflection.parameter_buffer.size - 4 });
check(small.drawError !== null, `a buffer of ${reflection.parameter_buffer.size - 4} bytes is refused: ${small.drawError}`);
await browser.close();
console.log(failures ? `${failures} failed` : 'all passed');
process.exit(failures ? 1 : 0);
