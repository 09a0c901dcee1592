// A finished clip or snapshot goes to the phone's share sheet where the browser can share files
// (Android Chrome, iOS Safari), with the run's link in its text; elsewhere it downloads. A
// refused or cancelled share loses nothing: the notice then offers the file for download.
import { download } from '../ui/download';
import type { NoticeAction } from '../ui/status';

/** What the page's notices need: a line, and a choice where there is one. */
export interface Notices {
  notify(text: string, reason: string, action?: NoticeAction): void;
}

/** "1.4 MB", "320 kB": the size a person reads. */
export function formatBytes(bytes: number): string {
  if (bytes >= 1e6) return `${(bytes / 1e6).toFixed(1)} MB`;
  return `${Math.max(1, Math.round(bytes / 1e3))} kB`;
}

function canShareFile(file: File): boolean {
  try {
    return typeof navigator.share === 'function' && typeof navigator.canShare === 'function' && navigator.canShare({ files: [file] });
  } catch {
    return false;
  }
}

/**
 * Shares `file` (`what`: "clip", "snapshot") with `link` in the text, or downloads it; the notice
 * starts with `said` (why a clip stopped). The share sheet needs a tap just made: when that has
 * passed (a clip that stopped at its limit), the notice offers "Share" to tap instead.
 */
export function shareOrDownload(file: File, what: string, link: string, notices: Notices, said: string): void {
  const saved = `${file.name} (${formatBytes(file.size)})`;
  if (!canShareFile(file)) {
    download(file, file.name);
    notices.notify(`${said}Saved the ${what}: ${saved}.`, `${what}-saved`);
    return;
  }
  const share = (): void => {
    navigator.share({ files: [file], title: 'TwoLinks', text: `A double pendulum: ${link}` }).then(
      () => notices.notify(`Shared the ${what}.`, `${what}-shared`),
      (error: unknown) => {
        const cancelled = error instanceof DOMException && error.name === 'AbortError';
        const why = cancelled ? 'Sharing cancelled' : `Sharing failed (${error instanceof Error ? error.message : String(error)})`;
        notices.notify(`${why}: the ${what} is kept, ${saved}.`, `${what}-share-refused`, {
          label: 'Download',
          run: () => download(file, file.name),
        });
      },
    );
  };
  // Browsers without userActivation (older Firefox) check the tap inside share() itself.
  if (!('userActivation' in navigator) || navigator.userActivation.isActive) share();
  else notices.notify(`${said}The ${what} is ready: ${saved}.`, `${what}-ready`, { label: 'Share', run: share });
}

/** `twolinks-live-2026-12-23-214512.png`: the mode, the date and the local time. */
export function captureFileName(mode: string, extension: string, at: Date = new Date()): string {
  const two = (n: number): string => String(n).padStart(2, '0');
  const day = `${at.getFullYear()}-${two(at.getMonth() + 1)}-${two(at.getDate())}`;
  const time = `${two(at.getHours())}${two(at.getMinutes())}${two(at.getSeconds())}`;
  return `twolinks-${mode}-${day}-${time}.${extension}`;
}
