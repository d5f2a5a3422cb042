//! The event log: each event as a line of text with its level, and a marker at
//! its position under `world/events`.

use super::base::{set_time, to_point};
use super::colors;
use super::layout::Paths;
use super::options::LARGE_SWARM;
use rerun::RecordingStream;
use surveil_core::metrics::{EventKind, Sortie};
use surveil_core::sim::{Event, Frame};

/// Levels of the text log.
pub use rerun::TextLogLevel as Level;

/// Marker colour of an event kind.
pub fn color(kind: &EventKind) -> [u8; 4] {
    match kind {
        EventKind::SchemeSwitch(_) => [255, 215, 0, 255],
        EventKind::Escape { .. } => [80, 220, 120, 255],
        EventKind::NearMiss { .. } | EventKind::Stuck { .. } | EventKind::Oscillation { .. } => {
            [255, 170, 0, 255]
        }
        EventKind::Collision { .. } | EventKind::Incursion { .. } => [255, 40, 40, 255],
        EventKind::UavLost { .. } | EventKind::UavJoined { .. } => colors::INCIDENT,
        EventKind::ZoneOn { .. } | EventKind::ZoneOff { .. } | EventKind::ZoneExit { .. } => {
            colors::NO_FLY
        }
        EventKind::Sortie { what, .. } => match what {
            Sortie::Exhausted => [255, 40, 40, 255],
            Sortie::Holding => [255, 170, 0, 255],
            _ => super::fleet::BASE,
        },
        EventKind::Link { lost: true, .. } => [255, 170, 0, 255],
        EventKind::Link { lost: false, .. } => [80, 220, 120, 255],
        // A kind newer than this viewer code: grey.
        _ => [200, 200, 200, 255],
    }
}

/// The level and the text of an event; `obstacles` names the obstacles by index.
pub fn describe(e: &Event, obstacles: &[String]) -> (&'static str, String) {
    let t = e.t;
    let name = |k: usize| obstacles.get(k).map_or("?", String::as_str);
    match &e.kind {
        EventKind::SchemeSwitch(sw) => (
            Level::INFO,
            format!(
                "t = {t:.1} s: scheme switch: goal → {} side at ({:.0}, {:.0}) (leg {}{})",
                sw.side,
                sw.goal.x,
                sw.goal.y,
                sw.leg,
                if sw.on_arrival { ", on arrival" } else { "" }
            ),
        ),
        EventKind::NearMiss { a, b, distance } => (
            Level::WARN,
            format!("t = {t:.1} s: near miss: UAV {a} and UAV {b} {distance:.1} m apart"),
        ),
        EventKind::Stuck { uav, progress } => (
            Level::WARN,
            format!(
                "t = {t:.1} s: stuck: UAV {uav} made {progress:.0} m of net progress over the window"
            ),
        ),
        EventKind::Escape { uav, after } => (
            Level::INFO,
            format!("t = {t:.1} s: escape: UAV {uav} is free again after {after:.0} s"),
        ),
        EventKind::Oscillation { uav, flips } => (
            Level::WARN,
            format!(
                "t = {t:.1} s: oscillation: UAV {uav}'s bank command flipped side {flips} times"
            ),
        ),
        EventKind::Collision { a, b, distance } => (
            Level::ERROR,
            format!("t = {t:.1} s: collision: UAV {a} and UAV {b} {distance:.2} m apart"),
        ),
        EventKind::Incursion { uav, obstacle } => (
            Level::ERROR,
            format!(
                "t = {t:.1} s: incursion: UAV {uav} inside `{}`",
                name(*obstacle)
            ),
        ),
        EventKind::UavLost { uav } => (
            Level::WARN,
            format!("t = {t:.1} s: incident: UAV {uav} lost"),
        ),
        EventKind::UavJoined { uav } => (
            Level::INFO,
            format!("t = {t:.1} s: incident: UAV {uav} joins"),
        ),
        EventKind::ZoneOn { zone, caught } => (
            Level::WARN,
            format!(
                "t = {t:.1} s: incident: no-fly zone `{}` appears{}",
                name(*zone),
                match caught {
                    0 => String::new(),
                    1 => ", over 1 UAV".into(),
                    n => format!(", over {n} UAVs"),
                }
            ),
        ),
        EventKind::ZoneOff { zone } => (
            Level::INFO,
            format!(
                "t = {t:.1} s: incident: no-fly zone `{}` is lifted",
                name(*zone)
            ),
        ),
        EventKind::ZoneExit { uav, zone, after } => (
            Level::INFO,
            format!(
                "t = {t:.1} s: UAV {uav} is out of no-fly zone `{}` after {after:.1} s",
                name(*zone)
            ),
        ),
        EventKind::Sortie { uav, what } => {
            let (level, text) = match what {
                Sortie::LowEnergy => (Level::INFO, "runs low: a spare is called"),
                Sortie::Returning => (
                    Level::INFO,
                    "turns home (its store at the return threshold)",
                ),
                Sortie::Holding => (Level::WARN, "holds over a full base"),
                Sortie::Landed => (Level::INFO, "lands"),
                Sortie::TurnedAround => (Level::INFO, "is turned around, ready"),
                Sortie::Launched => (Level::INFO, "launches"),
                Sortie::OnStation => (Level::INFO, "is on station over the ROI"),
                Sortie::Exhausted => (Level::ERROR, "ENERGY EXHAUSTED in the air: lost"),
                _ => (Level::INFO, what.name()),
            };
            (level, format!("t = {t:.1} s: UAV {uav} {text}"))
        }
        EventKind::Link { a, b, lost: true } => (
            Level::WARN,
            format!("t = {t:.1} s: link lost: UAV {a} no longer hears UAV {b}"),
        ),
        EventKind::Link { a, b, lost: false } => (
            Level::INFO,
            format!("t = {t:.1} s: link regained: UAV {a} hears UAV {b} again"),
        ),
        other => (Level::INFO, format!("t = {t:.1} s: {}", other.name())),
    }
}

/// Short marker label of an event.
pub fn label(kind: &EventKind) -> String {
    match kind {
        EventKind::SchemeSwitch(sw) => format!("goal → {}", sw.side),
        EventKind::NearMiss { a, b, .. } => format!("near miss {a}–{b}"),
        EventKind::Stuck { uav, .. } => format!("stuck {uav}"),
        EventKind::Escape { uav, .. } => format!("escape {uav}"),
        EventKind::Oscillation { uav, .. } => format!("oscillation {uav}"),
        EventKind::Collision { a, b, .. } => format!("COLLISION {a}–{b}"),
        EventKind::Incursion { uav, .. } => format!("INCURSION {uav}"),
        EventKind::UavLost { uav } => format!("UAV {uav} lost"),
        EventKind::UavJoined { uav } => format!("UAV {uav} joins"),
        EventKind::ZoneOn { .. } => "no-fly zone".into(),
        EventKind::ZoneOff { .. } => "zone lifted".into(),
        EventKind::ZoneExit { uav, .. } => format!("{uav} out"),
        EventKind::Sortie { uav, what } => format!("{uav} {}", what.name().replace('_', " ")),
        EventKind::Link { a, b, lost } => {
            format!("{a}–{b} {}", if *lost { "lost" } else { "back" })
        }
        other => other.name().to_string(),
    }
}

/// Whether an event is one of the routine warnings that a large swarm raises
/// by the thousand (near miss, stuck, escape, oscillation): a decimated
/// recording logs them as one summary line and one marker batch per frame.
pub fn is_routine(kind: &EventKind) -> bool {
    matches!(
        kind,
        EventKind::NearMiss { .. }
            | EventKind::Stuck { .. }
            | EventKind::Escape { .. }
            | EventKind::Oscillation { .. }
    )
}

/// Whether a large swarm logs `kind` as a count: the routine warnings, and
/// with several groups their goal switches (a hundred groups switch in the
/// same frame).
pub fn is_counted(kind: &EventKind, grouped: bool) -> bool {
    is_routine(kind) || (grouped && matches!(kind, EventKind::SchemeSwitch(_)))
}

/// The summary line of a frame's counted events, e.g. `"12 near misses, 3 stuck"`.
pub fn summarise<'a>(events: impl IntoIterator<Item = &'a Event>) -> String {
    let mut counts = [0usize; 5];
    for e in events {
        match e.kind {
            EventKind::NearMiss { .. } => counts[0] += 1,
            EventKind::Stuck { .. } => counts[1] += 1,
            EventKind::Escape { .. } => counts[2] += 1,
            EventKind::Oscillation { .. } => counts[3] += 1,
            EventKind::SchemeSwitch(_) => counts[4] += 1,
            _ => {}
        }
    }
    [
        "near misses",
        "stuck",
        "escapes",
        "oscillations",
        "group goal switches",
    ]
    .iter()
    .zip(counts)
    .filter(|(_, c)| *c > 0)
    .map(|(name, c)| format!("{c} {name}"))
    .collect::<Vec<_>>()
    .join(", ")
}

/// Logs a frame's events into the text log and as markers; a `large` swarm's
/// counted events (see [`is_counted`]; `grouped`: it flies several groups)
/// as one count line.
pub fn log(
    rec: &RecordingStream,
    p: &Paths,
    f: &Frame,
    obstacles: &[String],
    (large, grouped, per_uav): (bool, bool, bool),
) -> Result<(), rerun::RecordingStreamError> {
    let counted = |e: &Event| large && is_counted(&e.kind, grouped);
    if large {
        let routine: Vec<&Event> = f.events.iter().filter(|e| counted(e)).collect();
        if !routine.is_empty() {
            set_time(rec, f.t, f.step);
            let text = format!(
                "t = {:.1} s: since the last frame: {} (a swarm of over {LARGE_SWARM} UAVs logs \
                 these as counts, without markers; the metrics JSON has every one)",
                f.t,
                summarise(routine.iter().copied())
            );
            rec.log(
                p.at("events"),
                &rerun::TextLog::new(text).with_level(Level::WARN),
            )?;
        }
    }
    // Under the `per-uav` goal rule (`per_uav`) each UAV flies to its own
    // point of the side: the switch's one goal point (the midpoint) is nobody's.
    for e in f.events.iter().filter(|e| !counted(e)) {
        let (level, mut text) = describe(e, obstacles);
        if per_uav && let EventKind::SchemeSwitch(sw) = &e.kind {
            text = format!(
                "t = {:.1} s: scheme switch: goal → {} side, a point of it for each UAV (leg {}{})",
                e.t,
                sw.side,
                sw.leg,
                if sw.on_arrival { ", on arrival" } else { "" }
            );
        }
        set_time(rec, e.t, e.step);
        rec.log(p.at("events"), &rerun::TextLog::new(text).with_level(level))?;
        if let Some(at) = e.at {
            rec.log(
                p.at("world/events"),
                &rerun::Points2D::new([to_point(at)])
                    .with_colors([color(&e.kind)])
                    .with_radii([rerun::Radius::new_ui_points(7.0)])
                    .with_labels([label(&e.kind)])
                    .with_draw_order(60.0),
            )?;
        }
    }
    Ok(())
}
