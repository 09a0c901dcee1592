// One engine's WebDriver session for a describe block, and `test`, which declares a test on it:
// errors in the page fail it, a failure keeps a screenshot, and a lost session (the browser or
// its web process crashed: WebKitGTK's does, rarely, in Skia) is reported and the test run once
// more on a new session. A test that fails on a live session is not retried.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, it } from 'node:test';
import { App, baseUrl, startSession, type Browser, type Engine } from './harness.js';

/** Generous: WebKit draws 4–7 frames a second here (software GL), Firefox 9–35. */
const TEST_TIMEOUT_MS = 240_000;
const RESULTS_DIR = join(process.cwd(), 'test-results', 'engines');

export function saveArtifact(name: string, data: Buffer | string): string {
  mkdirSync(RESULTS_DIR, { recursive: true });
  const path = join(RESULTS_DIR, name);
  writeFileSync(path, data);
  return path;
}

const slug = (text: string): string =>
  text
    .replace(/[^a-z0-9]+/gi, '-')
    .replace(/^-|-$/g, '')
    .toLowerCase();

/** Says something worth knowing about the engine (shown by the reporter as ℹ), not an assertion. */
export type Note = (text: string) => void;

export type TestBody = (app: App, note: Note) => Promise<void>;

/** Whether the session is gone (as after a browser crash), rather than the test having failed in it. */
async function sessionLost(browser: Browser): Promise<boolean> {
  try {
    await browser.getUrl();
    return false;
  } catch (error) {
    return /invalid session id|page crash|no such window|session (is )?(deleted|not created)|ECONNREFUSED|socket hang up/i.test(
      String(error),
    );
  }
}

/** Starts a session for the enclosing describe block; returns its `test`. */
export function sessionTests(engine: Engine): (name: string, body: TestBody) => void {
  let browser: Browser | undefined;
  let app: App | undefined;
  const start = async (): Promise<App> => {
    browser = await startSession(engine);
    app = new App(browser, engine.name, baseUrl());
    return app;
  };
  before(start);
  after(async () => {
    await browser?.deleteSession().catch(() => undefined);
  });

  return (name, body) => {
    it(name, { timeout: TEST_TIMEOUT_MS }, async (t) => {
      const note: Note = (text) => {
        t.diagnostic(text);
      };
      for (let attempt = 1; ; attempt += 1) {
        if (app === undefined) throw new Error(`no ${engine.name} session`);
        const current = app;
        current.beginTest();
        try {
          await body(current, note);
          await current.expectNoErrors();
          return;
        } catch (error) {
          if (attempt === 1 && (await sessionLost(current.browser))) {
            note(
              `the ${engine.name} session was lost (the browser crashed?) after: ${String(error).split('\n')[0]}; run again on a new session`,
            );
            await current.browser.deleteSession().catch(() => undefined);
            await start();
            continue;
          }
          try {
            const shot = await current.browser.takeScreenshot();
            note(`screenshot of the failure: ${saveArtifact(`${engine.name}-${slug(name)}-failed.png`, Buffer.from(shot, 'base64'))}`);
          } catch {
            // no screenshot: the session itself is gone
          }
          throw error;
        } finally {
          await current.releaseMouse().catch(() => undefined);
        }
      }
    });
  };
}
