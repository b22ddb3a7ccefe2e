// The three.js target in a real browser (ctest: browser-threejs-render):
// headless Chromium, three.js from web/node_modules, WebGL2 on SwiftShader.
//
// 1. For each example given with --compare, the module `brdf-emit -O2
//    --target=threejs` writes draws brdf-render's sphere (same mesh, camera,
//    light, background, sRGB curve), and the picture must match
//    `brdf-render -O2`'s (OSMesa) with a PSNR of at least 35 dB.
// 2. Every example's module, at -O0 and -O2, compiles, links and draws
//    with no message from WebGL.
// 3. What three.js prepends to the shaders is what the glslang test
//    (test/Targets/ThreeJS) prepends: test/Targets/ThreeJS/Inputs/three-prefix.*.
//
// usage: node threejs-render.mjs BUILD_DIR WORK_DIR EXAMPLES_DIR [--compare EXAMPLE|all]... [--images DIR]
// Exit 0: passed; 1: failed; 77: skipped (no Chromium or node_modules).
import fs from 'node:fs';
import path from 'node:path';
import { webDir } from './browser.mjs';
import { decodePng, encodePng, psnr } from './png.mjs';
import { minimumPsnr, openRenderPage, renderTestSetup } from './render-test.mjs';

const { work, compare, imagesDir, tool, stem, allExamples } = renderTestSetup('threejs-render.mjs');
const prefixDir = path.resolve(webDir, '..', 'test', 'Targets', 'ThreeJS', 'Inputs');
const { server, browser, page } = await openRenderPage(work, 'render.html');
let failures = 0;
try {
  const render = (moduleName, options) =>
    page.evaluate((url, o) => window.renderModule(url, o), `/out/${moduleName}`, options);

  // 1. Against brdf-render.
  for (const example of compare) {
    const name = stem(example);
    tool('brdf-emit', '-O2', '--target=threejs', example, '-o', path.join(work, `${name}.mjs`));
    tool('brdf-render', '-O2', example, '-o', path.join(work, `${name}.render.png`));
    const reference = decodePng(fs.readFileSync(path.join(work, `${name}.render.png`)));
    const result = await render(`${name}.mjs`, { size: reference.width });
    const image = { width: result.width, height: result.height, rgba: Buffer.from(result.rgba, 'base64') };
    fs.writeFileSync(path.join(work, `${name}.threejs.png`), encodePng(image));
    for (const dir of imagesDir)
      fs.writeFileSync(path.join(dir, `threejs-${name}.png`), encodePng(image));
    const db = psnr(image, reference);
    const ok = result.errors.length === 0 && db >= minimumPsnr;
    failures += !ok;
    console.log(`${ok ? 'ok' : 'FAILED'} ${name}: PSNR ${db.toFixed(2)} dB against brdf-render (at least ${minimumPsnr})` +
                (result.errors.length ? `\n${result.errors.join('\n')}` : ''));
  }

  // 2. Every example compiles and draws, at -O0 and -O2.
  let prefixChecked = false;
  for (const level of ['-O0', '-O2']) {
    let passed = 0;
    for (const example of allExamples) {
      const name = `${stem(example)}${level}`;
      tool('brdf-emit', level, '--target=threejs', example, '-o', path.join(work, `${name}.mjs`));
      const result = await render(`${name}.mjs`, { size: 32 });
      const lit = Buffer.from(result.rgba, 'base64').some((v, i) => i % 4 !== 3 && v > 0);
      if (result.errors.length || !lit) {
        ++failures;
        console.log(`FAILED ${name}: ${result.errors.length ? result.errors.join('\n') : 'drew nothing'}`);
        continue;
      }
      ++passed;
      // 3. three.js's prefix: the compiled source minus the module's shader.
      if (!prefixChecked) {
        prefixChecked = true;
        for (const [k, stage] of [[0, 'vert'], [1, 'frag']]) {
          const file = path.join(prefixDir, `three-prefix.${stage}`);
          const source = result.sources[k], shader = result.shaders[k];
          const prefix = source.endsWith(shader) ? source.slice(0, source.length - shader.length)
            .replace(/^#define SHADER_NAME .*$/m, '#define SHADER_NAME BRDF') : null;
          if (prefix === null || !fs.existsSync(file) || prefix !== fs.readFileSync(file, 'utf8')) {
            ++failures;
            console.log(`FAILED: what three.js prepends to the ${stage} shader is not ${file}; it is now:\n${prefix ?? source}`);
            fs.writeFileSync(path.join(work, `three-prefix.${stage}`), prefix ?? source);
          } else {
            console.log(`ok three.js's ${stage} prefix is the one the glslang test uses`);
          }
        }
      }
    }
    console.log(`threejs ${level}: ${passed} of ${allExamples.length} examples compiled and drew in WebGL2 (SwiftShader)`);
  }
} finally {
  await browser.close();
  await server.close();
}
console.log(`${failures} failures`);
process.exit(failures ? 1 : 0);
