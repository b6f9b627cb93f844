//! The feedback loop in the time domain: per distance step, simulate some
//! revolutions with Newmark on the current profiles, map their wear onto the
//! bins and take it off, scaled to the step; the worn profiles excite the next
//! step. The run continues from one step to the next (no new start).
//!
//! The step in distance is an exponential integrator (exponential time
//! differencing of first order, Cox & Matthews, J. Comput. Phys. 176, 2002): the
//! wear per passage of orders 1 … max_order is split into the linearised law's
//! part A R + u ([`Growth`], the frequency engine's operator at this speed) and
//! the remainder g the simulated revolutions add to it (the creepage's square,
//! creep saturation, loss of contact, the response still settling). The linear
//! part is advanced exactly, g is held over the step. The operator is mostly a
//! phase rotation (at 335 km/h |A| P ≈ 0.56 for a 5,000 km step, its real part
//! a quarter of that), which the plain update R − W P turns into a spurious
//! growth of |1 − A P| − 1 ≈ 26 % per step; the exponential step has no such
//! error, and what it still depends on the step length, g's variation, is
//! tested in tests/wear.rs. Orders above max_order are taken off as simulated.

use super::frequency::{fourier, synthesise, Growth};
use super::{cancelled, feedback_steps, revolutions_in, take_off, Context, Evolved, Progress};
use crate::error::Errors;
use crate::wheel_rail::WheelProfile;

pub(super) fn evolve(cx: &Context, profiles: &mut [WheelProfile], progress: Progress) -> Result<Evolved, Errors> {
    let (input, track, per_rev) = (cx.input, cx.track, cx.per_rev);
    let (total_m, steps) = feedback_steps(input);
    let growth_law = Growth::new(track, &input.settings.law, input.settings.max_order)?;
    let response = track.profile_response(input.settings.max_order)?;
    // The profiles' low orders, kept from one step to the next (the run does not change them).
    let mut r0: Vec<_> = profiles.iter().map(|p| fourier(&p.radius_deviation_m, input.settings.max_order)).collect();
    let mut growth = vec![cx.step_record(0.0, &profiles[0].radius_deviation_m).with_creepage_ratio(growth_law.creepage_ratio(&r0))];
    let mut losses = 0usize;
    let mut simulated = 0usize;
    // The wheelset has been rolling on these profiles: start from their steady response.
    let mut state = track.initial_state();
    response.shift(&mut state, &r0);
    let settle = per_rev * input.settings.settle_revolutions;
    let work = settle + steps * per_rev * input.settings.revolutions;
    if settle > 0 {
        losses += track.run(&mut state, Some(&*profiles), settle, |_| {})?.iter().sum::<usize>();
    }
    simulated += input.settings.settle_revolutions;
    let mut done_steps = settle;
    let mut run_m = 0.0;
    let mut mean_worn_m = vec![0.0; profiles.len()];
    for _ in 0..steps {
        let step = input.step_m.min(total_m - run_m);
        let mut bins = cx.bins(profiles.len());
        for _ in 0..input.settings.revolutions {
            losses += track.run(&mut state, Some(&*profiles), per_rev, |s| bins.add(s, cx.depth_m(s)))?.iter().sum::<usize>();
            simulated += 1;
            done_steps += per_rev;
            if !progress(done_steps as f64 / work as f64) {
                return Err(cancelled());
            }
        }
        let passages = revolutions_in(step, cx.diameter_m);
        let per_passage: Vec<Vec<f64>> = bins.wear_m.iter().map(|w| w.iter().map(|d| d / input.settings.revolutions as f64).collect()).collect();
        // The simulated wear's low orders (the profile's, r0, are from before the step).
        let w: Vec<_> = per_passage.iter().map(|p| fourier(p, input.settings.max_order)).collect();
        // The plain update first (every order, the mean counted apart) …
        take_off(profiles, &mut mean_worn_m, &per_passage, bins.base_m, passages);
        // … then the low orders moved from R − W P to the exponential step's value.
        let linear = growth_law.wear_per_passage(&r0);
        let remainder: Vec<Vec<_>> = w.iter().zip(&linear).map(|(wi, li)| wi.iter().zip(li).map(|(a, b)| a - b).collect()).collect();
        let mut r1 = r0.clone();
        growth_law.advance_forced(&mut r1, passages, Some(&remainder), false);
        for (((p, a), b), wi) in profiles.iter_mut().zip(&r1).zip(&r0).zip(&w) {
            let fix: Vec<_> = a.iter().zip(b).zip(wi).map(|((a, b), wi)| a - (b - wi * passages)).collect();
            for (x, d) in p.radius_deviation_m.iter_mut().zip(synthesise(&fix, input.settings.bins)) {
                *x += d;
            }
        }
        // The response follows the profile: the state moves to the new profile's.
        let r_new: Vec<_> = profiles.iter().map(|p| fourier(&p.radius_deviation_m, input.settings.max_order)).collect();
        let delta: Vec<Vec<_>> = r_new.iter().zip(&r0).map(|(a, b)| a.iter().zip(b).map(|(a, b)| a - b).collect()).collect();
        response.shift(&mut state, &delta);
        run_m += step;
        let ratio = growth_law.creepage_ratio(&r_new);
        r0 = r_new;
        growth.push(cx.step_record(run_m, &profiles[0].radius_deviation_m).with_creepage_ratio(ratio));
        if ratio > 1.0 {
            break;
        }
    }
    Ok(Evolved { rates_per_passage: growth_law.rates(), driving_modes: growth_law.driving_modes(), growth, mean_worn_m, distance_m: run_m, revolutions_simulated: simulated, contact_losses: losses, repeated: 1.0 })
}
