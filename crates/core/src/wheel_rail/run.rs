//! The run: the wheel–track state stepped in time, the contact forces, the histories.

use super::*;

/// Histories at the contact wheels, one sample per step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationResult {
    pub rotation_frequency_hz: f64,
    pub spin_rad_s: f64,
    pub time_step_s: f64,
    pub wheel_nodes: Vec<usize>,
    /// `[wheel][step]`, m.
    pub vertical_m: Vec<Vec<f64>>,
    pub longitudinal_m: Vec<Vec<f64>>,
    /// `[wheel][step]`, N.
    pub normal_force_n: Vec<Vec<f64>>,
    pub creep_force_n: Vec<Vec<f64>>,
    /// Creepage ξ per wheel and step.
    pub creepage: Vec<Vec<f64>>,
    /// Steps in which a wheel left the rail (F_z clipped to 0), per wheel.
    pub contact_losses: Vec<usize>,
    /// Degrees of freedom integrated (modes kept, or the model's DOFs).
    pub coordinates: usize,
    /// Rail modes under each wheel on the flexible track (0 on the spring track).
    pub rail_modes: usize,
}

/// A wheel–rail contact: the wheel node, its contact spring and the rows of the
/// coordinate basis at its longitudinal (u) and vertical (v) DOFs.
pub(super) struct Contact {
    node: usize,
    k_r: f64,
    mass: f64,
    pub(super) row_u: DVector<f64>,
    pub(super) row_v: DVector<f64>,
}

/// One step at one wheel, as the wear integration sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSample {
    pub wheel: usize,
    pub time_s: f64,
    /// Angle of the contact point on the wheel, 0 … 2π (it runs backwards as the wheel turns).
    pub angle_rad: f64,
    pub vertical_m: f64,
    pub longitudinal_m: f64,
    pub normal_force_n: f64,
    pub creep_force_n: f64,
    pub creepage: f64,
}

/// The state of a run, to continue it later.
#[derive(Debug, Clone)]
pub struct RunState {
    pub time_s: f64,
    q: DVector<f64>,
    v: DVector<f64>,
    /// Each wheel's rail on the flexible track (empty on the spring track).
    rails: Vec<crate::track::moving::RailState>,
}

/// The steady response of a run's coordinates to the wheels' profile harmonics
/// (linearised: contact springs in K, the unsaturated creep law as a damper):
/// for order n at ω = n Ω and wheel j, the coordinates' complex amplitude per
/// metre of a harmonic Re(R e^(i n θ)) on wheel j, which pushes with k_R R̄ e^(i ω t).
pub struct ProfileResponse {
    per_order: Vec<(f64, Vec<DVector<Complex<f64>>>)>,
}

impl ProfileResponse {
    /// Moves `state` onto the steady response to a change `delta` of the wheels'
    /// profiles (`[wheel][order-1]` coefficients, m) at the state's time. A wheel's
    /// profile changes over hours of running, so its response is always steady;
    /// a run that takes a distance step's wear off at once would otherwise start
    /// the next revolutions on the old profile's response and ring toward the new
    /// one for about 1/(ζ ω) (0.3 s at the constant frequency, ζ ≈ 0.1 %), lagging
    /// the wear behind the profile.
    pub fn shift(&self, state: &mut RunState, delta: &[Vec<Complex<f64>>]) {
        let t = state.time_s;
        for (n, (w, x)) in self.per_order.iter().enumerate() {
            let e = Complex::from_polar(1.0, w * t);
            for (xj, dj) in x.iter().zip(delta) {
                let Some(r) = dj.get(n) else { continue };
                let a = r.conj() * e;
                for ((q, v), xi) in state.q.iter_mut().zip(state.v.iter_mut()).zip(xj.iter()) {
                    let z = xi * a;
                    *q += z.re;
                    *v += (Complex::new(0.0, *w) * z).re;
                }
            }
        }
    }
}

/// A wheel's radius deviation on a uniform grid of angles, m: the wheel's
/// current profile, read by linear interpolation at the contact angle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WheelProfile {
    pub radius_deviation_m: Vec<f64>,
}

impl WheelProfile {
    pub fn at(&self, angle_rad: f64) -> f64 {
        let m = self.radius_deviation_m.len();
        if m == 0 {
            return 0.0;
        }
        let x = angle_rad.rem_euclid(2.0 * PI) / (2.0 * PI) * m as f64;
        let i = (x.floor() as usize).min(m - 1);
        let t = x - i as f64;
        self.radius_deviation_m[i] * (1.0 - t) + self.radius_deviation_m[(i + 1) % m] * t
    }

    /// The seeded roughness sampled on `bins` angles.
    pub fn from_roughness(r: &Roughness, bins: usize) -> Self {
        Self { radius_deviation_m: (0..bins).map(|k| r.at(2.0 * PI * k as f64 / bins as f64)).collect() }
    }
}

/// The wheelset on the track at one speed, prepared once and run as often as
/// needed ("plan once, run many"): contacts found, coordinates chosen, the
/// effective stiffness factorised.
pub struct WheelTrack {
    input: SimulationInput,
    pub speed_m_s: f64,
    pub spin_rad_s: f64,
    pub radius_m: f64,
    pub(super) contacts: Vec<Contact>,
    integ: Integrator,
    /// Model DOFs → coordinates: q = Φ η (Φ = I for full coordinates).
    basis: DMatrix<f64>,
    /// Steady unbalance response in the coordinates (displacement, velocity).
    steady: (DVector<f64>, DVector<f64>),
    rails: Option<Vec<RailRoughness>>,
    /// The projected M, C + Ω G and K (without the contact springs), for the
    /// frequency-domain response.
    reduced: (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>),
    /// The static deflection under the wheel loads, in the coordinates.
    loaded: DVector<f64>,
    /// Modal coordinates: each coordinate's standstill mode on the track (its
    /// name and frequency, Hz); empty for full coordinates.
    coordinate_modes: Vec<(String, f64)>,
    /// The flexible track's rails under the wheels (None: the contact springs stand on
    /// rigid ground, the paper's section 3).
    flexible: Option<FlexibleRails>,
}

/// The rails of the paper's section 5 under a run: each wheel on its own rail ring
/// ([`crate::track::moving::RailRing`]; the two rails are alike, so one ring's modes
/// serve both).
#[derive(Debug, Clone)]
struct FlexibleRails {
    ring: crate::track::moving::RailRing,
    /// Where the wheels stand at t = 0 along the ring, m (mid-span).
    start_m: f64,
    /// The rail's static deflection under the wheel load where the run starts, m: the
    /// contact's preload is measured from it, so the run starts in equilibrium.
    offset_m: f64,
}

impl WheelTrack {
    pub fn new(model: &RotorModel, input: &SimulationInput) -> Result<Self, Errors> {
        check_input(input)?;
        let (free, found) = contacts_of(model)?;
        let mut asm = assemble(&free)?;
        if model.damps_modes() {
            let own = assemble(&RotorModel { modal_damping: Vec::new(), structural_damping_ratio: 0.0, ..model.clone() })?;
            asm.damping += crate::rotor::assembly::modal_damping_matrix(&own, &model.modal_damping, model.structural_damping_ratio)?;
        }
        let n = asm.dof();
        let speed_m_s = input.speed_m_s;
        let radius_m = 0.5 * input.diameter_m;
        let omega = crate::critical::angular_velocity_rad_s(speed_m_s, input.diameter_m);
        let d_full = &asm.damping + &asm.gyroscopic * omega;
        // The linear wheelset on its track: contact springs in K, creep dampers in C.
        let linear = on_track(model, speed_m_s, input.diameter_m, &input.run.creep)?;
        let track_asm = &linear.assembled;
        let mut coordinate_modes = Vec::new();
        let basis = match input.run.coordinates {
            Coordinates::Full => DMatrix::identity(n, n),
            Coordinates::Modal { max_frequency_hz } => {
                // Mass-normalised standstill modes of the wheelset on its track springs.
                let b = crate::rotor::modal::standstill_basis(track_asm)?;
                let keep = kept_modes(&b.omega_sq, max_frequency_hz)?;
                // Each coordinate's name: the standstill mode of the same frequency.
                let mut undamped = track_asm.clone();
                undamped.damping.fill(0.0);
                let named = crate::rotor::modal::ModalSolver::new(&undamped)?.modes(0.0, keep.len(), crate::rotor::modal::Solver::Reduced(usize::MAX))?;
                coordinate_modes = keep
                    .iter()
                    .map(|&j| {
                        let f = b.omega_sq[j].max(0.0).sqrt() / (2.0 * PI);
                        let name = named
                            .iter()
                            .min_by(|a, c| (a.frequency_hz - f).abs().total_cmp(&(c.frequency_hz - f).abs()))
                            .filter(|m| (m.frequency_hz - f).abs() <= 1e-6 * f.max(1.0))
                            .map(|m| m.label.clone())
                            .unwrap_or_else(|| format!("rigid-body mode at {f:.2} Hz"));
                        (name, f)
                    })
                    .collect();
                b.vectors.select_columns(&keep)
            }
        };
        let project = |a: &DMatrix<f64>| basis.transpose() * a * &basis;
        let reduced = (project(&asm.mass), project(&d_full), project(&asm.stiffness));
        // Integrated: the contact's linear part in K (k_R) and D (G a b C11 / v).
        let mut k_lin = reduced.2.clone();
        let mut d_lin = reduced.1.clone();
        let damper = linear.contact_damping_n_s_per_m;
        for &(node, k_r, _) in &found {
            let (ru, rv) = (basis.row(node * 4 + U), basis.row(node * 4 + V));
            k_lin += rv.transpose() * rv * k_r;
            d_lin += ru.transpose() * ru * damper;
        }
        // Prewarped so that the rule's period error does not move the modes (see
        // newmark::prewarped_stiffness); the frequency-domain response uses K as it is.
        let k_lin = crate::wheel_rail::newmark::prewarped_stiffness(&reduced.0, &k_lin, input.run.time_step_s);
        let integ = Integrator::new(&reduced.0, &d_lin, &k_lin, Newmark::average_acceleration(input.run.time_step_s))?;
        let contacts: Vec<Contact> = found
            .iter()
            .map(|&(node, k_r, mass)| Contact {
                node,
                k_r,
                mass,
                row_u: basis.row(node * 4 + U).transpose(),
                row_v: basis.row(node * 4 + V).transpose(),
            })
            .collect();
        // The steady unbalance response of the run as it is integrated (its coordinates,
        // the contact's linear part, the prewarped K), so that a steady start starts
        // exactly steady; the creep law acts as a damper G a b C11 / v on each wheel's
        // longitudinal motion.
        let e = input.run.eccentricity_m;
        let r = basis.ncols();
        let steady = if e > 0.0 {
            let mut fu = DVector::from_element(r, Complex::new(0.0, 0.0));
            for c in &contacts {
                let fe = c.mass * e * omega * omega;
                for i in 0..r {
                    fu[i] += Complex::new(c.row_u[i] * fe, -c.row_v[i] * fe);
                }
            }
            let x = harmonic_response(&reduced.0, &d_lin, &k_lin, omega, &fu)?;
            (x.map(|z| z.re), x.map(|z| -omega * z.im))
        } else {
            (DVector::zeros(r), DVector::zeros(r))
        };
        // Static deflection under the wheel loads (contact springs in K): a start
        // from rest begins undeflected, this far from equilibrium.
        let loaded = {
            let mut f = DVector::zeros(n);
            for c in &contacts {
                f[c.node * 4 + V] = input.run.wheel_load_n;
            }
            let x = track_asm.stiffness.clone().lu().solve(&f).ok_or_else(|| Errors::numerical("the wheelset on its track is not held: check the supports"))?;
            let mp = &asm.mass * &basis;
            let gram = (basis.transpose() * &mp).lu();
            gram.solve(&(mp.transpose() * x)).unwrap_or_else(|| DVector::zeros(r))
        };
        // The static deflection under the mean creep force (the traction, −G a b C11 ξ0
        // on each wheel at the static load): a steady run is already deflected by it;
        // starting without it would apply the whole traction at t = 0 as a step that
        // rings the wheelset's modes.
        let steady = if input.run.traction_creepage != 0.0 {
            let mut f = DVector::zeros(r);
            for c in &contacts {
                f.axpy(input.run.creep.force_n(input.run.traction_creepage, input.run.wheel_load_n), &c.row_u, 1.0);
            }
            let eta = k_lin.clone().lu().solve(&f).ok_or_else(|| Errors::numerical("the wheelset on its track is not held: check the supports"))?;
            (steady.0 + eta, steady.1)
        } else {
            steady
        };
        let rails = rails_of(input, contacts.len());
        Ok(Self { input: input.clone(), speed_m_s, spin_rad_s: omega, radius_m, contacts, integ, basis, steady, rails, reduced, loaded, coordinate_modes, flexible: None })
    }

    /// The run on the flexible track of `track` (paper, section 5): each wheel rolls
    /// along its rail, closed into a ring of `ring_spans` sleeper spacings, whose
    /// vertical modes the contact force loads where the wheel is. The contact spring is
    /// the track's `contact_vertical_stiffness_n_m` or, without one, the model's own
    /// track spring, as in the coupled modes (docs/track.md).
    pub fn on_flexible_track(model: &RotorModel, input: &SimulationInput, track: &crate::track::TrackModel, ring_spans: usize) -> Result<Self, Errors> {
        track.validate()?;
        if track.fastener.vertical_damping_n_s_m <= 0.0 {
            return Err(bad(
                "fastener.vertical_damping_n_s_m",
                format!("a wheel–track run needs damped rail pads (fastener.vertical_damping_n_s_m is 0): an undamped rail rings on without end; published pads: {:e} N·s/m (Zhai et al. 2004)", crate::track::RUN_FASTENER_DAMPING_N_S_M),
            ));
        }
        let mut model = model.clone();
        if let Some(k) = track.contact_vertical_stiffness_n_m {
            let (_, found) = contacts_of(&model)?;
            for s in model.supports.iter_mut().filter(|s| found.iter().any(|f| f.0 == s.node)) {
                s.stiffness_vertical_n_m = k;
            }
        }
        let mut run = Self::new(&model, input)?;
        let ring = crate::track::moving::RailRing::new(track, ring_spans, input.run.time_step_s)?;
        let start_m = 0.0;
        let rest = ring.static_state(start_m, input.run.wheel_load_n);
        let mut shape = vec![0.0; ring.modes()];
        ring.shape_at(start_m, &mut shape);
        let offset_m = ring.displacement_m(&rest, &shape);
        run.flexible = Some(FlexibleRails { ring, start_m, offset_m });
        Ok(run)
    }

    /// Rail modes per rail under the run (0 on the spring track).
    pub fn rail_modes(&self) -> usize {
        self.flexible.as_ref().map(|f| f.ring.modes()).unwrap_or(0)
    }

    pub fn input(&self) -> &SimulationInput {
        &self.input
    }

    /// The linearised steady response at angular frequency `w` about the static
    /// state: contact springs in K, the unsaturated creep law as a damper
    /// G a b C11 / v on each wheel's longitudinal motion. Returns `h[i][j]`, the
    /// longitudinal displacement of wheel i per newton of vertical force at wheel j
    /// (complex amplitudes of e^(i w t)), and the longitudinal displacement of each
    /// wheel under the rotating unbalance when `w` is the spin speed.
    pub fn longitudinal_response(&self, w: f64) -> Result<(Vec<Vec<Complex<f64>>>, Vec<Complex<f64>>), Errors> {
        let r = self.reduced.0.nrows();
        let lu = self.dynamic_stiffness(w).lu();
        let solve = |rhs: DVector<Complex<f64>>| {
            lu.solve(&rhs).ok_or_else(|| Errors::numerical(format!("the wheelset on its track is singular at {:.1} Hz", w / (2.0 * PI))))
        };
        let u_of = |x: &DVector<Complex<f64>>| -> Vec<Complex<f64>> {
            self.contacts.iter().map(|c| c.row_u.iter().zip(x.iter()).map(|(a, b)| b * *a).sum()).collect()
        };
        let mut h = vec![vec![Complex::new(0.0, 0.0); self.contacts.len()]; self.contacts.len()];
        for (j, c) in self.contacts.iter().enumerate() {
            let x = solve(c.row_v.map(|x| Complex::new(x, 0.0)))?;
            for (i, u) in u_of(&x).into_iter().enumerate() {
                h[i][j] = u;
            }
        }
        let e = self.input.run.eccentricity_m;
        let unbalance = if e > 0.0 && (w - self.spin_rad_s).abs() <= 1e-9 * w.abs().max(1.0) {
            let mut f = DVector::from_element(r, Complex::new(0.0, 0.0));
            for c in &self.contacts {
                let fe = c.mass * e * w * w;
                for i in 0..r {
                    f[i] += Complex::new(c.row_u[i] * fe, -c.row_v[i] * fe);
                }
            }
            u_of(&solve(f)?)
        } else {
            vec![Complex::new(0.0, 0.0); self.contacts.len()]
        };
        Ok((h, unbalance))
    }

    /// Modal coordinates: each coordinate's standstill mode on the track, its name
    /// and frequency, Hz (empty for full coordinates).
    pub fn coordinate_modes(&self) -> &[(String, f64)] {
        &self.coordinate_modes
    }

    /// The longitudinal displacement of each wheel, coordinate by coordinate, under
    /// profile harmonics Re(r_j e^(i n θ)) on the wheels at ω = n Ω: u`[i][m]` =
    /// (row of wheel i's U)_m z_m with z the coordinates' steady response; their
    /// sum over m is the wheel's displacement. In modal coordinates, each m is a mode's share.
    pub fn longitudinal_by_coordinate(&self, w: f64, r: &[Complex<f64>]) -> Result<Vec<Vec<Complex<f64>>>, Errors> {
        let lu = self.dynamic_stiffness(w).lu();
        let mut f = DVector::from_element(self.basis.ncols(), Complex::new(0.0, 0.0));
        for (c, rj) in self.contacts.iter().zip(r) {
            f += c.row_v.map(|x| Complex::new(x * c.k_r, 0.0)) * rj.conj();
        }
        let z = lu.solve(&f).ok_or_else(|| Errors::numerical(format!("the wheelset on its track is singular at {:.1} Hz", w / (2.0 * PI))))?;
        Ok(self.contacts.iter().map(|c| c.row_u.iter().zip(z.iter()).map(|(a, b)| b * *a).collect()).collect())
    }

    /// The steady response of the coordinates to each wheel's profile harmonics
    /// 1 … max_order, for [`ProfileResponse::shift`].
    pub fn profile_response(&self, max_order: u32) -> Result<ProfileResponse, Errors> {
        let mut per_order = Vec::with_capacity(max_order as usize);
        for n in 1..=max_order {
            let w = n as f64 * self.spin_rad_s;
            let lu = self.dynamic_stiffness(w).lu();
            let x: Result<Vec<DVector<Complex<f64>>>, Errors> = self
                .contacts
                .iter()
                .map(|c| {
                    lu.solve(&c.row_v.map(|x| Complex::new(x * c.k_r, 0.0)))
                        .ok_or_else(|| Errors::numerical(format!("the wheelset on its track is singular at {:.1} Hz", w / (2.0 * PI))))
                })
                .collect();
            per_order.push((w, x?));
        }
        Ok(ProfileResponse { per_order })
    }

    /// K − w² M + i w D of the linearised wheelset on its track in the run's
    /// coordinates: contact springs in K, creep dampers G a b C11 / v in D.
    pub(super) fn dynamic_stiffness(&self, w: f64) -> DMatrix<Complex<f64>> {
        let (m, d, k) = &self.reduced;
        let r = m.nrows();
        let creep_damper = contact_damping_n_s_per_m(&self.input.run.creep, self.speed_m_s);
        let mut z = DMatrix::from_fn(r, r, |i, j| Complex::new(k[(i, j)] - w * w * m[(i, j)], w * d[(i, j)]));
        for c in &self.contacts {
            for i in 0..r {
                for j in 0..r {
                    z[(i, j)] += Complex::new(c.k_r * c.row_v[i] * c.row_v[j], w * creep_damper * c.row_u[i] * c.row_u[j]);
                }
            }
        }
        z
    }

    pub fn wheel_nodes(&self) -> Vec<usize> {
        self.contacts.iter().map(|c| c.node).collect()
    }

    /// Each contact's spring k_R, N/m.
    pub fn contact_stiffness(&self) -> Vec<f64> {
        self.contacts.iter().map(|c| c.k_r).collect()
    }

    pub fn coordinates(&self) -> usize {
        self.basis.ncols()
    }

    pub fn time_step_s(&self) -> f64 {
        self.input.run.time_step_s
    }

    /// Steps in one revolution of the wheel (rounded).
    pub fn steps_per_revolution(&self) -> usize {
        (2.0 * PI / self.spin_rad_s / self.input.run.time_step_s).round().max(1.0) as usize
    }

    /// The state at t = 0 set by `input.start`.
    pub fn initial_state(&self) -> RunState {
        let r = self.basis.ncols();
        let rails = match &self.flexible {
            Some(f) => vec![f.ring.static_state(f.start_m, self.input.run.wheel_load_n); self.contacts.len()],
            None => Vec::new(),
        };
        match self.input.run.start {
            Start::SteadyUnbalance => RunState { time_s: 0.0, q: self.steady.0.clone(), v: self.steady.1.clone(), rails },
            Start::Rest => RunState { time_s: 0.0, q: -self.loaded.clone(), v: DVector::zeros(r), rails },
        }
    }

    /// Integrates `steps` steps from `state` (which it advances), with each wheel's
    /// radius profile (None: the input's seeded roughness, or a smooth wheel), and
    /// hands every step at every wheel to `sink` (a continued run does not repeat
    /// the step it starts from). Returns the contact losses per wheel.
    ///
    /// The contact's linear part (spring k_R, creep damper G a b C11 / v) sits in
    /// the integrated matrices, so in contact the loads are known in advance:
    /// k_R r(θ) vertically, −G a b C11 ξ0 longitudinally. Only loss of contact
    /// and creep saturation are corrected explicitly, from the state one step
    /// earlier. The samples are the contact quantities at each step's own state.
    pub fn run(
        &self,
        state: &mut RunState,
        profiles: Option<&[WheelProfile]>,
        steps: usize,
        mut sink: impl FnMut(&ContactSample),
    ) -> Result<Vec<usize>, Errors> {
        let input = &self.input;
        let omega = self.spin_rad_s;
        let v = self.speed_m_s;
        let e = input.run.eccentricity_m;
        let t0 = state.time_s;
        let dt = input.run.time_step_s;
        let nw = self.contacts.len();
        if let Some(p) = profiles {
            if p.len() != nw {
                return Err(bad("profiles", format!("the model has {nw} wheels on the track, {} profiles were given", p.len())));
            }
        }
        let rough = input.run.roughness_level_db.map(|l| Roughness::seeded(l, input.run.roughness_max_order, input.run.seed));
        let damper = contact_damping_n_s_per_m(&input.run.creep, v);
        // The track's total roughness under each wheel at the current step (set by
        // the force evaluation, read by the observer of the same step).
        let now: Vec<std::cell::Cell<f64>> = (0..nw).map(|_| std::cell::Cell::new(0.0)).collect();
        let losses: Vec<std::cell::Cell<usize>> = (0..nw).map(|_| std::cell::Cell::new(0)).collect();
        let wheel_at = |w: usize, angle: f64| match profiles {
            Some(p) => p[w].at(angle),
            None => rough.as_ref().map(|rg| rg.at(angle)).unwrap_or(0.0),
        };
        // On the flexible track: the rail's displacement under each wheel less the
        // static one the preload is measured from (set by the force evaluation after it
        // advances the rails, read by the observer of the same step).
        let rail_now: Vec<std::cell::Cell<f64>> = (0..nw).map(|_| std::cell::Cell::new(0.0)).collect();
        let rails = std::cell::RefCell::new(std::mem::take(&mut state.rails));
        let mut shape = vec![0.0; self.rail_modes()];
        if let Some(fl) = &self.flexible {
            for (w, rs) in rails.borrow().iter().enumerate() {
                fl.ring.shape_at(fl.start_m + v * t0, &mut shape);
                rail_now[w].set(fl.ring.displacement_m(rs, &shape) - fl.offset_m);
            }
        }
        let contact = |c: &Contact, vert: f64, vel_u: f64, r: f64| {
            let fz = (c.k_r * (input.run.wheel_load_n / c.k_r - vert + r)).max(0.0);
            let xi = input.run.traction_creepage + vel_u / v;
            (fz, input.run.creep.force_n(xi, fz), xi)
        };
        let mut last = (state.q.clone(), state.v.clone());
        let first = t0 == 0.0;
        self.integ.run(
            state.q.clone(),
            state.v.clone(),
            steps,
            |t_rel, q, qd, f| {
                f.fill(0.0);
                let t = t0 + t_rel;
                let theta = omega * t;
                // The contact point's angle on the wheel runs backwards as the wheel turns.
                let angle = (-theta).rem_euclid(2.0 * PI);
                for (w, c) in self.contacts.iter().enumerate() {
                    // The rail under the wheel: sample n at x = n v Δt.
                    let r = wheel_at(w, angle) + self.rails.as_ref().map(|rl| rl[w].sample((t / dt).round() as usize)).unwrap_or(0.0);
                    now[w].set(r);
                    // The rail under the wheel (one step late, as the other corrections).
                    let (vert, vel_u) = (c.row_v.dot(q), c.row_u.dot(qd));
                    let (fz, fx, _) = contact(c, vert, vel_u, r + rail_now[w].get());
                    if let (Some(fl), true) = (&self.flexible, t_rel > 0.0) {
                        // Advance the rail under this force to the step being taken, and
                        // read it where the wheel will be.
                        fl.ring.shape_at(fl.start_m + v * t, &mut shape);
                        let mut rs = rails.borrow_mut();
                        fl.ring.step(&mut rs[w], &shape, fz);
                        rail_now[w].set(fl.ring.displacement_m(&rs[w], &shape) - fl.offset_m);
                    }
                    if fz == 0.0 {
                        losses[w].set(losses[w].get() + 1);
                    }
                    // Unbalance rotating with the wheel.
                    let fe = c.mass * e * omega * omega;
                    // Contact forces less their linear part, which the matrices carry.
                    let fu = fe * theta.cos() + fx + damper * vel_u;
                    let fv = fe * theta.sin() + fz - input.run.wheel_load_n + c.k_r * vert;
                    f.axpy(fu, &c.row_u, 1.0);
                    f.axpy(fv, &c.row_v, 1.0);
                }
            },
            |s| {
                if s.step == steps {
                    last = (s.displacement.clone(), s.velocity.clone());
                }
                if s.step == 0 && !first {
                    return;
                }
                let t = t0 + s.time_s;
                let angle = (-omega * t).rem_euclid(2.0 * PI);
                for (w, c) in self.contacts.iter().enumerate() {
                    let (vert, vel_u) = (c.row_v.dot(s.displacement), c.row_u.dot(s.velocity));
                    let (fz, fx, xi) = contact(c, vert, vel_u, now[w].get() + rail_now[w].get());
                    sink(&ContactSample {
                        wheel: w,
                        time_s: t,
                        angle_rad: angle,
                        vertical_m: vert,
                        longitudinal_m: c.row_u.dot(s.displacement),
                        normal_force_n: fz,
                        creep_force_n: fx,
                        creepage: xi,
                    });
                }
            },
        )?;
        state.time_s = t0 + steps as f64 * dt;
        (state.q, state.v) = last;
        state.rails = rails.into_inner();
        Ok(losses.iter().map(|l| l.get()).collect())
    }
}

/// Runs the transient simulation and records the histories at the wheels.
pub fn simulate(model: &RotorModel, input: &SimulationInput) -> Result<SimulationResult, Errors> {
    simulate_with_progress(model, input, &mut |_| {})
}

/// As [`simulate`], calling `progress` with the fraction of the steps done every
/// 4096 steps (the run itself is the same).
pub fn simulate_with_progress(model: &RotorModel, input: &SimulationInput, progress: &mut dyn FnMut(f64)) -> Result<SimulationResult, Errors> {
    check_input(input)?;
    let steps = (input.run.duration_s / input.run.time_step_s).round() as usize;
    if steps > 2_000_000 {
        return Err(Error::limit("duration_s", format!("{steps} time steps is more than the 2000000 allowed: shorten the run or lengthen the step")).into());
    }
    let track = WheelTrack::new(model, input)?;
    record(&track, input, steps, progress)
}

/// [`simulate_with_progress`] on the flexible track of `track` ([`WheelTrack::on_flexible_track`]).
pub fn simulate_on_track_with_progress(
    model: &RotorModel,
    input: &SimulationInput,
    track: &crate::track::TrackModel,
    ring_spans: usize,
    progress: &mut dyn FnMut(f64),
) -> Result<SimulationResult, Errors> {
    check_input(input)?;
    let steps = (input.run.duration_s / input.run.time_step_s).round() as usize;
    if steps > 2_000_000 {
        return Err(Error::limit("duration_s", format!("{steps} time steps is more than the 2000000 allowed: shorten the run or lengthen the step")).into());
    }
    let run = WheelTrack::on_flexible_track(model, input, track, ring_spans)?;
    record(&run, input, steps, progress)
}

/// Runs `track` for `steps` steps from its initial state and records the histories.
fn record(track: &WheelTrack, input: &SimulationInput, steps: usize, progress: &mut dyn FnMut(f64)) -> Result<SimulationResult, Errors> {
    let nw = track.contacts.len();
    let mut out = SimulationResult {
        rotation_frequency_hz: track.spin_rad_s / (2.0 * PI),
        spin_rad_s: track.spin_rad_s,
        time_step_s: input.run.time_step_s,
        wheel_nodes: track.wheel_nodes(),
        vertical_m: vec![Vec::with_capacity(steps + 1); nw],
        longitudinal_m: vec![Vec::with_capacity(steps + 1); nw],
        normal_force_n: vec![Vec::with_capacity(steps + 1); nw],
        creep_force_n: vec![Vec::with_capacity(steps + 1); nw],
        creepage: vec![Vec::with_capacity(steps + 1); nw],
        contact_losses: vec![0; nw],
        coordinates: track.coordinates(),
        rail_modes: track.rail_modes(),
    };
    let mut state = track.initial_state();
    let mut samples = 0usize;
    out.contact_losses = track.run(&mut state, None, steps, |s| {
        if s.wheel == 0 {
            samples += 1;
            if samples % 4096 == 0 {
                progress(samples as f64 / (steps + 1) as f64);
            }
        }
        out.vertical_m[s.wheel].push(s.vertical_m);
        out.longitudinal_m[s.wheel].push(s.longitudinal_m);
        out.normal_force_n[s.wheel].push(s.normal_force_n);
        out.creep_force_n[s.wheel].push(s.creep_force_n);
        out.creepage[s.wheel].push(s.creepage);
    })?;
    Ok(out)
}
