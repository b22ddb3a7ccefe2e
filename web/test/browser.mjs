// One way to start the browser for every web test: Debian's Chromium,
// headless, with WebGL2 (SwiftShader) and WebGPU on SwiftShader's Vulkan.
// `headless: false` plus `--headless=new` is deliberate: puppeteer's own
// headless mode starts without the WebGPU adapter on this Chromium.
// Pages must be loaded from file:// or http://localhost (navigator.gpu
// needs a secure context).
import fs from 'node:fs';
import puppeteer from 'puppeteer-core';

export const chromiumPath = process.env.BRDF_CHROMIUM || '/usr/bin/chromium';

// Exit code 77 is ctest's SKIP_RETURN_CODE: a missing browser is reported
// as skipped with the reason, never as passed.
export function requireChromium() {
  if (!fs.existsSync(chromiumPath)) {
    console.log(`SKIP: no Chromium at ${chromiumPath} (apt-get install chromium, or set BRDF_CHROMIUM)`);
    process.exit(77);
  }
}

export async function launchBrowser() {
  requireChromium();
  return puppeteer.launch({
    executablePath: chromiumPath,
    headless: false,
    args: ['--headless=new', '--no-sandbox', '--enable-unsafe-webgpu', '--enable-unsafe-swiftshader',
           '--use-webgpu-adapter=swiftshader', '--use-angle=swiftshader', '--hide-scrollbars'],
  });
}
