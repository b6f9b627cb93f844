//! Unit conversions at the edge of the core. The core works in SI (m, m/s, Hz);
//! people type millimetres and kilometres per hour.

/// Metres per second in one kilometre per hour.
pub const M_S_PER_KMH: f64 = 1.0 / 3.6;

pub fn kmh_to_m_s(speed_kmh: f64) -> f64 {
    speed_kmh * M_S_PER_KMH
}

pub fn m_s_to_kmh(speed_m_s: f64) -> f64 {
    speed_m_s * 3.6
}

pub fn mm_to_m(length_mm: f64) -> f64 {
    length_mm * 1e-3
}

pub fn m_to_mm(length_m: f64) -> f64 {
    length_m * 1e3
}

pub fn km_to_m(length_km: f64) -> f64 {
    length_km * 1e3
}

pub fn m_to_km(length_m: f64) -> f64 {
    length_m / 1e3
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        assert!((m_s_to_kmh(kmh_to_m_s(300.0)) - 300.0).abs() < 1e-12);
        assert!((kmh_to_m_s(300.0) - 83.333_333_333).abs() < 1e-8);
        assert_eq!(m_to_mm(mm_to_m(920.0)), 920.0);
        assert_eq!(m_to_km(km_to_m(5000.0)), 5000.0);
    }
}
