// The chaos map's saved PNG is laid out as `twolinks map` lays out its figure: its text a share
// of the map's side with a floor (Rust's figure constants), so a 2048² map's picture seen whole
// reads as a 512² one does, and the map's cells stay whole blocks of pixels.
import { describe, expect, test } from 'vitest';
import './wasm';
import { constants } from '../../web/src/wasm/constants';
import { figureScale } from '../../web/src/modes/map/export';
import { LEGEND_FONT_PX } from '../../web/src/modes/map/legend';

describe("the saved map's legend scales with the map", () => {
  test('the text is the figure share of the side, never under its floor', () => {
    const figure = constants().map.figure;
    expect(figure.textShareOfSide).toBeGreaterThan(0.01);
    expect(figure.minTextPx).toBeGreaterThanOrEqual(10);
    const textShares = [512, 1024, 2048, 4096].map((side) => {
      const { legendSideCss, scale } = figureScale(side, figure);
      // The layout's square is the map's side exactly.
      expect(legendSideCss * scale).toBeCloseTo(side, 9);
      expect(Number.isInteger(legendSideCss)).toBe(true);
      const textPx = LEGEND_FONT_PX * scale;
      expect(textPx).toBeGreaterThanOrEqual(figure.minTextPx - 0.05);
      expect(textPx / side).toBeGreaterThanOrEqual(0.01);
      return textPx / side;
    });
    // From 1024² up the text is the same share, within the rounding of the legend's side.
    for (const share of textShares.slice(1)) expect(share).toBeCloseTo(figure.textShareOfSide, 3);
  });

  test('the figure colours are sRGB triples, the background neither "never" nor "not yet"', () => {
    const { figure, neverSrgb, notYetSrgb } = constants().map;
    for (const colour of [figure.backgroundSrgb, figure.inkSrgb, figure.frameSrgb]) {
      expect(colour).toHaveLength(3);
      for (const c of colour) expect(c >= 0 && c <= 255 && Number.isInteger(c)).toBe(true);
    }
    expect(figure.backgroundSrgb).not.toEqual(neverSrgb);
    expect(figure.backgroundSrgb).not.toEqual(notYetSrgb);
  });
});
