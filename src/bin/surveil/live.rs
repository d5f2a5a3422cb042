//! A run as a person watches it: the progress line (with the pace, and how
//! far behind it the machine is), and the keys of a paced live run in a
//! terminal: space pauses and resumes, `+` / `-` double and halve the pace,
//! `q` (or Ctrl-C) ends the run as Ctrl-C does. With standard input not a
//! terminal nothing changes.

use crate::output::{EXIT_INTERRUPTED, Stop};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use surveil_core::driver::{Control, Pace, PaceReport, Progress};

/// The progress bar on standard error: shown for runs longer than 2 s (and
/// only when standard error is a terminal), with the sim time and, for a
/// paced run, the pace and how it keeps up.
pub struct ProgressLine {
    bar: ProgressBar,
    started: Instant,
    shown: AtomicBool,
    enabled: bool,
    keys: AtomicBool,
    last: Mutex<Option<Progress>>,
}

impl ProgressLine {
    /// A bar of `total` steps.
    pub fn new(total: u64, enabled: bool) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if enabled {
            bar.set_style(
                ProgressStyle::with_template("{spinner} sim {msg} [{bar:24}] {percent:>3}%")
                    .unwrap_or_else(|_| ProgressStyle::default_bar())
                    .progress_chars("=> "),
            );
        }
        Self {
            bar,
            started: Instant::now(),
            shown: false.into(),
            enabled,
            keys: false.into(),
            last: Mutex::new(None),
        }
    }

    fn message(&self, p: &Progress, paused: bool) -> String {
        let mut m = format!("t = {:.0} s", p.t);
        if let Some(r) = p.pace {
            m += &pace_text(&r, paused);
        }
        if self.keys.load(Ordering::Relaxed) {
            m += " · [space] pause  [+/-] pace  [q] quit";
        }
        m
    }

    /// Shows where the run is.
    pub fn update(&self, p: &Progress) {
        if self.enabled
            && !self.shown.load(Ordering::Relaxed)
            && self.started.elapsed() > Duration::from_secs(2)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown.store(true, Ordering::Relaxed);
        }
        self.bar.set_position(p.step);
        self.bar
            .set_message(self.message(p, p.pace.is_some_and(|r| r.paused)));
        if let Ok(mut last) = self.last.lock() {
            *last = Some(*p);
        }
    }

    /// Redraws the last position with the control's state (after a key).
    fn redraw(&self, control: &Control) {
        let Ok(last) = self.last.lock() else { return };
        if let Some(mut p) = *last {
            if let Some(r) = &mut p.pace {
                r.pace = control.pace();
            }
            self.bar.set_message(self.message(&p, control.paused()));
        }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// ` · 30× · running`, ` · 100× asked, 42× reached (12 s behind)`, ` · PAUSED`.
fn pace_text(r: &PaceReport, paused: bool) -> String {
    if paused {
        return format!(" · {} · PAUSED", r.pace);
    }
    match r.pace {
        Pace::Rate(asked) if r.achieved < 0.98 * asked && r.behind_s > 0.5 => format!(
            " · {} asked, {:.1}× reached ({:.0} s behind)",
            r.pace, r.achieved, r.behind_s
        ),
        pace => format!(" · {pace} · running"),
    }
}

/// The keys of a paced live run, read on a thread of their own while the
/// terminal is in raw mode; dropped, it gives the terminal back.
pub struct Keys {
    done: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Keys {
    /// Starts reading keys when standard input is a terminal; else `None`.
    pub fn start(control: Arc<Control>, stop: &Stop, line: Arc<ProgressLine>) -> Option<Self> {
        if !std::io::stdin().is_terminal() {
            return None;
        }
        if let Err(e) = crossterm::terminal::enable_raw_mode() {
            eprintln!("note: no keys for this run (the terminal refused raw mode: {e})");
            return None;
        }
        line.keys.store(true, Ordering::Relaxed);
        let done = Arc::new(AtomicBool::new(false));
        let thread = {
            let (done, int) = (Arc::clone(&done), Arc::clone(&stop.int));
            std::thread::spawn(move || read_keys(&control, &int, &done, &line))
        };
        Some(Self {
            done,
            thread: Some(thread),
        })
    }
}

fn read_keys(control: &Control, int: &AtomicBool, done: &AtomicBool, line: &ProgressLine) {
    use crossterm::event::{self, Event, KeyCode, KeyEventKind, KeyModifiers};
    while !done.load(Ordering::SeqCst) {
        match event::poll(Duration::from_millis(100)) {
            Ok(true) => {}
            Ok(false) => continue,
            Err(_) => return,
        }
        let Ok(Event::Key(key)) = event::read() else {
            continue;
        };
        if key.kind != KeyEventKind::Press {
            continue;
        }
        let ctrl_c =
            key.code == KeyCode::Char('c') && key.modifiers.contains(KeyModifiers::CONTROL);
        match key.code {
            _ if ctrl_c || key.code == KeyCode::Char('q') => {
                if int.swap(true, Ordering::SeqCst) && ctrl_c {
                    // A second Ctrl-C leaves at once, as the signal's would.
                    let _ = crossterm::terminal::disable_raw_mode();
                    std::process::exit(EXIT_INTERRUPTED);
                }
                control.quit();
            }
            KeyCode::Char(' ') => control.toggle_pause(),
            KeyCode::Char('+') | KeyCode::Char('=') => control.scale_pace(2.0),
            KeyCode::Char('-') | KeyCode::Char('_') => control.scale_pace(0.5),
            _ => continue,
        }
        line.redraw(control);
    }
}

impl Drop for Keys {
    fn drop(&mut self) {
        self.done.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        let _ = crossterm::terminal::disable_raw_mode();
    }
}
