//! The re-profiling planner: a wheel turned on the lathe loses at least the cut that
//! removes its defects; a slightly deeper cut can land it where it stays clear of
//! every band for longer. For each candidate diameter (the minimum cut, then deeper
//! by a step up to an extra cut) it gives the status and the clear wear (diameter
//! wear until the wheel enters a band, 0 inside one) against every f1 and every
//! cruise speed of a line's speed mix together, and recommends one by a rule the
//! user chooses (docs/decisions.md, "Re-profiling").

use serde::{Deserialize, Serialize};

use crate::calculator::{check_diameter_rows, DEFAULT_FREQUENCY_HZ};
use crate::decisions::{self, clear_wear_of, diameter_bands, distance_km, DiameterBand, Status};
use crate::fields::text;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::{check_frequencies, check_tolerance, Limit, DIAMETER_MM, SPEED_KMH, WEAR_RATE_MM_PER_100000KM};

/// The cut a lathe pass takes from the diameter, mm: 0 (a wheel already clean) to
/// 100 (more than any wheel's life: ../shared/reference/domain.md, 920 → 830 mm).
pub const CUT_MM: Limit = Limit { what: "cut", unit: "mm", min: 0.0, max: 100.0, min_inclusive: true };
/// The step between candidate diameters, mm.
pub const STEP_MM: Limit = Limit { what: "candidate step", unit: "mm", min: 0.01, max: 50.0, min_inclusive: true };
/// Most candidates one plan lists: 10 mm in 0.01 mm steps.
pub const MAX_CANDIDATES: usize = 1001;
/// Most cruise speeds counted together.
pub const MAX_SPEEDS: usize = 8;

/// How the recommended candidate is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Rule {
    /// The smallest extra cut whose clear wear exceeds the minimum cut's by at least
    /// the extra cut (it pays for itself); the minimum cut when none does.
    #[default]
    PaysBack,
    /// The most clear wear; ties to the smaller cut.
    MostClear,
    /// Always the minimum cut.
    MinCut,
}

impl Rule {
    pub const NAMES: [&'static str; 3] = ["pays-back", "most-clear", "min-cut"];

    pub fn parse(field: &str, t: &str) -> Result<Rule, Error> {
        match t.trim() {
            "pays-back" => Ok(Rule::PaysBack),
            "most-clear" => Ok(Rule::MostClear),
            "min-cut" => Ok(Rule::MinCut),
            other => Err(Error::new(
                field,
                format!("rule must be one of pays-back, most-clear, min-cut, got '{}'", wheel_polygon_core::limits::clip(other)),
            )),
        }
    }

    /// The rule in words, as the report says it.
    pub fn text(self) -> &'static str {
        match self {
            Rule::PaysBack => "pays-back: the smallest extra cut whose clear wear exceeds the minimum cut's by at least the extra cut; the minimum cut when none does",
            Rule::MostClear => "most-clear: the candidate with the most clear wear (ties to the smaller cut)",
            Rule::MinCut => "min-cut: the minimum cut",
        }
    }
}

/// What the planner is asked, in the units people type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlanInput {
    /// The wheel's diameter before turning.
    pub diameter_mm: f64,
    /// The line's cruise speeds: each counts.
    pub speed_kmh: Vec<f64>,
    pub frequency_hz: Vec<f64>,
    pub tolerance_hz: f64,
    /// The cut that removes the wheel's defects.
    pub min_cut_mm: f64,
    pub max_extra_cut_mm: f64,
    pub step_mm: f64,
    pub limit_mm: f64,
    pub diameter_wear_mm_per_100000km: Option<f64>,
    pub rule: Rule,
}

impl Default for PlanInput {
    fn default() -> Self {
        Self {
            diameter_mm: 880.0,
            speed_kmh: vec![300.0],
            frequency_hz: vec![DEFAULT_FREQUENCY_HZ],
            tolerance_hz: 5.0,
            min_cut_mm: 2.0,
            max_extra_cut_mm: 10.0,
            step_mm: 0.5,
            limit_mm: 830.0,
            diameter_wear_mm_per_100000km: None,
            rule: Rule::PaysBack,
        }
    }
}

/// One diameter the wheel could be turned to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    pub diameter_mm: f64,
    /// Total cut, mm (the minimum cut plus the extra).
    pub cut_mm: f64,
    pub extra_cut_mm: f64,
    /// The worst over every f1 and speed.
    pub status: Status,
    /// The order of the band that binds: the one the wheel is in, else the one it enters first.
    pub order: Option<u32>,
    /// The speed and f1 of that band.
    pub speed_kmh: Option<f64>,
    pub frequency_hz: Option<f64>,
    /// Diameter wear until the wheel enters a band at any of the speeds (0 inside one),
    /// or until the limit when none starts before it, mm.
    pub clear_wear_mm: f64,
    pub clear_to_limit: bool,
    pub clear_distance_km: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Recommended {
    pub diameter_mm: f64,
    pub cut_mm: f64,
    pub rule: Rule,
    /// The rule in words.
    pub rule_text: String,
    /// Why this candidate, in one sentence.
    pub reason: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanReport {
    pub input: PlanInput,
    pub candidates: Vec<Candidate>,
    pub recommended: Recommended,
}

struct Collector(Vec<Error>);
impl Collector {
    fn take(&mut self, r: Result<f64, Error>) {
        if let Err(e) = r {
            self.0.push(e);
        }
    }
}

impl PlanInput {
    /// Checks every value and the relations between them; every problem at once.
    pub fn validate(&self) -> Result<(), Errors> {
        let mut c = Collector(Vec::new());
        c.take(DIAMETER_MM.check("diameter_mm", self.diameter_mm));
        if self.speed_kmh.is_empty() || self.speed_kmh.len() > MAX_SPEEDS {
            c.0.push(Error::new("speed_kmh", format!("give 1 to {MAX_SPEEDS} cruise speeds, got {}", self.speed_kmh.len())));
        }
        for &v in &self.speed_kmh {
            c.take(SPEED_KMH.check("speed_kmh", v));
        }
        let freqs = check_frequencies("frequency_hz", &self.frequency_hz).unwrap_or_else(|e| {
            c.0.push(e);
            Vec::new()
        });
        c.take(check_tolerance("tolerance_hz", self.tolerance_hz, &freqs));
        c.take(CUT_MM.check("min_cut_mm", self.min_cut_mm));
        c.take(CUT_MM.check("max_extra_cut_mm", self.max_extra_cut_mm));
        c.take(STEP_MM.check("step_mm", self.step_mm));
        c.take(DIAMETER_MM.check("limit_mm", self.limit_mm));
        if let Some(r) = self.diameter_wear_mm_per_100000km {
            c.take(WEAR_RATE_MM_PER_100000KM.check("diameter_wear_mm_per_100000km", r));
        }
        if c.0.is_empty() {
            let after = self.diameter_mm - self.min_cut_mm;
            if after < self.limit_mm {
                c.0.push(Error::new(
                    "min_cut_mm",
                    format!(
                        "the minimum cut takes the wheel from {} to {} mm, below its limit diameter ({} mm): the wheel is scrapped, not turned",
                        text(self.diameter_mm),
                        text(after),
                        text(self.limit_mm)
                    ),
                ));
            }
            let count = (self.max_extra_cut_mm / self.step_mm + 1e-9).floor() + 1.0;
            if count > MAX_CANDIDATES as f64 {
                c.0.push(Error::limit(
                    "step_mm",
                    format!(
                        "an extra cut of {} mm in steps of {} mm gives {} candidates, more than the {} a plan lists; give a larger step",
                        text(self.max_extra_cut_mm),
                        text(self.step_mm),
                        wheel_polygon_core::limits::count_text(count),
                        wheel_polygon_core::limits::count_text(MAX_CANDIDATES as f64)
                    ),
                ));
            }
            for &v in &self.speed_kmh {
                if after >= self.limit_mm {
                    if let Err(e) = check_diameter_rows("speed_kmh", v, &self.frequency_hz, (self.limit_mm, after)) {
                        c.0.push(e);
                        break;
                    }
                }
            }
        }
        if c.0.is_empty() {
            Ok(())
        } else {
            Err(Errors(c.0))
        }
    }
}

/// The planner panel's own fields on the page; the wheel (diameter, f1, tolerance,
/// limit, wear rate) comes from the calculator's form.
pub const FORM_KEYS: [&str; 5] = ["min_cut_mm", "max_extra_cut_mm", "step_mm", "plan_speeds_kmh", "rule"];

/// The planner panel's fields, in [`FORM_KEYS`]' order, with the defaults.
pub fn fields() -> Vec<crate::fields::Field> {
    use crate::fields::Field;
    let d = PlanInput::default();
    vec![
        Field::number("min_cut_mm", "Minimum cut", &CUT_MM, text(d.min_cut_mm)).hint("removes the defects"),
        Field::number("max_extra_cut_mm", "Extra cut up to", &CUT_MM, text(d.max_extra_cut_mm)),
        Field::number("step_mm", "Step", &STEP_MM, text(d.step_mm)),
        Field { default: String::new(), ..Field::number("plan_speeds_kmh", "Line speeds", &SPEED_KMH, String::new()) }
            .optional("blank: cruise speed")
            .list(),
        Field::choice("rule", "Recommend", "pays-back", &[("pays-back", "a cut that pays back"), ("most-clear", "the most clear wear"), ("min-cut", "the minimum cut")]),
    ]
}

/// Where a plan's error goes on the page: the planner's own fields by their keys,
/// the wheel's by the calculator's.
fn page_field(field: &str) -> &str {
    match field {
        "speed_kmh" => "plan_speeds_kmh",
        "frequency_hz" => "frequencies_hz",
        "limit_mm" => "diameter_limit_mm",
        other => other,
    }
}

impl PlanInput {
    /// The plan the page asks for: the wheel from the calculator's checked input, the
    /// cuts, speeds and rule from the planner's form (text by [`FORM_KEYS`]; missing
    /// keys take their defaults). Errors name the page's fields.
    pub fn from_forms(calc: &crate::calculator::CalculatorInput, form: &std::collections::BTreeMap<String, String>) -> Result<Self, Errors> {
        let d = PlanInput::default();
        let mut errors = Vec::new();
        let mut num = |key: &str, lim: &Limit, dflt: f64| match form.get(key).map(|t| t.trim()).filter(|t| !t.is_empty()) {
            Some(t) => lim.parse(key, t).unwrap_or_else(|e| {
                errors.push(e);
                dflt
            }),
            None => dflt,
        };
        let min_cut_mm = num("min_cut_mm", &CUT_MM, d.min_cut_mm);
        let max_extra_cut_mm = num("max_extra_cut_mm", &CUT_MM, d.max_extra_cut_mm);
        let step_mm = num("step_mm", &STEP_MM, d.step_mm);
        let speed_kmh = match form.get("plan_speeds_kmh").map(|t| t.trim()).filter(|t| !t.is_empty()) {
            Some(t) => wheel_polygon_core::limits::parse_numbers("plan_speeds_kmh", t, &SPEED_KMH, MAX_SPEEDS, "cruise speeds").unwrap_or_else(|e| {
                errors.push(e);
                vec![calc.speed_kmh]
            }),
            None => vec![calc.speed_kmh],
        };
        let rule = match form.get("rule") {
            Some(t) => Rule::parse("rule", t).unwrap_or_else(|e| {
                errors.push(e);
                d.rule
            }),
            None => d.rule,
        };
        if !errors.is_empty() {
            return Err(Errors(errors));
        }
        let p = PlanInput {
            diameter_mm: calc.diameter_mm,
            speed_kmh,
            frequency_hz: calc.frequencies_hz.clone(),
            tolerance_hz: calc.tolerance_hz,
            min_cut_mm,
            max_extra_cut_mm,
            step_mm,
            limit_mm: calc.diameter_limit_mm,
            diameter_wear_mm_per_100000km: calc.diameter_wear_mm_per_100000km,
            rule,
        };
        p.validate().map_err(|e| Errors(e.0.into_iter().map(|x| Error { field: page_field(&x.field).to_string(), ..x }).collect()))?;
        Ok(p)
    }
}

/// Every candidate's status and clear wear, and the recommended one.
pub fn plan(input: &PlanInput) -> Result<PlanReport, Errors> {
    input.validate()?;
    let start = input.diameter_mm - input.min_cut_mm;
    let count = (input.max_extra_cut_mm / input.step_mm + 1e-9).floor() as usize + 1;
    // Each (speed, f1)'s bands from the deepest candidate's diameter to the minimum cut's.
    let combos: Vec<(f64, f64, Vec<DiameterBand>)> = input
        .speed_kmh
        .iter()
        .flat_map(|&v| input.frequency_hz.iter().map(move |&f| (v, f)))
        .map(|(v, f)| (v, f, diameter_bands(v, f, input.tolerance_hz, input.limit_mm, start)))
        .collect();
    let mut candidates = Vec::with_capacity(count);
    for k in 0..count {
        let extra = (k as f64 * input.step_mm).min(input.max_extra_cut_mm);
        let d = start - extra;
        if d < input.limit_mm {
            break;
        }
        let mut best: Option<(f64, bool, Option<(u32, f64, f64)>)> = None;
        let mut status = Status::Clear;
        for (v, f, bands) in &combos {
            status = status.max(decisions::status_at(d, *v, *f, input.tolerance_hz));
            // One look along the bands gives both the clear wear and the band that binds.
            let (inside, next) = decisions::wear_ahead_in(bands, d, input.limit_mm);
            let (wear, to_limit) = clear_wear_of(inside.as_ref(), next.as_ref(), d, input.limit_mm);
            if best.as_ref().is_none_or(|b| wear < b.0) {
                let binding = inside.map(|b| (b.order, *v, *f)).or(next.map(|n| (n.order, *v, *f)));
                best = Some((wear, to_limit, binding));
            }
        }
        let (wear, to_limit, binding) = best.unwrap_or((0.0, false, None));
        candidates.push(Candidate {
            diameter_mm: d,
            cut_mm: input.min_cut_mm + extra,
            extra_cut_mm: extra,
            status,
            order: binding.map(|b| b.0),
            speed_kmh: binding.map(|b| b.1),
            frequency_hz: binding.map(|b| b.2),
            clear_wear_mm: wear,
            clear_to_limit: to_limit,
            clear_distance_km: input.diameter_wear_mm_per_100000km.map(|r| distance_km(wear, r)),
        });
    }
    let recommended = recommend(&candidates, input.rule);
    Ok(PlanReport { input: input.clone(), candidates, recommended })
}

/// The candidate `rule` chooses (candidates: the minimum cut first, deeper after).
pub fn choose(candidates: &[Candidate], rule: Rule) -> usize {
    let w0 = candidates[0].clear_wear_mm;
    match rule {
        Rule::MinCut => 0,
        Rule::PaysBack => candidates
            .iter()
            .position(|c| c.extra_cut_mm > 0.0 && c.clear_wear_mm - w0 >= c.extra_cut_mm)
            .unwrap_or(0),
        Rule::MostClear => {
            let mut best = 0;
            for (i, c) in candidates.iter().enumerate() {
                if c.clear_wear_mm > candidates[best].clear_wear_mm {
                    best = i;
                }
            }
            best
        }
    }
}

fn recommend(candidates: &[Candidate], rule: Rule) -> Recommended {
    let i = choose(candidates, rule);
    let (c, c0) = (&candidates[i], &candidates[0]);
    let clear = |c: &Candidate| {
        let mut t = format!("{} mm of clear wear", text((c.clear_wear_mm * 10.0).round() / 10.0));
        if let Some(km) = c.clear_distance_km {
            t += &format!(" (about {} km)", decisions::km_text(km));
        }
        if c.clear_to_limit {
            t += ", to the limit";
        }
        t
    };
    let mut reason = if i == 0 {
        format!("turn to {} mm (the minimum cut, {} mm): {}", text(c.diameter_mm), text(c.cut_mm), clear(c))
    } else {
        format!(
            "turn to {} mm ({} mm more than the minimum cut): {} instead of {}",
            text(c.diameter_mm),
            text(c.extra_cut_mm),
            clear(c),
            clear(c0)
        )
    };
    if c.status == Status::On {
        if let (Some(n), Some(v)) = (c.order, c.speed_kmh) {
            reason += &format!("; it runs on the {n}-lobe band at {} km/h", text(v));
        }
        if candidates.iter().all(|k| k.status == Status::On) {
            reason += &format!(
                ", and so does every candidate down to {} mm: a deeper extra cut, another speed or the band's wear-out are the choices",
                text(candidates[candidates.len() - 1].diameter_mm)
            );
        }
    }
    Recommended { diameter_mm: c.diameter_mm, cut_mm: c.cut_mm, rule, rule_text: rule.text().to_string(), reason }
}

impl PlanReport {
    /// The candidates as CSV, the minimum cut first.
    pub fn to_csv(&self) -> String {
        let mut s = format!(
            "# re-profiling plan: {} mm, speeds {} km/h, f1 {} Hz ± {} Hz, limit {} mm; recommended {} mm ({})\n",
            text(self.input.diameter_mm),
            self.input.speed_kmh.iter().map(|v| text(*v)).collect::<Vec<_>>().join(" "),
            self.input.frequency_hz.iter().map(|v| text(*v)).collect::<Vec<_>>().join(" "),
            text(self.input.tolerance_hz),
            text(self.input.limit_mm),
            text(self.recommended.diameter_mm),
            self.recommended.rule.text().split(':').next().unwrap_or_default()
        );
        s += "diameter_mm,cut_mm,extra_cut_mm,status,order,speed_kmh,frequency_hz,clear_wear_mm,clear_to_limit,clear_distance_km\n";
        for c in &self.candidates {
            let o = |x: Option<f64>| x.map(|v| text(v)).unwrap_or_default();
            s += &format!(
                "{:.2},{:.2},{:.2},{},{},{},{},{:.3},{},{}\n",
                c.diameter_mm,
                c.cut_mm,
                c.extra_cut_mm,
                c.status.word(),
                c.order.map(|n| n.to_string()).unwrap_or_default(),
                o(c.speed_kmh),
                o(c.frequency_hz),
                c.clear_wear_mm,
                c.clear_to_limit,
                c.clear_distance_km.map(|k| format!("{k:.0}")).unwrap_or_default()
            );
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input() -> PlanInput {
        PlanInput { diameter_mm: 880.0, min_cut_mm: 2.0, ..PlanInput::default() }
    }

    /// Clear wear by brute force: step down in 1 µm from `d` until any (speed, f1) is on a band.
    fn scan(d: f64, p: &PlanInput) -> f64 {
        let on = |x: f64| p.speed_kmh.iter().any(|&v| p.frequency_hz.iter().any(|&f| decisions::status_at(x, v, f, p.tolerance_hz) == Status::On));
        let mut x = d;
        while x >= p.limit_mm && !on(x) {
            x -= 1e-3;
        }
        (d - x.max(p.limit_mm)).max(0.0)
    }

    #[test]
    fn candidates_match_a_brute_force_scan() {
        for p in [
            input(),
            PlanInput { speed_kmh: vec![300.0, 250.0], ..input() },
            PlanInput { frequency_hz: vec![580.0, 600.0], speed_kmh: vec![310.0, 280.0, 200.0], diameter_mm: 905.0, ..input() },
            PlanInput { diameter_mm: 845.0, min_cut_mm: 5.0, ..input() },
        ] {
            let r = plan(&p).unwrap();
            assert_eq!(r.candidates.len(), 21.min(((p.diameter_mm - p.min_cut_mm - p.limit_mm) / 0.5) as usize + 1));
            for c in &r.candidates {
                let s = scan(c.diameter_mm, &p);
                assert!((c.clear_wear_mm - s).abs() < 1.1e-3, "{} mm: {} vs scan {s}", c.diameter_mm, c.clear_wear_mm);
                assert_eq!(c.clear_wear_mm == 0.0, c.status == Status::On, "{c:?}");
                assert!((c.cut_mm - (p.diameter_mm - c.diameter_mm)).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn each_rule_chooses_as_it_says() {
        // 880 − 6 = 874 mm lies in the 19-lobe band at 300 km/h (861.5 … 876.5 mm): the
        // minimum cut is on a band, clear wear 0; cutting past 861.5 mm buys a gap.
        let p = PlanInput { min_cut_mm: 6.0, max_extra_cut_mm: 20.0, ..input() };
        let r = plan(&p).unwrap();
        assert_eq!(r.candidates[0].status, Status::On);
        assert_eq!(r.candidates[0].clear_wear_mm, 0.0);
        let i = choose(&r.candidates, Rule::PaysBack);
        let c = &r.candidates[i];
        assert!(c.diameter_mm < 861.6 && c.clear_wear_mm >= c.extra_cut_mm, "{c:?}");
        // Every shallower candidate fails the test.
        for s in &r.candidates[1..i] {
            assert!(s.clear_wear_mm < s.extra_cut_mm, "{s:?}");
        }
        assert_eq!(r.recommended.diameter_mm, c.diameter_mm);
        assert!(r.recommended.reason.contains("more than the minimum cut"), "{}", r.recommended.reason);
        let m = choose(&r.candidates, Rule::MostClear);
        assert!(r.candidates.iter().all(|x| x.clear_wear_mm <= r.candidates[m].clear_wear_mm));
        assert_eq!(choose(&r.candidates, Rule::MinCut), 0);
        // A minimum cut already well clear keeps the minimum cut.
        let q = plan(&PlanInput { min_cut_mm: 0.5, max_extra_cut_mm: 2.0, ..input() }).unwrap();
        assert_eq!(choose(&q.candidates, Rule::PaysBack), 0);
    }

    #[test]
    fn bad_plans_name_their_field() {
        let err = |p: PlanInput| {
            let e = plan(&p).unwrap_err();
            (e.0.iter().map(|x| x.field.clone()).collect::<Vec<_>>(), e.to_string())
        };
        let (f, m) = err(PlanInput { min_cut_mm: 60.0, ..input() });
        assert!(f == ["min_cut_mm"] && m.contains("below its limit diameter (830 mm)"), "{f:?} {m}");
        let (f, m) = err(PlanInput { step_mm: 0.001, ..input() });
        assert!(f == ["step_mm"] && m.contains("between 0.01 and 50 mm"), "{f:?} {m}");
        let (f, m) = err(PlanInput { max_extra_cut_mm: 50.0, step_mm: 0.01, ..input() });
        assert!(f == ["step_mm"] && m.contains("5,001 candidates"), "{f:?} {m}");
        let (f, _) = err(PlanInput { speed_kmh: vec![], ..input() });
        assert_eq!(f, ["speed_kmh"]);
        let (f, _) = err(PlanInput { diameter_wear_mm_per_100000km: Some(f64::NAN), ..input() });
        assert_eq!(f, ["diameter_wear_mm_per_100000km"]);
        let (f, _) = err(PlanInput { tolerance_hz: 600.0, ..input() });
        assert_eq!(f, ["tolerance_hz"]);
        // Every bad field at once.
        let (f, _) = err(PlanInput { diameter_mm: 0.0, min_cut_mm: -1.0, limit_mm: 2000.0, ..input() });
        assert_eq!(f, ["diameter_mm", "min_cut_mm", "limit_mm"]);
        assert!(Rule::parse("rule", "deepest").unwrap_err().to_string().contains("pays-back"));
        assert_eq!(Rule::parse("rule", " most-clear ").unwrap(), Rule::MostClear);
    }

    #[test]
    fn distance_follows_the_rate() {
        let r = plan(&PlanInput { diameter_wear_mm_per_100000km: Some(2.0), ..input() }).unwrap();
        for c in &r.candidates {
            assert!((c.clear_distance_km.unwrap() - c.clear_wear_mm * 50_000.0).abs() < 1e-6);
        }
        assert!(r.to_csv().lines().count() == r.candidates.len() + 2);
    }
}
