// One way to start the browser for every web test: Debian's Chromium,
// headless, with WebGL2 (SwiftShader) and WebGPU on SwiftShader's Vulkan.
// `headless: false` plus `--headless=new` is deliberate: puppeteer's own
// headless mode starts without the WebGPU adapter on this Chromium.
// Vulkan on SwiftShader for the compositor too: without it, presenting a
// WebGPU canvas (the viewer's webgpu.html draws to the screen) drops the
// WebGPU instance ("A valid external Instance reference no longer exists").
// Pages must be loaded from file:// or http://localhost (navigator.gpu
// needs a secure context).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const chromiumPath = process.env.BRDF_CHROMIUM || '/usr/bin/chromium';

// Exit code 77 is ctest's SKIP_RETURN_CODE: a missing browser is reported
// as skipped with the reason, never as passed.
export function requireChromium() {
  if (!fs.existsSync(chromiumPath)) {
    console.log(`SKIP: no Chromium at ${chromiumPath} (apt-get install chromium, or set BRDF_CHROMIUM)`);
    process.exit(77);
  }
}

// The same for web/node_modules (`cd web && npm ci`): three, lil-gui and
// puppeteer-core, which launchBrowser imports only once they are there.
export const webDir = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export function requireNodeModules() {
  for (const name of ['three', 'lil-gui', 'puppeteer-core'])
    if (!fs.existsSync(path.join(webDir, 'node_modules', name, 'package.json'))) {
      console.log(`SKIP: ${path.join(webDir, 'node_modules', name)} is missing (cd web && npm ci)`);
      process.exit(77);
    }
}

export async function launchBrowser() {
  requireChromium();
  requireNodeModules();
  const { default: puppeteer } = await import('puppeteer-core');
  return puppeteer.launch({
    executablePath: chromiumPath,
    headless: false,
    args: ['--headless=new', '--no-sandbox', '--enable-unsafe-webgpu', '--enable-unsafe-swiftshader',
           '--use-webgpu-adapter=swiftshader', '--use-angle=swiftshader', '--enable-features=Vulkan',
           '--use-vulkan=swiftshader', '--hide-scrollbars'],
  });
}
