// `vite preview` of dist/ on a port of its own, for the scripts that drive the production build
// in a browser (bench-web.ts, startup-webgl2.mjs).
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const repoRoot = fileURLToPath(new URL('..', import.meta.url));
const START_TIMEOUT_MS = 30_000;

/**
 * Serves dist/ at http://127.0.0.1:`port` and resolves, once `probePath` answers, to a function
 * that stops the server.
 */
export async function startPreview(port, probePath = '/') {
  const baseUrl = `http://127.0.0.1:${port}`;
  const server = spawn(
    'npx',
    // --bypass-lock: Vite 8 refuses a second preview of the same project, but the browser tests'
    // preview on 4173 may be up; this one only reads dist/ on its own port.
    ['vite', 'preview', '--config', 'web/vite.config.ts', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'],
    // Its own process group, so stopping it also stops the node that npx starts.
    { cwd: repoRoot, detached: true, stdio: ['ignore', 'pipe', 'pipe'] },
  );
  let output = '';
  server.stdout.on('data', (chunk) => (output += chunk));
  server.stderr.on('data', (chunk) => (output += chunk));
  let exited = false;
  server.on('exit', () => (exited = true));
  const stop = () => {
    if (exited) return;
    try {
      process.kill(-server.pid, 'SIGTERM');
    } catch {
      // Already gone.
    }
  };
  const deadline = Date.now() + START_TIMEOUT_MS;
  while (Date.now() < deadline) {
    if (exited) throw new Error(`vite preview exited early:\n${output}`);
    try {
      const response = await fetch(`${baseUrl}${probePath}`);
      if (response.ok) return stop;
    } catch {
      // Not listening yet.
    }
    await new Promise((resolve) => setTimeout(resolve, 200));
  }
  stop();
  throw new Error(`vite preview did not answer on ${baseUrl} within ${START_TIMEOUT_MS} ms:\n${output}`);
}
