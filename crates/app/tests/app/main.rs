//! The app crate's integration tests: one binary, one module per file.

mod charts;
mod files;
mod fuzz_corpus;
mod inputs;
mod paper;
mod paper_transient;
mod profile;
mod track;
mod track_transient;
mod wear;
mod wear_convergence;
mod wheel_track_reduced;
mod wheelset;
