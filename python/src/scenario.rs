//! Scenarios from Python: a built-in name, a TOML file or a dict, under a
//! parameter profile and the CLI's overrides, validated by the core with the
//! CLI's messages ([`surveil_core::scenario::overrides`]).

use crate::errors::ScenarioError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::Path;
use surveil_core::named::Named;
use surveil_core::scenario::builtin;
use surveil_core::scenario::overrides::{self, Knob, Overrides, Source};
use surveil_core::scenario::profile::Profile;
use surveil_core::scenario::source::{self, Loaded};
use surveil_core::{ScenarioFile, Scheme};

fn err(message: impl Into<String>) -> PyErr {
    ScenarioError::new_err(message.into())
}

/// Reads `name` from the file system: `None` when it is not a file.
fn disk(name: &str) -> Option<Result<Vec<u8>, String>> {
    let path = Path::new(name);
    path.is_file()
        .then(|| std::fs::read(path).map_err(|e| e.to_string()))
}

/// A scenario file or built-in name, read as `surveil run` reads it.
pub(crate) fn read(name: &str) -> PyResult<Loaded> {
    source::scenario(name, &disk).map_err(|e| err(e.to_string()))
}

/// A profile file or built-in profile name, read as `--params` reads it.
pub(crate) fn read_profile(name: &str) -> PyResult<Profile> {
    source::profile(name, &disk).map_err(|e| match e {
        source::SourceError::NoProfile { .. } => {
            err(format!("{}: {e}", keyword(Knob::Params, Some(name))))
        }
        e => err(e.to_string()),
    })
}

/// An override as Python writes it: `speed=5`, `dt=`.
pub(crate) fn keyword(knob: Knob, value: Option<&str>) -> String {
    let name = knob.name();
    match (knob, value) {
        // Python's own spelling of a name: quoted.
        (Knob::Scheme | Knob::Params, Some(v)) => {
            format!("{name}='{}'", v.replace('\\', "\\\\").replace('\'', "\\'"))
        }
        (Knob::Lose, Some(v)) => match v.split_once('@') {
            Some((uav, at)) => format!("{name}=[({uav}, {at})]"),
            None => format!("{name}={v}"),
        },
        (_, Some(v)) => format!("{name}={v}"),
        (_, None) => format!("{name}="),
    }
}

/// The overrides the keywords give (`scheme` by its name).
#[allow(clippy::too_many_arguments)]
fn overrides(
    scheme: Option<String>,
    uavs: Option<u32>,
    rc: Option<f64>,
    speed: Option<f64>,
    dt: Option<f64>,
    duration: Option<f64>,
    seed: Option<u64>,
    lose: Vec<(u32, f64)>,
) -> PyResult<Overrides> {
    let scheme = scheme
        .map(|s| {
            Scheme::parse(&s).map_err(|e| err(format!("{}: {e}", keyword(Knob::Scheme, Some(&s)))))
        })
        .transpose()?;
    Ok(Overrides {
        scheme,
        uavs,
        rc,
        speed,
        dt,
        duration,
        seed,
        lose,
    })
}

/// The built-in scenarios' names.
#[pyfunction]
pub(crate) fn builtin_names() -> Vec<String> {
    builtin::names().split(", ").map(str::to_string).collect()
}

/// A validated scenario.
///
/// ``Scenario(source="default", *, params=None, scheme=None, uavs=None,
/// rc=None, speed=None, dt=None, duration=None, seed=None, lose=())``:
/// ``source`` is a built-in scenario's name, a TOML file's path, or a dict of
/// the file's tables; the keywords override its values as the CLI's flags do
/// (``params`` is ``--params``: a profile file or a built-in profile's name;
/// ``lose`` a list of ``(uav, seconds)``). A bad scenario raises
/// :class:`ScenarioError` with the CLI's message.
#[pyclass(module = "surveil._core", frozen, from_py_object)]
#[derive(Clone)]
pub struct Scenario {
    pub(crate) source: String,
    pub(crate) text: String,
    pub(crate) base: ScenarioFile,
    pub(crate) profile: Option<String>,
    pub(crate) overrides: Overrides,
    pub(crate) resolved: overrides::Resolved,
}

impl Scenario {
    /// `self` with other overrides (the same source and profile).
    pub(crate) fn with(&self, o: Overrides) -> PyResult<Self> {
        build(
            Loaded {
                source: self.source.clone(),
                text: self.text.clone(),
                file: self.base.clone(),
            },
            self.profile.clone(),
            o,
        )
    }
}

fn build(read: Loaded, profile: Option<String>, o: Overrides) -> PyResult<Scenario> {
    let p = profile.as_deref().map(read_profile).transpose()?;
    let src = Source {
        name: &read.source,
        text: &read.text,
        file: &read.file,
    };
    let resolved = overrides::resolve(src, p.as_ref(), &o).map_err(|e| err(e.render(&keyword)))?;
    Ok(Scenario {
        source: read.source,
        text: read.text,
        base: read.file,
        profile,
        overrides: o,
        resolved,
    })
}

#[pymethods]
impl Scenario {
    #[new]
    #[pyo3(signature = (source = None, *, params = None, scheme = None, uavs = None, rc = None, speed = None, dt = None, duration = None, seed = None, lose = Vec::new()))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        source: Option<&Bound<'_, PyAny>>,
        params: Option<String>,
        scheme: Option<String>,
        uavs: Option<u32>,
        rc: Option<f64>,
        speed: Option<f64>,
        dt: Option<f64>,
        duration: Option<f64>,
        seed: Option<u64>,
        lose: Vec<(u32, f64)>,
    ) -> PyResult<Self> {
        let read = match source {
            None => read(builtin::DEFAULT)?,
            Some(s) if s.is_instance_of::<PyDict>() => {
                let json: String = s
                    .py()
                    .import("json")?
                    .call_method1("dumps", (s,))?
                    .extract()?;
                let file =
                    ScenarioFile::from_json(&json, "dict").map_err(|e| err(e.to_string()))?;
                Loaded {
                    source: "dict".into(),
                    text: String::new(),
                    file,
                }
            }
            Some(s) => {
                let name: String = match s.extract::<String>() {
                    Ok(n) => n,
                    Err(_) => s.str()?.extract()?,
                };
                read(&name)?
            }
        };
        let o = overrides(scheme, uavs, rc, speed, dt, duration, seed, lose)?;
        build(read, params, o)
    }

    /// The scenario's name.
    #[getter]
    fn name(&self) -> String {
        self.resolved.scenario.name().to_string()
    }
    /// Where it came from (a path, a built-in name, ``"dict"``).
    #[getter]
    fn source(&self) -> String {
        self.source.clone()
    }
    /// The scheme's name.
    #[getter]
    fn scheme(&self) -> String {
        self.resolved.scenario.scheme().name().into()
    }
    /// UAVs at the start.
    #[getter]
    fn uavs(&self) -> usize {
        self.resolved.scenario.uavs()
    }
    /// UAV ids over the run (those that start and those that join).
    #[getter]
    fn uav_ids(&self) -> usize {
        self.resolved.scenario.uav_ids()
    }
    /// Simulated time, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.resolved.scenario.duration()
    }
    /// Time step h, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.resolved.scenario.dt()
    }
    /// The RNG's seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.resolved.scenario.seed()
    }
    /// The ROI's width and height, m.
    #[getter]
    fn roi(&self) -> (f64, f64) {
        let r = self.resolved.scenario.world().roi;
        (r.width, r.height)
    }
    /// The entry side's name.
    #[getter]
    fn entry(&self) -> String {
        self.resolved.scenario.world().entry.name().into()
    }
    /// Downward sensor radius Rc, m.
    #[getter]
    fn rc(&self) -> f64 {
        self.resolved.scenario.sensing().rc_m
    }
    /// Cruise speed, m/s.
    #[getter]
    fn speed(&self) -> f64 {
        self.resolved.scenario.dynamics().cruise_speed
    }
    /// The schedule's intervals, s: (τ_tf, τ_q).
    #[getter]
    fn intervals(&self) -> (f64, f64) {
        let s = &self.resolved.scenario.intervals();
        (s.to_and_fro, s.quarter)
    }
    /// How close to a side the swarm's centroid counts as arrived, m.
    #[getter]
    fn arrive_distance(&self) -> f64 {
        self.resolved.scenario.schedule().arrive_distance_m
    }
    /// The safety radius R_safe as flown, m (starts lie further apart).
    #[getter]
    fn safe_radius(&self) -> f64 {
        self.resolved.scenario.fields().safe_radius_m
    }
    /// Where the UAVs start: ``(x_m, y_m, heading_deg)`` each.
    #[getter]
    fn starts(&self) -> Vec<(f64, f64, f64)> {
        (self.resolved.scenario.starts().iter())
            .map(|s| (s.x, s.y, s.theta.to_degrees()))
            .collect()
    }
    /// Coverage cell side, m.
    #[getter]
    fn cell(&self) -> f64 {
        self.resolved.scenario.world().cell
    }
    /// The file form, every override applied, as TOML text.
    fn to_toml(&self) -> String {
        self.resolved.file.to_toml()
    }
    /// This scenario with more overrides (the same keywords as the constructor).
    #[pyo3(signature = (*, scheme = None, uavs = None, rc = None, speed = None, dt = None, duration = None, seed = None))]
    #[allow(clippy::too_many_arguments)]
    fn replace(
        &self,
        scheme: Option<String>,
        uavs: Option<u32>,
        rc: Option<f64>,
        speed: Option<f64>,
        dt: Option<f64>,
        duration: Option<f64>,
        seed: Option<u64>,
    ) -> PyResult<Self> {
        let mut o = self.overrides.clone();
        if let Some(s) = scheme {
            o.scheme = Some(Scheme::parse(&s).map_err(|e| err(format!("scheme={s:?}: {e}")))?);
        }
        o.uavs = uavs.or(o.uavs);
        o.rc = rc.or(o.rc);
        o.speed = speed.or(o.speed);
        o.dt = dt.or(o.dt);
        o.duration = duration.or(o.duration);
        o.seed = seed.or(o.seed);
        self.with(o)
    }
    /// The same scenario with the UAVs starting at ``starts``, a list of
    /// ``(x_m, y_m, heading_deg)`` (one per UAV; headings counter-clockwise
    /// from east), and, if given, the ROI's ``entry`` side (``south``,
    /// ``east``, ``north``, ``west``). Checked as the file's ``swarm.starts``
    /// are: inside the ROI, apart, clear of the obstacles.
    #[pyo3(signature = (starts, entry = None))]
    fn with_starts(&self, starts: Vec<(f64, f64, f64)>, entry: Option<String>) -> PyResult<Self> {
        let mut file = self.base.clone();
        file.swarm.starts = Some(starts.iter().map(|&(x, y, h)| [x, y, h]).collect());
        file.swarm.uavs = None;
        if let Some(e) = entry {
            file.roi.entry_side = surveil_core::world::Side::parse(&e)
                .map_err(|why| err(format!("entry={e:?}: {why}")))?;
        }
        let mut o = self.overrides.clone();
        o.uavs = None;
        build(
            Loaded {
                source: format!("{} with starts", self.source),
                text: String::new(),
                file,
            },
            self.profile.clone(),
            o,
        )
    }
    fn __copy__(&self) -> Self {
        self.clone()
    }
    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }
    /// Pickled as what it was read from and the overrides (read again, and
    /// checked again, when unpickled).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let restore = py.get_type::<Scenario>().getattr("_restore")?;
        let o = &self.overrides;
        let args = (
            self.source.clone(),
            self.text.clone(),
            self.base.to_toml(),
            self.profile.clone(),
            o.scheme.map(|s| s.name().to_string()),
            o.uavs,
            o.rc,
            o.speed,
            o.dt,
            o.duration,
            o.seed,
            o.lose.clone(),
        )
            .into_pyobject(py)?
            .into_any();
        Ok((restore, args))
    }
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _restore(
        source: String,
        text: String,
        base: String,
        profile: Option<String>,
        scheme: Option<String>,
        uavs: Option<u32>,
        rc: Option<f64>,
        speed: Option<f64>,
        dt: Option<f64>,
        duration: Option<f64>,
        seed: Option<u64>,
        lose: Vec<(u32, f64)>,
    ) -> PyResult<Self> {
        let file = ScenarioFile::from_toml(&base, &source).map_err(|e| err(e.to_string()))?;
        let o = overrides(scheme, uavs, rc, speed, dt, duration, seed, lose)?;
        build(Loaded { source, text, file }, profile, o)
    }
    fn __repr__(&self) -> String {
        let sc = &self.resolved.scenario;
        format!(
            "Scenario({:?}: {}, {} UAVs, {} s, seed {})",
            self.source,
            sc.scheme().name(),
            sc.uavs(),
            sc.duration(),
            sc.seed()
        )
    }
}
