//! The wheelset as a rotor: Timoshenko shaft elements, rigid disks and supports,
//! each owning its matrices; a model file that lists them; assembly into the
//! global M, C, G, K of M q'' + (C + Ω G) q' + K q = F (paper, equation 5).
//!
//! Degrees of freedom per node, in this order: u (longitudinal), v (vertical),
//! α (rotation about the longitudinal axis, = −dv/dz), β (rotation about the
//! vertical axis, = +du/dz). The frame (longitudinal, vertical, axial) is
//! right-handed and positive spin is about the axial direction from node 0 to
//! the last node: this is ROSS's (x, y, z) with its [x, y, α, β] lateral order.

pub mod assembly;
pub mod calibration;
pub mod disk;
pub mod modal;
pub mod model;
pub(crate) mod contacts;
pub mod shaft;
pub mod support;
pub mod wheelset;

pub use assembly::{assemble, Assembled};
pub use disk::Disk;
pub use model::RotorModel;
pub use shaft::{Material, ShaftElement};
pub use support::Support;

/// Degrees of freedom per node.
pub const DOF_PER_NODE: usize = 4;
/// Index of each degree of freedom within a node.
pub const U: usize = 0;
pub const V: usize = 1;
pub const ALPHA: usize = 2;
pub const BETA: usize = 3;
