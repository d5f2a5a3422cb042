//! The threaded [`Executor`]: runs the core's per-UAV chunks on scoped
//! threads, one chunk per thread, the calling thread taking the first. The
//! core's results do not depend on it.
//!
//! Scoped threads per call, not a pool: a pool's idle workers spin between the
//! calls and, on two cores, take time from the serial part of the step
//! (measured: 3.1 s against 2.6 s for 10 s of `stress-10k`).

use crate::sim::Executor;
use crate::swarm::fields::Forces;

/// Chunks of at least this many UAVs, so that a chunk outweighs its dispatch.
const MIN_CHUNK: usize = 128;

/// Runs chunks on a fixed number of threads.
#[derive(Debug, Clone, Copy)]
pub struct Threads {
    n: usize,
}

impl Threads {
    /// `n` threads (0: one per core).
    pub fn new(n: usize) -> Self {
        let n = if n == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            n
        };
        Self { n }
    }
}

impl Executor for Threads {
    fn threads(&self) -> usize {
        self.n
    }

    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync)) {
        let threads = self.threads();
        if threads <= 1 || out.len() < 2 * MIN_CHUNK {
            f(0, out);
            return;
        }
        let chunk = out.len().div_ceil(threads).max(MIN_CHUNK);
        std::thread::scope(|s| {
            let mut parts = out.chunks_mut(chunk).enumerate();
            let mine = parts.next();
            for (k, c) in parts {
                s.spawn(move || f(k * chunk, c));
            }
            if let Some((k, c)) = mine {
                f(k * chunk, c);
            }
        });
    }
}
