// The icon saved as a PNG: the renderer's offscreen pixels, encoded by the browser.

export function iconFileName(sidePx: number): string {
  return `twolinks-icon-${sidePx}.png`;
}

/** RGBA8 rows (sRGB, top to bottom) → a PNG, encoded by the browser. */
export function encodePng(pixels: Uint8Array, sidePx: number): Promise<Blob> {
  const canvas = document.createElement('canvas');
  canvas.width = sidePx;
  canvas.height = sidePx;
  const context = canvas.getContext('2d');
  if (context === null) return Promise.reject(new Error('this browser cannot encode pictures (no 2D canvas)'));
  // A copy into a fresh ArrayBuffer (ImageData refuses views that could be shared memory).
  const rgba = new Uint8ClampedArray(pixels);
  context.putImageData(new ImageData(rgba, sidePx, sidePx), 0, 0);
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => (blob === null ? reject(new Error('the PNG could not be encoded')) : resolve(blob)), 'image/png'),
  );
}
