// The web viewer in headless Chromium (ctest: browser-viewer): it loads the
// module brdf-emit --target=threejs writes for the paper's Blinn-Phong,
// builds the parameters' controls from its reflection, and draws what the
// interpreter predicts: its picture matches `brdf-render --backend=cpu`
// (the interpreter shading every pixel) at the defaults; then the test
// drags the `ks` slider with the mouse, reads the value the GUI now holds,
// and the new picture matches brdf-render --backend=cpu at that value, and
// differs from the first as much as the interpreter's two pictures differ.
// The same for the logarithmic slider of the exponent `c`. Then webgpu.html
// with the threejs-tsl module: on WebGPU and, by its backend switch, on
// WebGPURenderer's WebGL 2 backend, against the interpreter.
//
// usage: node viewer.mjs BUILD_DIR WORK_DIR EXAMPLES_DIR [--screenshot FILE.png]
// Exit 0: passed; 1: failed; 77: skipped (no Chromium or node_modules).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { launchBrowser, requireChromium, requireNodeModules, webDir } from './browser.mjs';
import { decodePng, psnr } from './png.mjs';
import { serve } from './server.mjs';

const [build, work, examplesDir, flag, screenshot] = process.argv.slice(2);
if (!build || !work || !examplesDir || (flag && flag !== '--screenshot')) {
  console.error('usage: node viewer.mjs BUILD_DIR WORK_DIR EXAMPLES_DIR [--screenshot FILE.png]');
  process.exit(1);
}
requireChromium();
requireNodeModules();
const minimumPsnr = 35, size = 256;
const example = path.join(examplesDir, 'paper', 'blinn-phong-params.brdf');
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const tool = (name, ...args) => execFileSync(path.join(build, 'bin', name), args,
                                             { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
tool('brdf-emit', '-O2', '--target=threejs', example, '-o', path.join(work, 'blinn-phong.mjs'));
let references = 0;
const interpreter = (...params) => {
  const file = path.join(work, `interpreter-${references++}.png`);
  tool('brdf-render', '--backend=cpu', `--size=${size}`, ...params.flatMap((p) => ['--param', p]), example, '-o', file);
  return decodePng(fs.readFileSync(file));
};

const server = await serve({ '/': webDir, '/out/': work });
const browser = await launchBrowser();
let failures = 0;
const check = (ok, what) => { failures += !ok; console.log(`${ok ? 'ok' : 'FAILED'} ${what}`); };
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 900, height: 600 });
  page.on('pageerror', (e) => check(false, `page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') console.log(`console: ${m.text()}`); });
  page.on('response', (r) => { if (r.status() >= 400) console.log(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(`${server.url}/index.html?module=/out/blinn-phong.mjs&size=${size}x${size}`);
  await page.waitForFunction(() => window.viewer !== undefined);
  await page.evaluate(() => window.viewer.ready);
  const picture = async () => {
    const r = await page.evaluate(() => window.viewer.pixels());
    return { width: r.width, height: r.height, rgba: Buffer.from(r.rgba, 'base64') };
  };
  const names = await page.evaluate(() => [...document.querySelectorAll('[data-parameter]')].map((e) => e.dataset.parameter));
  check(names.join(',') === 'kd,ks,c', `the reflection's parameters have controls: ${names.join(', ')}`);

  let before = await picture(), expectedBefore = interpreter();
  check(psnr(before, expectedBefore) >= minimumPsnr,
        `at the defaults: PSNR ${psnr(before, expectedBefore).toFixed(2)} dB against the interpreter`);

  // Drag a slider to `fraction` of its length; returns the value the GUI holds.
  const drag = async (name, fraction) => {
    const slider = await page.$(`[data-parameter="${name}"] .lil-slider`);
    const box = await slider.boundingBox();
    await page.mouse.click(box.x + fraction * box.width, box.y + box.height / 2);
    return page.evaluate((n) => {
      const c = window.viewer.gui.controllersRecursive().find((k) => k.domElement.dataset.parameter === n);
      const p = window.viewer.module.reflection.parameters.find((q) => q.name === n);
      return { gui: c.getValue(), uniform: window.viewer.material.uniforms[p.uniform].value };
    }, name);
  };
  const set = [];
  for (const [name, fraction, toValue] of [['ks', 0.9, (v) => v], ['c', 0.15, (v) => 10 ** v]]) {
    const { gui, uniform } = await drag(name, fraction);
    const value = toValue(gui);
    check(Math.abs(uniform - value) <= 1e-6 * Math.max(1, Math.abs(value)),
          `${name}: the slider set ${value} and the uniform holds ${uniform}`);
    set.push(`${name}=${value}`);
    const after = await picture(), expected = interpreter(...set);
    const db = psnr(after, expected), moved = psnr(after, before), predicted = psnr(expected, expectedBefore);
    check(db >= minimumPsnr, `${set.join(', ')}: PSNR ${db.toFixed(2)} dB against the interpreter at those values`);
    check(moved < minimumPsnr && predicted < minimumPsnr,
          `${name} = ${value}: the picture changed (PSNR ${moved.toFixed(2)} dB against the one before; the ` +
          `interpreter's two pictures ${predicted.toFixed(2)} dB)`);
    before = after;
    expectedBefore = expected;
  }
  // The logarithmic slider's number box shows the value, not its log10,
  // and a typed value sets the value (issue #37).
  const box = async () => page.evaluate(() => document.querySelector('[data-parameter="c"] input').value);
  const uniformOf = async (n) => page.evaluate((name) => {
    const p = window.viewer.module.reflection.parameters.find((q) => q.name === name);
    return window.viewer.material.uniforms[p.uniform].value;
  }, n);
  const shownBefore = Number(await box()), held = await uniformOf('c');
  check(Math.abs(shownBefore - held) <= 1e-4 * held, `the log slider's box shows the value ${shownBefore} (uniform ${held})`);
  await page.click('[data-parameter="c"] input', { clickCount: 3 });
  await page.keyboard.type('64');
  await page.keyboard.press('Enter');
  const typed = await uniformOf('c');
  check(Math.abs(typed - 64) <= 1e-6 * 64 && Number(await box()) === 64, `typing 64 in the box sets c = ${typed}, shown ${await box()}`);
  // ?module= loads only a module of this server: a data: URL or another
  // origin's script never runs (issue #34, G24).
  for (const hostile of ['data:text/javascript,window.pwned=1', 'http://127.0.0.1:9/evil.mjs',
                         '//example.invalid/evil.mjs']) {
    const attacked = await browser.newPage();
    attacked.on('pageerror', () => {});
    await attacked.goto(`${server.url}/index.html?module=${encodeURIComponent(hostile)}`);
    await attacked.waitForFunction(() => window.viewer !== undefined);
    const outcome = await attacked.evaluate(() => window.viewer.ready.then(() => 'loaded', (e) => e.message));
    const pwned = await attacked.evaluate(() => window.pwned);
    const text = await attacked.evaluate(() => document.getElementById('status').textContent);
    check(pwned === undefined && outcome.includes('only a module on this server loads') &&
          text.includes('only a module on this server loads'),
          `?module=${hostile} is refused: ${text}`);
    await attacked.close();
  }
  // And the Content-Security-Policy stops a data: module even if the check
  // were gone: import() of one is refused by the browser.
  const blocked = await page.evaluate(() => import('data:text/javascript,window.pwned=1').then(() => 'ran', (e) => e.message));
  check(blocked !== 'ran' && (await page.evaluate(() => window.pwned)) === undefined,
        `the page's policy refuses a data: module: ${blocked}`);
  // webgpu.html: the same BRDF's threejs-tsl module on three.js's
  // WebGPURenderer, on WebGPU and then, by the backend switch, on its
  // WebGL 2 backend; each picture against the interpreter, at the defaults
  // and after a parameter changes through the GUI.
  tool('brdf-emit', '-O2', '--target=threejs-tsl', example, '-o', path.join(work, 'blinn-phong-tsl.mjs'));
  const gpu = await browser.newPage();
  gpu.on('pageerror', (e) => check(false, `webgpu.html: page error: ${e.message}`));
  gpu.on('console', (m) => { if (m.type() === 'error') console.log(`console: ${m.text()}`); });
  await gpu.goto(`${server.url}/webgpu.html?module=/out/blinn-phong-tsl.mjs&size=${size}x${size}`);
  await gpu.waitForFunction(() => window.viewer !== undefined);
  await gpu.evaluate(() => window.viewer.ready);
  const gpuPicture = async () => {
    const r = await gpu.evaluate(() => window.viewer.pixels());
    return { width: r.width, height: r.height, rgba: Buffer.from(r.rgba, 'base64') };
  };
  const defaults = interpreter(), brighter = interpreter('ks=0.9');
  check(psnr(defaults, brighter) < minimumPsnr, `ks = 0.9 changes the interpreter's picture (PSNR ${psnr(defaults, brighter).toFixed(2)} dB)`);
  for (const backend of ['WebGPU', 'WebGL 2']) {
    if (backend === 'WebGL 2') {
      await gpu.select('[data-control="backend"] select', 'WebGL 2');
      await gpu.waitForFunction(() => window.viewer.backend() === 'WebGL 2' && /on WebGL 2$/.test(document.getElementById('status').textContent));
      await gpu.evaluate(() => window.viewer.gui.controllersRecursive().find((k) => k.domElement.dataset.parameter === 'ks').setValue(0.5));
    }
    check(await gpu.evaluate(() => window.viewer.backend()) === backend, `webgpu.html draws on ${backend}`);
    const db = psnr(await gpuPicture(), defaults);
    check(db >= minimumPsnr, `webgpu.html on ${backend}, at the defaults: PSNR ${db.toFixed(2)} dB against the interpreter`);
    await gpu.evaluate(() => window.viewer.gui.controllersRecursive().find((k) => k.domElement.dataset.parameter === 'ks').setValue(0.9));
    const moved = psnr(await gpuPicture(), brighter);
    check(moved >= minimumPsnr, `webgpu.html on ${backend}, ks = 0.9 from the GUI: PSNR ${moved.toFixed(2)} dB against the interpreter`);
  }
  // A module of the other kind is refused, naming the page that draws it.
  const wrong = await gpu.evaluate(() => window.viewer.load('/out/blinn-phong.mjs').then(() => 'loaded', (e) => e.message));
  check(wrong.includes('open it in index.html'), `webgpu.html refuses a threejs module: ${wrong}`);
  const wrongWay = await page.evaluate(() => window.viewer.load('/out/blinn-phong-tsl.mjs').then(() => 'loaded', (e) => e.message));
  check(wrongWay.includes('open it in webgpu.html'), `index.html refuses a threejs-tsl module: ${wrongWay}`);
  await gpu.close();
  if (screenshot) {
    await page.goto(`${server.url}/index.html?module=/out/blinn-phong.mjs&background=grey`);
    await page.waitForFunction(() => window.viewer !== undefined);
    await page.evaluate(() => window.viewer.ready);
    await page.screenshot({ path: screenshot });
  }
} finally {
  await browser.close();
  await server.close();
}
console.log(`${failures} failures`);
process.exit(failures ? 1 : 0);
