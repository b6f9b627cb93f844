//! The paper's evolution (section 4.2): one wheel–track run from the input's
//! start, its wear mapped onto the circumference bins revolution after
//! revolution, and repeated to the distance without feedback (the profile the
//! run rolls on stays the initial one).

use std::f64::consts::PI;

use super::{cancelled, revolutions_in, take_off, Context, Evolved, Progress};
use crate::error::Errors;
use crate::wheel_rail::WheelProfile;

pub(super) fn evolve(cx: &Context, profiles: &mut [WheelProfile], progress: Progress) -> Result<Evolved, Errors> {
    let (input, track, per_rev) = (cx.input, cx.track, cx.per_rev);
    let mut losses = 0usize;
    let mut bins = cx.bins(profiles.len());
    let mut state = track.initial_state();
    let chunk = per_rev;
    let skip = per_rev * input.settings.settle_revolutions;
    if skip > 0 {
        losses += track.run(&mut state, Some(&*profiles), skip, |_| {})?.iter().sum::<usize>();
    }
    let total = per_rev * input.settings.revolutions;
    let mut done = 0;
    while done < total {
        let n = chunk.min(total - done);
        let l = track.run(&mut state, Some(&*profiles), n, |s| bins.add(s, cx.depth_m(s)))?;
        losses += l.iter().sum::<usize>();
        done += n;
        if !progress(done as f64 / total as f64) {
            return Err(cancelled());
        }
    }
    let scale = match input.distance_m {
        Some(d) => revolutions_in(d, cx.diameter_m) / input.settings.revolutions as f64,
        None => 1.0,
    };
    let distance_m = input.distance_m.unwrap_or(input.settings.revolutions as f64 * PI * cx.diameter_m);
    let mut mean_worn_m = vec![0.0; profiles.len()];
    take_off(profiles, &mut mean_worn_m, &bins.wear_m, bins.base_m * input.settings.revolutions as f64, scale);
    Ok(Evolved {
        growth: vec![cx.step_record(distance_m, &profiles[0].radius_deviation_m)],
        mean_worn_m,
        rates_per_passage: Vec::new(),
        driving_modes: Vec::new(),
        distance_m,
        revolutions_simulated: input.settings.settle_revolutions + input.settings.revolutions,
        contact_losses: losses,
        repeated: scale,
    })
}
