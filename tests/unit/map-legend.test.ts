// The page's map legend says what `twolinks map`'s figure says: every word and number it draws for
// the seed's links over the whole circle is tests/fixtures/map-legend.json's, which the CLI's
// legend is tested against too (crates/cli/src/map/legend/tests.rs). The legend is drawn on a
// context that keeps the text it is given.
import { describe, expect, test } from 'vitest';
import './wasm';
import { readFileSync } from 'node:fs';
import { drawLegend } from '../../web/src/modes/map/legend';
import type { MapSquare } from '../../web/src/wasm/renderer';
import type { MapWindow } from '../../web/src/wasm/map-grid';

interface LegendCase {
  readonly quantity: 'flip' | 'lyapunov';
  readonly tSecs: number;
  readonly tauSecs: number;
  readonly top: number;
  readonly labels: readonly string[];
}
const table = JSON.parse(readFileSync(new URL('../fixtures/map-legend.json', import.meta.url), 'utf8')) as { cases: LegendCase[] };

/** The text `drawLegend` writes, in order; every other call draws nothing. */
function textsDrawn(draw: (g: CanvasRenderingContext2D) => void): string[] {
  const texts: string[] = [];
  const gradient = { addColorStop: () => undefined };
  const kept: Record<string | symbol, unknown> = {
    fillText: (text: string) => texts.push(text),
    // No width: each label is kept whole on one line, as the CLI writes it.
    measureText: () => ({ width: 0 }),
    createLinearGradient: () => gradient,
    getTransform: () => ({ a: 1 }),
    canvas: { width: 2000, height: 2000 },
  };
  const context = new Proxy(kept, {
    get: (target, key) => (key in target ? target[key] : () => undefined),
    set: () => true,
  });
  draw(context as unknown as CanvasRenderingContext2D);
  return texts;
}

const square: MapSquare = {
  leftCss: 60,
  topCss: 20,
  sideCss: 512,
  stripRight: true,
  strip: { leftCss: 600, topCss: 20, widthCss: 112, heightCss: 512 },
};
const wholeCircle: MapWindow = { phiAMinRad: -Math.PI, phiAMaxRad: Math.PI, phiBMinRad: -Math.PI, phiBMaxRad: Math.PI };

describe("the page's map legend is the CLI's", () => {
  for (const c of table.cases) {
    test(`${c.quantity}: the same ticks, labels and words`, () => {
      const texts = textsDrawn((g) =>
        drawLegend(g, {
          square,
          window: wholeCircle,
          colouring: c.quantity,
          tauSecs: c.tauSecs,
          ...(c.quantity === 'lyapunov' ? { lyapunov: { topPerSec: c.top, tSecs: c.tSecs } } : {}),
        }),
      );
      expect([...texts].sort()).toEqual([...c.labels].sort());
    });
  }
});
