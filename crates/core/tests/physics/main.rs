//! The core crate's integration tests: one binary, one module per file.

mod modal_solver;
mod properties;
mod rotor_validation;
mod transient_validation;
