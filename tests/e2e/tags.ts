// Tags the Playwright projects select tests by (playwright.config.ts).
/**
 * The tag of a test (or a describe block) whose outcome depends on the backend: what draws,
 * the GPU map and butterfly against the worker's, the lost WebGL2 context, loading the build,
 * the service worker keeping it. The webgl2 project runs only these (playwright.config.ts);
 * the rest (controls, input, physics, panels, links) is the same page logic on either backend
 * and runs once, on WebGPU. A new test runs once unless it carries this tag.
 */
export const ON_BOTH_BACKENDS = { tag: '@both-backends' } as const;
