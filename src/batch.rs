//! Using the cores: several recordings processed at once ([`process_files_parallel`]), and one
//! recording read and decoded on a thread of its own while the pipeline runs on the calling
//! one ([`with_read_ahead`], which [`crate::process::process_file`] uses).
//!
//! Both keep the streaming promise of DESIGN.md: memory does not grow with a walk's length.
//! The read-ahead hands samples over in batches of [`READ_AHEAD_BATCH`] through a channel that
//! holds at most [`READ_AHEAD_DEPTH`] of them, so at most a few hundred kilobytes are in
//! flight whatever the file's length.

use crate::error::Result;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

/// Samples per batch handed from the reading thread to the pipeline: large enough that the
/// channel costs nothing per sample, small enough to stay in the caches (4096 samples of 56
/// bytes).
pub const READ_AHEAD_BATCH: usize = 4096;

/// Batches that may wait in the channel; the reader blocks when it is full.
pub const READ_AHEAD_DEPTH: usize = 4;

/// The threads to use: `requested`, or with 0 one per core the system offers.
pub fn thread_count(requested: usize) -> usize {
    if requested > 0 {
        requested
    } else {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    }
}

/// Runs `work` on every input, on up to `threads` threads at once (0: one per core), each
/// input wholly on one thread; returns the results in the order of the inputs. An input's
/// error is its own result and does not stop the others.
///
/// Each call of `work` must write only its own outputs: the inputs are processed at the
/// same time.
pub fn process_files_parallel<T, F>(inputs: &[PathBuf], threads: usize, work: F) -> Vec<Result<T>>
where
    T: Send,
    F: Fn(&Path) -> Result<T> + Sync,
{
    let workers = thread_count(threads).min(inputs.len());
    if workers <= 1 {
        return inputs.iter().map(|p| work(p)).collect();
    }
    let next = AtomicUsize::new(0);
    let mut done: Vec<(usize, Result<T>)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..workers)
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        let Some(path) = inputs.get(k) else { break };
                        mine.push((k, work(path)));
                    }
                    mine
                })
            })
            .collect();
        handles
            .into_iter()
            // A worker can only panic if `work` panicked: hand the panic on.
            .flat_map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
            .collect()
    });
    done.sort_by_key(|(k, _)| *k);
    done.into_iter().map(|(_, r)| r).collect()
}

/// Runs `source` on a thread of its own, `READ_AHEAD_DEPTH` batches of `READ_AHEAD_BATCH`
/// items ahead of `consume`, which gets an iterator over the same items in the same order on
/// the calling thread. Returns the source (for its counters: truncation, nIMU statistics)
/// and what `consume` returned.
///
/// If `consume` stops early the reading thread stops too, at its next batch.
pub fn with_read_ahead<S, R, C>(source: S, consume: C) -> (S, R)
where
    S: Iterator + Send,
    S::Item: Send,
    C: FnOnce(&mut dyn Iterator<Item = S::Item>) -> R,
{
    let (tx, rx) = mpsc::sync_channel::<Vec<S::Item>>(READ_AHEAD_DEPTH);
    std::thread::scope(|s| {
        let reader = s.spawn(move || {
            let mut source = source;
            loop {
                let batch: Vec<S::Item> = source.by_ref().take(READ_AHEAD_BATCH).collect();
                let last = batch.len() < READ_AHEAD_BATCH;
                // A closed channel means the consumer has stopped: so does the reader.
                if (!batch.is_empty() && tx.send(batch).is_err()) || last {
                    break;
                }
            }
            source
        });
        // The iterator owns the receiving end: dropping it closes the channel, which stops a
        // reader waiting on a full channel when `consume` stopped early.
        let mut items = rx.into_iter().flatten();
        let result = consume(&mut items);
        drop(items);
        let source = reader
            .join()
            .unwrap_or_else(|p| std::panic::resume_unwind(p));
        (source, result)
    })
}
