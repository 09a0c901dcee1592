//! The map's pixels by RK4 at 1 ms in f64: each row of a tile is one [`Ensemble`] (with a
//! tangent per pixel for a Lyapunov map), every core steps a row at a time, taking the next as
//! it finishes one, and the rows go to the output in the order it needs (a PNG from the top),
//! so memory holds a few rows per core, never the map.

use super::run::{MapRunSpec, Quantity};
use super::{Cell, MapRow, RowOrder};
use crate::CliError;
use indicatif::ProgressBar;
use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::ops::Range;
use std::sync::{Condvar, Mutex, PoisonError, mpsc};
use twolinks_core::State;
use twolinks_core::ensemble::{Ensemble, MapGrid, MapWindow, down_rad};

// The pixels' definition, shared with the Python package's `flip_map`.
pub use twolinks_core::ensemble::{flip_states, lyapunov_states, offline_map_steps as step_count};

/// The grid of a run: both start angles from the down of its gravity.
pub fn grid(run: &MapRunSpec) -> Result<MapGrid, CliError> {
    MapGrid::new(
        run.size,
        MapWindow::FULL,
        down_rad(run.params.gravity()),
        1..=run.size.max(1),
    )
    .map_err(|e| CliError::new("--size", e))
}

/// Computes columns × rows of `run`'s map and hands the rows to `sink` in `order`.
///
/// Each core takes the next row as soon as it is done with one, and this thread hands the
/// finished rows to `sink` in order meanwhile: no core waits for another's slowest row, and
/// memory holds the rows at most [`AHEAD_ROWS_PER_CORE`] per core ahead of the writer.
pub fn compute(
    run: &MapRunSpec,
    columns: Range<usize>,
    rows: Range<usize>,
    order: RowOrder,
    sink: &mut dyn FnMut(MapRow) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let model = run.model().map_err(|e| CliError::new("--params", e))?;
    let grid = grid(run)?;
    let progress = std::io::stderr()
        .is_terminal()
        .then(|| ProgressBar::new(rows.len() as u64));
    let steps = step_count(&model, run.duration_secs);
    let mut ordered: Vec<usize> = rows.collect();
    if order == RowOrder::TopFirst {
        ordered.reverse();
    }
    let compute_row = |j: usize| -> MapRow {
        let starts: Vec<State> = columns.clone().map(|i| grid.start(i, j)).collect();
        let pixels = match run.quantity {
            Quantity::Flip => flip_states(
                &model,
                &starts,
                steps,
                run.duration_secs,
                Ensemble::step_widest,
            )
            .into_iter()
            .map(|flip| (flip, None))
            .collect(),
            Quantity::Lyapunov => lyapunov_states(
                &model,
                &starts,
                steps,
                run.duration_secs,
                Ensemble::step_widest,
            ),
        };
        MapRow {
            j,
            theta_b0: grid.theta_b0(j),
            cells: columns
                .clone()
                .zip(pixels)
                .map(|(i, (flip, lyapunov_per_sec))| Cell {
                    i,
                    theta_a0: grid.theta_a0(i),
                    flip,
                    lyapunov_per_sec,
                })
                .collect(),
        }
    };
    let cores = rayon::current_num_threads().max(1);
    let written = in_order(
        &ordered,
        cores,
        AHEAD_ROWS_PER_CORE * cores,
        compute_row,
        |row| {
            if let Some(bar) = &progress {
                bar.inc(1);
            }
            sink(row)
        },
    );
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    written
}

/// How many rows each core may finish ahead of the one the output needs next.
const AHEAD_ROWS_PER_CORE: usize = 8;

/// `work(item)` for every item on `threads` threads, each taking the next item when it is free,
/// and `sink` of the results in the items' order on this thread; no item starts more than
/// `ahead` places past the next one `sink` waits for. Stops at `sink`'s first error.
fn in_order<T: Send>(
    items: &[usize],
    threads: usize,
    ahead: usize,
    work: impl Fn(usize) -> T + Sync,
    mut sink: impl FnMut(T) -> Result<(), CliError>,
) -> Result<(), CliError> {
    // The place of the next item to start, and of the next result `sink` takes.
    struct Places {
        next_start: usize,
        next_written: usize,
        stopped: bool,
    }
    struct StopOnPanic<'a> {
        places: &'a Mutex<Places>,
        room: &'a Condvar,
    }
    impl Drop for StopOnPanic<'_> {
        fn drop(&mut self) {
            if std::thread::panicking() {
                self.places
                    .lock()
                    .unwrap_or_else(PoisonError::into_inner)
                    .stopped = true;
                self.room.notify_all();
            }
        }
    }
    let places = Mutex::new(Places {
        next_start: 0,
        next_written: 0,
        stopped: false,
    });
    let room = Condvar::new();
    let (done, finished) = mpsc::channel::<(usize, T)>();
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            let done = done.clone();
            let (places, room, work) = (&places, &room, &work);
            scope.spawn(move || {
                // A panicking worker stops the others, which would wait for its row forever.
                let _stop_on_panic = StopOnPanic { places, room };
                loop {
                    let place = {
                        let mut guard = places.lock().unwrap_or_else(PoisonError::into_inner);
                        while !guard.stopped
                            && guard.next_start < items.len()
                            && guard.next_start >= guard.next_written + ahead.max(1)
                        {
                            guard = room.wait(guard).unwrap_or_else(PoisonError::into_inner);
                        }
                        if guard.stopped || guard.next_start >= items.len() {
                            return;
                        }
                        guard.next_start += 1;
                        guard.next_start - 1
                    };
                    if done.send((place, work(items[place]))).is_err() {
                        return;
                    }
                }
            });
        }
        drop(done);
        let mut waiting: BTreeMap<usize, T> = BTreeMap::new();
        let mut next = 0;
        let mut outcome = Ok(());
        while next < items.len() {
            let Ok((place, result)) = finished.recv() else {
                break;
            };
            waiting.insert(place, result);
            while let Some(result) = waiting.remove(&next) {
                outcome = sink(result);
                next += 1;
                places
                    .lock()
                    .unwrap_or_else(PoisonError::into_inner)
                    .next_written = next;
                room.notify_all();
                if outcome.is_err() {
                    break;
                }
            }
            if outcome.is_err() {
                break;
            }
        }
        places
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .stopped = true;
        room.notify_all();
        outcome
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_reach_the_sink_in_order_however_long_each_takes() {
        let items: Vec<usize> = (0..40).rev().collect();
        let mut seen = Vec::new();
        // Uneven work: every third item takes far longer, so later items finish first.
        let work = |j: usize| {
            if j.is_multiple_of(3) {
                std::thread::sleep(std::time::Duration::from_millis(5));
            }
            j * 10
        };
        in_order(&items, 3, 4, work, |value| {
            seen.push(value);
            Ok(())
        })
        .expect("no sink error");
        let expected: Vec<usize> = items.iter().map(|j| j * 10).collect();
        assert_eq!(seen, expected);
    }

    #[test]
    fn the_sinks_first_error_stops_the_work_and_is_returned() {
        let items: Vec<usize> = (0..1000).collect();
        let started = std::sync::atomic::AtomicUsize::new(0);
        let mut taken = 0;
        let outcome = in_order(
            &items,
            2,
            4,
            |j| {
                started.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                j
            },
            |j| {
                taken += 1;
                if j == 5 {
                    Err(CliError::new("--out x.csv", "disk full"))
                } else {
                    Ok(())
                }
            },
        );
        let error = outcome.expect_err("the sink's error");
        assert!(error.to_string().contains("disk full"), "{error}");
        assert_eq!(taken, 6);
        // No more than the look-ahead past the failed row was started.
        assert!(
            started.into_inner() <= 6 + 4 + 2,
            "work went on past the error"
        );
    }
}
