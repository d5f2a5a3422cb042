//! A work queue on scoped threads: jobs `0..count`, taken in order by
//! `threads` workers until they run out or `stop()` says so. Used by the
//! experiments that fly many independent runs (`sweep`, `reproduce`).

use std::sync::atomic::{AtomicUsize, Ordering};

/// Runs `job(k)` for every `k < count` on `threads` threads (at least one);
/// no new job starts once `stop()` is true.
pub fn run_indexed(
    count: usize,
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    job: &(dyn Fn(usize) + Sync),
) {
    let next = AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..threads.max(1) {
            s.spawn(|| {
                while !stop() {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    if k >= count {
                        return;
                    }
                    job(k);
                }
            });
        }
    });
}
