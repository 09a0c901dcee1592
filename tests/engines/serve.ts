// A tiny static server for the built app (dist/) on 127.0.0.1, for the engine suite only.
// It serves the files as they are, with one addition: every HTML page gets
// `<script src="/__engines/probe.js"></script>` before its first script, a same-origin classic
// script (the page's Content-Security-Policy allows it, and applies to it) that records uncaught
// errors, unhandled rejections, CSP violations, failed resource loads and console.error calls
// from the very start, where WebDriver has no console (WebKitWebDriver, classic geckodriver).
//
//   node serve.js DIST_DIR PORT      prints "serving http://127.0.0.1:PORT/" once listening
import { createReadStream } from 'node:fs';
import { readFile, stat } from 'node:fs/promises';
import { createServer, type ServerResponse } from 'node:http';
import { extname, join, normalize, resolve, sep } from 'node:path';

const TYPES: Readonly<Record<string, string>> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.webmanifest': 'application/manifest+json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.map': 'application/json',
};

const PROBE_PATH = '/__engines/probe.js';

/** Runs in the page before the app's module: `window.__enginesErrors` collects what went wrong. */
const PROBE = `(() => {
  const errors = [];
  Object.defineProperty(window, '__enginesErrors', { value: errors });
  const text = (value) => {
    if (value instanceof Error) return value.name + ': ' + value.message;
    try { return typeof value === 'string' ? value : JSON.stringify(value) ?? String(value); } catch { return String(value); }
  };
  window.addEventListener('error', (event) => {
    const target = event.target;
    if (target && target !== window && target instanceof Element) {
      errors.push('failed to load: <' + target.localName + '> ' + (target.getAttribute('src') || target.getAttribute('href') || ''));
      return;
    }
    errors.push('uncaught: ' + event.message + ' (' + event.filename + ':' + event.lineno + ')');
  }, true);
  window.addEventListener('unhandledrejection', (event) => errors.push('unhandled rejection: ' + text(event.reason)));
  document.addEventListener('securitypolicyviolation', (event) =>
    errors.push('CSP violation: ' + event.violatedDirective + ' ' + event.blockedURI));
  const original = console.error;
  console.error = function (...args) {
    errors.push('console.error: ' + args.map(text).join(' '));
    return original.apply(this, args);
  };
})();
`;

function send(res: ServerResponse, status: number, type: string, body: string | Buffer): void {
  res.writeHead(status, { 'content-type': type, 'cache-control': 'no-store', 'content-length': Buffer.byteLength(body) });
  res.end(body);
}

function injectProbe(html: string): string {
  const tag = `<script src="${PROBE_PATH}"></script>`;
  const at = html.indexOf('<script');
  if (at >= 0) return html.slice(0, at) + tag + '\n    ' + html.slice(at);
  const head = html.indexOf('</head>');
  if (head < 0) throw new Error('an HTML page without <head> and without <script>');
  return html.slice(0, head) + tag + html.slice(head);
}

function serve(root: string, port: number): Promise<() => Promise<void>> {
  const base = resolve(root);
  const server = createServer((req, res) => {
    void (async () => {
      if (req.method !== 'GET' && req.method !== 'HEAD') {
        send(res, 405, 'text/plain', 'GET only');
        return;
      }
      const url = new URL(req.url ?? '/', 'http://127.0.0.1');
      if (url.pathname === PROBE_PATH) {
        send(res, 200, TYPES['.js'] ?? '', PROBE);
        return;
      }
      let path = normalize(join(base, decodeURIComponent(url.pathname)));
      if (path !== base && !path.startsWith(base + sep)) {
        send(res, 403, 'text/plain', 'outside the root');
        return;
      }
      let info = await stat(path).catch(() => null);
      if (info?.isDirectory()) {
        path = join(path, 'index.html');
        info = await stat(path).catch(() => null);
      }
      if (!info?.isFile()) {
        send(res, 404, 'text/plain', `not found: ${url.pathname}`);
        return;
      }
      const type = TYPES[extname(path)] ?? 'application/octet-stream';
      if (extname(path) === '.html') {
        send(res, 200, type, injectProbe(await readFile(path, 'utf8')));
        return;
      }
      res.writeHead(200, { 'content-type': type, 'content-length': info.size, 'cache-control': 'no-cache' });
      if (req.method === 'HEAD') {
        res.end();
        return;
      }
      createReadStream(path).pipe(res);
    })().catch((error: unknown) => {
      if (!res.headersSent) send(res, 500, 'text/plain', String(error));
      else res.destroy();
    });
  });
  return new Promise((resolveListen, reject) => {
    server.once('error', reject);
    server.listen(port, '127.0.0.1', () => {
      resolveListen(
        () =>
          new Promise<void>((done) =>
            server.close(() => {
              done();
            }),
          ),
      );
    });
  });
}

const [root, portText] = process.argv.slice(2);
const port = Number(portText);
if (root === undefined || !Number.isInteger(port) || port <= 0) {
  console.error('usage: node serve.js DIST_DIR PORT');
  process.exit(2);
}
serve(root, port).then(
  () => {
    console.log(`serving http://127.0.0.1:${port}/ from ${resolve(root)}`);
  },
  (error: unknown) => {
    console.error(`serve: ${String(error)}`);
    process.exit(1);
  },
);
