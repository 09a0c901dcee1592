// Keeps the screen awake while tilt steers (a phone held still would otherwise dim).
// Failure is normal (no support, no permission, hidden page): it is only logged.

export class WakeLockKeeper {
  private sentinel: WakeLockSentinel | null = null;
  private pending = false;
  private wanted = false;
  /** After a refusal, wait for the next visibilitychange before asking again. */
  private refused = false;

  constructor() {
    document.addEventListener('visibilitychange', () => {
      this.refused = false;
      if (document.visibilityState === 'visible') this.sync();
    });
  }

  /** Called every frame with whether tilt steers gravity now. */
  want(wanted: boolean): void {
    if (wanted === this.wanted) return;
    this.wanted = wanted;
    this.sync();
  }

  private sync(): void {
    if (this.wanted) {
      if (this.sentinel !== null || this.pending || this.refused) return;
      if (!('wakeLock' in navigator) || document.visibilityState !== 'visible') return;
      this.pending = true;
      navigator.wakeLock.request('screen').then(
        (sentinel) => {
          this.pending = false;
          this.sentinel = sentinel;
          sentinel.addEventListener('release', () => {
            if (this.sentinel === sentinel) this.sentinel = null;
          });
          if (!this.wanted) this.sync();
        },
        (error: unknown) => {
          this.pending = false;
          this.refused = true;
          console.info('Screen wake lock not available:', error);
        },
      );
    } else if (this.sentinel !== null) {
      const sentinel = this.sentinel;
      this.sentinel = null;
      sentinel.release().catch(() => undefined);
    }
  }
}
