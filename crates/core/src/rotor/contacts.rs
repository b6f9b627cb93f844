//! Where a rotor model stands on its track: the wheels (a disk and a support at one
//! node), each support's vertical spring being the wheel–rail contact spring. The
//! wheel–track runs (`wheel_rail`) and the coupled track (`track::coupled`) both start
//! from it.

use crate::error::{Error, Errors};
use crate::rotor::RotorModel;

/// The model with the track's vertical springs taken out at the wheels, and the
/// contacts found: (node, contact spring k_R, wheel mass) for every node with a
/// wheel disk and a support; the support's vertical spring becomes k_R.
/// (node, contact spring k_R, wheel mass) of each wheel on the track.
pub(crate) type Found = Vec<(usize, f64, f64)>;

pub(crate) fn contacts_of(model: &RotorModel) -> Result<(RotorModel, Found), Errors> {
    model.validate()?;
    let mut free = model.clone();
    // The modal damping belongs to the model's own modes (with the track springs in
    // place); the run adds it back from those (see WheelTrack::new).
    free.modal_damping.clear();
    free.structural_damping_ratio = 0.0;
    let mut found: Found = Vec::new();
    for s in free.supports.iter_mut() {
        if let Some(d) = model.disks.iter().find(|d| d.node == s.node) {
            if s.stiffness_vertical_n_m > 0.0 {
                found.push((s.node, s.stiffness_vertical_n_m, d.unbalance_mass_kg()));
                s.stiffness_vertical_n_m = 0.0;
            }
        }
    }
    if found.is_empty() {
        return Err(Error::new("model", "the model has no wheel on a track support (a disk and a support at one node)").into());
    }
    Ok((free, found))
}

