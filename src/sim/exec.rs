//! How the simulation splits its per-UAV work: [`Serial`] in the core, or any
//! [`Executor`] an edge supplies (the binary's runs the chunks on threads).

use crate::swarm::fields::Forces;

/// Runs a per-UAV computation over disjoint chunks of its output.
///
/// The simulation computes each UAV's forces from the stage's positions alone,
/// so the result never depends on how the chunks are cut or run: one thread
/// and many give the same bits.
pub trait Executor: Send + Sync {
    /// How many threads the chunks may run on (1 for [`Serial`]).
    fn threads(&self) -> usize;
    /// Calls `f(first, chunk)` for disjoint chunks that together cover `out`,
    /// where `first` is the index of the chunk's first element in `out`.
    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync));
}

/// Everything on the calling thread, in one chunk.
#[derive(Debug, Clone, Copy, Default)]
pub struct Serial;

impl Executor for Serial {
    fn threads(&self) -> usize {
        1
    }
    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync)) {
        f(0, out);
    }
}
