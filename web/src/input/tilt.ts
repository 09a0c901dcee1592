// DeviceMotion and DeviceOrientation tilt: the handlers only store the latest finite sample of
// each; the loop reads them once per frame (web/src/gravity.ts decides which one steers).
import type { MotionReading, OrientationReading } from '../gravity';

/** accelerationIncludingGravity in device axes, m/s² (azMps2 NaN when the browser gives none). */
export type TiltSample = MotionReading;
/** beta and gamma of a `deviceorientation` event with real values, degrees. */
export type OrientationSample = OrientationReading;

type PermissionState = 'granted' | 'denied';
interface EventWithPermission {
  requestPermission?: () => Promise<PermissionState>;
}

function permissionCtor(name: 'DeviceMotionEvent' | 'DeviceOrientationEvent'): EventWithPermission | undefined {
  const ctor = (globalThis as unknown as Record<string, unknown>)[name];
  return typeof ctor === 'function' ? (ctor as unknown as EventWithPermission) : undefined;
}

export class TiltInput {
  private latest: TiltSample | null = null;
  private latestOrientation: OrientationSample | null = null;
  /** False after the user (or iOS) refused motion access: samples are then ignored. */
  private allowed = true;
  private orientationAllowed = true;

  constructor(target: Window = window) {
    target.addEventListener('devicemotion', (event) => this.store(event));
    target.addEventListener('deviceorientation', (event) => this.storeOrientation(event));
  }

  private store(event: DeviceMotionEvent): void {
    if (!this.allowed) return;
    const acceleration = event.accelerationIncludingGravity;
    const axMps2 = acceleration?.x;
    const ayMps2 = acceleration?.y;
    const az = acceleration?.z;
    if (typeof axMps2 !== 'number' || typeof ayMps2 !== 'number') return;
    if (!Number.isFinite(axMps2) || !Number.isFinite(ayMps2)) return;
    const azMps2 = typeof az === 'number' && Number.isFinite(az) ? az : Number.NaN;
    this.latest = { axMps2, ayMps2, azMps2, timeMs: event.timeStamp };
  }

  /** Only real values count: desktop Chromium sends one event of nulls when it has no sensor. */
  private storeOrientation(event: DeviceOrientationEvent): void {
    if (!this.orientationAllowed) return;
    const { beta, gamma } = event;
    if (typeof beta !== 'number' || typeof gamma !== 'number') return;
    if (!Number.isFinite(beta) || !Number.isFinite(gamma)) return;
    this.latestOrientation = { betaDeg: beta, gammaDeg: gamma, timeMs: event.timeStamp };
  }

  /** The newest finite motion sample, or null if none has arrived. */
  sample(): TiltSample | null {
    return this.latest;
  }

  /** The newest orientation sample with real beta and gamma, or null if none has arrived. */
  orientation(): OrientationSample | null {
    return this.latestOrientation;
  }

  /** Whether iOS 13+ (and now Chromium) ask for a permission before motion events flow. */
  static needsPermission(): boolean {
    return typeof permissionCtor('DeviceMotionEvent')?.requestPermission === 'function';
  }

  /**
   * Whether a motion sensor is plausible before any event says so: a coarse pointer or a touch
   * screen (phones and tablets; not a desktop with a mouse).
   */
  static sensorPlausible(): boolean {
    const coarse = typeof matchMedia === 'function' && matchMedia('(any-pointer: coarse)').matches;
    return coarse || navigator.maxTouchPoints > 0;
  }

  /**
   * Call only from a click handler (iOS requires a user gesture). Both permissions are asked
   * at once, before either is awaited, so both requests carry the gesture. Resolves true if
   * motion was granted; a refusal of motion ignores motion and orientation from then on, one of
   * orientation ignores orientation.
   */
  async requestPermission(): Promise<boolean> {
    const ask = (ctor: EventWithPermission | undefined): Promise<boolean> | null => {
      const request = ctor?.requestPermission;
      if (typeof request !== 'function') return null;
      try {
        return request.call(ctor).then(
          (answer) => answer === 'granted',
          () => false,
        );
      } catch {
        return Promise.resolve(false);
      }
    };
    const motion = ask(permissionCtor('DeviceMotionEvent'));
    const orientation = ask(permissionCtor('DeviceOrientationEvent'));
    // Orientation's own answer is not waited for (it only ever takes orientation away).
    void orientation?.then((orientationGranted) => {
      if (orientationGranted) return;
      this.orientationAllowed = false;
      this.latestOrientation = null;
    });
    const granted = (await motion) ?? false;
    this.allowed = granted;
    if (!granted) {
      this.latest = null;
      this.orientationAllowed = false;
      this.latestOrientation = null;
    }
    return granted;
  }
}

/** Screen rotation in degrees (0, 90, 180, 270 or −90), read each frame by the loop. */
export function screenAngleDeg(): number {
  // eslint-disable-next-line @typescript-eslint/no-unnecessary-condition -- lib.dom types screen.orientation as always there; Safari before 16.4 lacks it.
  const angle = screen.orientation?.angle;
  if (typeof angle === 'number' && Number.isFinite(angle)) return angle;
  const legacy = (window as unknown as { orientation?: unknown }).orientation;
  return typeof legacy === 'number' && Number.isFinite(legacy) ? legacy : 0;
}
