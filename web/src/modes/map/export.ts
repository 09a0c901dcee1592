// The chaos map as shown, kept: a PNG with the page's legend and axes around the map's pixels
// (each cell a block of whole pixels, at least 512 px a side), its text a share of the map's
// side in the colours `twolinks map` draws (Rust's figure constants), and a CSV in `twolinks map`'s
// columns (i, j, theta_a0, theta_b0 in the seed's absolute angles, flip_time in s, empty where
// none). Both come from the engine that computes the map (a GPU read-back or the worker's frame).
import { download } from '../../ui/download';
import { constants } from '../../wasm/constants';
import { cellStart, type MapQuantity, type MapWindow } from '../../wasm/map-grid';
import { mapLayoutFor, mapPictureSize, type MapColouring } from '../../wasm/renderer';
import { drawLegend, LEGEND_FONT_PX, type LegendPalette } from './legend';
import type { MapEngine } from './engine';

/** The map's side in the PNG is at least this, px (each cell a square of whole pixels). */
const PNG_MIN_SIDE_PX = 512;
/** The CSV's header: `twolinks map`'s; a Lyapunov map's adds λ_T, s⁻¹ (`twolinks map --quantity lyapunov`). */
export const MAP_CSV_HEADER = 'i,j,theta_a0,theta_b0,flip_time';
export const LYAPUNOV_MAP_CSV_HEADER = `${MAP_CSV_HEADER},lyapunov_per_s`;

/** What an export needs of the running map. */
export interface MapShown {
  readonly engine: MapEngine;
  readonly size: number;
  readonly window: MapWindow;
  /** The down the grid is measured from, rad. */
  readonly downRad: number;
  readonly colouring: MapColouring;
  readonly tauSecs: number;
  readonly quantity: MapQuantity;
}

/** The file's name: what it is, its size and its time. */
function fileStem(shown: MapShown): string {
  return `twolinks-map-${shown.size}-t${shown.engine.tSecs.toFixed(2)}s`;
}

/** How a picture with a map `sidePx` a side is laid out: the legend's side in its own CSS px,
 * and the scale from those to the picture's px, so the text is the figure's share of the side. */
export function figureScale(
  sidePx: number,
  figure: { textShareOfSide: number; minTextPx: number },
): { legendSideCss: number; scale: number } {
  const textPx = Math.max(figure.minTextPx, figure.textShareOfSide * sidePx);
  // A whole number of CSS px a side, so the layout's square is the map's exactly.
  const legendSideCss = Math.max(1, Math.round((sidePx * LEGEND_FONT_PX) / textPx));
  return { legendSideCss, scale: sidePx / legendSideCss };
}

function cssColour(srgb: readonly number[], alpha = 1): string {
  return `rgba(${srgb[0] ?? 0}, ${srgb[1] ?? 0}, ${srgb[2] ?? 0}, ${alpha})`;
}

/** Saves the map as shown, with its legend, as a PNG. */
export async function exportMapPng(shown: MapShown): Promise<void> {
  const { size } = shown;
  const rgba = await shown.engine.picture(shown.colouring);
  const side = size * Math.max(1, Math.ceil(PNG_MIN_SIDE_PX / size));
  const figure = constants().map.figure;
  const { legendSideCss, scale } = figureScale(side, figure);
  // Room for the axes and the colour bar as the page lays them out, the strip at the right.
  const { widthCss, heightCss } = mapPictureSize(legendSideCss);
  const layout = mapLayoutFor(widthCss, heightCss);
  const canvas = document.createElement('canvas');
  canvas.width = Math.ceil(widthCss * scale);
  canvas.height = Math.ceil(heightCss * scale);
  const g = canvas.getContext('2d');
  if (g === null) throw new Error('this browser cannot draw pictures (no 2D canvas)');
  g.fillStyle = cssColour(figure.backgroundSrgb);
  g.fillRect(0, 0, canvas.width, canvas.height);
  const cells = document.createElement('canvas');
  cells.width = size;
  cells.height = size;
  cells.getContext('2d')?.putImageData(new ImageData(new Uint8ClampedArray(rgba), size, size), 0, 0);
  g.imageSmoothingEnabled = false;
  // The map at whole pixels, each cell a block; the legend scaled round it.
  g.drawImage(cells, Math.round(layout.leftCss * scale), Math.round(layout.topCss * scale), side, side);
  g.setTransform(scale, 0, 0, scale, 0, 0);
  const palette: LegendPalette = { ink: cssColour(figure.inkSrgb), faint: cssColour(figure.frameSrgb) };
  const lyapunov =
    shown.quantity === 'lyapunov' ? { lyapunov: { topPerSec: shown.engine.lyapunovTopPerSec, tSecs: shown.engine.tSecs } } : {};
  drawLegend(g, { square: layout, window: shown.window, colouring: shown.colouring, tauSecs: shown.tauSecs, ...lyapunov }, palette);
  const png = await new Promise<Blob>((resolve, reject) =>
    canvas.toBlob((blob) => (blob === null ? reject(new Error('the PNG could not be encoded')) : resolve(blob)), 'image/png'),
  );
  download(png, `${fileStem(shown)}.png`);
}

/** The grid's columns' θa₀ and rows' θb₀, rad (θa₀ depends on the column alone, θb₀ on the row). */
export function mapAxes(size: number, window: MapWindow, downRad: number): { thetaA0Rad: number[]; thetaB0Rad: number[] } {
  return {
    thetaA0Rad: Array.from({ length: size }, (_, i) => cellStart(size, window, downRad, i, 0).thetaA0),
    thetaB0Rad: Array.from({ length: size }, (_, j) => cellStart(size, window, downRad, 0, j).thetaB0),
  };
}

/** The map's flip times so far as `twolinks map`'s CSV. */
export async function mapCsv(shown: MapShown): Promise<string> {
  const { size, window, downRad } = shown;
  const times = await shown.engine.flipTimes();
  const exponents = shown.quantity === 'lyapunov' ? await shown.engine.lyapunovExponents() : null;
  const { thetaA0Rad: thetaA, thetaB0Rad: thetaB } = mapAxes(size, window, downRad);
  const lines = [exponents === null ? MAP_CSV_HEADER : LYAPUNOV_MAP_CSV_HEADER];
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) {
      const t = times[j * size + i] ?? Number.NaN;
      const flip = Number.isNaN(t) || t < 0 ? '' : String(Number(t.toPrecision(7)));
      const row = `${i},${j},${thetaA[i]},${thetaB[j]},${flip}`;
      if (exponents === null) lines.push(row);
      else {
        const lambda = exponents[j * size + i] ?? Number.NaN;
        lines.push(`${row},${Number.isNaN(lambda) ? '' : String(Number(lambda.toPrecision(7)))}`);
      }
    }
  }
  return `${lines.join('\n')}\n`;
}

/** Saves the map's flip times as a CSV. */
export async function exportMapCsv(shown: MapShown): Promise<void> {
  download(new Blob([await mapCsv(shown)], { type: 'text/csv' }), `${fileStem(shown)}.csv`);
}
