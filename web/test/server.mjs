// A static file server on localhost for the browser tests (WebGPU and
// module imports need http://localhost, not file://): each URL prefix
// maps to one folder; nothing outside those folders is served.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
                '.png': 'image/png', '.css': 'text/css', '.wgsl': 'text/plain' };

// roots: { '/': '/path/to/web', '/out/': '/tmp/x' }. Resolves to
// { url: 'http://127.0.0.1:PORT', close() }.
export function serve(roots) {
  const prefixes = Object.keys(roots).sort((a, b) => b.length - a.length);
  const server = http.createServer((request, response) => {
    const url = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
    const prefix = prefixes.find((p) => url.startsWith(p));
    const root = prefix && path.resolve(roots[prefix]);
    const file = root && path.resolve(root, '.' + url.slice(prefix.length - 1));
    if (!file || (file !== root && !file.startsWith(root + path.sep)) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
      response.writeHead(404, { 'Content-Type': 'text/plain' });
      response.end(`not found: ${url}`);
      return;
    }
    response.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream',
                              'Cache-Control': 'no-store' });
    fs.createReadStream(file).pipe(response);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({
    url: `http://127.0.0.1:${server.address().port}`,
    close: () => new Promise((done) => server.close(done)),
  })));
}
