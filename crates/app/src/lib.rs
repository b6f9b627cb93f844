//! The application layer: one module per user job. Each owns its defaults, the
//! units people type (mm, km/h, Hz, µm, dB), validation with messages that name
//! the field, the shape of its report and its CSV export. The command line, the
//! wasm-bindgen layer and the Web Workers are thin maps from options or JS values
//! to these modules and back; the physics below them works in SI.
//!
//! | job | module |
//! | --- | --- |
//! | critical speeds and diameters, verdicts, f1 from field records | [`calculator`], [`records`] |
//! | decisions: on/near/clear, speeds to avoid, wear to the next band, re-profiling | [`decisions`], [`turning`] |
//! | the wheelset: model table, modes, Campbell diagram, calibration | [`wheelset`], [`model_table`] |
//! | a measured wheel: profile file, order spectrum, bands, alarms | [`measured`] |
//! | the fleet table | [`fleet`] |
//! | the wheel–track run at one speed | [`transient`] |
//! | the wheelsets on the paper's flexible track: coupled modes, Table 3 | [`track`], the page's Track section [`track_panel`] |
//! | predicted polygons, at one or several speeds, and speed sweeps | [`wear`], [`prediction`] (one prediction: input, defaults, report), the page's form [`polygons`] |
//! | what a form's fields are (label, unit, default, range) | [`fields`] |
//!
//! [`wheel_polygon_core::limits`] holds the allowed range of every quantity (one place, shared
//! with the core's own checks) and [`table`] the CSV reader the file jobs share.

pub mod calculator;
pub mod decisions;
pub mod fields;
pub mod files;
pub mod fleet;
pub mod measured;
pub mod model_table;
pub mod polygons;
pub mod prediction;
pub mod records;
pub mod table;
pub mod track;
pub mod track_panel;
pub mod transient;
pub mod turning;
pub mod wear;
pub mod wheelset;
pub mod plot;
#[cfg(not(target_arch = "wasm32"))]
pub mod fuzzing;
