import type { TwoLinksTestApi } from './test-api';

declare global {
  interface Window {
    /** The read-only test interface (web/src/test-api.ts). */
    readonly twolinks: TwoLinksTestApi;
  }
}

export {};
