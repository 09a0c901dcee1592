// "Download CSV", "Download JSON", "Copy link" and "Reset to the seed". Downloads read the
// recording as it is (no physics is stepped); a reset to the seed is queued for the loop.
import type { CommandQueue } from '../commands';
import type { Session } from '../session';
import { clearHash, copyText, writeHash } from '../settings/share';
import type { SettingsStore } from '../settings/store';
import type { Trajectory } from '../trajectory';
import { byId } from './dom';
import { download } from './download';
import type { StatusView } from './status';

export const CSV_FILE_NAME = 'twolinks-trajectory.csv';
export const JSON_FILE_NAME = 'twolinks-trajectory.json';

export function listenToExports(
  commands: CommandQueue,
  session: () => Session,
  trajectory: Trajectory,
  store: SettingsStore,
  status: StatusView,
): void {
  const on = (id: string, handler: () => void): void => byId(id, HTMLButtonElement).addEventListener('click', handler);

  on('btn-csv', () => download(new Blob([trajectory.toCsv()], { type: 'text/csv' }), CSV_FILE_NAME));
  on('btn-json', () => {
    const sim = session().pendulum;
    download(new Blob([trajectory.toJson(sim.params(), initialStateArray(session()))], { type: 'application/json' }), JSON_FILE_NAME);
  });
  on('btn-share', () => {
    const href = writeHash(session().settings());
    void copyText(href).then((copied) =>
      status.notify(
        copied ? 'Link copied: it opens this run.' : 'Link in the address bar: it opens this run.',
        copied ? 'link-copied' : 'link-in-address-bar',
      ),
    );
  });
  on('btn-reset-seed', () => {
    store.clear();
    clearHash();
    commands.push({ kind: 'resetToSeed' });
    status.notify('Back to the seed; saved settings cleared.', 'seed-restored');
  });
}

/** The run's start as the CLI's JSON writes it: [θa, θb, ωa, ωb]. */
function initialStateArray(session: Session): number[] {
  const s = session.initialState;
  return [s.thetaARad, s.thetaBRad, s.omegaARadps, s.omegaBRadps];
}
