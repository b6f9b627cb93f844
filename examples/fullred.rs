use wheel_polygon::modal::{ModalSolver, Solver};
use wheel_polygon::rotor::{assemble, wheelset::WheelsetParameters};
fn main() {
    let a = assemble(&WheelsetParameters::default().model()).unwrap();
    let s = ModalSolver::new(&a).unwrap();
    println!("dof {} basis {}", a.dof(), s.basis_size(12, usize::MAX));
    for w in [0.0, 100.0, 200.0, 400.0] {
        let f = s.modes(w, 12, Solver::Full).unwrap();
        let r = s.modes(w, 12, Solver::Reduced(usize::MAX)).unwrap();
        let worst = f.iter().zip(&r).map(|(a, b)| ((a.damped_frequency_hz - b.damped_frequency_hz)/a.damped_frequency_hz).abs()).fold(0.0, f64::max);
        println!("{w}: worst rel {worst:.2e}; {}", f.iter().zip(&r).map(|(a,b)| format!("{:.3}/{:.3} {}", a.damped_frequency_hz, b.damped_frequency_hz, b.label)).collect::<Vec<_>>().join(", "));
    }
    let t = std::time::Instant::now();
    for _ in 0..100 { let s = ModalSolver::new(&a).unwrap(); s.modes(200.0, 12, Solver::Reduced(usize::MAX)).unwrap(); }
    println!("new+modes: {:.3} ms", t.elapsed().as_secs_f64()*10.0);
    let t = std::time::Instant::now();
    for _ in 0..100 { s.modes(200.0, 12, Solver::Reduced(usize::MAX)).unwrap(); }
    println!("modes only: {:.3} ms", t.elapsed().as_secs_f64()*10.0);
    let t = std::time::Instant::now();
    for _ in 0..10 { s.modes(200.0, 12, Solver::Full).unwrap(); }
    println!("full: {:.3} ms", t.elapsed().as_secs_f64()*100.0);
    let speeds: Vec<f64> = (0..100).map(|i| i as f64 * 4.0).collect();
    let t = std::time::Instant::now();
    let c = wheel_polygon::modal::campbell(&s, &speeds, 12, Solver::Reduced(usize::MAX)).unwrap();
    println!("campbell 100: {:.1} ms", t.elapsed().as_secs_f64()*1e3);
    let t = std::time::Instant::now();
    let cf = wheel_polygon::modal::campbell(&s, &speeds, 12, Solver::Full).unwrap();
    println!("campbell full 100: {:.1} ms", t.elapsed().as_secs_f64()*1e3);
    let mut worst: f64 = 0.0;
    for (a, b) in c.iter().zip(&cf) { for (x, y) in a.frequencies_hz.iter().zip(&b.frequencies_hz) { worst = worst.max(((x-y)/y).abs()); } }
    println!("campbell worst rel vs full {worst:.2e}");
    for t in &c { println!("{} {:.1}->{:.1} minmac {:.3}", t.label, t.frequencies_hz[0], t.frequencies_hz[99], t.mac.iter().cloned().fold(1.0, f64::min)); }
}
#[allow(dead_code)]
fn unused() {}
