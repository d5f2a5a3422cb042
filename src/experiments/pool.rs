//! A rayon thread pool as the simulation's executor, every chunk on its
//! workers while the caller waits: the alternative to the core's
//! [`Threads`](surveil_core::sim::exec::Threads) (the caller runs a chunk
//! itself, beside parked workers) that
//! `surveil bench --executor rayon` measures (docs/PERFORMANCE.md, "How the
//! threads were chosen"). The same chunks, the same jobs: the results are the
//! same bits on either.

use surveil_core::sim::{Executor, Parcel, Producer, Task};
use surveil_core::swarm::fields::Forces;

/// The core's chunking on a rayon pool of `n` threads.
pub struct Pool {
    pool: rayon::ThreadPool,
    chunking: surveil_core::sim::exec::Threads,
}

impl Pool {
    /// A pool of `n` threads (0: one per core).
    pub fn new(n: usize) -> Result<Self, rayon::ThreadPoolBuildError> {
        let chunking = surveil_core::sim::exec::Threads::new(n);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(chunking.threads())
            .build()?;
        Ok(Self { pool, chunking })
    }
}

impl Executor for Pool {
    fn threads(&self) -> usize {
        self.chunking.threads()
    }

    fn chunks(&self, uavs: usize) -> usize {
        self.chunking.chunks(uavs)
    }

    fn for_chunks(&self, out: &mut [Forces], f: &(dyn Fn(usize, &mut [Forces]) + Sync)) {
        let Some(chunk) = self.chunk_len(out.len()) else {
            f(0, out);
            return;
        };
        self.pool.scope(|s| {
            for (k, c) in out.chunks_mut(chunk).enumerate() {
                s.spawn(move |_| f(k * chunk, c));
            }
        });
    }

    fn run_jobs(&self, jobs: &mut [Task<'_>]) {
        if self.threads() <= 1 || jobs.len() <= 1 {
            jobs.iter_mut().for_each(|job| job());
            return;
        }
        self.pool.scope(|s| {
            for job in jobs.iter_mut() {
                s.spawn(move |_| job());
            }
        });
    }

    fn pipeline(
        &self,
        depth: usize,
        produce: &mut Producer<'_>,
        consume: &mut (dyn FnMut(Parcel) + Send),
    ) {
        if self.threads() < 2 {
            produce(&mut |parcel| consume(parcel));
            return;
        }
        let (tx, rx) = crossbeam_channel::bounded::<Parcel>(depth.max(1));
        self.pool.in_place_scope(|s| {
            s.spawn(move |_| rx.into_iter().for_each(&mut *consume));
            produce(&mut |parcel| {
                let _ = tx.send(parcel);
            });
            drop(tx);
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;
    use surveil_core::sim::{SimOptions, Simulation};

    #[test]
    fn the_pool_gives_the_serial_steps_bits() {
        // 2,500 UAVs: two chunks of the core's size, so both workers run.
        let sc = surveil_core::scenario::stress::bench_scenario(2500).unwrap();
        let pool = Pool::new(2).unwrap();
        assert_eq!(pool.chunks(2500), 2);
        let mut serial = Simulation::with_options(&sc, SimOptions { coverage: true });
        let mut pooled = Simulation::with_options(&sc, SimOptions { coverage: true });
        pooled.set_executor(Arc::new(pool));
        for _ in 0..20 {
            serial.step();
            pooled.step();
        }
        assert_eq!(serial.states(), pooled.states());
        assert_eq!(serial.summary().results(), pooled.summary().results());
    }
}
