//! How the simulation splits its per-UAV work and the coverage stamp's jobs:
//! [`Serial`] in the core, or any [`Executor`] an edge supplies (the binary's
//! runs them on threads).

pub use crate::coverage::Task;
use crate::swarm::fields::Forces;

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
    /// Calls `f(first, chunk)` for disjoint chunks that together cover `out`,
    /// where `first` is the index of the chunk's first element in `out`.
    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync));
    /// Runs every job once, in any order, possibly at once (they touch
    /// disjoint data).
    fn run_jobs(&self, jobs: &mut [Task<'_>]);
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
