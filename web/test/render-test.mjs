// What the two three.js render tests share (threejs-render.mjs,
// tsl-render.mjs): their command line, the tools, the examples, the work
// folder.
//   node TEST BUILD_DIR WORK_DIR EXAMPLES_DIR [--compare FILE.brdf|all]... [--images DIR]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { launchBrowser, requireChromium, requireNodeModules, webDir } from './browser.mjs';
import { serve } from './server.mjs';

// What each picture must reach against brdf-render's.
export const minimumPsnr = 35;

// web/test/PAGE_FILE in a fresh headless Chromium, with WORK_DIR served at
// /out/, once the page has set window.renderPageReady. Exits 77 (skipped)
// without Chromium or web/node_modules.
export async function openRenderPage(work, pageFile) {
  requireChromium();
  requireNodeModules();
  const server = await serve({ '/': webDir, '/out/': work });
  const browser = await launchBrowser();
  const page = await browser.newPage();
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await page.goto(`${server.url}/test/${pageFile}`);
  await page.waitForFunction(() => window.renderPageReady === true);
  return { server, browser, page };
}

export function renderTestSetup(script) {
  const args = process.argv.slice(2);
  const [build, work, examplesDir] = args;
  const compare = [], imagesDir = [];
  for (let i = 3; i < args.length; i += 2)
    (args[i] === '--compare' ? compare : args[i] === '--images' ? imagesDir : null)?.push(args[i + 1]);
  if (!build || !work || !examplesDir || compare.length === 0) {
    console.error(`usage: node ${script} BUILD_DIR WORK_DIR EXAMPLES_DIR --compare FILE.brdf|all... [--images DIR]`);
    process.exit(1);
  }
  fs.rmSync(work, { recursive: true, force: true });
  fs.mkdirSync(work, { recursive: true });
  const tool = (name, ...toolArgs) =>
    execFileSync(path.join(build, 'bin', name), toolArgs, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  // paper/lambert.brdf -> paper-lambert; a file outside EXAMPLES_DIR by its own name.
  const stem = (file) => {
    const relative = path.relative(examplesDir, file);
    return (relative.startsWith('..') ? path.basename(file) : relative).replace(/\.brdf$/, '').replaceAll('/', '-');
  };
  const allExamples = fs.readdirSync(examplesDir, { recursive: true }).filter((f) => f.endsWith('.brdf'))
    .map((f) => path.join(examplesDir, f)).sort();
  if (compare.includes('all'))
    compare.splice(compare.indexOf('all'), 1, ...allExamples);
  return { build, work, examplesDir, compare, imagesDir, tool, stem, allExamples };
}
