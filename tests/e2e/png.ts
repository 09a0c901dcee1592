// A tiny PNG decoder (8-bit greyscale, RGB, RGBA; no interlace) and pixel statistics, so the
// screenshot tests need no image package: node:zlib inflates, the filters are undone here.
import { inflateSync } from 'node:zlib';

export interface Image {
  readonly width: number;
  readonly height: number;
  /** RGBA, 8 bits per channel, row-major. */
  readonly rgba: Uint8Array;
}

const SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
const CHANNELS: Readonly<Record<number, number>> = { 0: 1, 2: 3, 4: 2, 6: 4 };

export function decodePng(png: Buffer): Image {
  SIGNATURE.forEach((byte, i) => {
    if (png[i] !== byte) throw new Error('not a PNG');
  });
  let width = 0;
  let height = 0;
  let colourType = -1;
  const idat: Buffer[] = [];
  for (let offset = 8; offset < png.length;) {
    const length = png.readUInt32BE(offset);
    const type = png.toString('latin1', offset + 4, offset + 8);
    const data = png.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const bitDepth = data[8];
      colourType = data[9] ?? -1;
      const interlace = data[12];
      if (bitDepth !== 8 || CHANNELS[colourType] === undefined || interlace !== 0) {
        throw new Error(`unsupported PNG: depth ${bitDepth}, colour type ${colourType}, interlace ${interlace}`);
      }
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
    offset += 12 + length;
  }
  const channels = CHANNELS[colourType];
  if (channels === undefined || width === 0 || height === 0) throw new Error('PNG without IHDR');

  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = new Uint8Array(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = y * (stride + 1) + 1;
    const dst = y * stride;
    for (let x = 0; x < stride; x++) {
      const value = raw[src + x] ?? 0;
      const left = x >= channels ? (pixels[dst + x - channels] ?? 0) : 0;
      const up = y > 0 ? (pixels[dst - stride + x] ?? 0) : 0;
      const upLeft = y > 0 && x >= channels ? (pixels[dst - stride + x - channels] ?? 0) : 0;
      let predictor = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          predictor = left;
          break;
        case 2:
          predictor = up;
          break;
        case 3:
          predictor = (left + up) >> 1;
          break;
        case 4: {
          const p = left + up - upLeft;
          const pa = Math.abs(p - left);
          const pb = Math.abs(p - up);
          const pc = Math.abs(p - upLeft);
          predictor = pa <= pb && pa <= pc ? left : pb <= pc ? up : upLeft;
          break;
        }
        default:
          throw new Error(`bad PNG filter ${filter} on row ${y}`);
      }
      pixels[dst + x] = (value + predictor) & 0xff;
    }
  }

  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    const p = i * channels;
    const grey = channels <= 2;
    rgba[i * 4] = pixels[p] ?? 0;
    rgba[i * 4 + 1] = (grey ? pixels[p] : pixels[p + 1]) ?? 0;
    rgba[i * 4 + 2] = (grey ? pixels[p] : pixels[p + 2]) ?? 0;
    rgba[i * 4 + 3] = channels === 4 ? (pixels[p + 3] ?? 255) : channels === 2 ? (pixels[p + 1] ?? 255) : 255;
  }
  return { width, height, rgba };
}

export const HUE_SECTORS = ['red', 'yellow', 'green', 'cyan', 'blue', 'magenta'] as const;

export interface ColourStats {
  readonly pixels: number;
  /** Fraction of pixels with luminance below 0.12 (the night sky). */
  readonly darkFraction: number;
  /** Saturated, bright pixels (the trace; link B is orange too). */
  readonly saturated: number;
  /** Saturated pixels per 60° hue sector centred on red, yellow, green, cyan, blue, magenta. */
  readonly sectors: Readonly<Record<(typeof HUE_SECTORS)[number], number>>;
  /** Bright, nearly grey pixels (stars, the pale link A, the pivot). */
  readonly brightGrey: number;
  /** Number of distinct colours seen (a blank or single-colour image has very few). */
  readonly distinctColours: number;
}

export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Pixel statistics of `image` (image px), leaving out the `exclude` rectangles (e.g. overlays). */
export function colourStats(image: Image, exclude: readonly Rect[] = []): ColourStats {
  const sectors = { red: 0, yellow: 0, green: 0, cyan: 0, blue: 0, magenta: 0 };
  let dark = 0;
  let saturated = 0;
  let pixels = 0;
  let brightGrey = 0;
  const colours = new Set<number>();
  const excluded = (x: number, y: number): boolean => exclude.some((r) => x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height);
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) {
      if (excluded(x, y)) continue;
      const i = (y * image.width + x) * 4;
      const r = (image.rgba[i] ?? 0) / 255;
      const g = (image.rgba[i + 1] ?? 0) / 255;
      const b = (image.rgba[i + 2] ?? 0) / 255;
      pixels += 1;
      colours.add(((image.rgba[i] ?? 0) << 16) | ((image.rgba[i + 1] ?? 0) << 8) | (image.rgba[i + 2] ?? 0));
      const luminance = 0.2126 * r + 0.7152 * g + 0.0722 * b;
      if (luminance < 0.12) dark += 1;
      const max = Math.max(r, g, b);
      const min = Math.min(r, g, b);
      const chroma = max - min;
      if (max > 0.55 && chroma / max < 0.25) brightGrey += 1;
      // Saturated and bright: stars, text and the pale link A are grey-white, the sky is dark.
      // (The rainbow's green, (0.50, 1.00, 0.70), has chroma / max = 0.5.)
      if (max < 0.35 || chroma / max < 0.4) continue;
      saturated += 1;
      let hue: number;
      if (max === r) hue = 60 * (((g - b) / chroma + 6) % 6);
      else if (max === g) hue = 60 * ((b - r) / chroma + 2);
      else hue = 60 * ((r - g) / chroma + 4);
      const sector = HUE_SECTORS[Math.floor(((hue + 30) % 360) / 60)] ?? 'red';
      sectors[sector] += 1;
    }
  }
  return { pixels, darkFraction: dark / Math.max(1, pixels), saturated, sectors, brightGrey, distinctColours: colours.size };
}
