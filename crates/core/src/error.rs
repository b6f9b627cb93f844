//! The one error type of the crate.
//!
//! Every entry point returns [`Errors`]: one or more [`Error`]s, each of a
//! [`ErrorKind`] with a sentence a depot user understands. A bad input names its
//! field by the path the application layer uses (`diameter_mm`,
//! `simulation.time_step_s`, `disks[0].node`); each edge turns that path into
//! the name its caller typed: the command line into `--diameter-mm`, the page
//! into the form field it marks. Failures that are not the user's input (a
//! solver that did not converge, a cancelled run) carry no field, so no edge
//! blames an option for them.

use std::fmt;

use serde::Serialize;

/// What went wrong, so an edge can word it and choose what to mark.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// A value the user typed or uploaded is outside what is allowed.
    BadInput,
    /// A job would exceed the work or size bounded per job (steps, rows, bytes).
    LimitExceeded,
    /// The numerics failed on an accepted input (singular matrix, no convergence).
    Numerical,
    /// The caller stopped the job.
    Cancelled,
}

/// One problem: its kind, the input it concerns (empty when none), and a sentence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Error {
    pub kind: ErrorKind,
    /// Path of the input in the application layer's names; empty when no input is at fault.
    pub field: String,
    pub message: String,
}

impl Error {
    /// A rejected input value.
    pub fn new(field: &str, message: impl Into<String>) -> Self {
        Self { kind: ErrorKind::BadInput, field: field.to_string(), message: message.into() }
    }

    /// An input that would make the job exceed its bounded work or size.
    pub fn limit(field: &str, message: impl Into<String>) -> Self {
        Self { kind: ErrorKind::LimitExceeded, field: field.to_string(), message: message.into() }
    }

    /// A numerical failure on an accepted input.
    pub fn numerical(message: impl Into<String>) -> Self {
        Self { kind: ErrorKind::Numerical, field: String::new(), message: message.into() }
    }

    /// The job was stopped by its caller.
    pub fn cancelled() -> Self {
        Self { kind: ErrorKind::Cancelled, field: String::new(), message: "the computation was cancelled".into() }
    }

    /// The same problem reported under another field path (an edge or an outer
    /// job that knows the input by another name).
    pub fn at(mut self, field: &str) -> Self {
        self.field = field.to_string();
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// Several problems at once, so a form can mark every bad field.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Errors(pub Vec<Error>);

impl Errors {
    /// The kind of the first problem (a list holds one kind in practice).
    pub fn kind(&self) -> ErrorKind {
        self.0.first().map_or(ErrorKind::BadInput, |e| e.kind)
    }

    /// Whether the caller stopped the job.
    pub fn is_cancelled(&self) -> bool {
        self.0.iter().any(|e| e.kind == ErrorKind::Cancelled)
    }

    /// A numerical failure with one message.
    pub fn numerical(message: impl Into<String>) -> Self {
        Error::numerical(message).into()
    }

    /// Every problem reported under `field` (see [`Error::at`]).
    pub fn at(self, field: &str) -> Self {
        Errors(self.0.into_iter().map(|e| e.at(field)).collect())
    }
}

impl fmt::Display for Errors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let msgs: Vec<&str> = self.0.iter().map(|e| e.message.as_str()).collect();
        f.write_str(&msgs.join("; "))
    }
}

impl std::error::Error for Errors {}

impl From<Error> for Errors {
    fn from(e: Error) -> Self {
        Errors(vec![e])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_and_fields() {
        let e = Error::new("diameter_mm", "wheel diameter must be …");
        assert_eq!((e.kind, e.field.as_str()), (ErrorKind::BadInput, "diameter_mm"));
        let n = Errors::numerical("the mass matrix is not positive definite");
        assert_eq!(n.kind(), ErrorKind::Numerical);
        assert!(n.0[0].field.is_empty());
        let c: Errors = Error::cancelled().into();
        assert!(c.is_cancelled() && !n.is_cancelled());
        assert_eq!(Errors::from(Error::limit("steps", "too many")).at("duration_s").0[0].field, "duration_s");
    }
}
