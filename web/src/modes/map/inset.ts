// From a pixel to a pendulum: an inset beside the pointer that replays one pixel's pendulum
// from its start at real time (a simulation of its own, under the gravity the map started
// under), its links drawn as the seed draws them, and the map's flip of that pixel marked:
// the time under the picture, and the links turn red from that moment. Hovering shows it on
// a desktop, a long press on a phone; the replay starts over a second after the flip (or after
// REPLAY_MAX_SECS without one).
import { errorMessage } from '../../errors';
import type { ParamsObject } from '../../wasm/constants';
import { Pendulum } from '../../wasm/pendulum';

/** The inset's side, CSS px. */
const INSET_CSS = 152;
/** How far from the pointer the inset sits, CSS px. */
const OFFSET_CSS = 18;
/** A replay without a flip starts over after this long, s; one with a flip a second after it. */
const REPLAY_MAX_SECS = 10;
const AFTER_FLIP_SECS = 1;
const LINK_A = '#c7d1e6';
const LINK_B = '#f5ad4d';
const FLIPPED = '#ff4d4d';
const INK = '#cfd6e4';

/** Which pixel the inset replays: its start and the map's first flip of it. */
export interface InsetPixel {
  readonly i: number;
  readonly j: number;
  readonly thetaA0: number;
  readonly thetaB0: number;
  /** The same start from down, rad (the map's axes). */
  readonly phiA0: number;
  readonly phiB0: number;
  /** The map's first flip, s; null: none (yet). */
  readonly flipTimeSecs: number | null;
  /** The links and the gravity the map started under. */
  readonly params: ParamsObject;
}

export class MapInset {
  private readonly box: HTMLDivElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly caption: HTMLParagraphElement;
  private replay: { pixel: InsetPixel; pendulum: Pendulum; extentM: number; startEnergyJ: number } | null = null;

  constructor(stage: HTMLElement) {
    this.box = document.createElement('div');
    this.box.id = 'map-inset';
    this.box.hidden = true;
    this.canvas = document.createElement('canvas');
    this.caption = document.createElement('p');
    this.box.append(this.canvas, this.caption);
    stage.append(this.box);
  }

  /** The energy of the start it replays, J (its pendulum at rest there); null: none. */
  startEnergyJ(): number | null {
    return this.replay?.startEnergyJ ?? null;
  }

  /** Whether it shows pixel (i, j) now. */
  shows(i: number, j: number): boolean {
    const pixel = this.replay?.pixel;
    return pixel?.i === i && pixel.j === j && !this.box.hidden;
  }

  /** Starts replaying `pixel` beside the point (x, y), CSS px of the stage. */
  show(pixel: InsetPixel, xCss: number, yCss: number, stageWidthCss: number, stageHeightCss: number): void {
    this.stop();
    try {
      const pendulum = new Pendulum(pixel.params, { thetaARad: pixel.thetaA0, thetaBRad: pixel.thetaB0, omegaARadps: 0, omegaBRadps: 0 });
      const p = pixel.params;
      const startEnergyJ = pendulum.snapshot().energy.totalJ;
      this.replay = { pixel, pendulum, extentM: 1.1 * Math.max(p.x_p + p.l_b, p.l_a), startEnergyJ };
    } catch (error) {
      this.caption.textContent = `This start cannot be replayed: ${errorMessage(error)}`;
      return;
    }
    // Beside the pointer, on whichever side has room.
    const left = xCss + OFFSET_CSS + INSET_CSS <= stageWidthCss ? xCss + OFFSET_CSS : xCss - OFFSET_CSS - INSET_CSS;
    const top = Math.min(Math.max(0, yCss - INSET_CSS / 2), Math.max(0, stageHeightCss - INSET_CSS - 40));
    this.box.style.left = `${Math.max(0, left)}px`;
    this.box.style.top = `${top}px`;
    this.box.hidden = false;
    this.draw();
  }

  hide(): void {
    this.stop();
    this.box.hidden = true;
  }

  /** One frame of the replay: `dtSecs` more of the pixel's pendulum, at real time. */
  frame(dtSecs: number): void {
    const replay = this.replay;
    if (replay === null || this.box.hidden) return;
    const t = replay.pendulum.snapshot().tSecs;
    const flip = replay.pixel.flipTimeSecs;
    const endSecs = flip === null ? REPLAY_MAX_SECS : flip + AFTER_FLIP_SECS;
    if (t >= endSecs) replay.pendulum.reset();
    else replay.pendulum.advance(Math.min(dtSecs, 0.1));
    this.draw();
  }

  private draw(): void {
    const replay = this.replay;
    if (replay === null) return;
    const dpr = window.devicePixelRatio || 1;
    const side = Math.round(INSET_CSS * dpr);
    if (this.canvas.width !== side) {
      this.canvas.width = side;
      this.canvas.height = side;
    }
    const g = this.canvas.getContext('2d');
    if (g === null) return;
    const { points, tSecs } = replay.pendulum.snapshot();
    const { pixel } = replay;
    const flipped = pixel.flipTimeSecs !== null && tSecs >= pixel.flipTimeSecs;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, INSET_CSS, INSET_CSS);
    const scale = INSET_CSS / 2 / replay.extentM;
    const at = (v: { x: number; y: number }): [number, number] => [INSET_CSS / 2 + v.x * scale, INSET_CSS / 2 - v.y * scale];
    g.lineCap = 'round';
    g.lineWidth = 5;
    for (const [from, to, colour] of [
      [points.aStart, points.aEnd, LINK_A],
      [points.bStart, points.bEnd, LINK_B],
    ] as const) {
      g.strokeStyle = flipped ? FLIPPED : colour;
      g.beginPath();
      g.moveTo(...at(from));
      g.lineTo(...at(to));
      g.stroke();
    }
    g.fillStyle = INK;
    g.beginPath();
    g.arc(...at(points.pivot), 3, 0, 2 * Math.PI);
    g.fill();
    g.font = '11px system-ui, sans-serif';
    g.textBaseline = 'top';
    g.fillText(`t ${tSecs.toFixed(2)} s`, 6, 6);
    const degrees = (rad: number): string => `${Math.round((rad * 180) / Math.PI)}°`;
    const flipText = pixel.flipTimeSecs === null ? 'no flip yet' : `flips at ${pixel.flipTimeSecs.toFixed(2)} s${flipped ? ' ✓' : ''}`;
    const text = `from down θa ${degrees(pixel.phiA0)}, θb ${degrees(pixel.phiB0)} · ${flipText}`;
    if (this.caption.textContent !== text) this.caption.textContent = text;
    this.box.dataset['flipped'] = String(flipped);
  }

  private stop(): void {
    this.replay?.pendulum.free();
    this.replay = null;
  }
}
