// Settings kept across reloads in localStorage (`twolinks.settings.v1`, the flat record of
// settings.ts as JSON), read back through the same strict validator. Saved at most every
// SAVE_EVERY_MS, and only when something changed since the last save or apply.
import { parseSettings, toRecord, type ParsedSettings, type Settings } from './schema';

export const STORAGE_KEY = 'twolinks.settings.v1';
const SAVE_EVERY_MS = 300;
const STORED_MAX_CHARS = 4000;

export class SettingsStore {
  private lastJson: string | null = null;
  private lastCheckMs = -Infinity;
  private failed = false;

  constructor(private readonly notify: (text: string, reason: string) => void) {}

  /** The stored settings; null when none. A corrupt or unreadable entry is said and dropped. */
  load(): ParsedSettings | null {
    let text: string | null;
    try {
      text = localStorage.getItem(STORAGE_KEY);
    } catch {
      this.notify('Saved settings are not available here (storage blocked): the seed is used.', 'storage-blocked');
      return null;
    }
    if (text === null) return null;
    let value: unknown;
    try {
      if (text.length > STORED_MAX_CHARS) throw new Error('too long');
      value = JSON.parse(text);
    } catch {
      value = undefined;
    }
    if (typeof value !== 'object' || value === null || Array.isArray(value)) {
      this.notify('Saved settings were unreadable and have been discarded: the seed is used.', 'storage-unreadable');
      this.clear();
      return null;
    }
    return parseSettings(Object.entries(value));
  }

  /** Marks `settings` as what is stored (or as not worth storing): no save until they change. */
  markApplied(settings: Settings): void {
    this.lastJson = JSON.stringify(toRecord(settings));
  }

  /** Called each frame; writes when the settings changed. */
  maybeSave(current: () => Settings, nowMs: number): void {
    if (this.failed || nowMs - this.lastCheckMs < SAVE_EVERY_MS) return;
    this.lastCheckMs = nowMs;
    const json = JSON.stringify(toRecord(current()));
    if (json === this.lastJson) return;
    try {
      localStorage.setItem(STORAGE_KEY, json);
      this.lastJson = json;
    } catch {
      this.failed = true;
      this.notify('Settings cannot be saved here (storage blocked or full).', 'storage-full');
    }
  }

  clear(): void {
    try {
      localStorage.removeItem(STORAGE_KEY);
    } catch {
      // Nothing stored that could be read either.
    }
  }
}
