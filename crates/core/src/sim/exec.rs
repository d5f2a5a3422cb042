//! How the simulation splits its per-UAV work and the coverage stamp's jobs:
//! [`Serial`] in the core, or any [`Executor`] an edge supplies (the binary's
//! runs them on threads).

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
