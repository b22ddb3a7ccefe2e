// The threejs-tsl target in a real browser (ctest: browser-threejs-tsl-render):
// headless Chromium, three.js's WebGPURenderer from web/node_modules, WebGPU
// on SwiftShader (browser.mjs).
//
// 1. For each BRDF given with --compare (all: every example), the module `brdf-emit -O2
//    --target=threejs-tsl` writes draws brdf-render's sphere (same mesh,
//    camera, light, background, sRGB curve) with WebGPURenderer on WebGPU,
//    and the picture must match `brdf-render -O2`'s (OSMesa) with a PSNR of
//    at least 35 dB.
// 2. Every example's module, at -O0 and -O2, compiles and draws on WebGPU
//    with no error or warning from three.js or WebGPU; at -O2 also on
//    WebGPURenderer's WebGL 2 backend (forceWebGL), where TSL becomes GLSL.
//
// usage: node tsl-render.mjs BUILD_DIR WORK_DIR EXAMPLES_DIR [--compare FILE.brdf|all]... [--images DIR]
// Exit 0: passed; 1: failed; 77: skipped (no Chromium, node_modules or WebGPU adapter).
import fs from 'node:fs';
import path from 'node:path';
import { decodePng, encodePng, psnr } from './png.mjs';
import { minimumPsnr, openRenderPage, renderTestSetup } from './render-test.mjs';

const { work, compare, imagesDir, tool, stem, allExamples } = renderTestSetup('tsl-render.mjs');
const { server, browser, page } = await openRenderPage(work, 'tsl-render.html');
let failures = 0;
try {
  const adapter = await page.evaluate(async () => Boolean(navigator.gpu && await navigator.gpu.requestAdapter()));
  if (!adapter) {
    console.log('SKIP: Chromium has no WebGPU adapter here');
    process.exit(77);
  }
  const render = (moduleName, options) =>
    page.evaluate((url, o) => window.renderTslModule(url, o), `/out/${moduleName}`, options);
  const decoded = (result) => ({ width: result.width, height: result.height, rgba: Buffer.from(result.rgba, 'base64') });
  const problems = (result, backend) => [
    ...(result.backend === backend ? [] : [`drew on ${result.backend}, not ${backend}`]), ...result.errors];

  // 1. Against brdf-render, on WebGPU.
  for (const example of compare) {
    const name = stem(example);
    tool('brdf-emit', '-O2', '--target=threejs-tsl', example, '-o', path.join(work, `${name}.mjs`));
    tool('brdf-render', '-O2', example, '-o', path.join(work, `${name}.render.png`));
    const reference = decodePng(fs.readFileSync(path.join(work, `${name}.render.png`)));
    const result = await render(`${name}.mjs`, { size: reference.width });
    const image = decoded(result);
    fs.writeFileSync(path.join(work, `${name}.tsl.png`), encodePng(image));
    for (const dir of imagesDir)
      fs.writeFileSync(path.join(dir, `threejs-tsl-${name}.png`), encodePng(image));
    const db = psnr(image, reference);
    const issues = problems(result, 'WebGPU');
    const ok = issues.length === 0 && db >= minimumPsnr;
    failures += !ok;
    console.log(`${ok ? 'ok' : 'FAILED'} ${name}: PSNR ${db.toFixed(2)} dB against brdf-render (at least ${minimumPsnr}), WebGPU` +
                (issues.length ? `\n${issues.join('\n')}` : ''));
  }

  // 2. Every example compiles and draws: WebGPU at -O0 and -O2, WebGL 2 at -O2.
  for (const [level, webgl] of [['-O0', false], ['-O2', false], ['-O2', true]]) {
    const backend = webgl ? 'WebGL2' : 'WebGPU';
    let passed = 0;
    for (const example of allExamples) {
      const name = `${stem(example)}${level}`;
      tool('brdf-emit', level, '--target=threejs-tsl', example, '-o', path.join(work, `${name}.mjs`));
      const result = await render(`${name}.mjs`, { size: 32, webgl });
      const lit = decoded(result).rgba.some((v, i) => i % 4 !== 3 && v > 0);
      const issues = problems(result, backend);
      if (issues.length || !lit) {
        ++failures;
        console.log(`FAILED ${name} on ${backend}: ${issues.length ? issues.join('\n') : 'drew nothing'}`);
        continue;
      }
      ++passed;
    }
    console.log(`threejs-tsl ${level}: ${passed} of ${allExamples.length} examples compiled and drew with WebGPURenderer on ${backend} (SwiftShader)`);
  }
} finally {
  await browser.close();
  await server.close();
}
console.log(`${failures} failures`);
process.exit(failures ? 1 : 0);
