// ESLint with typescript-eslint's strict type-checked rules: the page is async GPU and worker
// code, where a promise nobody awaits (no-floating-promises, no-misused-promises) or a value
// typed `any` hides the bug; these rules need the types, which is why this is ESLint and not a
// linter without them. Formatting is Prettier's (.prettierrc.json); eslint-config-prettier turns
// off the rules it owns. `npm run lint` checks what package.json's config.lint names, and its format.
import js from '@eslint/js';
import prettier from 'eslint-config-prettier';
import { defineConfig, globalIgnores } from 'eslint/config';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default defineConfig(
  globalIgnores(['dist/', 'target/', 'node_modules/', 'crates/*/pkg/', 'web/public/', 'test-results/', 'playwright-report/']),
  js.configs.recommended,
  tseslint.configs.strictTypeChecked,
  tseslint.configs.stylisticTypeChecked,
  {
    languageOptions: {
      parserOptions: {
        // The root's config files belong to no tsconfig's folder: the default project types them.
        projectService: { allowDefaultProject: ['*.config.ts'] },
        tsconfigRootDir: import.meta.dirname,
      },
    },
    rules: {
      // Template literals with numbers are how the page words its notices and its test names.
      '@typescript-eslint/restrict-template-expressions': ['error', { allowNumber: true }],
      // `dataset['reason']`, `record['m_b']`: a key of an index signature reads as a key.
      '@typescript-eslint/dot-notation': ['error', { allowIndexSignaturePropertyAccess: true }],
      // It asks for `x!` where `x as T` is written, which no-non-null-assertion then forbids.
      '@typescript-eslint/non-nullable-type-assertion-style': 'off',
      // node:test's describe and it return promises that the runner itself awaits.
      '@typescript-eslint/no-floating-promises': [
        'error',
        { allowForKnownSafeCalls: [{ from: 'package', package: 'node:test', name: ['describe', 'it', 'test', 'suite'] }] },
      ],
      // `() => doThing()` callbacks (listeners, optional.run stages) return what they call: that a
      // void comes back through an arrow's shorthand body confuses no reader.
      '@typescript-eslint/no-confusing-void-expression': ['error', { ignoreArrowShorthand: true }],
      // `const { g_x, g_y, ...links } = params` takes keys out of an object: the rest is what is used.
      '@typescript-eslint/no-unused-vars': ['error', { ignoreRestSiblings: true }],
      // `void app;` marks a fixture asked for its effect (the page opened, listeners set) as used.
      '@typescript-eslint/no-meaningless-void-operator': 'off',
    },
  },
  {
    // Node scripts and this file: plain JavaScript, no types to lint with. Functions they hand
    // to a page (Playwright's evaluate) run there: the browser's globals too.
    files: ['**/*.mjs', '**/*.js'],
    extends: [tseslint.configs.disableTypeChecked],
    languageOptions: { globals: { ...globals.node, ...globals.browser } },
  },
  prettier,
);
