//! The action log: what a caller ordered a run (goals under scheme
//! `external`, losses), each at the step it took effect, with the scenario it
//! was flown on. [`Steered`] writes one as it goes; [`Replayer`] flies it
//! again, bit for bit (`surveil replay`). One JSON object per line: a header,
//! the actions in order, and the step the episode ended at.

use super::{Simulation, SteerError};
use crate::named::Named;
use crate::scenario::{Scenario, ScenarioError, ScenarioFile};
use crate::world::Side;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// The version of the log's format this build reads and writes.
pub const FORMAT: u32 = 1;

/// One order of a caller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "order", rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Order {
    /// The swarm's goal: a point of the ROI.
    Goal {
        /// x, y in m.
        goal: [f64; 2],
    },
    /// The swarm's goal on a side, at a fraction along it.
    Side {
        /// The side's name (`south`, `east`, `north`, `west`).
        side: String,
        /// Fraction along the side, counter-clockwise, in `[0, 1]`.
        at: f64,
    },
    /// Per-UAV goals: (UAV id, point).
    UavGoals {
        /// Each UAV's new goal.
        goals: Vec<(usize, [f64; 2])>,
    },
    /// A UAV leaves the swarm.
    Lose {
        /// Its id.
        uav: usize,
    },
    /// The episode ended here (the last line).
    End,
}

/// An order at the step it took effect (before that step was flown).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Action {
    /// Steps flown when it was given.
    pub step: u64,
    /// The sim time then, s (for people reading the log; `step` rules).
    pub t: f64,
    /// What was ordered.
    #[serde(flatten)]
    pub order: Order,
}

/// The first line of a log.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Header {
    surveil_action_log: u32,
    /// Where the scenario came from (a path, a built-in name).
    source: String,
    /// The scenario, every override applied, as TOML.
    scenario: String,
}

/// A whole log.
#[derive(Debug, Clone, PartialEq)]
pub struct ActionLog {
    /// Where the scenario came from.
    pub source: String,
    /// The scenario as TOML (its file form, overrides applied).
    pub scenario: String,
    /// The orders, in the order given (the last may be [`Order::End`]).
    pub actions: Vec<Action>,
    /// The 1-based line of each action in the text it was read from.
    lines: Vec<usize>,
}

/// Why a log could not be read or flown.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LogError {
    /// A line is not what the format says.
    #[error("line {line}: {message}")]
    Line {
        /// 1-based line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The log's scenario is not valid.
    #[error("the log's scenario: {0}")]
    Scenario(#[from] ScenarioError),
    /// An order was refused when flown.
    #[error("line {line}: {source}")]
    Refused {
        /// 1-based line of the order.
        line: usize,
        /// Why.
        source: SteerError,
    },
}

impl Order {
    /// Gives the order to `sim`.
    pub fn apply(&self, sim: &mut Simulation) -> Result<(), SteerError> {
        match self {
            Order::Goal { goal: [x, y] } => sim.set_goal(DVec2::new(*x, *y)),
            Order::Side { side, at } => {
                let side = Side::parse(side).map_err(|_| SteerError::Side(side.clone()))?;
                sim.set_goal_on_side(side, *at)
            }
            Order::UavGoals { goals } => {
                let goals: Vec<_> = goals
                    .iter()
                    .map(|&(uav, [x, y])| (uav, DVec2::new(x, y)))
                    .collect();
                sim.set_uav_goals(&goals)
            }
            Order::Lose { uav } => sim.lose_uav(*uav),
            Order::End => Ok(()),
        }
    }
}

impl ActionLog {
    /// The log as JSON lines.
    pub fn to_jsonl(&self) -> String {
        let header = Header {
            surveil_action_log: FORMAT,
            source: self.source.clone(),
            scenario: self.scenario.clone(),
        };
        let mut out = serde_json::to_string(&header).unwrap_or_default();
        out.push('\n');
        for a in &self.actions {
            out.push_str(&serde_json::to_string(a).unwrap_or_default());
            out.push('\n');
        }
        out
    }

    /// Reads JSON lines (blank lines skipped).
    pub fn parse(text: &str) -> Result<Self, LogError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(k, l)| (k + 1, l))
            .filter(|(_, l)| !l.trim().is_empty());
        let bad = |line, message: String| LogError::Line { line, message };
        let Some((n, first)) = lines.next() else {
            return Err(bad(
                1,
                "the log is empty: its first line is a header".into(),
            ));
        };
        let header: Header = serde_json::from_str(first).map_err(|e| {
            bad(n, format!("not an action log's header ({e}): an action log starts with {{\"surveil_action_log\": {FORMAT}, \"source\": …, \"scenario\": …}}"))
        })?;
        if header.surveil_action_log != FORMAT {
            return Err(bad(
                n,
                format!(
                    "format {} (this surveil reads format {FORMAT})",
                    header.surveil_action_log
                ),
            ));
        }
        let mut actions: Vec<Action> = Vec::new();
        let mut numbers = Vec::new();
        for (n, line) in lines {
            if actions.last().is_some_and(|a| a.order == Order::End) {
                return Err(bad(n, "an action after the end of the episode".into()));
            }
            let a: Action = serde_json::from_str(line).map_err(|e| bad(n, e.to_string()))?;
            if let Some(prev) = actions.last()
                && a.step < prev.step
            {
                return Err(bad(
                    n,
                    format!(
                        "step {} comes after step {}: actions are in the order flown",
                        a.step, prev.step
                    ),
                ));
            }
            actions.push(a);
            numbers.push(n);
        }
        Ok(Self {
            source: header.source,
            scenario: header.scenario,
            actions,
            lines: numbers,
        })
    }

    /// The log's scenario, validated.
    pub fn scenario(&self) -> Result<Scenario, LogError> {
        let name = format!("{} (as logged)", self.source);
        Ok(Scenario::from_toml(&self.scenario, &name)?)
    }

    /// The step the episode ended at, if the log says.
    pub fn end_step(&self) -> Option<u64> {
        self.actions
            .last()
            .filter(|a| a.order == Order::End)
            .map(|a| a.step)
    }
}

/// Flies a log's orders at their steps.
#[derive(Debug, Clone)]
pub struct Replayer {
    log: ActionLog,
    next: usize,
    /// 1-based line of the first action (the header and blank lines before).
    lines: Vec<usize>,
}

impl Replayer {
    /// A replayer of `log`, from its first action.
    pub fn new(log: ActionLog) -> Self {
        // Lines as read, or as `to_jsonl` writes them: the header, then one per action.
        let lines = if log.lines.len() == log.actions.len() {
            log.lines.clone()
        } else {
            (0..log.actions.len()).map(|k| k + 2).collect()
        };
        Self {
            log,
            next: 0,
            lines,
        }
    }

    /// Before `sim`'s next step: gives every order due at this step. `Ok(false)`
    /// when the episode ended here (fly no further).
    pub fn before_step(&mut self, sim: &mut Simulation) -> Result<bool, LogError> {
        let step = sim.step_count();
        while let Some(a) = self.log.actions.get(self.next) {
            if a.step > step {
                break;
            }
            let line = self.lines[self.next];
            if a.step < step {
                return Err(LogError::Line {
                    line,
                    message: format!("step {} was already flown", a.step),
                });
            }
            self.next += 1;
            if a.order == Order::End {
                return Ok(false);
            }
            a.order
                .apply(sim)
                .map_err(|source| LogError::Refused { line, source })?;
        }
        Ok(true)
    }

    /// The line of the first order not flown (beyond the run's end), if any.
    pub fn unflown(&self) -> Option<usize> {
        let a = self.log.actions.get(self.next)?;
        (a.order != Order::End).then(|| self.lines[self.next])
    }

    /// After the run: an error at the first order left beyond its end.
    pub fn finished(&self) -> Result<(), LogError> {
        match self.unflown() {
            Some(line) => Err(LogError::Line {
                line,
                message: "an order after the end of the scenario's run (its duration_s)".into(),
            }),
            None => Ok(()),
        }
    }

    /// Flies `sim` through the log: each order before its step, to the step
    /// the episode ended at (or the run's end).
    pub fn fly(&mut self, sim: &mut Simulation) -> Result<(), LogError> {
        while !sim.finished() && self.before_step(sim)? {
            sim.step();
        }
        self.finished()
    }
}

/// A simulation that logs every order given to it.
pub struct Steered {
    /// The simulation.
    pub sim: Simulation,
    log: ActionLog,
}

impl Steered {
    /// A fresh simulation of `file` (validated as `scenario`), whose log names `source`.
    pub fn new(scenario: &Scenario, file: &ScenarioFile, source: &str) -> Self {
        Self {
            sim: Simulation::new(scenario),
            log: ActionLog {
                source: source.to_string(),
                scenario: file.to_toml(),
                actions: Vec::new(),
                lines: Vec::new(),
            },
        }
    }

    /// Gives `order` to the simulation now, and logs it if taken.
    pub fn order(&mut self, order: Order) -> Result<(), SteerError> {
        order.apply(&mut self.sim)?;
        self.log.actions.push(Action {
            step: self.sim.step_count(),
            t: self.sim.time(),
            order,
        });
        Ok(())
    }

    /// The log so far, ended at the current step.
    pub fn log(&self) -> ActionLog {
        let mut log = self.log.clone();
        log.actions.push(Action {
            step: self.sim.step_count(),
            t: self.sim.time(),
            order: Order::End,
        });
        log
    }
}
