//! The Campbell diagram: modes followed across speeds by shape similarity (MAC).

use super::*;

/// Modal assurance criterion |aᴴ b|² / ((aᴴ a)(bᴴ b)) of two shapes.
pub fn mac(a: &[C64], b: &[C64]) -> f64 {
    mac_with_norms(a, norm_sqr(a), b, norm_sqr(b))
}

/// aᴴ a.
fn norm_sqr(a: &[C64]) -> f64 {
    a.iter().map(|x| x.norm_sqr()).sum()
}

/// [`mac`] with aᴴ a and bᴴ b given (a Campbell diagram compares every shape many times).
fn mac_with_norms(a: &[C64], aa: f64, b: &[C64], bb: f64) -> f64 {
    let ab: C64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab.norm_sqr() / (aa * bb)
    }
}

/// One mode followed across the speeds of a Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellTrack {
    /// The mode's identity at the first speed.
    pub key: ModeKey,
    /// Its display name.
    pub label: String,
    pub frequencies_hz: Vec<f64>,
    pub whirl: Vec<Whirl>,
    pub log_dec: Vec<f64>,
    /// MAC between the shape at each speed and at the previous one (1 at the first).
    pub mac: Vec<f64>,
}

/// Most speeds in one Campbell diagram.
pub const MAX_CAMPBELL_SPEEDS: usize = 1000;

/// Damped frequencies of the lowest `count` modes over `speeds_rad_s`, each mode
/// followed from speed to speed by the best MAC match (not by sort order).
pub fn campbell(
    solver: &ModalSolver,
    speeds_rad_s: &[f64],
    count: usize,
    method: Solver,
) -> Result<Vec<CampbellTrack>, Errors> {
    if speeds_rad_s.is_empty() || speeds_rad_s.len() > MAX_CAMPBELL_SPEEDS {
        return Err(Error::new(
            "speeds",
            format!("a Campbell diagram needs 1 to {MAX_CAMPBELL_SPEEDS} speeds, got {}", speeds_rad_s.len()),
        )
        .into());
    }
    // A spare few candidates let a mode that crosses the top of the list be found.
    let spare = count + 4;
    // Plan once: the basis that converges at the fastest speed serves them all.
    let method = match method {
        Solver::Reduced(max) => {
            let fastest = speeds_rad_s.iter().fold(0.0f64, |a, w| a.max(w.abs()));
            Solver::Fixed(solver.converged_basis_size(fastest, count, max)?)
        }
        other => other,
    };
    let first = solver.modes(speeds_rad_s[0], count, method)?;
    let mut tracks: Vec<CampbellTrack> = first
        .iter()
        .map(|m| CampbellTrack {
            key: m.key,
            label: m.label.clone(),
            frequencies_hz: vec![m.damped_frequency_hz],
            whirl: vec![m.whirl],
            log_dec: vec![m.log_dec],
            mac: vec![1.0],
        })
        .collect();
    // Each track's last shape with its squared norm (the MAC's denominator).
    let mut last: Vec<(Vec<C64>, f64)> = first.into_iter().map(|m| { let n = norm_sqr(&m.shape); (m.shape, n) }).collect();
    for &w in &speeds_rad_s[1..] {
        // Past the first speed only the eigenvalue, whirl and shape are reported or
        // compared: the candidates are not named.
        let cands = solver.motions(w, spare, method)?;
        let cand_norms: Vec<f64> = cands.iter().map(|m| norm_sqr(&m.shape)).collect();
        let mut taken = vec![false; cands.len()];
        let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(last.len() * cands.len());
        for (t, (shape, aa)) in last.iter().enumerate() {
            for (c, m) in cands.iter().enumerate() {
                pairs.push((mac_with_norms(shape, *aa, &m.shape, cand_norms[c]), t, c));
            }
        }
        crate::sorting::sort_by(&mut pairs, |a, b| b.0.total_cmp(&a.0));
        let mut assigned: Vec<Option<(usize, f64)>> = vec![None; tracks.len()];
        for (score, t, c) in pairs {
            if assigned[t].is_none() && !taken[c] {
                assigned[t] = Some((c, score));
                taken[c] = true;
            }
        }
        let mut cands: Vec<Option<Motion>> = cands.into_iter().map(Some).collect();
        for (t, a) in assigned.into_iter().enumerate() {
            let (c, score) = a.ok_or_else(|| err("a mode could not be followed across speeds"))?;
            let m = cands[c].take().expect("each candidate is assigned once");
            tracks[t].frequencies_hz.push(m.damped_frequency_hz());
            tracks[t].whirl.push(m.whirl);
            tracks[t].log_dec.push(m.damping().1);
            tracks[t].mac.push(score);
            last[t] = (m.shape, cand_norms[c]);
        }
    }
    Ok(tracks)
}
