// Unit tests without a browser (tests/unit): the page's pure logic in Node, with the same
// WebGPU wasm build the page loads for what asks Rust (tests/unit/wasm.ts). `npm run test:unit`.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    // Two shared cores: one worker keeps the run's time steady and leaves a core to the rest.
    maxWorkers: 1,
  },
});
