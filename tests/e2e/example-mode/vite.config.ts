// The page with the example mode added (dist-example/, served for tests/e2e/example-mode.spec.ts):
// the production config, plus the one line a new mode adds to web/src/modes/registry.ts. The
// line is added as the file is built, so that the shipped page never has the example.
import { fileURLToPath } from 'node:url';
import { mergeConfig, type Plugin } from 'vite';
import site from '../../../web/vite.config.ts';

/** The registry's list of modes, whatever modes it names: the example goes at its end. */
const MODES_LINE = /export const MODES = \[([^\]]*)\] as const;/;

function addExampleMode(): Plugin {
  return {
    name: 'twolinks-example-mode',
    // Before TypeScript is stripped: the line is matched as written.
    enforce: 'pre',
    transform(code, id) {
      if (!id.endsWith('/web/src/modes/registry.ts')) return null;
      if (!MODES_LINE.test(code)) throw new Error(`registry.ts no longer has the line the example extends: ${String(MODES_LINE)}`);
      const manifest = fileURLToPath(new URL('manifest.ts', import.meta.url));
      return `import { exampleManifest } from ${JSON.stringify(manifest)};\n${code.replace(
        MODES_LINE,
        (_line, modes: string) => `export const MODES = [${modes}, exampleManifest] as const;`,
      )}`;
    },
  };
}

export default mergeConfig(site, {
  build: { outDir: fileURLToPath(new URL('../../../dist-example', import.meta.url)) },
  plugins: [addExampleMode()],
});
