//! wheel-polygon's physics core: at which speeds and wheel diameters high-speed
//! wheels wear polygonal, and why. SI units throughout; nothing here knows of the
//! web, of files people bring or of prose.
//!
//! | idea | module |
//! | --- | --- |
//! | the rule f1 / f2 = N, critical speeds and diameters, bands | [`critical`] |
//! | the wheelset as a Timoshenko-beam rotor: elements, assembly, modes, Campbell, calibration | [`rotor`] |
//! | the wheel–track run: contact, creep, Newmark integration | [`wheel_rail`] |
//! | the flexible track of the paper's section 5 and its coupling to the wheelsets | [`track`] |
//! | wear: the law, the paper's and the feedback engines | [`wear`] |
//! | a measured wheel's order analysis, windowed spectra, the FFT | [`measured`], [`spectrum`], [`fft`] |
//! | allowed ranges, errors, unit conversions shared by every layer | [`limits`], [`error`], [`units`] |
//!
//! ```
//! use wheel_polygon_core::critical::{critical_speed_m_s, analyse_order};
//! // Paper, Figure 7: a 920 mm wheel and f1 = 580 Hz make order 23 critical near 262 km/h.
//! let v = critical_speed_m_s(0.920, 580.0, 23);
//! assert!((v * 3.6 - 262.39).abs() < 0.01);
//! assert_eq!(analyse_order(0.920, 262.0 / 3.6, 580.0).nearest_order, 23);
//! ```

pub mod critical;
pub mod error;
pub mod fft;
pub mod limits;
pub mod measured;
pub mod rotor;
pub mod sorting;
pub mod spectrum;
pub mod track;
pub mod units;
pub mod wear;
pub mod wheel_rail;
