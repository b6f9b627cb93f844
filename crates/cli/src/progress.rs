//! Progress of a long run on stderr, only when stderr is a terminal: a person
//! waiting sees how far the run is; a script reading stderr still gets nothing but
//! the one line of a failure. The line is redrawn in place ("\r") at most a few
//! times a second, only after the run has taken half a second, and cleared when
//! the run ends, so a failure's message starts on a clean line.

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Runs shorter than this show nothing.
const QUIET_FOR: Duration = Duration::from_millis(500);
/// Least time between two redraws.
const EVERY: Duration = Duration::from_millis(200);

pub struct Progress {
    label: String,
    enabled: bool,
    start: Instant,
    last: Option<Instant>,
}

impl Progress {
    /// Progress of `label` ("wear at 262 km/h"), shown if stderr is a terminal.
    pub fn new(label: impl Into<String>) -> Self {
        Self::with(label, std::io::stderr().is_terminal())
    }

    fn with(label: impl Into<String>, enabled: bool) -> Self {
        Self { label: label.into(), enabled, start: Instant::now(), last: None }
    }

    /// The line for `fraction` done: "wear at 262 km/h: 42 % (3 s)".
    fn line(&self, fraction: f64) -> String {
        let pct = (fraction.clamp(0.0, 1.0) * 100.0).floor();
        format!("{}: {pct:.0} % ({:.0} s)", self.label, self.start.elapsed().as_secs_f64())
    }

    /// Shows `fraction` (0 to 1) done; always true (the run goes on).
    pub fn update(&mut self, fraction: f64) -> bool {
        if !self.enabled || self.start.elapsed() < QUIET_FOR || self.last.is_some_and(|t| t.elapsed() < EVERY) {
            return true;
        }
        self.last = Some(Instant::now());
        let mut err = std::io::stderr().lock();
        let _ = write!(err, "\r\x1b[K{}", self.line(fraction));
        let _ = err.flush();
        true
    }
}

impl Drop for Progress {
    /// Clears the line, if anything was shown.
    fn drop(&mut self) {
        if self.last.is_some() {
            let mut err = std::io::stderr().lock();
            let _ = write!(err, "\r\x1b[K");
            let _ = err.flush();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_is_shown_when_stderr_is_not_a_terminal() {
        let mut p = Progress::with("wear", false);
        std::thread::sleep(QUIET_FOR + Duration::from_millis(10));
        assert!(p.update(0.5));
        assert!(p.last.is_none(), "a disabled progress draws nothing");
    }

    #[test]
    fn the_line_gives_the_percentage_done() {
        let p = Progress::with("wear at 262 km/h", true);
        assert!(p.line(0.426).starts_with("wear at 262 km/h: 42 % ("), "{}", p.line(0.426));
        assert!(p.line(7.0).contains(": 100 % "));
    }
}
