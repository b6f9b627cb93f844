//! The cli crate's integration tests: one binary, one module per file.

mod common;
mod cli;
mod cli_decisions;
mod cli_help;
mod cli_inputs;
mod cli_limits;
mod cli_messages;
mod cli_profile;
mod cli_rotor;
mod cli_track;
mod cli_wear;
mod golden;
mod typed;
