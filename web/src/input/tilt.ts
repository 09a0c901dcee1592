// DeviceMotion tilt: the event handler only stores the latest finite sample; the loop reads it.

export interface TiltSample {
  /** accelerationIncludingGravity in device axes, m/s². */
  readonly axMps2: number;
  readonly ayMps2: number;
  readonly timeMs: number;
}

type PermissionState = 'granted' | 'denied';
interface DeviceMotionEventWithPermission {
  requestPermission?: () => Promise<PermissionState>;
}

export class TiltInput {
  private latest: TiltSample | null = null;
  /** False after the user (or iOS) refused motion access: samples are then ignored. */
  private allowed = true;

  constructor(target: Window = window) {
    target.addEventListener('devicemotion', (event) => this.store(event));
  }

  private store(event: DeviceMotionEvent): void {
    if (!this.allowed) return;
    const acceleration = event.accelerationIncludingGravity;
    const axMps2 = acceleration?.x;
    const ayMps2 = acceleration?.y;
    if (typeof axMps2 !== 'number' || typeof ayMps2 !== 'number') return;
    if (!Number.isFinite(axMps2) || !Number.isFinite(ayMps2)) return;
    this.latest = { axMps2, ayMps2, timeMs: event.timeStamp };
  }

  /** The newest finite sample, or null if none has arrived. */
  sample(): TiltSample | null {
    return this.latest;
  }

  /** Whether iOS 13+ needs a user gesture before motion events flow. */
  static needsPermission(): boolean {
    if (typeof DeviceMotionEvent === 'undefined') return false;
    const ctor = DeviceMotionEvent as unknown as DeviceMotionEventWithPermission;
    return typeof ctor.requestPermission === 'function';
  }

  /** Call only from a click handler (iOS requires a user gesture). Resolves true if granted. */
  async requestPermission(): Promise<boolean> {
    const ctor = DeviceMotionEvent as unknown as DeviceMotionEventWithPermission;
    let granted = false;
    try {
      granted = (await ctor.requestPermission?.()) === 'granted';
    } catch {
      granted = false;
    }
    this.allowed = granted;
    if (!granted) this.latest = null;
    return granted;
  }
}

/** Screen rotation in degrees (0, 90, 180, 270 or −90), read each frame by the loop. */
export function screenAngleDeg(): number {
  const angle = screen.orientation?.angle;
  if (typeof angle === 'number' && Number.isFinite(angle)) return angle;
  const legacy = (window as unknown as { orientation?: unknown }).orientation;
  return typeof legacy === 'number' && Number.isFinite(legacy) ? legacy : 0;
}
