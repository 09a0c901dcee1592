// WebKitGTK started under LANG=C.UTF-8 (this machine's default, and many a server's): its
// `navigator.language` is then "C", which `Intl` refuses ("invalid language tag"). The page must
// start all the same: ready resolves, the read-outs are filled, the presets are listed.
import assert from 'node:assert/strict';
import { describe } from 'node:test';
import { poll, webkit } from './harness.js';
import { sessionTests } from './session.js';

describe('webkit under LANG=C.UTF-8 (navigator.language "C")', () => {
  const test = sessionTests(webkit('ENGINES_WEBKIT_C_URL'));

  test('the page starts: ready resolves, the status is filled, the preset list is not empty', async (page) => {
    await page.open('/', false);
    const language = await page.browser.execute(() => navigator.language);
    assert.equal(language, 'C', 'the browser runs with the C locale (what this test is about)');
    const state = await poll(
      () => page.readyState(),
      (s) => s === 'ready' || s.startsWith('failed'),
      { timeoutMs: page.readyTimeoutMs, intervalMs: 250, message: 'window.twolinks.ready settles' },
    ).catch((error: unknown) => `never settled: ${String(error)}`);
    const report = JSON.stringify({
      ready: state,
      fatal: await page.fatalText(),
      backend: await page.text('status-backend'),
      errors: await page.errors(),
    });
    assert.equal(state, 'ready', `window.twolinks.ready resolves: ${report}`);
    assert.equal(await page.fatalText(), null, `#fatal hidden: ${report}`);
    await poll(
      () => page.text('status-backend'),
      (t) => t !== null && t !== '…',
      { message: '#status-backend is filled' },
    );
    await poll(
      () => page.text('status-time'),
      (t) => t !== null && /^\d+\.\d\d s$/.test(t),
      { message: '#status-time is filled' },
    );
    const presets = await page.browser.execute(() => document.querySelectorAll('#preset option').length);
    assert.ok(presets > 0, `the preset list is filled (${presets})`);
    await page.waitSimTime(0.5);
  });
});
