//! One simulation from Python: steps with the GIL released, the swarm's
//! state and the age map as fresh numpy arrays (copies, never views into
//! Rust memory), events and metrics as dicts, the caller's orders (scheme
//! `external`) logged as they are given, for `surveil replay`.

use crate::errors::{ActionLogError, SteerError};
use crate::scenario::Scenario;
use numpy::PyArray2;
use numpy::ndarray::Array2;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::time::Instant;
use surveil_core::Simulation as Sim;
use surveil_core::metrics::EventKind;
use surveil_core::named::Named;
use surveil_core::sim::actions::{ActionLog, Order, Replayer, Steered};

fn steer_err(e: impl std::fmt::Display) -> PyErr {
    SteerError::new_err(e.to_string())
}

fn json_to_py<'py>(py: Python<'py>, json: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (json,))
}

/// A running simulation of a :class:`Scenario`.
///
/// ``Simulation(scenario, seed=None)``: ``seed`` replaces the scenario's.
/// Under scheme ``external`` the goal is set between steps
/// (:meth:`set_goal`, :meth:`set_goal_on_side`, :meth:`set_uav_goals`);
/// every order, and every :meth:`lose`, goes into the action log
/// (:meth:`action_log`) that ``surveil replay`` flies again bit for bit.
#[pyclass(module = "surveil._core", unsendable)]
pub struct Simulation {
    steered: Steered,
    scenario: Scenario,
    /// Wall time spent stepping, s (the metrics' `wall_time_s`).
    busy: f64,
}

impl Simulation {
    fn sim(&self) -> &Sim {
        &self.steered.sim
    }

    fn order(&mut self, order: Order) -> PyResult<()> {
        self.steered.order(order).map_err(steer_err)
    }

    fn centroid_arrived(&self) -> bool {
        let sim = self.sim();
        let states = sim.states();
        let c = states
            .iter()
            .fold(glam::DVec2::ZERO, |acc, s| acc + s.pos())
            / states.len() as f64;
        sim.schedule().arrived(c)
    }
}

#[pymethods]
impl Simulation {
    #[new]
    #[pyo3(signature = (scenario, seed = None))]
    fn new(scenario: &Scenario, seed: Option<u64>) -> PyResult<Self> {
        let scenario = match seed {
            Some(s) => {
                let mut o = scenario.overrides.clone();
                o.seed = Some(s);
                scenario.with(o)?
            }
            None => scenario.clone(),
        };
        let r = &scenario.resolved;
        let steered = Steered::new(&r.scenario, &r.file, &scenario.source);
        Ok(Self {
            steered,
            scenario,
            busy: 0.0,
        })
    }

    /// Advances ``n`` steps of h (fewer at the end of the run), with the
    /// GIL released; returns the steps taken.
    #[pyo3(signature = (n = 1))]
    fn step(&mut self, py: Python<'_>, n: i64) -> PyResult<u64> {
        let Ok(n) = u64::try_from(n) else {
            return Err(steer_err(format!(
                "step({n}): the number of steps is 0 or more"
            )));
        };
        let sim = &mut self.steered.sim;
        let (taken, secs) = py.detach(|| {
            let t0 = Instant::now();
            let mut k = 0;
            while k < n && !sim.finished() {
                sim.step();
                k += 1;
            }
            (k, t0.elapsed().as_secs_f64())
        });
        self.busy += secs;
        Ok(taken)
    }

    /// Flies until the swarm's centroid is within the scenario's arrival
    /// distance of the goal's side, or ``max_s`` seconds have passed, or the
    /// run ends (GIL released); returns ``(steps, arrived)``.
    fn fly_leg(&mut self, py: Python<'_>, max_s: f64) -> PyResult<(u64, bool)> {
        if !(max_s.is_finite() && max_s > 0.0) {
            return Err(steer_err(format!(
                "max_s = {max_s}: a leg lasts a positive, finite number of seconds"
            )));
        }
        let dt = self.sim().scenario().dt();
        let limit = (max_s / dt).ceil() as u64;
        let t0 = Instant::now();
        let mut k = 0;
        let mut arrived = false;
        // Released in chunks: the arrival test needs the centroid each step.
        let this = &mut *self;
        py.detach(|| {
            while k < limit && !this.steered.sim.finished() {
                this.steered.sim.step();
                k += 1;
                if this.centroid_arrived() {
                    arrived = true;
                    break;
                }
            }
        });
        self.busy += t0.elapsed().as_secs_f64();
        Ok((k, arrived))
    }

    /// Simulated time, s.
    #[getter]
    fn time(&self) -> f64 {
        self.sim().time()
    }
    /// Steps taken.
    #[getter]
    fn steps(&self) -> u64 {
        self.sim().step_count()
    }
    /// Steps of the whole run.
    #[getter]
    fn total_steps(&self) -> u64 {
        self.sim().total_steps()
    }
    /// Whether the run reached its duration.
    #[getter]
    fn finished(&self) -> bool {
        self.sim().finished()
    }
    /// The scenario (its seed as flown).
    #[getter]
    fn scenario(&self) -> Scenario {
        self.scenario.clone()
    }
    /// The ids of the UAVs flying, in the rows' order of :meth:`state`.
    #[getter]
    fn uav_ids(&self) -> Vec<usize> {
        self.sim().uav_ids().to_vec()
    }
    /// The current goal point of the swarm, m.
    #[getter]
    fn goal(&self) -> (f64, f64) {
        let g = self.sim().schedule().goal();
        (g.x, g.y)
    }
    /// The current target side's name.
    #[getter]
    fn side(&self) -> String {
        self.sim().schedule().side().name().into()
    }

    /// The swarm's state: an ``(N, 4)`` float64 array of v (m/s), θ (rad),
    /// x, y (m), one row per flying UAV (a copy). A scenario at altitude
    /// adds two columns: z (m above the datum) and its height above the
    /// ground (m); :attr:`state_columns` names them.
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let sim = self.sim();
        let states = sim.states();
        let alts = sim.alts();
        let ground = sim.scenario().air().map(|a| &a.terrain);
        let flat: Vec<f64> = match (ground, sim.airframes(), sim.scenario().endurance()) {
            (None, Some(frames), Some(e)) => {
                let usable = e.params.usable_j();
                states
                    .iter()
                    .zip(sim.uav_ids())
                    .flat_map(|(s, &id)| {
                        let f = &frames[id];
                        [
                            s.v,
                            s.theta,
                            s.x,
                            s.y,
                            f.energy_j / usable,
                            phase_code(f.phase),
                        ]
                    })
                    .collect()
            }
            (None, _, _) => states
                .iter()
                .flat_map(|s| [s.v, s.theta, s.x, s.y])
                .collect(),
            (Some(t), _, _) => states
                .iter()
                .zip(alts)
                .flat_map(|(s, &z)| [s.v, s.theta, s.x, s.y, z, z - t.height_at(s.pos())])
                .collect(),
        };
        let columns = self.state_columns().len();
        let arr = Array2::from_shape_vec((states.len(), columns), flat).unwrap_or_default();
        PyArray2::from_owned_array(py, arr)
    }

    /// The names of :meth:`state`'s columns: ``("v", "theta", "x", "y")``,
    /// and ``"z", "agl"`` after them at altitude; with ``[energy]``,
    /// ``"energy"`` (the share of the usable store left) and ``"state"``
    /// (0 on station, 1 outbound, 2 returning, 3 holding over a full base).
    #[getter]
    fn state_columns(&self) -> Vec<&'static str> {
        let sc = self.sim().scenario();
        if sc.air().is_some() {
            vec!["v", "theta", "x", "y", "z", "agl"]
        } else if sc.endurance().is_some() {
            vec!["v", "theta", "x", "y", "energy", "state"]
        } else {
            vec!["v", "theta", "x", "y"]
        }
    }

    /// The age map: a ``(ny, nx)`` float64 array of seconds since each cell
    /// was last seen (row 0 at y = 0), NaN for blocked cells (a copy).
    fn ages<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let sim = self.sim();
        let arr = match sim.coverage() {
            Some(g) => {
                let v: Vec<f64> = g
                    .ages(sim.scenario().dt())
                    .into_iter()
                    .map(f64::from)
                    .collect();
                Array2::from_shape_vec((g.ny(), g.nx()), v).unwrap_or_default()
            }
            None => Array2::zeros((0, 0)),
        };
        PyArray2::from_owned_array(py, arr)
    }

    /// The age map in ``k × k`` blocks and each block's never-seen share,
    /// in one pass over the grid: ``(ages, unseen)``, two ``(k, k)`` arrays
    /// (row 0 at y = 0): each block's mean age (s) of its surveyable cells,
    /// and the fraction of them never seen yet (0 and 0 where it has none).
    #[allow(clippy::type_complexity)]
    fn coarse_blocks<'py>(
        &self,
        py: Python<'py>,
        k: usize,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>)> {
        if k == 0 || k > 64 {
            return Err(steer_err(format!("k = {k}: from 1 to 64 blocks a side")));
        }
        let sim = self.sim();
        let (ages, unseen) = sim.coverage().map_or_else(
            || (vec![0.0; k * k], vec![0.0; k * k]),
            |g| g.block_stats(k, sim.scenario().dt()),
        );
        let arr = |v: Vec<f64>| {
            PyArray2::from_owned_array(py, Array2::from_shape_vec((k, k), v).unwrap_or_default())
        };
        Ok((arr(ages), arr(unseen)))
    }

    /// The age map in ``k × k`` blocks: the first array of :meth:`coarse_blocks`.
    fn coarse_ages<'py>(&self, py: Python<'py>, k: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(self.coarse_blocks(py, k)?.0)
    }

    /// What a reward needs, at once: ``(time, steps, mean_age, coverage,
    /// sensed_area_sum, age_integral)``: s, steps, s, 0..1, the sensed area
    /// summed over the steps flown (m²), and the integral of the mean age
    /// over the time flown (s², the sum of each step's mean age times h: over
    /// the run, ``age_mean_time_avg_s`` × the duration).
    fn tallies(&self) -> (f64, u64, f64, f64, f64, f64) {
        let sim = self.sim();
        (
            sim.time(),
            sim.step_count(),
            self.mean_age(),
            self.coverage(),
            sim.sensed_area_sum(),
            sim.age_mean_sum() * sim.scenario().dt(),
        )
    }

    /// Mean age of the surveyable cells now, s.
    fn mean_age(&self) -> f64 {
        let sim = self.sim();
        sim.coverage()
            .map_or(0.0, |g| g.mean_age(sim.scenario().dt()))
    }
    /// Fraction of the surveyable cells ever seen.
    fn coverage(&self) -> f64 {
        self.sim().coverage().map_or(0.0, |g| g.coverage())
    }
    /// Area inside the sensor disks now, m².
    fn sensed_area(&self) -> f64 {
        self.sim().coverage().map_or(0.0, |g| g.sensed_area())
    }
    /// The run's metrics so far: the keys of ``surveil run --metrics``.
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_py(
            py,
            &self.sim().summary().with_wall_time(self.busy).to_json(),
        )
    }

    /// The time series so far as the ``--timeseries`` CSV text (a row every
    /// ``metrics.sample_every_s``, the same file the command line writes).
    fn timeseries_csv(&self) -> String {
        surveil_core::TimeSample::csv(self.sim().samples())
    }

    /// The events from the ``since``-th on, each a dict: ``t``, ``step``,
    /// ``kind`` (the metrics' event names), ``uavs``, ``at``, and for a
    /// switch its ``side`` and ``goal``.
    #[pyo3(signature = (since = 0))]
    fn events<'py>(&self, py: Python<'py>, since: usize) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for e in self.sim().events().iter().skip(since) {
            let d = PyDict::new(py);
            d.set_item("t", e.t)?;
            d.set_item("step", e.step)?;
            d.set_item("kind", e.kind.name())?;
            let (a, b) = e.kind.uavs();
            let uavs: Vec<usize> = [a, b].into_iter().flatten().collect();
            d.set_item("uavs", uavs)?;
            d.set_item("at", e.at.map(|p| (p.x, p.y)))?;
            if let EventKind::SchemeSwitch(sw) = &e.kind {
                d.set_item("side", sw.side.name())?;
                d.set_item("goal", (sw.goal.x, sw.goal.y))?;
            }
            out.append(d)?;
        }
        Ok(out)
    }

    /// Under scheme ``external``: the swarm's goal, any point of the ROI.
    fn set_goal(&mut self, x: f64, y: f64) -> PyResult<()> {
        self.order(Order::Goal { goal: [x, y] })
    }
    /// Under scheme ``external``: the swarm's goal on ``side`` (``south``,
    /// ``east``, ``north``, ``west``) at fraction ``at`` along it
    /// (counter-clockwise, 0.5 the midpoint).
    fn set_goal_on_side(&mut self, side: String, at: f64) -> PyResult<()> {
        self.order(Order::Side { side, at })
    }
    /// Under scheme ``external``: per-UAV goals, ``{uav_id: (x, y)}`` or a
    /// list of ``(uav_id, x, y)``; the others keep theirs.
    fn set_uav_goals(&mut self, goals: &Bound<'_, PyAny>) -> PyResult<()> {
        let list: Vec<(usize, [f64; 2])> = if let Ok(d) = goals.cast::<PyDict>() {
            d.iter()
                .map(|(k, v)| {
                    let (x, y): (f64, f64) = v.extract()?;
                    Ok((k.extract()?, [x, y]))
                })
                .collect::<PyResult<_>>()?
        } else {
            let v: Vec<(usize, f64, f64)> = goals.extract()?;
            v.into_iter().map(|(u, x, y)| (u, [x, y])).collect()
        };
        self.order(Order::UavGoals { goals: list })
    }
    /// UAV ``uav`` leaves the swarm now (an incident, under any scheme).
    fn lose(&mut self, uav: usize) -> PyResult<()> {
        self.order(Order::Lose { uav })
    }

    /// The action log so far (JSON lines), ended at the current step.
    fn action_log(&self) -> String {
        self.steered.log().to_jsonl()
    }
    /// Writes :meth:`action_log` to ``path``.
    fn save_actions(&self, path: std::path::PathBuf) -> PyResult<()> {
        std::fs::write(&path, self.action_log()).map_err(|e| {
            pyo3::exceptions::PyOSError::new_err(format!("cannot write {}: {e}", path.display()))
        })
    }
    fn __repr__(&self) -> String {
        let sim = self.sim();
        format!(
            "Simulation({}, t = {} s of {} s, {} UAVs)",
            sim.scenario().name(),
            sim.time(),
            sim.scenario().duration(),
            sim.states().len()
        )
    }
}

/// Flies an action log (JSON lines) again and returns its metrics (the keys
/// of ``--metrics``), as ``surveil replay LOG --no-viz`` would.
#[pyfunction]
pub(crate) fn replay_json<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    let fail = |e: &dyn std::fmt::Display| ActionLogError::new_err(e.to_string());
    let log = ActionLog::parse(text).map_err(|e| fail(&e))?;
    let sc = log.scenario().map_err(|e| fail(&e))?;
    let json = py.detach(|| -> Result<String, String> {
        let mut sim = Sim::new(&sc);
        Replayer::new(log)
            .fly(&mut sim)
            .map_err(|e| e.to_string())?;
        Ok(sim.summary().to_json())
    });
    json_to_py(py, &json.map_err(|e| fail(&e))?)
}

/// :meth:`Simulation.state`'s ``state`` column of a flying airframe.
fn phase_code(phase: surveil_core::sim::Phase) -> f64 {
    use surveil_core::sim::Phase;
    match phase {
        Phase::Mission => 0.0,
        Phase::Outbound => 1.0,
        Phase::Returning => 2.0,
        Phase::Holding => 3.0,
        // Not in the air: never a flying row.
        _ => f64::NAN,
    }
}
