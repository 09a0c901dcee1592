// The built site's strict Content-Security-Policy. The page carries it, nothing the
// app does violates it (load, running, a download), and it is enforced: an injected inline
// script does not run.
import { readFile } from 'node:fs/promises';
import { expect, poll, test } from './fixtures';

declare global {
  interface Window {
    __cspViolations?: string[];
    __inlineRan?: boolean;
  }
}

const EXPECTED: Readonly<Record<string, readonly string[]>> = {
  'default-src': ["'self'"],
  'script-src': ["'self'", "'wasm-unsafe-eval'"],
  'style-src': ["'self'"],
  'img-src': ["'self'", 'data:', 'blob:'],
  'connect-src': ["'self'"],
  'worker-src': ["'self'"],
  'manifest-src': ["'self'"],
  'object-src': ["'none'"],
  'base-uri': ["'self'"],
  'form-action': ["'none'"],
};

function parsePolicy(policy: string): Record<string, string[]> {
  const directives: Record<string, string[]> = {};
  for (const part of policy.split(';')) {
    const [name, ...values] = part.trim().split(/\s+/);
    if (name) directives[name] = values;
  }
  return directives;
}

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      (window.__cspViolations ??= []).push(`${e.violatedDirective} ${e.blockedURI}`);
    });
  });
});

test('the page carries the strict policy and has no inline script', async ({ app, page }) => {
  void app;
  const response = await page.request.get('/');
  const header = response.headers()['content-security-policy'];
  const meta = await page.evaluate(
    () => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? null,
  );
  const policy = meta ?? header ?? '';
  expect(policy, 'a Content-Security-Policy (meta or header)').not.toBe('');
  expect(parsePolicy(policy)).toEqual(EXPECTED);
  expect(policy).not.toContain('unsafe-inline');
  expect(policy).not.toMatch(/https?:|\*/);
  // The built pages: every script is a file.
  expect(await page.evaluate(() => [...document.scripts].filter((s) => !s.src).length), 'inline scripts').toBe(0);
  for (const page of ['dist/index.html', 'dist/bench.html']) {
    const html = await readFile(page, 'utf8');
    expect(html, `${page} carries the policy`).toContain('http-equiv="Content-Security-Policy"');
    expect(html.match(/<script(?![^>]*\ssrc=)[^>]*>/g) ?? [], `${page}: inline scripts`).toEqual([]);
    expect(html, `${page}: inline style attributes`).not.toMatch(/\sstyle=/);
  }
});

test('no violation while loading, running and downloading', async ({ app, page, pageErrors }) => {
  const cspConsole: string[] = [];
  page.on('console', (m) => {
    if (/Content Security Policy/i.test(m.text())) cspConsole.push(m.text());
  });
  await app.waitSimTime(2);
  await page.locator('#panel').evaluate((el) => ((el as HTMLDetailsElement).open = true));
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#btn-csv').click()]);
  expect(download.suggestedFilename()).toMatch(/\.csv$/);
  // The icon view and its PNG (offscreen render, a 2D canvas, toBlob, a blob: download).
  await page.locator('#btn-icon').click();
  const [png] = await Promise.all([page.waitForEvent('download'), page.locator('#btn-icon-512').click()]);
  expect(png.suggestedFilename()).toBe('twolinks-icon-512.png');
  await page.locator('#btn-icon').click();
  await page.locator('#btn-reset').click();
  await app.waitFrames(5);
  expect(await page.evaluate(() => window.__cspViolations ?? []), 'securitypolicyviolation events').toEqual([]);
  expect(cspConsole, 'console CSP messages').toEqual([]);
  expect(pageErrors).toEqual([]);
});

test('the policy is enforced: an injected inline script does not run', async ({ app, page, pageErrors }) => {
  void app;
  await page.evaluate(() => {
    const script = document.createElement('script');
    script.textContent = 'window.__inlineRan = true;';
    document.head.append(script);
  });
  await poll(() => page.evaluate(() => window.__cspViolations ?? [])).toContainEqual(expect.stringMatching(/^script-src/));
  expect(await page.evaluate(() => window.__inlineRan ?? false), 'the inline script ran').toBe(false);
  // The refusal is the console error this test expects; any other error still fails it.
  await poll(() => pageErrors.filter((e) => e.includes('Content Security Policy')).length).toBeGreaterThan(0);
  const others = pageErrors.filter((e) => !e.includes('Content Security Policy'));
  pageErrors.length = 0;
  pageErrors.push(...others);
});
