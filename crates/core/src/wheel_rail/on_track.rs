//! The linear wheelset on its track: the contacts found, the contact springs in K
//! and the creep dampers in C.

use super::*;

pub(crate) use crate::rotor::contacts::contacts_of;

/// The wheelset on the track as a linear model at one train speed: the model's
/// M, C, G, K (the track's vertical springs under the wheels are the contact
/// springs k_R), with the creep law's linear part, a damper G a b C11 / v, added
/// on each wheel's longitudinal DOF. This is the linear part every rail run
/// integrates ([`WheelTrack::new`] builds its matrices from it); the modal solver
/// gives the modes of the wheelset on its track from it.
#[derive(Debug, Clone)]
pub struct OnTrack {
    /// The assembled matrices, the creep dampers in `damping`.
    pub assembled: crate::rotor::Assembled,
    /// Wheel spin Ω = 2 v / D, rad/s.
    pub spin_rad_s: f64,
    /// The creep damper G a b C11 / v on each wheel's longitudinal DOF, N·s/m.
    pub contact_damping_n_s_per_m: f64,
    /// The wheel nodes that carry it (the contacts).
    pub wheel_nodes: Vec<usize>,
}

/// The creep law's linear part at a train speed: the damper G a b C11 / v, N·s/m
/// (F_x = −G a b C11 u̇ / v for the wheel's longitudinal vibration velocity u̇).
pub fn contact_damping_n_s_per_m(creep: &CreepLaw, speed_m_s: f64) -> f64 {
    creep.stiffness_n() / speed_m_s
}

/// [`OnTrack`] for `model` at `speed_m_s` on wheels of `diameter_m` with `creep`
/// (speed and diameter checked as a run checks them, fields `speed_m_s` and `diameter_m`).
pub fn on_track(model: &RotorModel, speed_m_s: f64, diameter_m: f64, creep: &CreepLaw) -> Result<OnTrack, Errors> {
    check_rolling(&SimulationInput { speed_m_s, diameter_m, ..rolling_only() })?;
    check_run(&rolling_only().with(|r| r.creep = *creep))?;
    let (_, found) = contacts_of(model)?;
    let mut assembled = assemble(model)?;
    let c = contact_damping_n_s_per_m(creep, speed_m_s);
    for &(node, _, _) in &found {
        assembled.damping[(node * 4 + U, node * 4 + U)] += c;
    }
    Ok(OnTrack { assembled, spin_rad_s: crate::critical::angular_velocity_rad_s(speed_m_s, diameter_m), contact_damping_n_s_per_m: c, wheel_nodes: found.iter().map(|f| f.0).collect() })
}
