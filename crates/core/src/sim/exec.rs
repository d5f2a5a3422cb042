//! Threading, in one module: how the simulation splits its per-UAV work and
//! the coverage stamp's jobs ([`Executor`]), on the calling thread
//! ([`Serial`]) or on scoped threads ([`Threads`]); the machine's core
//! count and the bound every `--threads` flag is clamped to; and the work
//! queue the batches fly their independent runs on ([`run_indexed`]). The
//! results do not depend on which runs them. Why scoped threads per call and not a
//! pool (rayon measured too): docs/PERFORMANCE.md, "How the threads were
//! chosen".

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

pub use crate::coverage::Task;
use crate::swarm::fields::Forces;

pub use super::pipeline::Parcel;

/// A producer of parcels: it is handed the function that sends one.
pub type Producer<'a> = dyn FnMut(&mut dyn FnMut(Parcel)) + 'a;

/// Runs a per-UAV computation over disjoint chunks of its output.
///
/// The simulation computes each UAV's forces from the stage's positions alone,
/// so the result never depends on how the chunks are cut or run: one thread
/// and many give the same bits.
pub trait Executor: Send + Sync {
    /// How many threads the chunks may run on (1 for [`Serial`]).
    fn threads(&self) -> usize;
    /// Into how many parts work over `uavs` UAVs is worth cutting (1 to
    /// [`threads`](Executor::threads)): below some size a thread costs more
    /// than it saves.
    fn chunks(&self, uavs: usize) -> usize;
    /// The length of each chunk when work over `len` UAVs is cut into
    /// [`chunks`](Executor::chunks) parts; `None` when it stays in one.
    fn chunk_len(&self, len: usize) -> Option<usize> {
        let parts = self.chunks(len);
        (parts > 1).then(|| len.div_ceil(parts))
    }
    /// Calls `f(first, chunk)` for disjoint chunks that together cover `out`,
    /// where `first` is the index of the chunk's first element in `out`.
    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync));
    /// Runs every job once, in any order, possibly at once (they touch
    /// disjoint data).
    fn run_jobs(&self, jobs: &mut [Task<'_>]);
    /// Runs `produce` on this thread, handing each parcel it sends to
    /// `consume`, in order; possibly beside it, up to `depth` parcels behind.
    /// Returns when both are done. By default `consume` runs at each send.
    fn pipeline(
        &self,
        depth: usize,
        produce: &mut Producer<'_>,
        consume: &mut (dyn FnMut(Parcel) + Send),
    ) {
        let _ = depth;
        produce(&mut |parcel| consume(parcel));
    }
}

/// Everything on the calling thread, in one chunk.
#[derive(Debug, Clone, Copy, Default)]
pub struct Serial;

impl Executor for Serial {
    fn threads(&self) -> usize {
        1
    }
    fn chunks(&self, _: usize) -> usize {
        1
    }
    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync)) {
        f(0, out);
    }
    fn run_jobs(&self, jobs: &mut [Task<'_>]) {
        jobs.iter_mut().for_each(|job| job());
    }
}

/// The most threads any command starts.
pub const MAX_THREADS: usize = 256;

/// Chunks of at least this many UAVs, so that a chunk outweighs its dispatch
/// (on the pool, chunks of 150–250 UAVs ran slower on two threads than on
/// one, chunks of 300–500 faster: docs/PERFORMANCE.md).
pub const MIN_CHUNK: usize = 384;

/// The machine's cores (1 when it cannot tell).
pub fn available() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// A requested thread count: 0 means one per core; above [`MAX_THREADS`] it
/// is clamped, and the second value says so.
pub fn resolve(requested: usize) -> (usize, bool) {
    match requested {
        0 => (available(), false),
        n if n > MAX_THREADS => (MAX_THREADS, true),
        n => (n, false),
    }
}

/// Runs chunks on a fixed number of threads: the calling thread and a pool
/// of `n − 1` parked workers, made at the first split and kept (a parked
/// worker wakes in microseconds, a scoped spawn costs tens: docs/PERFORMANCE.md,
/// "How the threads were chosen"). Where the pool cannot be made, scoped
/// threads run the chunks instead.
#[derive(Debug, Clone)]
pub struct Threads {
    n: usize,
    min_chunk: usize,
    workers: Arc<OnceLock<Option<rayon_core::ThreadPool>>>,
}

impl Threads {
    /// `n` threads (0: one per core; at most [`MAX_THREADS`]), each given at
    /// least [`MIN_CHUNK`] UAVs.
    pub fn new(n: usize) -> Self {
        Self::with_min_chunk(n, MIN_CHUNK)
    }

    /// `n` threads, each given at least `min_chunk` UAVs (at least 1): small
    /// chunks let a test split a small swarm.
    pub fn with_min_chunk(n: usize, min_chunk: usize) -> Self {
        Self {
            n: resolve(n).0,
            min_chunk: min_chunk.max(1),
            workers: Arc::default(),
        }
    }

    /// The same threads with a scoped thread spawned for each chunk beside
    /// the calling one and no pool: the way before the pool, kept for
    /// `surveil bench --executor scoped` to measure against.
    pub fn scoped(self) -> Self {
        Self {
            workers: Arc::new(OnceLock::from(None)),
            ..self
        }
    }

    /// The pool of `n − 1` workers beside the calling thread (`None` when
    /// it could not be made).
    fn workers(&self) -> Option<&rayon_core::ThreadPool> {
        self.workers
            .get_or_init(|| {
                rayon_core::ThreadPoolBuilder::new()
                    .num_threads(self.n.saturating_sub(1).max(1))
                    .thread_name(|k| format!("surveil-step-{k}"))
                    .build()
                    .ok()
            })
            .as_ref()
    }

    /// Runs `mine` here and each of `rest` on a worker (or a scoped thread),
    /// returning when all are done.
    fn beside<T: Send>(
        &self,
        rest: impl Iterator<Item = T>,
        mine: Option<T>,
        run: &(dyn Fn(T) + Sync),
    ) {
        match self.workers() {
            Some(pool) => pool.in_place_scope(|s| {
                for item in rest {
                    s.spawn(move |_| run(item));
                }
                if let Some(item) = mine {
                    run(item);
                }
            }),
            None => std::thread::scope(|s| {
                for item in rest {
                    s.spawn(move || run(item));
                }
                if let Some(item) = mine {
                    run(item);
                }
            }),
        }
    }
}

impl Executor for Threads {
    fn threads(&self) -> usize {
        self.n
    }

    fn chunks(&self, uavs: usize) -> usize {
        (uavs / self.min_chunk).clamp(1, self.n.max(1))
    }

    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync)) {
        let Some(chunk) = self.chunk_len(out.len()) else {
            f(0, out);
            return;
        };
        let mut chunks = out.chunks_mut(chunk).enumerate();
        let mine = chunks.next();
        self.beside(chunks, mine, &|(k, c)| f(k * chunk, c));
    }

    fn pipeline(
        &self,
        depth: usize,
        produce: &mut Producer<'_>,
        consume: &mut (dyn FnMut(Parcel) + Send),
    ) {
        if self.n < 2 {
            produce(&mut |parcel| consume(parcel));
            return;
        }
        // One consumer thread for the whole call (its own, not a worker: the
        // producer's steps split onto the workers meanwhile), fed through a
        // bounded queue: the producer waits only when it is `depth` parcels ahead.
        let (tx, rx) = crossbeam_channel::bounded::<Parcel>(depth.max(1));
        std::thread::scope(|s| {
            s.spawn(move || rx.into_iter().for_each(&mut *consume));
            produce(&mut |parcel| {
                // The consumer ends only when the queue closes below.
                let _ = tx.send(parcel);
            });
            drop(tx);
        });
    }

    fn run_jobs(&self, jobs: &mut [Task<'_>]) {
        let threads = self.threads().min(jobs.len());
        if threads <= 1 {
            jobs.iter_mut().for_each(|job| job());
            return;
        }
        let per = jobs.len().div_ceil(threads);
        let mut groups = jobs.chunks_mut(per);
        let mine = groups.next();
        self.beside(groups, mine, &|group: &mut [Task<'_>]| {
            group.iter_mut().for_each(|job| job())
        });
    }
}

/// Runs `job(k)` for every `k < count` on `threads` scoped threads (at least
/// one), each taking the next job in order until they run out; no new job
/// starts once `stop()` is true. The batches (`sweep`, `reproduce`, `size`)
/// fly their independent runs on it.
pub fn run_indexed(
    count: usize,
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    job: &(dyn Fn(usize) + Sync),
) {
    let next = AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..threads.max(1).min(count.max(1)) {
            s.spawn(|| {
                while !stop() {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= count {
                        return;
                    }
                    job(k);
                }
            });
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_swarms_stay_on_one_thread_and_large_ones_split() {
        let t = Threads::new(2);
        assert_eq!(t.chunks(700), 1);
        assert_eq!(t.chunks(1000), 2);
        assert_eq!(t.chunks(2 * MIN_CHUNK - 1), 1);
        assert_eq!(t.chunks(2 * MIN_CHUNK), 2);
        assert_eq!(t.chunks(10_000), 2);
        assert_eq!(Threads::with_min_chunk(8, 100).chunks(350), 3);
        assert_eq!(Threads::new(1).chunks(10_000), 1);
    }

    #[test]
    fn the_queue_runs_every_job_once_and_stops_when_told() {
        use std::sync::Mutex;
        let seen = Mutex::new(Vec::new());
        run_indexed(10, 3, &|| false, &|k| seen.lock().unwrap().push(k));
        let mut seen = seen.into_inner().unwrap();
        seen.sort_unstable();
        assert_eq!(seen, (0..10).collect::<Vec<_>>());

        let done = AtomicUsize::new(0);
        run_indexed(10, 1, &|| done.load(Ordering::Relaxed) >= 4, &|_| {
            done.fetch_add(1, Ordering::Relaxed);
        });
        assert_eq!(done.into_inner(), 4, "no job starts once stop() holds");
        run_indexed(0, 4, &|| false, &|_| panic!("no job in an empty queue"));
    }
}
