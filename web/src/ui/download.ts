// Saving a file from the page: an object URL clicked through a hidden link.

export function download(data: Blob, fileName: string): void {
  const url = URL.createObjectURL(data);
  const link = document.createElement('a');
  link.href = url;
  link.download = fileName;
  link.hidden = true;
  document.body.append(link);
  link.click();
  link.remove();
  // Well after the click has started the download.
  window.setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
