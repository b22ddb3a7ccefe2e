// The WGSL target in a real WebGPU implementation (Chromium's, headless,
// on SwiftShader): every example's module at -O0 and -O2 compiles with no
// message at all from getCompilationInfo() and its render pipeline builds
// and binds buffers of exactly the reflection's sizes, not 4 bytes less
// (--compile); the sphere it draws matches brdf-render's PNG for the same
// camera and light (--render: PSNR against `brdf-render` at -O0, the
// formula as written, for both levels; the bar is 35 dB).
// --images DIR (with --render) also writes each example's -O2 frame, as the
// browser drew it, to DIR/wgsl-NAME.png (docs/engines.md's pictures).
// usage: node web/test/wgsl-check.mjs --build BUILD (--compile | --render [--images DIR]) [EXAMPLE...]
import fs from 'node:fs';
import path from 'node:path';
import { encodePng } from './png.mjs';
import { buildDir, defaultSettings, examples, openGpuPage, parameterBytes, psnr, readPng, runModule,
         sceneBytes, sourceDir, sphere, tempDir, toneMap, tool } from './wgsl-gpu.mjs';

const PSNR_BAR = 35;
const build = buildDir();
const mode = process.argv.includes('--render') ? 'render' : 'compile';
const imagesAt = process.argv.indexOf('--images');
const imageDir = imagesAt > 0 ? path.resolve(process.argv[imagesAt + 1]) : null;
const named = process.argv.slice(2).filter((a) => a.endsWith('.brdf')).map((a) => path.resolve(a));
// Without names: every example, and for --compile the WGSL target's own
// test inputs too (test/Targets/WGSL) and every operation of the language
// (test/Targets/GLSL/Inputs/every-operation.brdf).
const targetTests = path.join(sourceDir, 'test', 'Targets', 'WGSL');
const ownInputs = [targetTests, path.join(targetTests, 'Inputs')].flatMap((d) =>
  fs.readdirSync(d).filter((n) => n.endsWith('.brdf') && n !== 'infinity.brdf').sort().map((n) => path.join(d, n)));
ownInputs.push(path.join(sourceDir, 'test', 'Targets', 'GLSL', 'Inputs', 'every-operation.brdf'));
const files = named.length ? named : examples().concat(mode === 'compile' ? ownInputs : []);
const { browser, page } = await openGpuPage();
// The validator must be able to fail: a malformed module reports an error.
const control = await runModule(page, 'fn broken( -> f32 { return 1.0; }',
                                { interface: { attributes: [], vertex_entry_point: 'v', fragment_entry_point: 'f' } });
if (!control.messages.some((m) => m.startsWith('error'))) {
  console.log('FAIL: a malformed module compiled without an error message: the check cannot fail');
  process.exit(1);
}
const work = tempDir();
const mesh = sphere();
let failures = 0, passed = 0;
for (const file of files) {
  const name = path.relative(sourceDir, file);
  let reference = null;
  for (const level of ['-O0', '-O2']) {
    const code = tool(build, 'brdf-emit', [level, '--target=wgsl', file]);
    const reflection = JSON.parse(tool(build, 'brdf-emit', [level, '--target=wgsl', '--emit=reflection', file]));
    const settings = defaultSettings(reflection);
    const draw = mode === 'render';
    const r = await runModule(page, code, reflection, draw ? {
      draw, settings, mesh, scene: sceneBytes(reflection, settings), parameters: parameterBytes(reflection),
    } : { checkSizes: true });
    const problems = [...r.messages, ...(r.sizeProblems || [])];
    if (r.pipelineError) problems.push(`render pipeline: ${r.pipelineError}`);
    if (r.drawError) problems.push(`draw: ${r.drawError}`);
    let figure = '';
    if (draw && !problems.length) {
      if (!reference) {
        const png = path.join(work, path.basename(file, '.brdf') + '.png');
        tool(build, 'brdf-render', ['--size=256', file, '-o', png]);
        reference = readPng(png);
        // A comparison that cannot fail proves nothing: the reference must
        // be far from a black frame.
        const black = psnr(new Uint8Array(reference.rgb.length), reference.rgb);
        if (black >= PSNR_BAR - 10) problems.push(`brdf-render's image is nearly black (${black.toFixed(1)} dB from black)`);
      }
      const frame = toneMap(r.pixels, settings.width, settings.height);
      const db = psnr(frame, reference.rgb);
      if (imageDir && level === '-O2') {
        const rgba = new Uint8Array(settings.width * settings.height * 4);
        for (let i = 0; i < settings.width * settings.height; ++i) {
          rgba.set(frame.subarray(i * 3, i * 3 + 3), i * 4);
          rgba[i * 4 + 3] = 255;
        }
        fs.mkdirSync(imageDir, { recursive: true });
        fs.writeFileSync(path.join(imageDir, `wgsl-${path.basename(file, '.brdf')}.png`),
                         encodePng({ width: settings.width, height: settings.height, rgba }));
      }
      figure = ` PSNR ${db.toFixed(2)} dB`;
      if (!(db >= PSNR_BAR)) problems.push(`PSNR ${db.toFixed(2)} dB is under ${PSNR_BAR} dB`);
    }
    if (problems.length) {
      ++failures;
      console.log(`FAIL ${name} ${level}:${figure}\n  ${problems.join('\n  ')}`);
    } else {
      ++passed;
      console.log(`ok ${name} ${level}${mode === 'compile' ? ': no messages, pipeline built, buffer sizes exact' : ':' + figure}`);
    }
  }
}
await browser.close();
console.log(`${passed} passed, ${failures} failed (${mode})`);
process.exit(failures ? 1 : 0);
