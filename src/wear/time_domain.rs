//! The feedback loop in the time domain: per distance step, simulate some
//! revolutions with Newmark on the current profiles, map their wear onto the
//! bins, scale it to the step and take it off; the worn profiles excite the next
//! step. The run continues from one step to the next (no new start).

use super::{cancelled, feedback_steps, revolutions_in, take_off, Bins, Context, Evolved, Progress};
use crate::error::Errors;
use crate::wheel_rail::WheelProfile;

pub(super) fn evolve(cx: &Context, profiles: &mut [WheelProfile], progress: Progress) -> Result<Evolved, Errors> {
    let (input, track, per_rev) = (cx.input, cx.track, cx.per_rev);
    let (total_m, steps) = feedback_steps(input);
    let mut growth = vec![cx.step_record(0.0, &profiles[0].radius_deviation_m)];
    let mut losses = 0usize;
    let mut simulated = 0usize;
    let mut state = track.initial_state();
    let settle = per_rev * input.settle_revolutions;
    let work = settle + steps * per_rev * input.revolutions;
    if settle > 0 {
        losses += track.run(&mut state, Some(&*profiles), settle, |_| {})?.iter().sum::<usize>();
    }
    simulated += input.settle_revolutions;
    let mut done_steps = settle;
    let mut run_m = 0.0;
    for _ in 0..steps {
        let step = input.step_m.min(total_m - run_m);
        let mut bins = Bins::new(profiles.len(), input.bins, track.spin_rad_s, track.time_step_s());
        for _ in 0..input.revolutions {
            losses += track.run(&mut state, Some(&*profiles), per_rev, |s| bins.add(s, cx.depth_m(s)))?.iter().sum::<usize>();
            simulated += 1;
            done_steps += per_rev;
            if !progress(done_steps as f64 / work as f64) {
                return Err(cancelled());
            }
        }
        let scale = revolutions_in(step, cx.diameter_m) / input.revolutions as f64;
        take_off(profiles, &bins.wear_m, scale);
        run_m += step;
        growth.push(cx.step_record(run_m, &profiles[0].radius_deviation_m));
    }
    Ok(Evolved { growth, distance_m: run_m, revolutions_simulated: simulated, contact_losses: losses, repeated: 1.0 })
}
